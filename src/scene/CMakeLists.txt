# Scenes (issue 6): JSON scene files → built objective, supports and loads → a run with outputs and metrics.
add_library(bendlab_scene
  json_reader.cpp
  scene_parser.cpp
  scene_builder.cpp
  drape_metrics.cpp
  scene_runner.cpp
  output_directory.cpp
  shell_course.cpp
  sze_benchmarks.cpp
)
target_link_libraries(bendlab_scene PUBLIC bendlab_solvers nlohmann_json::nlohmann_json)
