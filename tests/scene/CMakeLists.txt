bendlab_add_test_binary(test_scene
  drape_metrics.cpp
  scene_parser.cpp
  cusick.cpp
  examples.cpp
  shell_course.cpp
  supports.cpp
  nested.cpp
  limit_surface.cpp
  faults.cpp
)
target_link_libraries(test_scene PRIVATE bendlab_scene)
