#include <bendlab/energies/model_check.hpp>

#include <random>

#include <bendlab/energies/calibration.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/topology.hpp>

namespace bendlab {

TriangleMesh derivative_check_sheet() {
  return make_rectangle(0.04, 0.03, 4, 3, TriangulationPattern::Jittered, 0.25, 1);
}

QuadGrid derivative_check_grid() { return quad_grid_view(4, 3); }

Eigen::VectorXd derivative_check_state(const TriangleMesh& rest, unsigned seed) {
  double edge_sum = 0.0;
  for (int f = 0; f < rest.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) edge_sum += (rest.V.row(rest.F(f, k)) - rest.V.row(rest.F(f, (k + 1) % 3))).norm();
  const double mean_edge = edge_sum / (3.0 * rest.num_faces());
  const Eigen::RowVector3d centroid = rest.V.colwise().mean();
  const double size = std::sqrt((rest.V.rowwise() - centroid).rowwise().squaredNorm().mean());
  // Only a flat sheet in a z = const plane is rolled (roll_onto_cylinder maps the plane); any other mesh is
  // just perturbed.
  const bool flat = (rest.V.col(2).array() - centroid[2]).abs().maxCoeff() <= 1e-12 * size;
  Eigen::VectorXd x = flat ? as_dof_vector(roll_onto_cylinder(rest.V, 10.0 * size, 0.3)) : as_dof_vector(rest.V);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.2 * mean_edge, 0.2 * mean_edge);
  for (int i = 0; i < x.size(); ++i) x[i] += u(rng);
  return x;
}

DerivativeCheckReport check_model_derivatives(const ModelInfo& model, const TriangleMesh& rest,
                                              const Material& material, unsigned seed, const QuadGrid* grid) {
  const MeshTopology topology = build_topology(rest.F, rest.num_vertices());
  const ModelContext context{rest, topology, material, grid};
  Objective objective(objective_layout(context, {model.id}));
  if (model.is_force_model())  // the energy checks then see an empty energy; the force checks do the work
    objective.add_force_term(model.make_force(context));
  else
    objective.add_term(model.make(context));
  DerivativeCheckOptions options;
  options.seed = seed;
  // Scalar unknowns (edge directors, rad) at uniform values in [−0.2, 0.2]: generic, well inside tan's pole.
  Eigen::VectorXd x = objective.layout().with_zero_scalars(derivative_check_state(rest, seed));
  std::mt19937 rng(seed + 1);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  for (int i = objective.layout().num_position_dofs(); i < x.size(); ++i) x[i] = u(rng);
  return check_derivatives(objective, x, options);
}

}  // namespace bendlab
