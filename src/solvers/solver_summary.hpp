#pragma once
/// \file
/// What every static solver (Newton, NLopt, Ceres) reports: a status saying how it stopped, whether the state it
/// returns is usable, counts, norms and times, and the per-iteration records.

#include <string>
#include <vector>

namespace bendlab {

enum class SolverStatus {
  Converged,           ///< a stopping test passed (which one: the message)
  IterationLimit,      ///< max_iterations reached; x is the last iterate (lowest energy so far)
  LineSearchFailed,    ///< no step along the search direction decreased the energy; x is the last good iterate
  NumericalError,      ///< an energy or derivative was NaN at an iterate (not a trial point): message names it
  LinearSolverFailed,  ///< the Newton system could not be solved (even with the largest diagonal shift)
};

/// "converged", "iteration-limit", "line-search-failed", "numerical-error", "linear-solver-failed" — the one
/// spelling of each status, used in logs and result.json.
std::string to_string(SolverStatus status);

/// The likely causes of a non-finite (inf or NaN) energy or gradient, appended to the messages that report one:
/// a convergence test on such a value would pass (|g| = inf <= inf), so every back end refuses it instead.
std::string non_finite_causes();

/// One line of a solver's log.
struct IterationRecord {
  int iteration = 0;               ///< 0 is the initial state
  double energy = 0.0;             ///< E at the iterate, J
  double gradient_norm = 0.0;      ///< ‖g_free‖₂, J/m
  double step_length = 0.0;        ///< line-search α of the step that led here (1 = full Newton step)
  double step_norm = 0.0;          ///< ‖Δx_free‖₂ of that step, m
  double linear_solve_seconds = 0.0;  ///< factorization + solve (Newton), 0 for the gradient back ends
  int line_search_evaluations = 0; ///< energy evaluations of that step's line search
  int linear_iterations = 0;       ///< CG iterations (0 for direct solvers)
  std::string psd_fix;             ///< "none", "projected", "shift 1.0e-06" (τ relative to mean |diag H|), …
  /// The record as one log line.
  std::string line() const;
  /// The header matching line().
  static std::string header();
};

struct SolverSummary {
  SolverStatus status = SolverStatus::NumericalError;
  std::string message;              ///< why it stopped, in words
  std::string backend;              ///< "newton", "nlopt-lbfgs", …
  /// The returned x is a finite state that the solver evaluated and that is no worse than the start — true for
  /// every status except NumericalError at the initial state (then x is the input, untouched) and, for
  /// solve_static, a solve that stopped without converging before its first accepted iteration (x is then the
  /// start, which proves nothing). A usable state that did not converge is still the best the solver found:
  /// keep it to restart from.
  bool usable = false;
  int iterations = 0;
  int function_evaluations = 0;     ///< energy-only and energy+gradient evaluations
  int gradient_evaluations = 0;
  int hessian_evaluations = 0;
  /// Gradient back ends only: trial states refused (+inf, not evaluated) because the straight path to them from
  /// the best state crossed an obstacle (detail/free_dof_evaluator.hpp). Newton bounds its steps instead.
  int obstacle_crossings = 0;
  double initial_energy = 0.0, final_energy = 0.0;               ///< J
  double initial_gradient_norm = 0.0, final_gradient_norm = 0.0;  ///< ‖g_free‖₂, J/m
  double seconds = 0.0;             ///< wall time of the solve
  double linear_solver_seconds = 0.0;
  std::vector<IterationRecord> records;

  bool converged() const { return status == SolverStatus::Converged; }
  /// A few lines: status, message, counts, energies, time.
  std::string report() const;
};

}  // namespace bendlab
