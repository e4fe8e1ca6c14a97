#include <bendlab/solvers/stiffness_sweep.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include <Eigen/Eigenvalues>

#include <bendlab/common/error.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/topology.hpp>
#include <bendlab/solvers/dof_map.hpp>
#include <bendlab/solvers/static_solver.hpp>

namespace bendlab {
namespace {

constexpr double kSide = 0.2;  // L, m
constexpr int kCells = 8;

double condition_number(const Objective& objective, const DofMap& dofs, const Eigen::VectorXd& x) {
  Eigen::VectorXd g;
  Eigen::SparseMatrix<double> h, hf;
  objective.hessian(x, g, h);
  dofs.restrict_matrix(h, hf);
  // ~190 free DOFs: a dense symmetric eigen-solve is exact and cheap here.
  const Eigen::VectorXd lambda = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Eigen::MatrixXd(hf)).eigenvalues();
  if (!(lambda.minCoeff() > 0.0)) return std::numeric_limits<double>::infinity();
  return lambda.maxCoeff() / lambda.minCoeff();
}

}  // namespace

std::vector<double> stiffness_ratios() { return {1e2, 1e4, 1e6, 1e8}; }

StiffnessRun run_stiffness_case(const ModelInfo& bending, double ratio) {
  if (bending.kind != ModelKind::Bending)
    throw ParameterError(detail::concat("run_stiffness_case: model `", bending.id, "` is a ",
                                        to_string(bending.kind), " model; a bending model is needed"));
  if (!(ratio > 0.0 && std::isfinite(ratio)))
    throw ParameterError(detail::concat("run_stiffness_case: ratio ", ratio, " must be finite and > 0"));
  const TriangleMesh mesh = make_rectangle(kSide, kSide, kCells, kCells);
  const MeshTopology topology = build_topology(mesh.F, mesh.num_vertices());
  const QuadGrid grid = quad_grid_view(kCells, kCells);
  Material material;  // E h = 2e6 Pa × 5e-4 m = 1000 N/m, ν = 0.3, ρ_A = 0.2 kg/m²
  material.bending_stiffness_override = material.youngs_modulus * material.thickness * kSide * kSide / ratio;
  const ModelContext context{mesh, topology, material, &grid};
  const Objective objective = make_objective(context, {"stvk", bending.id, "gravity"});

  std::vector<int> clamped;  // rows j = 0 and 1: vertex j·(nx+1) + i
  for (int v = 0; v < 2 * (kCells + 1); ++v) clamped.push_back(v);
  const DofMap dofs(objective.num_dofs(), vertex_dofs(clamped));

  StiffnessRun run;
  run.model = bending.id;
  run.ratio = ratio;
  Eigen::VectorXd x = objective.layout().with_zero_scalars(as_dof_vector(mesh.V));  // directors (if any) at rest
  const ObjectiveFunction energy(objective);
  run.summary = solve_static(energy, dofs, x);
  const int tip = kCells * (kCells + 1) + kCells / 2;  // middle of the free edge y = L
  run.tip_sag = -x[3 * tip + 2];
  run.condition_number = condition_number(objective, dofs, x);
  return run;
}

std::string stiffness_sweep_table(const std::vector<double>& ratios) {
  std::ostringstream out;
  out << "| model |";
  for (double s : ratios) {
    char cell[32];
    std::snprintf(cell, sizeof cell, " S = %.0e |", s);
    out << cell;
  }
  out << "\n|---|";
  for (std::size_t k = 0; k < ratios.size(); ++k) out << "---|";
  out << "\n";
  for (const ModelInfo& model : model_registry()) {
    if (model.kind != ModelKind::Bending) continue;
    if (model.is_force_model()) continue;  // a static sweep: a force model has no energy (docs/solvers.md)
    out << "| " << model.id << " |";
    for (double s : ratios) {
      char cell[96];
      try {
        const StiffnessRun r = run_stiffness_case(model, s);
        if (r.summary.converged())
          std::snprintf(cell, sizeof cell, " %d it, κ = %.1e, sag %.3f m |", r.summary.iterations,
                        r.condition_number, r.tip_sag);
        else
          std::snprintf(cell, sizeof cell, " **%s** after %d it |", to_string(r.summary.status).c_str(),
                        r.summary.iterations);
      } catch (const Error& e) {
        std::snprintf(cell, sizeof cell, " **error**: %.60s |", e.what());
      }
      out << cell;
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace bendlab
