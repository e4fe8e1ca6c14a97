#pragma once
// The benchmark sheet: a 1 m × 1 m regular rectangle mesh of about `faces` triangles with the cloth terms
// StVK + GH+03 (default Material), at a smooth out-of-plane ripple (amplitude 5 cm) so that every element is
// bent and stretched. Shared by the assembly and linear-solver benchmarks; built once per size and cached.
#include <sys/resource.h>

#include <cmath>
#include <map>
#include <memory>

#include <bendlab/energies/bending/discrete_shells.hpp>
#include <bendlab/energies/core/objective.hpp>
#include <bendlab/energies/membrane/stvk_triangle.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/topology.hpp>

namespace bendlab::bench {

struct Sheet {
  TriangleMesh mesh;
  MeshTopology topology;
  Material material;
  std::unique_ptr<Objective> objective;
  Eigen::VectorXd x;  ///< the rippled state, 3·#V, m
};

inline const Sheet& sheet(int faces) {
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

/// Peak resident set size of the process so far, in MB (getrusage: kilobytes on Linux).
inline double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

/// Memory of a compressed sparse matrix's arrays in MB: 8-byte values, 4-byte row indices and column starts.
inline double sparse_mb(const Eigen::SparseMatrix<double>& h) {
  return (h.nonZeros() * 12.0 + (h.cols() + 1) * 4.0) / 1e6;
}

}  // namespace bendlab::bench
