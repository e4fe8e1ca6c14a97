bendlab_add_test_binary(test_energies
  core/derivative_check.cpp
  ../common/geometry.cpp
  core/objective.cpp
  core/hand_derived.cpp
  membrane/stvk_triangle.cpp
  bending/discrete_shells.cpp
  bending/baraff_witkin.cpp
  bending/volino.cpp
  bending/quadratic_bending.cpp
  bending/breen.cpp
  bending/eberhardt.cpp
  bending/eischen_bigliani.cpp
  bending/choi_ko.cpp
  bending/etzmuss.cpp
  bending/mean_curvature.cpp
  bending/umbrella.cpp
  external/gravity.cpp
  external/obstacles.cpp
  robustness.cpp
)
target_link_libraries(test_energies PRIVATE bendlab_energies)
# core/hand_derived.cpp checks the benchmark yardstick (bench/hand_derived.hpp) against the AD core.
target_include_directories(test_energies PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
