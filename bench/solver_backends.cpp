// The static back ends on one drape: examples/scenes/pinned_sheet.json (a 0.5 m square sheet, stvk + GH+03,
// pinned at the two corners of its y = 0 edge, released flat under gravity) solved at the full load from the
// flat start by each back end of solve_static that can take it (ceres-lm cannot: gravity is not a sum of
// squares, docs/solvers.md). One solve per back end (Iterations(1)); the counters say what it reached — status
// (1 = converged), iterations, evaluations, final energy and |g|, the lowest point — and the time is the solve's.
// docs/solvers.md ("Drape") has the table and the reading.
//
//   build/bench/bench_solver_backends [--benchmark_filter=newton]
//
// The scene's own solver options are kept (max_step 0.05 m for Newton) except the iteration limit, raised for the
// gradient back ends, which need thousands of iterations on this drape.
#include <algorithm>
#include <memory>
#include <string>

#include <benchmark/benchmark.h>

#include <bendlab/scene/scene_builder.hpp>
#include <bendlab/scene/scene_parser.hpp>
#include <bendlab/solvers/energy_function.hpp>
#include <bendlab/solvers/static_solver.hpp>

namespace {

using namespace bendlab;

// `psd` matters to Newton only.
void drape(benchmark::State& state, const std::string& backend, PsdStrategy psd) {
  Scene scene = read_scene(BENDLAB_EXAMPLE_SCENES "/pinned_sheet.json");
  const std::unique_ptr<BuiltScene> built = build_scene(scene);
  SolverOptions options = scene.static_solve->solver;
  options.backend = solver_backend_from_string(backend);
  options.psd = psd;
  options.max_iterations = 50000;
  const ObjectiveFunction internal(built->objective);
  const LoadScaledFunction total(internal, built->load, 1.0);
  SolverSummary s;
  Eigen::VectorXd x;
  for (auto _ : state) {
    x = built->start;
    s = solve_static(total, built->dofs, x, options);
  }
  if (!s.usable) state.SkipWithError(("not usable: " + s.message).c_str());
  state.counters["free_dofs"] = built->dofs.num_free();
  state.counters["converged"] = s.converged() ? 1.0 : 0.0;
  state.counters["iterations"] = s.iterations;
  state.counters["evaluations"] = s.function_evaluations;
  state.counters["final_energy_J"] = s.final_energy;
  state.counters["final_gradient_norm"] = s.final_gradient_norm;
  state.counters["linear_solve_s"] = s.linear_solver_seconds;
  double lowest = 0.0;
  for (int v = 0; v < built->rest.num_vertices(); ++v) lowest = std::min(lowest, x[3 * v + 2]);
  state.counters["lowest_z_m"] = lowest;
}

}  // namespace

BENCHMARK_CAPTURE(drape, newton_project, std::string("newton"), PsdStrategy::ProjectElements)
    ->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(drape, newton_shift, std::string("newton"), PsdStrategy::DiagonalShift)
    ->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(drape, newton_hybrid, std::string("newton"), PsdStrategy::Hybrid)
    ->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(drape, nlopt_lbfgs, std::string("nlopt-lbfgs"), PsdStrategy::Hybrid)
    ->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(drape, nlopt_tnewton, std::string("nlopt-tnewton"), PsdStrategy::Hybrid)
    ->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(drape, ceres_lbfgs, std::string("ceres-lbfgs"), PsdStrategy::Hybrid)
    ->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
BENCHMARK_MAIN();
