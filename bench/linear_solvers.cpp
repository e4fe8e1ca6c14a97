// Newton linear solves on cloth Hessians: the backward-Euler step matrix A = H_psd + M/Δt² of the benchmark sheet
// (bench/sheet.hpp; H element-projected to PSD, lumped masses ρ_A·(1/3 of the incident face areas), Δt = 0.01 s)
// at about 10k, 100k and 1M DOFs, for each solver of solvers/linear_solver.hpp:
//   analyze_factorize — a fresh solver: symbolic analysis + numeric factorization (the first Newton iteration);
//   refactorize       — numeric factorization with the analysis reused (every later iteration and time step);
//   solve             — triangular solves (direct) or the CG iterations (CG).
// Sizes where a solver would take minutes per factorization are left out (docs/performance.md says which).
#include <omp.h>

#include <benchmark/benchmark.h>

#include <bendlab/mesh/curvature.hpp>
#include <bendlab/solvers/linear_solver.hpp>

#include "sheet.hpp"

namespace {

using namespace bendlab;

struct System {
  Eigen::SparseMatrix<double> a;
  Eigen::VectorXd b;
};

// The step matrix of the sheet with about `dofs` DOFs (n × n cells, 3(n + 1)² DOFs), built once per size.
const System& system(int dofs) {
  static std::map<int, std::unique_ptr<System>> cache;
  auto& s = cache[dofs];
  if (!s) {
    s = std::make_unique<System>();
    const int n = static_cast<int>(std::lround(std::sqrt(dofs / 3.0))) - 1;
    const bench::Sheet& sheet = bench::sheet(2 * n * n);
    Eigen::VectorXd g;
    sheet.objective->hessian(sheet.x, g, s->a, HessianOptions{.project_psd = true});
    const Eigen::VectorXd mass = sheet.material.areal_density * barycentric_areas(sheet.mesh);
    const double dt = 0.01;
    for (int i = 0; i < s->a.rows(); ++i) s->a.coeffRef(i, i) += mass[i / 3] / (dt * dt);
    s->b = -g;
  }
  return *s;
}

LinearSolverOptions options(int type) {
  LinearSolverOptions o;
  o.type = static_cast<LinearSolverType>(type);
  return o;
}

void count(benchmark::State& state, const System& s) {
  state.counters["dofs"] = static_cast<double>(s.a.rows());
  state.counters["nnz"] = static_cast<double>(s.a.nonZeros());
  state.counters["peak_rss_MB"] = bench::peak_rss_mb();
}

void analyze_factorize(benchmark::State& state) {
  const System& s = system(static_cast<int>(state.range(1)));
  for (auto _ : state) {
    LinearSolver solver(options(static_cast<int>(state.range(0))));
    if (!solver.factorize(s.a)) state.SkipWithError("factorization failed");
  }
  count(state, s);
}

void refactorize(benchmark::State& state) {
  const System& s = system(static_cast<int>(state.range(1)));
  LinearSolver solver(options(static_cast<int>(state.range(0))));
  solver.factorize(s.a);
  for (auto _ : state)
    if (!solver.factorize(s.a)) state.SkipWithError("factorization failed");
  if (solver.num_analyses() != 1) state.SkipWithError("the symbolic analysis was not reused");
  count(state, s);
}

void solve(benchmark::State& state) {
  const System& s = system(static_cast<int>(state.range(1)));
  LinearSolver solver(options(static_cast<int>(state.range(0))));
  solver.factorize(s.a);
  Eigen::VectorXd x;
  for (auto _ : state)
    if (!solver.solve(s.b, x)) state.SkipWithError("solve failed");
  count(state, s);
  state.counters["cg_iterations"] = solver.last_iterations();
  state.counters["relative_residual"] = (s.a * x - s.b).norm() / s.b.norm();
}

// Solver types in the order of LinearSolverType: 0 cholmod-simplicial, 1 cholmod-supernodal, 2 eigen-ldlt, 3 cg.
void sizes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"solver", "dofs"});
  for (int type = 0; type < 4; ++type)
    for (int dofs : {10000, 100000}) b->Args({type, dofs});
  b->Args({1, 1000000});  // 1M DOFs: only the supernodal factorization finishes in reasonable time here
}

}  // namespace

BENCHMARK(analyze_factorize)->Apply(sizes)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(refactorize)->Apply(sizes)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(solve)->Apply(sizes)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
