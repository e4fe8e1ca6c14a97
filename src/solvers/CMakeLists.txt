# Static and dynamic solvers (issue 3). Ceres (the solver part, with glog) and NLopt are linked here only.
find_package(NLopt CONFIG REQUIRED PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx NO_DEFAULT_PATH)
# CHOLMOD has no CMake config or pkg-config file on Debian 12 (docs/design.md, "Build facts").
find_path(BENDLAB_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(BENDLAB_CHOLMOD_LIBRARY cholmod REQUIRED)
# Spectra (libspectra-dev) is header-only.
find_path(BENDLAB_SPECTRA_INCLUDE_DIR Spectra/SymEigsShiftSolver.h REQUIRED)

add_library(bendlab_solvers
  energy_function.cpp
  dof_map.cpp
  linear_solver.cpp
  line_search.cpp
  solver_options.cpp
  solver_summary.cpp
  newton.cpp
  edge_unknowns.cpp
  residual_newton.cpp
  nlopt_backend.cpp
  ceres_backend.cpp
  ceres_lm_backend.cpp
  clamp_motion.cpp
  static_solver.cpp
  time_integrator.cpp
  frame_writer.cpp
  continuation.cpp
  stability.cpp
  stiffness_sweep.cpp
  wrinkling.cpp
)
target_link_libraries(bendlab_solvers PUBLIC bendlab_energies
                      PRIVATE Ceres::ceres NLopt::nlopt_cxx ${BENDLAB_CHOLMOD_LIBRARY})
target_include_directories(bendlab_solvers PRIVATE ${BENDLAB_CHOLMOD_INCLUDE_DIR} ${BENDLAB_SPECTRA_INCLUDE_DIR})
