#pragma once
/// \file
/// Backtracking line search with the Armijo sufficient-decrease test, for Newton.

#include <functional>

namespace bendlab {

struct LineSearchResult {
  bool success = false;
  double alpha = 0.0;   ///< accepted step length (0 when none was)
  double energy = 0.0;  ///< E at the accepted point, J
  int evaluations = 0;  ///< trials made
};

/// Finds α ∈ {α0, α0·ρ, α0·ρ², …} (at most `max_steps` trials), α0 = min(1, alpha_max), with
/// φ(α) ≤ φ(0) + c1·α·slope and φ(α) < φ(0), where φ(α) = E(x + αp), `energy0` = φ(0) and `slope` = φ'(0) = gᵀp < 0.
/// `alpha_max` is a step bound (EnergyFunction::max_step: no trial beyond it, e.g. through an obstacle); when it
/// is not > 0 the search makes no trial and fails. A trial whose energy is +inf or NaN — or whose evaluation
/// throws NumericalError (a NaN inside an element) — is rejected like one with insufficient decrease, so the
/// search steps back from infeasible states and never accepts one.
LineSearchResult backtracking_armijo(const std::function<double(double)>& phi, double energy0, double slope,
                                     double c1, double rho, int max_steps, double alpha_max = 1.0);

}  // namespace bendlab
