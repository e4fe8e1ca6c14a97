#pragma once
// The static plate solve the director-shell tests share (kl_director.cpp, kl_director_plates.cpp): a flat mesh
// under a transverse dead load, supported by held vertices and clamped boundary edges.
#include <string>
#include <vector>

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include <bendlab/energies/registry.hpp>
#include <bendlab/mesh/topology.hpp>
#include <bendlab/solvers/dof_map.hpp>
#include <bendlab/solvers/energy_function.hpp>
#include <bendlab/solvers/newton.hpp>
#include <bendlab/solvers/time_integrator.hpp>

namespace bendlab::test {

// The dead load (3 entries per vertex, N) of a uniform transverse pressure q (N/m², along −z) on the lumped vertex
// areas of `mesh`.
inline Eigen::VectorXd uniform_transverse_load(const TriangleMesh& mesh, double q) {
  Eigen::VectorXd load = Eigen::VectorXd::Zero(3 * mesh.num_vertices());
  const Eigen::VectorXd area = lumped_masses(mesh, 1.0);  // 3 entries per vertex: its lumped area (m²)
  for (int v = 0; v < mesh.num_vertices(); ++v) load[3 * v + 2] = -q * area[3 * v];
  return load;
}

// The equilibrium of `stvk` + the director model `model` on the flat `mesh` under the dead load `position_load`
// (3 entries per vertex, N), with `held_vertices` held and the boundary edges `clamped_edges` clamped (in the
// context, and their directors held at 0): Newton to |g| <= 1e-10 |g0|, required to converge. The full state
// (positions, directors).
inline Eigen::VectorXd solve_director_plate(const TriangleMesh& mesh, const MeshTopology& topology,
                                            const Material& material, const std::string& model,
                                            const std::vector<int>& held_vertices,
                                            const std::vector<int>& clamped_edges,
                                            const Eigen::VectorXd& position_load) {
  const ModelContext context{mesh, topology, material, nullptr, &clamped_edges};
  const Objective objective = make_objective(context, {"stvk", model});
  const DofLayout& layout = objective.layout();
  std::vector<int> fixed = vertex_dofs(held_vertices);
  for (int e : clamped_edges) fixed.push_back(layout.num_position_dofs() + e);
  const DofMap dofs(layout.num_dofs(), fixed);
  Eigen::VectorXd load = Eigen::VectorXd::Zero(layout.num_dofs());
  load.head(layout.num_position_dofs()) = position_load;
  const ObjectiveFunction base(objective);
  const LoadScaledFunction loaded(base, load);
  Eigen::VectorXd x = layout.with_zero_scalars(as_dof_vector(mesh.V));
  SolverOptions options;
  options.gradient_tolerance = 1e-10;
  const SolverSummary summary = newton_solve(loaded, dofs, x, options);
  INFO(summary.report());
  REQUIRE(summary.converged());
  return x;
}

}  // namespace bendlab::test
