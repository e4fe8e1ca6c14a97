bendlab_add_test_binary(test_energies
  core/derivative_check.cpp
  ../common/geometry.cpp
  core/objective.cpp
  core/hand_derived.cpp
  core/second_order.cpp
  core/primitives.cpp
  membrane/stvk_triangle.cpp
  membrane/neo_hookean_triangle.cpp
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
  bending/kl_midedge.cpp
  bending/kirchhoff_plate.cpp
  bending/bridson_force.cpp
  external/gravity.cpp
  external/obstacles.cpp
  robustness.cpp
  registry_facts.cpp
  unit_scale.cpp
  core/material.cpp
)
target_link_libraries(test_energies PRIVATE bendlab_energies)
# core/hand_derived.cpp checks the benchmark yardstick (bench/hand_derived.hpp) against the AD core.
target_include_directories(test_energies PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})

# COS00 (src/energies/shell/) in its own binary: its tests compile and run in a few seconds and do not wait for the
# rest of the energy tests when only the shell changes.
bendlab_add_test_binary(test_shell
  shell/loop_basis.cpp
  shell/subdivision_shell.cpp
  shell/subdivision_shell_plates.cpp
)
target_link_libraries(test_shell PRIVATE bendlab_energies)
target_include_directories(test_shell PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# The director shells (bending/kl_director.hpp) in their own binary: their convergence tests solve for the
# directors (src/solvers/edge_unknowns.hpp), so this binary links the solvers too.
bendlab_add_test_binary(test_director
  bending/kl_director.cpp
)
target_link_libraries(test_director PRIVATE bendlab_solvers bendlab_energies)
target_include_directories(test_director PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# The director shells against Kirchhoff's plates and the heavy elastica (issue 18): their own binary, so that the
# verification solves build and run apart from the model's unit tests.
bendlab_add_test_binary(test_director_plates
  bending/kl_director_plates.cpp
)
target_link_libraries(test_director_plates PRIVATE bendlab_study bendlab_solvers bendlab_energies)
target_include_directories(test_director_plates PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
