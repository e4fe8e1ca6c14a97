#include <bendlab/scene/sze_cantilever.hpp>

#include <algorithm>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/core/objective.hpp>
#include <bendlab/energies/registry.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/topology.hpp>
#include <bendlab/solvers/continuation.hpp>
#include <bendlab/solvers/energy_function.hpp>

namespace bendlab {

std::vector<TipPoint> sze_cantilever_path(const std::string& model_id, int nx, int steps) {
  if (nx < 4 || steps < 1)
    throw ParameterError(detail::concat("sze_cantilever_path: nx = ", nx, " must be >= 4 and steps = ", steps,
                                        " >= 1"));
  constexpr double kLength = 10.0, kWidth = 1.0, kMaxLoad = 4.0;
  const int ny = std::max(2, nx / 8);
  const double dx = kLength / nx;
  TriangleMesh mesh = make_rectangle(kLength + dx, kWidth, nx + 1, ny);
  mesh.V.col(0).array() -= dx;
  Material material;
  material.youngs_modulus = 1.2e6;
  material.poisson_ratio = 0.0;
  material.thickness = 0.1;
  std::vector<int> fixed, tip;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (mesh.V(v, 0) < 1e-9)
      for (int c = 0; c < 3; ++c) fixed.push_back(3 * v + c);
    if (mesh.V(v, 0) > kLength - 1e-9) tip.push_back(v);
  }
  // The end force as a uniform line load: trapezoidal nodal shares (half at the two corners).
  Eigen::VectorXd load = Eigen::VectorXd::Zero(3 * mesh.num_vertices());
  for (int v : tip) {
    const bool corner = mesh.V(v, 1) < 1e-9 || mesh.V(v, 1) > kWidth - 1e-9;
    load[3 * v + 2] = kMaxLoad / ny * (corner ? 0.5 : 1.0);
  }
  const MeshTopology topology = build_topology(mesh.F, mesh.num_vertices());
  Objective objective(mesh.num_vertices());
  const ModelContext context{mesh, topology, material};
  objective.add_term(find_model("stvk").make(context));
  objective.add_term(find_model(model_id).make(context));
  const ObjectiveFunction internal(objective);
  const DofMap dofs(objective.num_dofs(), fixed);
  const Eigen::VectorXd rest = as_dof_vector(mesh.V);
  Eigen::VectorXd x = rest;
  std::vector<TipPoint> path{TipPoint{0.0, 0.0, 0.0, true}};
  for (const EquilibriumPoint& p : load_stepping(internal, load, dofs, x, 1.0, steps)) {
    TipPoint t{p.load_factor * kMaxLoad, 0.0, 0.0, p.converged};
    for (int v : tip) {
      t.minus_u -= (p.x[3 * v] - rest[3 * v]) / tip.size();
      t.w += (p.x[3 * v + 2] - rest[3 * v + 2]) / tip.size();
    }
    path.push_back(t);
  }
  return path;
}

}  // namespace bendlab
