#include <bendlab/study/bending_evaluation.hpp>

#include <chrono>
#include <cmath>

#include <bendlab/energies/core/objective.hpp>
#include <bendlab/mesh/topology.hpp>
#include <bendlab/solvers/edge_unknowns.hpp>

namespace bendlab {

BendingEvaluation evaluate_bending(const ModelInfo& model, const TriangleMesh& rest, const QuadGrid* grid,
                                   const Material& material, const Positions& deformed) {
  using Clock = std::chrono::steady_clock;
  const auto seconds = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  };
  const Clock::time_point t0 = Clock::now();
  const MeshTopology topology = build_topology(rest.F, rest.num_vertices());
  const ModelContext context{rest, topology, material, grid};
  Objective objective(objective_layout(context, {model.id}));
  objective.add_term(model.make(context));
  objective.pattern();  // the Hessian pattern is built once per topology: part of building, not of assembly
  Eigen::VectorXd x = objective.layout().with_zero_scalars(as_dof_vector(deformed));
  // A director model's state is the deformed positions with the directors that belong to them (all free).
  if (objective.layout().num_scalars > 0) minimise_scalar_unknowns(objective, x);
  const Clock::time_point t1 = Clock::now();
  Eigen::VectorXd g;
  Eigen::SparseMatrix<double> h;
  BendingEvaluation e;
  e.energy = objective.hessian(x, g, h);
  const Clock::time_point t2 = Clock::now();
  e.build_seconds = seconds(t0, t1);
  e.hessian_seconds = seconds(t1, t2);
  e.dofs = objective.num_dofs();
  return e;
}

StudyRun energy_ratio_run(const ModelInfo& model, const std::string& pattern, int resolution,
                          const BendingEvaluation& e, double ratio) {
  StudyRun r;
  r.model = model.id;
  r.pattern = pattern;
  r.resolution = resolution;
  r.dofs = e.dofs;
  r.converged = true;
  r.seconds = e.build_seconds + e.hessian_seconds;
  r.evaluation_seconds = e.hessian_seconds;
  r.quantity = ratio;
  r.reference = 1.0;
  r.error = std::abs(ratio - 1.0);
  r.note = "evaluation only: seconds = build the term + one Hessian assembly";
  return r;
}

}  // namespace bendlab
