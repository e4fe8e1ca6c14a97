#include <bendlab/solvers/solver_summary.hpp>

#include <cstdio>
#include <string>

namespace bendlab {

std::string to_string(SolverStatus status) {
  switch (status) {
    case SolverStatus::Converged: return "converged";
    case SolverStatus::IterationLimit: return "iteration-limit";
    case SolverStatus::LineSearchFailed: return "line-search-failed";
    case SolverStatus::NumericalError: return "numerical-error";
    case SolverStatus::LinearSolverFailed: return "linear-solver-failed";
  }
  return "?";
}

std::string non_finite_causes() {
  return "likely causes: the material (E*h^3 or D = E h^3/(12(1 - nu^2)) overflowing or underflowing), loads too "
         "large (point loads, pressure, gravity x areal density), the start state (initial_state), the time step "
         "(dynamics: above the stability limit), or the mesh (a degenerate triangle)";
}

std::string IterationRecord::header() {
  return "iter        energy [J]    |g| [J/m]    step   |dx| [m]  ls  lin [s]  lin-it  psd";
}

std::string IterationRecord::line() const {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%4d  %+.10e  %.4e  %6.4f  %.3e  %2d  %7.4f  %6d  %s", iteration, energy,
                gradient_norm, step_length, step_norm, line_search_evaluations, linear_solve_seconds,
                linear_iterations, psd_fix.c_str());
  return buf;
}

std::string SolverSummary::report() const {
  char buf[768];
  std::snprintf(buf, sizeof buf,
                "%s: %s (%s)\n  iterations %d, evaluations: energy %d, gradient %d, Hessian %d\n"
                "  energy %.10e -> %.10e J, |g| %.3e -> %.3e J/m\n  time %.3f s (linear solver %.3f s), usable: %s\n",
                backend.c_str(), to_string(status).c_str(), message.c_str(), iterations, function_evaluations,
                gradient_evaluations, hessian_evaluations, initial_energy, final_energy, initial_gradient_norm,
                final_gradient_norm, seconds, linear_solver_seconds, usable ? "yes" : "no");
  std::string text = buf;
  if (obstacle_crossings > 0)
    text += "  trial states refused because their path crossed an obstacle: " + std::to_string(obstacle_crossings) + "\n";
  return text;
}

}  // namespace bendlab
