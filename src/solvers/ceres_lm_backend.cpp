#include <bendlab/solvers/ceres_lm_backend.hpp>

#include <array>
#include <chrono>
#include <cmath>
#include <vector>

#include <ceres/cost_function.h>
#include <ceres/iteration_callback.h>
#include <ceres/manifold.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <bendlab/common/error.hpp>
#include <bendlab/solvers/detail/ceres_callback.hpp>
#include <bendlab/solvers/detail/free_dof_evaluator.hpp>

namespace bendlab {

namespace {
// Largest stencil and residual count one cost function handles with stack buffers (a Loop-subdivision patch has
// 12 vertices; the library's residual energies have ≤ 4 residuals).
constexpr int kMaxVertices = 16;
constexpr int kMaxResiduals = 16;

// One element of a sum-of-squares term as a Ceres residual block over its vertices' parameter blocks.
class ElementCost final : public ceres::CostFunction {
 public:
  ElementCost(const TermBase& term, int element, int num_vertices)
      : term_(term), element_(element), n_(num_vertices) {
    set_num_residuals(term.num_residuals());
    mutable_parameter_block_sizes()->assign(num_vertices, 3);
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    std::array<double, 3 * kMaxVertices> q;
    for (int k = 0; k < n_; ++k)
      for (int c = 0; c < 3; ++c) q[3 * k + c] = parameters[k][c];
    const int r = num_residuals();
    if (jacobians == nullptr) {
      term_.element_residuals(element_, q.data(), residuals, nullptr);
    } else {
      std::array<double, kMaxResiduals * 3 * kMaxVertices> j;  // r × 3n, row-major
      term_.element_residuals(element_, q.data(), residuals, j.data());
      for (int k = 0; k < n_; ++k) {
        if (jacobians[k] == nullptr) continue;
        for (int i = 0; i < r; ++i)
          for (int c = 0; c < 3; ++c) jacobians[k][3 * i + c] = j[i * 3 * n_ + 3 * k + c];
      }
    }
    // A non-finite residual (a collapsed triangle in a trial step) makes Ceres reject the step and shrink the
    // trust region.
    for (int i = 0; i < r; ++i)
      if (!std::isfinite(residuals[i])) return false;
    return true;
  }

 private:
  const TermBase& term_;
  int element_, n_;
};


constexpr const char* kOtherBackends =
    "newton, nlopt-lbfgs, nlopt-tnewton, nlopt-mma, ceres-lbfgs, ceres-bfgs or ceres-ncg";

// The objective behind `energy`, or ParameterError saying why ceres-lm cannot take the problem.
const Objective& sum_of_squares_objective(const EnergyFunction& energy) {
  const auto* plain = dynamic_cast<const ObjectiveFunction*>(&energy);
  if (plain == nullptr)
    throw ParameterError(detail::concat(
        "ceres-lm: the energy is not a plain Objective (ObjectiveFunction): a load-scaled function adds a dead "
        "load λfᵀx, which is linear in x, and a time step's incremental potential adds inertia, which is not "
        "exposed as residuals — neither is a sum of squares ½|r|²; solve it with ", kOtherBackends));
  std::string offending;
  for (const auto& term : plain->objective().terms())
    if (term->num_residuals() == 0 && term->elements().num_elements > 0)
      offending += (offending.empty() ? "`" : ", `") + term->name() + "`";
  if (!offending.empty())
    throw ParameterError(detail::concat(
        "ceres-lm needs every term to be a sum of squares ½|r_e|²; not one: ", offending,
        " (gravity and other loads are linear in x; stvk with ν < 0 subtracts a square). The sum-of-squares "
        "models are those whose term has residuals (residual_evaluator.hpp: stvk with ν >= 0, BW98, GH+03). "
        "Solve this problem with ", kOtherBackends));
  return plain->objective();
}

ceres::LinearSolverType ceres_type(LeastSquaresLinearSolver solver) {
  switch (solver) {
    case LeastSquaresLinearSolver::SparseNormalCholesky: return ceres::SPARSE_NORMAL_CHOLESKY;
    case LeastSquaresLinearSolver::Cgnr: return ceres::CGNR;
    case LeastSquaresLinearSolver::DenseQr: return ceres::DENSE_QR;
  }
  return ceres::SPARSE_NORMAL_CHOLESKY;
}
}  // namespace

SolverSummary ceres_lm_solve(const EnergyFunction& energy, const DofMap& dofs, Eigen::VectorXd& x,
                             const SolverOptions& options) {
  options.validate();
  if (options.backend != SolverBackend::CeresLevenbergMarquardt)
    throw ParameterError(detail::concat("ceres_lm_solve: SolverOptions::backend = ", to_string(options.backend),
                                        " is not ceres-lm"));
  BENDLAB_REQUIRE(x.size() == energy.num_dofs() && dofs.num_dofs() == energy.num_dofs(), "x has ", x.size(),
                  " entries, the energy ", energy.num_dofs(), ", the DofMap ", dofs.num_dofs());
  const Objective& objective = sum_of_squares_objective(energy);

  const auto t0 = std::chrono::steady_clock::now();
  SolverSummary s;
  s.backend = to_string(options.backend);
  detail::FreeDofEvaluator evaluator(energy, dofs, x, options, s);
  auto finish = [&] {
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return s;
  };
  const Eigen::VectorXd xf0 = dofs.restrict(x);
  if (!evaluator.start(xf0.data())) return finish();
  evaluator.rethrow_pending();  // a stop requested at the initial record: x is still the start
  const double target = evaluator.gradient_target();
  if (s.initial_gradient_norm <= target) {
    s.status = SolverStatus::Converged;
    s.message = detail::concat("|g| <= ", target, " at the start");
    s.final_energy = s.initial_energy;
    s.final_gradient_norm = s.initial_gradient_norm;
    return finish();
  }

  // Parameter blocks point into y, Ceres' working copy of x.
  Eigen::VectorXd y = x;
  ceres::Problem::Options po;  // takes ownership of cost functions and manifolds
  ceres::Problem problem(po);
  std::vector<bool> added(objective.num_vertices(), false);
  for (const auto& term : objective.terms()) {
    const ElementList elements = term->elements();
    BENDLAB_REQUIRE(elements.stencil_size <= kMaxVertices && term->num_residuals() <= kMaxResiduals, "term `",
                    term->name(), "` has ", elements.stencil_size, " vertices and ", term->num_residuals(),
                    " residuals per element; ceres-lm handles up to ", kMaxVertices, " and ", kMaxResiduals);
    std::vector<double*> blocks(elements.stencil_size);
    for (int e = 0; e < elements.num_elements; ++e) {
      for (int k = 0; k < elements.stencil_size; ++k) {
        const int v = elements.element(e)[k];
        blocks[k] = y.data() + 3 * v;
        added[v] = true;
      }
      problem.AddResidualBlock(new ElementCost(*term, e, elements.stencil_size), nullptr, blocks);
    }
  }
  for (int v = 0; v < objective.num_vertices(); ++v) {
    if (!added[v]) continue;
    std::vector<int> fixed;
    for (int c = 0; c < 3; ++c)
      if (dofs.is_fixed(3 * v + c)) fixed.push_back(c);
    if (fixed.size() == 3) {
      problem.SetParameterBlockConstant(y.data() + 3 * v);
    } else if (!fixed.empty()) {
      problem.SetManifold(y.data() + 3 * v, new ceres::SubsetManifold(3, fixed));
    }
  }

  detail::CeresCallback callback(evaluator, target, true);
  ceres::Solver::Options o;
  o.minimizer_type = ceres::TRUST_REGION;
  o.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  o.linear_solver_type = ceres_type(options.lm_linear_solver);
  o.initial_trust_region_radius = options.lm_initial_trust_region_radius;
  o.max_num_iterations = options.max_iterations;
  o.function_tolerance = options.function_tolerance;
  o.gradient_tolerance = 0.0;  // our test, in the callback
  o.parameter_tolerance = options.step_tolerance;
  o.num_threads = options.lm_num_threads;
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  o.callbacks.push_back(&callback);
  std::string invalid;
  if (!o.IsValid(&invalid)) throw ParameterError("ceres-lm: Ceres rejected the options: " + invalid);
  ceres::Solver::Summary cs;
  ceres::Solve(o, &problem, &cs);

  s.iterations = cs.iterations.empty() ? 0 : static_cast<int>(cs.iterations.size()) - 1;
  s.function_evaluations += cs.num_residual_evaluations;
  s.gradient_evaluations += cs.num_jacobian_evaluations;
  s.linear_solver_seconds = std::max(0.0, cs.linear_solver_time_in_seconds);
  const std::string steps = detail::concat(" (", cs.num_successful_steps, " successful, ",
                                           cs.num_unsuccessful_steps, " rejected steps)");
  if (callback.converged) {
    s.status = SolverStatus::Converged;
    s.message = detail::concat("|g| <= ", target, steps);
  } else if (cs.termination_type == ceres::CONVERGENCE || cs.termination_type == ceres::USER_SUCCESS) {
    s.status = SolverStatus::Converged;
    s.message = "Ceres: " + cs.message + steps;
  } else if (cs.termination_type == ceres::NO_CONVERGENCE) {
    s.status = SolverStatus::IterationLimit;
    s.message = "Ceres: " + cs.message + steps;
  } else {
    // FAILURE: Ceres could not evaluate or solve (a linear-solver failure, or residuals non-finite at every
    // trial); y is still its last accepted, finite state.
    s.status = SolverStatus::LinearSolverFailed;
    s.message = "Ceres failed: " + cs.message + steps;
  }
  x = y;
  evaluator.rethrow_pending();  // the callback's exception (an interrupt), now that x holds the last state
  // The final energy and gradient norm as every back end reports them: from the energy itself.
  Eigen::VectorXd g;
  s.final_energy = energy.gradient(x, g);
  ++s.function_evaluations;
  ++s.gradient_evaluations;
  s.final_gradient_norm = dofs.restrict(g).norm();
  return finish();
}

}  // namespace bendlab
