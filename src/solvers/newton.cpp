#include <bendlab/solvers/newton.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>

#include <bendlab/common/error.hpp>
#include <bendlab/solvers/line_search.hpp>

namespace bendlab {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void emit(const SolverOptions& o, SolverSummary& s, const IterationRecord& r) {
  s.records.push_back(r);
  if (o.log) *o.log << r.line() << "\n" << std::flush;
  if (o.callback) o.callback(r);
}
}  // namespace

SolverSummary newton_solve(const EnergyFunction& energy, const DofMap& dofs, Eigen::VectorXd& x,
                           const SolverOptions& o) {
  require_conservative(energy, "Newton energy minimisation");
  o.validate();
  BENDLAB_REQUIRE(x.size() == energy.num_dofs() && dofs.num_dofs() == energy.num_dofs(), "x has ", x.size(),
                  " entries, the energy ", energy.num_dofs(), ", the DofMap ", dofs.num_dofs());
  const auto t0 = Clock::now();
  SolverSummary s;
  s.backend = "newton";
  // Hybrid: `exact` says whether the current hf is the exact Hessian; exact attempts back off after failures.
  bool exact = o.psd == PsdStrategy::Hybrid;
  int exact_wait = 0, exact_backoff = 1;
  auto hessian_options = [&] { return HessianOptions{o.psd == PsdStrategy::ProjectElements || (o.psd == PsdStrategy::Hybrid && !exact)}; };

  Eigen::VectorXd g, gf, p, x_trial;
  Eigen::SparseMatrix<double> h, hf, a;
  double e = 0.0;
  auto evaluate = [&](const Eigen::VectorXd& at) {
    e = energy.hessian(at, g, h, hessian_options());
    ++s.function_evaluations, ++s.gradient_evaluations, ++s.hessian_evaluations;
    dofs.restrict_matrix(h, hf);
    gf = dofs.restrict(g);
  };
  try {
    evaluate(x);
  } catch (const NumericalError& error) {
    s.status = SolverStatus::NumericalError;
    s.message = detail::concat("at the initial state: ", error.what());
    s.usable = false;
    s.seconds = seconds_since(t0);
    return s;
  }
  // A finite energy is not enough: |g| = inf makes the gradient target inf, which every |g| passes ("converged"
  // at iteration 0 on the rest shape under a 1e300 N load).
  if (!std::isfinite(e) || !std::isfinite(gf.norm())) {
    s.status = SolverStatus::NumericalError;
    s.message = std::isfinite(e) ? detail::concat("at the initial state the gradient norm is ", gf.norm(), "; ",
                                                  non_finite_causes())
                                 : detail::concat("the initial state is infeasible (energy ", e,
                                                  ": a point inside an obstacle, or ", non_finite_causes(), ")");
    s.usable = false;
    s.seconds = seconds_since(t0);
    return s;
  }
  s.usable = true;
  s.initial_energy = s.final_energy = e;
  s.initial_gradient_norm = s.final_gradient_norm = gf.norm();
  const double gradient_target = std::max(o.gradient_tolerance * s.initial_gradient_norm, o.absolute_gradient_tolerance);
  // The scales of the round-off stop tests, fixed at the start: the size of the body, max|x0|, and the energy of
  // the problem, max(|E(x0)|, |g(x0)|·max|x0|). Scales taken from the current iterate would grow with it on an
  // energy unbounded below — a sheet with nothing to hold it falls, |E| and max|x| grow without bound, and the
  // relative tests then pass (measured: a sheet 1e10 m down reported converged).
  const double x_scale = dofs.restrict(x).cwiseAbs().maxCoeff();
  const double energy_scale = std::max({std::abs(e), s.initial_gradient_norm * x_scale, 1e-300});
  if (o.log) *o.log << IterationRecord::header() << "\n";
  {
    IterationRecord r;
    r.energy = e;
    r.gradient_norm = gf.norm();
    r.psd_fix = "-";
    emit(o, s, r);
  }

  LinearSolver solver(o.linear_solver);
  std::vector<int> diagonal;
  double mu_last = 0.0;
  bool done = false;
  while (!done) {
    const double gnorm = gf.norm();
    if (gnorm <= gradient_target) {
      s.status = SolverStatus::Converged;
      s.message = detail::concat("|g| = ", gnorm, " <= ", gradient_target,
                                 " (gradient_tolerance * |g0|, or absolute_gradient_tolerance)");
      break;
    }
    if (s.iterations >= o.max_iterations) {
      s.status = SolverStatus::IterationLimit;
      s.message = detail::concat("max_iterations = ", o.max_iterations, " reached with |g| = ", gnorm, " > ",
                                 gradient_target);
      break;
    }
    // 1. The Newton step, shifted until it is a descent direction of a positive definite system; 2. the line
    // search along it. A failed line search means the quadratic model is poor (a nearly singular Hessian: the
    // step is far too long), so it also raises the shift, Levenberg style, before LineSearchFailed is declared.
    diagonal = diagonal_slots(hf);  // every iteration: an EnergyFunction may change its pattern
    auto mean_abs_diagonal = [&] {  // s, the scale of the diagonal shift
      double sum = 0.0;
      for (int k : diagonal) sum += std::abs(hf.valuePtr()[k]);
      return diagonal.empty() || sum == 0.0 ? 1.0 : sum / static_cast<double>(diagonal.size());
    };
    double diag_scale = mean_abs_diagonal();
    double mu = mu_last * o.shift_decrease;
    if (mu < o.shift_initial) mu = 0.0;
    auto raise_shift = [&] { mu = mu == 0.0 ? o.shift_initial : mu * o.shift_increase; };
    auto fall_back_to_projection = [&] {  // hybrid: this iteration goes on with the projected Hessian at x
      exact = false;
      exact_wait = exact_backoff;
      exact_backoff *= 2;
      e = energy.hessian(x, g, h, hessian_options());
      ++s.hessian_evaluations;
      dofs.restrict_matrix(h, hf);
      diag_scale = mean_abs_diagonal();
    };
    double linear_seconds = 0.0;
    int linear_iterations = 0, evaluations = 0;
    LineSearchResult ls;
    double slope = 0.0;
    bool stop = false;
    for (;;) {
      const auto t_solve = Clock::now();
      bool solved = false;
      if (exact) {
        // Hybrid: the exact Hessian, unshifted, or nothing — on failure fall back to the projected Hessian at x.
        if (solver.factorize(hf) && solver.solve(-gf, p) && gf.dot(p) < 0.0) {
          solved = true;
          linear_iterations = solver.last_iterations();
          exact_backoff = 1;
        } else {
          fall_back_to_projection();
        }
      }
      while (!solved && mu <= o.shift_max) {
        a = hf;
        if (mu > 0.0)
          for (int k : diagonal) a.valuePtr()[k] += mu * diag_scale;
        if (solver.factorize(a) && solver.solve(-gf, p) && gf.dot(p) < 0.0) {
          solved = true;
          linear_iterations = solver.last_iterations();
          break;
        }
        raise_shift();
      }
      linear_seconds += seconds_since(t_solve);
      if (!solved) {
        s.status = SolverStatus::LinearSolverFailed;
        s.message = detail::concat("no descent direction from ", to_string(o.linear_solver.type),
                                   " even with the diagonal shift at shift_max = ", o.shift_max,
                                   " x mean|diag H| (a NaN in the Hessian, or a singular system)");
        stop = true;
        break;
      }
      // Converged when the step or the predicted decrease is below round-off.
      slope = gf.dot(p);
      if (mu == 0.0 && p.cwiseAbs().maxCoeff() <= o.step_tolerance * x_scale) {
        s.status = SolverStatus::Converged;
        s.message = detail::concat("Newton step max|p| = ", p.cwiseAbs().maxCoeff(), " m <= step_tolerance * max|x0| = ",
                                   o.step_tolerance * x_scale, " m (|g| = ", gnorm, ")");
        stop = true;
        break;
      }
      if (-0.5 * slope <= o.function_tolerance * energy_scale) {
        s.status = SolverStatus::Converged;
        s.message = detail::concat("predicted decrease ", -0.5 * slope,
                                   " J <= function_tolerance * max(|E0|, |g0| max|x0|) = ",
                                   o.function_tolerance * energy_scale, " J (|g| = ", gnorm, ")");
        stop = true;
        break;
      }
      if (o.max_step > 0.0) {
        const double pmax = p.cwiseAbs().maxCoeff();
        if (pmax > o.max_step) {
          p *= o.max_step / pmax;
          slope = gf.dot(p);
        }
      }
      const Eigen::VectorXd step = dofs.extend(p);
      ls = backtracking_armijo(
          [&](double alpha) {
            x_trial = x + alpha * step;
            return energy.value(x_trial);
          },
          e, slope, o.armijo_c1, o.backtrack_factor, o.max_line_search_steps, energy.max_step(x, step));
      evaluations += ls.evaluations;
      s.function_evaluations += ls.evaluations;
      if (ls.success) break;
      if (exact) {  // the exact model's step is poor here: retry this iteration projected
        fall_back_to_projection();
        continue;
      }
      raise_shift();
      if (mu > o.shift_max) {
        s.status = SolverStatus::LineSearchFailed;
        s.message = detail::concat("no sufficient decrease along the Newton direction, even with the shift at "
                                   "shift_max (", evaluations, " trials); |g| = ", gnorm, ", predicted decrease ",
                                   -0.5 * slope, " J");
        stop = true;
        break;
      }
    }
    s.linear_solver_seconds += linear_seconds;
    if (stop) break;
    mu_last = mu;
    std::string psd_fix = exact ? "exact" : o.psd == PsdStrategy::DiagonalShift ? "none" : "projected";
    if (o.psd == PsdStrategy::Hybrid && !exact && --exact_wait <= 0) exact = true;  // try exact at the next x
    if (mu > 0.0) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%sshift %.1e", o.psd == PsdStrategy::DiagonalShift ? "" : "projected+", mu);
      psd_fix = buf;
    }
    const Eigen::VectorXd x_previous = x;
    x += ls.alpha * dofs.extend(p);
    ++s.iterations;
    try {
      evaluate(x);
    } catch (const NumericalError& error) {
      x = x_previous;  // the last good state
      s.status = SolverStatus::NumericalError;
      s.message = detail::concat("at iteration ", s.iterations, ": ", error.what(),
                                 "; returned the previous iterate");
      --s.iterations;
      break;
    }
    if (!std::isfinite(e) || !std::isfinite(gf.norm())) {  // never let a convergence test see inf or NaN
      s.status = SolverStatus::NumericalError;
      s.message = detail::concat("at iteration ", s.iterations, " the energy is ", e, " and |g| = ", gf.norm(),
                                 "; returned the previous iterate; ", non_finite_causes());
      x = x_previous;
      --s.iterations;
      break;
    }
    IterationRecord r;
    r.iteration = s.iterations;
    r.energy = e;
    r.gradient_norm = gf.norm();
    r.step_length = ls.alpha;
    r.step_norm = ls.alpha * p.norm();
    r.linear_solve_seconds = linear_seconds;
    r.line_search_evaluations = evaluations;
    r.linear_iterations = linear_iterations;
    r.psd_fix = psd_fix;
    s.final_energy = e;
    s.final_gradient_norm = r.gradient_norm;
    emit(o, s, r);
  }
  s.seconds = seconds_since(t0);
  return s;
}

}  // namespace bendlab
