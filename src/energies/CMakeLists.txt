# Each energy lives in its own translation unit (its explicit Term<E> instantiation): GCC stops inlining Jet
# code when many kernels share a TU, which made the same code ~5x slower (../shared/TOOLCHAIN.md).
add_library(bendlab_energies
  core/coloring.cpp
  core/derivative_check.cpp
  core/hessian_pattern.cpp
  core/material.cpp
  core/model.cpp
  core/objective.cpp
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
  membrane/stvk_triangle.cpp
  external/gravity.cpp
  calibration.cpp
  model_check.cpp
  robustness.cpp
  registry.cpp
)
target_link_libraries(bendlab_energies PUBLIC bendlab_mesh bendlab_options OpenMP::OpenMP_CXX)
