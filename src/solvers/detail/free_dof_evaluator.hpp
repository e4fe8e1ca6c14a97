#pragma once
// Internal to the gradient back ends: E and g_f as functions of the free DOFs, with the bookkeeping that makes
// every back end report the same summary — evaluation counts, the best (lowest finite energy) state seen, the
// first NaN error, and the shared gradient stopping test.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <ostream>
#include <string>

#include <Eigen/Core>

#include <bendlab/common/error.hpp>
#include <bendlab/solvers/dof_map.hpp>
#include <bendlab/solvers/energy_function.hpp>
#include <bendlab/solvers/solver_options.hpp>
#include <bendlab/solvers/solver_summary.hpp>

namespace bendlab::detail {

class FreeDofEvaluator {
 public:
  FreeDofEvaluator(const EnergyFunction& energy, const DofMap& dofs, const Eigen::VectorXd& x0,
                   const SolverOptions& options, SolverSummary& summary)
      : energy_(energy), dofs_(dofs), x_(x0), options_(options), summary_(summary) {}

  /// E at the free DOFs xf (when `gradient` is not null, also writes g_f there). Returns +inf for an infeasible
  /// state and NaN when the evaluation threw NumericalError (recorded in error()).
  ///
  /// Also +inf, without evaluating, for a trial state that the straight path from the best state crosses an
  /// obstacle to reach (EnergyFunction::max_step < 1): these back ends' line searches cannot be bounded, and a
  /// long trial step can land on a feasible point behind an obstacle (under a table), which the barrier alone
  /// would accept. Their line searches search along a ray from the current iterate, the best state so far (every
  /// accepted step lowers E), so every accepted state is joined to the previous one by an obstacle-free segment.
  double evaluate(const double* xf, double* gradient) {
    dofs_.scatter(Eigen::Map<const Eigen::VectorXd>(xf, dofs_.num_free()), x_);
    if (has_best_ && energy_.max_step(best_x_, x_ - best_x_) < 1.0) {
      ++summary_.function_evaluations;
      ++summary_.obstacle_crossings;
      if (gradient) Eigen::Map<Eigen::VectorXd>(gradient, dofs_.num_free()).setZero();
      return std::numeric_limits<double>::infinity();
    }
    double e;
    try {
      if (gradient) {
        e = energy_.gradient(x_, g_);
        ++summary_.gradient_evaluations;
      } else {
        e = energy_.value(x_);
      }
    } catch (const NumericalError& err) {
      if (error_.empty()) error_ = err.what();
      ++summary_.function_evaluations;
      return std::numeric_limits<double>::quiet_NaN();
    }
    ++summary_.function_evaluations;
    if (gradient) {
      Eigen::Map<Eigen::VectorXd> gf(gradient, dofs_.num_free());
      for (int i = 0; i < dofs_.num_free(); ++i) gf[i] = g_[dofs_.free_dofs()[i]];
      if (std::isfinite(e) && gf.allFinite() && (!has_best_ || e < best_energy_)) {
        has_best_ = true;
        best_energy_ = e;
        best_x_ = x_;
        best_gradient_norm_ = gf.norm();
      }
    }
    return e;
  }

  /// Evaluates the initial state x_free (the free DOFs) and fills the summary's initial fields, the log header and
  /// the iteration-0 record, as every gradient back end starts. Returns false, with status NumericalError and a
  /// message in the summary, when the start is infeasible (+inf) or NaN.
  bool start(const double* x_free) {
    Eigen::VectorXd g0(dofs_.num_free());
    const double e0 = evaluate(x_free, g0.data());
    if (!has_best_ || !std::isfinite(g0.norm())) {
      // A finite energy with |g0| = inf (entries near 1e300) would make the gradient target inf, which every
      // state passes: refuse it like a NaN.
      has_best_ = false;
      summary_.status = SolverStatus::NumericalError;
      summary_.message = !error_.empty() ? "at the initial state: " + error_
                         : std::isfinite(e0)
                             ? detail::concat("at the initial state the gradient norm is ", g0.norm(), "; ",
                                              non_finite_causes())
                             : detail::concat("the initial state is infeasible (energy ", e0, "); ", non_finite_causes());
      return false;
    }
    summary_.usable = true;
    summary_.initial_energy = e0;
    summary_.initial_gradient_norm = g0.norm();
    if (options_.log) *options_.log << IterationRecord::header() << "\n";
    record(0, e0, summary_.initial_gradient_norm, 0.0, 0.0);
    return true;
  }

  /// The gradient-norm target of the back ends: max(gradient_tolerance·‖g0‖, absolute_gradient_tolerance).
  double gradient_target() const {
    return std::max(options_.gradient_tolerance * summary_.initial_gradient_norm,
                    options_.absolute_gradient_tolerance);
  }

  bool has_best() const { return has_best_; }
  double best_energy() const { return best_energy_; }
  double best_gradient_norm() const { return best_gradient_norm_; }
  const Eigen::VectorXd& best_x() const { return best_x_; }
  const std::string& error() const { return error_; }

  /// Records one iteration (log line, callback) of a gradient back end.
  void record(int iteration, double e, double gnorm, double step_length, double step_norm) {
    IterationRecord r;
    r.iteration = iteration;
    r.energy = e;
    r.gradient_norm = gnorm;
    r.step_length = step_length;
    r.step_norm = step_norm;
    r.psd_fix = "-";
    summary_.records.push_back(r);
    if (options_.log) *options_.log << r.line() << "\n" << std::flush;
    // The callback may throw (a stop request: scene_runner's Interrupted). An exception must not cross NLopt's
    // or Ceres' C code, which would swallow it (NLopt reports a generic failure, so an interrupted solve looked
    // like a failed line search): it is kept here, the back end stops its library (stop_requested()) and
    // rethrows it once x holds the best state (rethrow_pending()).
    if (options_.callback && !pending_) {
      try {
        options_.callback(r);
      } catch (...) {
        pending_ = std::current_exception();
      }
    }
  }

  /// True once the callback has thrown: the back end must stop its library and call rethrow_pending().
  bool stop_requested() const { return static_cast<bool>(pending_); }
  /// Rethrows the callback's exception, if any.
  void rethrow_pending() const {
    if (pending_) std::rethrow_exception(pending_);
  }

 private:
  const EnergyFunction& energy_;
  const DofMap& dofs_;
  Eigen::VectorXd x_, g_;
  const SolverOptions& options_;
  SolverSummary& summary_;
  bool has_best_ = false;
  double best_energy_ = std::numeric_limits<double>::infinity();
  double best_gradient_norm_ = 0.0;
  Eigen::VectorXd best_x_;
  std::string error_;
  std::exception_ptr pending_;
};

}  // namespace bendlab::detail
