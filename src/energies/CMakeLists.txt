# Each energy lives in its own translation unit (its explicit Term<E> instantiation): GCC's inlining limits are
# per TU, and the AD code is fast only when inlined (docs/design.md, "Build facts").
add_library(bendlab_energies
  core/coloring.cpp
  core/derivative_check.cpp
  core/hessian_pattern.cpp
  core/material.cpp
  core/model.cpp
  core/objective.cpp
  core/ring_term.cpp
  bending/hinge_rest.cpp
  bending/discrete_shells.cpp
  bending/baraff_witkin.cpp
  bending/volino.cpp
  bending/quadratic_bending.cpp
  bending/thread_rest.cpp
  bending/breen.cpp
  bending/eberhardt.cpp
  bending/eischen_bigliani.cpp
  bending/choi_ko.cpp
  bending/etzmuss.cpp
  bending/mean_curvature.cpp
  bending/umbrella.cpp
  bending/kl_midedge.cpp
  bending/kl_director.cpp
  bending/kl_director_tan.cpp
  bending/kl_director_sin.cpp
  bending/kirchhoff_plate.cpp
  bending/bridson_force.cpp
  membrane/triangle_rest.cpp
  membrane/stvk_triangle.cpp
  membrane/neo_hookean_triangle.cpp
  shell/loop_basis.cpp
  shell/loop_patch.cpp
  shell/subdivision_shell.cpp
  external/gravity.cpp
  external/obstacle.cpp
  external/obstacle_barrier.cpp
  external/end_moment.cpp
  calibration.cpp
  model_check.cpp
  robustness.cpp
  registry.cpp
)
target_link_libraries(bendlab_energies PUBLIC bendlab_mesh bendlab_options OpenMP::OpenMP_CXX)
# One-ring models (core/ring_term.hpp): the second-order variable vector of the valence-12 bucket, 36 ×
# SecondOrder<36> = 202 464 bytes, is above Eigen's 131 072-byte compile-time check on fixed-size stack objects;
# still needed (umbrella.cpp fails to compile without it). The stack itself is large enough: 8 MB threads.
set_source_files_properties(bending/etzmuss.cpp bending/mean_curvature.cpp bending/umbrella.cpp
  PROPERTIES COMPILE_DEFINITIONS EIGEN_STACK_ALLOCATION_LIMIT=2097152)
