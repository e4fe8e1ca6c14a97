// Assembly of energy + gradient + Hessian of a sheet (StVK + discrete shells, bench/sheet.hpp) at 10k / 100k /
// 1M faces, with 1 and 2 threads. The pattern is built once (outside the timed loop), values written in place.
#include <omp.h>

#include <benchmark/benchmark.h>

#include "sheet.hpp"

namespace {

using namespace bendlab;

void energy_gradient_hessian(benchmark::State& state) {
  const bench::Sheet& s = bench::sheet(static_cast<int>(state.range(0)));
  omp_set_num_threads(static_cast<int>(state.range(1)));
  const HessianOptions options{.project_psd = state.range(2) != 0};
  Eigen::VectorXd g;
  Eigen::SparseMatrix<double> h;
  s.objective->hessian(s.x, g, h, options);  // give h its pattern once
  for (auto _ : state) benchmark::DoNotOptimize(s.objective->hessian(s.x, g, h, options));
  state.counters["faces"] = s.mesh.num_faces();
  state.counters["threads"] = static_cast<double>(state.range(1));
  state.counters["hessian_nnz"] = static_cast<double>(h.nonZeros());
  state.counters["hessian_MB"] = bench::sparse_mb(h);
  state.counters["peak_rss_MB"] = bench::peak_rss_mb();
}

}  // namespace

// Arguments: faces, threads, PSD projection (0/1).
BENCHMARK(energy_gradient_hessian)
    ->ArgNames({"faces", "threads", "psd"})
    ->ArgsProduct({{10000, 100000, 1000000}, {1, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0);
