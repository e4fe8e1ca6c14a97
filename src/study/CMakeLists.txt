# The speed-against-error study (issue 9): one problem per file, a runner over the model registry.
add_library(bendlab_study
  study_problem.cpp
  timed_energy.cpp
  bending_evaluation.cpp
  heavy_elastica.cpp
  cylinder_problem.cpp
  sphere_cap_problem.cpp
  cantilever_problem.cpp
  cusick_problem.cpp
  shell_course_problem.cpp
  study_runner.cpp
)
target_link_libraries(bendlab_study PUBLIC bendlab_scene)
