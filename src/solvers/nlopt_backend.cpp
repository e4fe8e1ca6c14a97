#include <bendlab/solvers/nlopt_backend.hpp>

#include <chrono>
#include <vector>

#include <nlopt.hpp>

#include <bendlab/solvers/detail/free_dof_evaluator.hpp>

namespace bendlab {

namespace {
struct Context {
  detail::FreeDofEvaluator* evaluator;
  nlopt::opt* opt;
  double gradient_target;
  bool gradient_converged = false;
  int improvements = 0;
  double last_best = std::numeric_limits<double>::infinity();
  Eigen::VectorXd last_best_x;
};

double objective(unsigned n, const double* x, double* grad, void* data) {
  auto& c = *static_cast<Context*>(data);
  const double e = c.evaluator->evaluate(x, grad);
  if (!std::isfinite(e)) return HUGE_VAL;  // NLopt's convention for "do not go there"
  if (grad && c.evaluator->best_energy() < c.last_best) {
    const Eigen::Map<const Eigen::VectorXd> xf(x, n);
    const double step = c.last_best_x.size() == n ? (xf - c.last_best_x).norm() : 0.0;
    c.last_best = c.evaluator->best_energy();
    c.last_best_x = xf;
    c.evaluator->record(c.improvements++, e, c.evaluator->best_gradient_norm(), 1.0, step);
    if (c.evaluator->stop_requested()) {  // the callback threw (an interrupt): rethrown after optimize
      c.opt->force_stop();
    } else if (c.evaluator->best_gradient_norm() <= c.gradient_target) {
      c.gradient_converged = true;
      c.opt->force_stop();
    }
  }
  return e;
}
}  // namespace

SolverSummary nlopt_solve(const EnergyFunction& energy, const DofMap& dofs, Eigen::VectorXd& x,
                          const SolverOptions& options) {
  options.validate();
  BENDLAB_REQUIRE(x.size() == energy.num_dofs() && dofs.num_dofs() == energy.num_dofs(), "x has ", x.size(),
                  " entries, the energy ", energy.num_dofs(), ", the DofMap ", dofs.num_dofs());
  nlopt::algorithm algorithm;
  switch (options.backend) {
    case SolverBackend::NloptLbfgs: algorithm = nlopt::LD_LBFGS; break;
    case SolverBackend::NloptTruncatedNewton: algorithm = nlopt::LD_TNEWTON_PRECOND_RESTART; break;
    case SolverBackend::NloptMma: algorithm = nlopt::LD_MMA; break;
    default:
      throw ParameterError(detail::concat("nlopt_solve: SolverOptions::backend = ", to_string(options.backend),
                                          " is not an NLopt back end (nlopt-lbfgs, nlopt-tnewton, nlopt-mma)"));
  }
  const auto t0 = std::chrono::steady_clock::now();
  SolverSummary s;
  s.backend = to_string(options.backend);
  detail::FreeDofEvaluator evaluator(energy, dofs, x, options, s);
  std::vector<double> xf(dofs.num_free());
  Eigen::VectorXd::Map(xf.data(), dofs.num_free()) = dofs.restrict(x);

  // The initial state: its gradient norm anchors the relative test, and a NaN there is a NumericalError.
  auto finish = [&] {
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return s;
  };
  if (!evaluator.start(xf.data())) return finish();
  evaluator.rethrow_pending();  // a stop requested at the initial record: x is still the start
  const double e0 = s.initial_energy;
  const double target = evaluator.gradient_target();

  nlopt::opt opt(algorithm, static_cast<unsigned>(dofs.num_free()));
  Context context{&evaluator, &opt, target, false, 0, 0.0, Eigen::VectorXd()};
  context.last_best = e0;
  context.last_best_x = dofs.restrict(x);
  context.improvements = 1;
  opt.set_min_objective(objective, &context);
  opt.set_ftol_rel(options.function_tolerance);
  opt.set_maxeval(20 * options.max_iterations);
  opt.set_vector_storage(static_cast<unsigned>(options.lbfgs_memory));

  if (s.initial_gradient_norm <= target) {
    s.status = SolverStatus::Converged;
    s.message = "the initial state already passes the gradient test";
  } else {
    nlopt::result result = nlopt::FAILURE;
    std::string failure;
    double f_opt = 0.0;
    try {
      result = opt.optimize(xf, f_opt);
    } catch (const nlopt::forced_stop&) {
      result = nlopt::FORCED_STOP;
    } catch (const nlopt::roundoff_limited&) {
      result = nlopt::ROUNDOFF_LIMITED;
    } catch (const std::exception& e) {
      failure = e.what();
    }
    if (context.gradient_converged) {
      s.status = SolverStatus::Converged;
      s.message = detail::concat("|g| = ", evaluator.best_gradient_norm(), " <= ", target);
    } else if (result == nlopt::FTOL_REACHED || result == nlopt::XTOL_REACHED || result == nlopt::SUCCESS) {
      s.status = SolverStatus::Converged;
      s.message = detail::concat("NLopt result ", static_cast<int>(result),
                                 " (relative energy change <= function_tolerance)");
    } else if (result == nlopt::MAXEVAL_REACHED) {
      s.status = SolverStatus::IterationLimit;
      s.message = detail::concat("NLopt evaluation limit 20 * max_iterations = ", 20 * options.max_iterations);
    } else if (result == nlopt::ROUNDOFF_LIMITED) {
      s.status = SolverStatus::LineSearchFailed;
      s.message = "NLopt stopped: round-off limited (no further decrease could be verified)";
    } else {
      s.status = evaluator.error().empty() ? SolverStatus::LineSearchFailed : SolverStatus::NumericalError;
      s.message = detail::concat("NLopt failed (result ", static_cast<int>(result), ") ", failure,
                                 evaluator.error().empty() ? "" : "; a trial state had NaN: " + evaluator.error());
    }
  }
  x = evaluator.best_x();
  evaluator.rethrow_pending();  // an interrupt is an interrupt, not the NLopt failure that force_stop reports
  s.iterations = context.improvements - 1;
  s.final_energy = evaluator.best_energy();
  s.final_gradient_norm = evaluator.best_gradient_norm();
  return finish();
}

}  // namespace bendlab
