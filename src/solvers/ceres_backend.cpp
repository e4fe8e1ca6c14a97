#include <bendlab/solvers/ceres_backend.hpp>

#include <chrono>

#include <ceres/gradient_problem.h>
#include <ceres/gradient_problem_solver.h>
#include <ceres/iteration_callback.h>
#include <glog/logging.h>

#include <bendlab/solvers/detail/ceres_callback.hpp>
#include <bendlab/solvers/detail/free_dof_evaluator.hpp>

namespace bendlab {

namespace {
class Function final : public ceres::FirstOrderFunction {
 public:
  Function(detail::FreeDofEvaluator& evaluator, int n) : evaluator_(evaluator), n_(n) {}
  bool Evaluate(const double* parameters, double* cost, double* gradient) const override {
    *cost = evaluator_.evaluate(parameters, gradient);
    return std::isfinite(*cost);  // false: Ceres' line search steps back
  }
  int NumParameters() const override { return n_; }

 private:
  detail::FreeDofEvaluator& evaluator_;
  int n_;
};


// Ceres reports through glog; a line-search warning on stderr is noise to a user who reads our summary.
class QuietGlog {
 public:
  QuietGlog() : saved_(FLAGS_minloglevel) { FLAGS_minloglevel = 2; }
  ~QuietGlog() { FLAGS_minloglevel = saved_; }

 private:
  int saved_;
};
}  // namespace

SolverSummary ceres_solve(const EnergyFunction& energy, const DofMap& dofs, Eigen::VectorXd& x,
                          const SolverOptions& options) {
  options.validate();
  BENDLAB_REQUIRE(x.size() == energy.num_dofs() && dofs.num_dofs() == energy.num_dofs(), "x has ", x.size(),
                  " entries, the energy ", energy.num_dofs(), ", the DofMap ", dofs.num_dofs());
  ceres::GradientProblemSolver::Options o;
  switch (options.backend) {
    case SolverBackend::CeresLbfgs: o.line_search_direction_type = ceres::LBFGS; break;
    case SolverBackend::CeresBfgs: o.line_search_direction_type = ceres::BFGS; break;
    case SolverBackend::CeresNonlinearCg: o.line_search_direction_type = ceres::NONLINEAR_CONJUGATE_GRADIENT; break;
    default:
      throw ParameterError(detail::concat("ceres_solve: SolverOptions::backend = ", to_string(options.backend),
                                          " is not a Ceres back end (ceres-lbfgs, ceres-bfgs, ceres-ncg)"));
  }
  const auto t0 = std::chrono::steady_clock::now();
  SolverSummary s;
  s.backend = to_string(options.backend);
  detail::FreeDofEvaluator evaluator(energy, dofs, x, options, s);
  Eigen::VectorXd xf = dofs.restrict(x);
  auto finish = [&] {
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return s;
  };
  if (!evaluator.start(xf.data())) return finish();
  evaluator.rethrow_pending();  // a stop requested at the initial record: x is still the start
  const double target = evaluator.gradient_target();

  detail::CeresCallback callback(evaluator, target, false);
  o.line_search_type = ceres::WOLFE;
  o.max_lbfgs_rank = options.lbfgs_memory;
  o.max_num_iterations = options.max_iterations;
  o.function_tolerance = options.function_tolerance;
  o.gradient_tolerance = 0.0;   // our test, in the callback
  o.parameter_tolerance = 0.0;
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  o.callbacks.push_back(&callback);
  ceres::GradientProblem problem(new Function(evaluator, dofs.num_free()));
  ceres::GradientProblemSolver::Summary cs;
  {
    QuietGlog quiet;
    ceres::Solve(o, problem, xf.data(), &cs);
  }
  if (callback.converged || s.initial_gradient_norm <= target) {
    s.status = SolverStatus::Converged;
    s.message = detail::concat("|g| <= ", target);
  } else if (cs.termination_type == ceres::CONVERGENCE || cs.termination_type == ceres::USER_SUCCESS) {
    s.status = SolverStatus::Converged;
    s.message = "Ceres: " + cs.message;
  } else if (cs.termination_type == ceres::NO_CONVERGENCE) {
    s.status = SolverStatus::IterationLimit;
    s.message = "Ceres: " + cs.message;
  } else {
    s.status = SolverStatus::LineSearchFailed;
    s.message = "Ceres: " + cs.message + (evaluator.error().empty() ? "" : "; a trial state had NaN: " + evaluator.error());
  }
  x = evaluator.best_x();
  evaluator.rethrow_pending();  // the callback's exception (an interrupt), now that x holds the best state
  s.iterations = cs.iterations.empty() ? 0 : static_cast<int>(cs.iterations.size()) - 1;
  s.final_energy = evaluator.best_energy();
  s.final_gradient_norm = evaluator.best_gradient_norm();
  return finish();
}

}  // namespace bendlab
