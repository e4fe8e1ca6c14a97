// Assembly of energy + gradient + Hessian of a sheet (StVK + discrete shells) at 10k / 100k / 1M faces,
// with 1 and 2 threads. The pattern is built once (outside the timed loop), values written in place.
#include <omp.h>

#include <cmath>
#include <map>
#include <memory>

#include <benchmark/benchmark.h>

#include <bendlab/energies/bending/discrete_shells.hpp>
#include <bendlab/energies/membrane/stvk_triangle.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/topology.hpp>

namespace {

using namespace bendlab;

struct Sheet {
  TriangleMesh mesh;
  MeshTopology topology;
  Material material;
  std::unique_ptr<Objective> objective;
  Eigen::VectorXd x;
};

const Sheet& sheet(int faces) {
  static std::map<int, std::unique_ptr<Sheet>> cache;
  auto& s = cache[faces];
  if (!s) {
    s = std::make_unique<Sheet>();
    const int n = static_cast<int>(std::lround(std::sqrt(faces / 2.0)));
    s->mesh = make_rectangle(1.0, 1.0, n, n, TriangulationPattern::Regular);
    s->topology = build_topology(s->mesh.F, s->mesh.num_vertices());
    s->objective = std::make_unique<Objective>(s->mesh.num_vertices());
    const ModelContext context{s->mesh, s->topology, s->material};
    s->objective->add_term(make_stvk_term(context));
    s->objective->add_term(make_discrete_shells_term(context));
    s->x = as_dof_vector(s->mesh.V);
    for (int i = 0; i < s->mesh.num_vertices(); ++i)
      s->x[3 * i + 2] = 0.05 * std::sin(7.0 * s->x[3 * i]) * std::cos(5.0 * s->x[3 * i + 1]);
    s->objective->pattern();
  }
  return *s;
}

void energy_gradient_hessian(benchmark::State& state) {
  const Sheet& s = sheet(static_cast<int>(state.range(0)));
  omp_set_num_threads(static_cast<int>(state.range(1)));
  Eigen::VectorXd g;
  Eigen::SparseMatrix<double> h;
  s.objective->hessian(s.x, g, h);  // give h its pattern once
  for (auto _ : state) benchmark::DoNotOptimize(s.objective->hessian(s.x, g, h));
  state.counters["faces"] = s.mesh.num_faces();
  state.counters["hessian_nnz"] = static_cast<double>(h.nonZeros());
  state.counters["hessian_MB"] = h.nonZeros() * 12.0 / 1e6;  // 8-byte value + 4-byte row index
}

}  // namespace

BENCHMARK(energy_gradient_hessian)
    ->ArgsProduct({{10000, 100000, 1000000}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);
