find_package(benchmark REQUIRED)

# Per-element value / gradient / Hessian / PSD costs of each energy and of each core strategy, against
# hand-derived references written here only, as the yardstick (issue: performance).
add_executable(bench_elements element_derivatives.cpp)
target_link_libraries(bench_elements PRIVATE bendlab_energies benchmark::benchmark_main)

# Assembly of value + gradient + Hessian on sheets of 10k, 100k, 1M faces, 1 and 2 threads.
add_executable(bench_assembly assembly.cpp)
target_link_libraries(bench_assembly PRIVATE bendlab_energies benchmark::benchmark_main)

# Newton linear solves (factorization with and without the symbolic analysis, solve) at 10k, 100k, 1M DOFs.
add_executable(bench_linear_solvers linear_solvers.cpp)
target_link_libraries(bench_linear_solvers PRIVATE bendlab_solvers benchmark::benchmark_main)

# The static back ends (Newton with each PSD strategy, NLopt, Ceres) on the pinned-sheet drape of
# examples/scenes/pinned_sheet.json, one solve each (docs/solvers.md, "Drape").
add_executable(bench_solver_backends solver_backends.cpp)
target_link_libraries(bench_solver_backends PRIVATE bendlab_scene benchmark::benchmark)
target_compile_definitions(bench_solver_backends PRIVATE BENDLAB_EXAMPLE_SCENES="${PROJECT_SOURCE_DIR}/examples/scenes")

# Per-element value / gradient / Hessian / Hessian+PSD (force models: force / force Jacobian) of every model in
# the registry, one thread, on the sheet of model_sheet.hpp.
add_executable(bench_models model_elements.cpp)
target_link_libraries(bench_models PRIVATE bendlab_energies benchmark::benchmark)

# The cost of one AD Hessian at -O0 against the build type's optimisation (docs/design.md, "Build facts"): the
# reason the build defaults to Release. A plain program (no Google Benchmark), built twice from one source.
add_executable(bench_optimization optimization_level.cpp)
target_link_libraries(bench_optimization PRIVATE bendlab_options)
add_executable(bench_optimization_O0 optimization_level.cpp)
target_link_libraries(bench_optimization_O0 PRIVATE bendlab_options)
target_compile_options(bench_optimization_O0 PRIVATE -O0)
