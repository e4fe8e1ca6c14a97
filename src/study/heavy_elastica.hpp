#pragma once
/// \file
/// Reference solution of the large-deflection cantilever under its own weight: the inextensible, unshearable
/// elastica ("heavy elastica") clamped horizontally at s = 0, free at s = L, loaded by a uniform weight q per
/// unit length (N/m) acting downwards, bending stiffness EI (N·m²).
///
/// With θ(s) the angle of the tangent below the horizontal, the moment at s is the weight beyond s times its
/// lever arm, EI θ'(s) = q ∫_s^L (x(σ) − x(s)) dσ; differentiating once, EI θ'' = −q (L − s) cos θ. In t = s/L
/// and α = q L³/EI:
///     θ'' = −α (1 − t) cos θ,  θ(0) = 0 (clamp),  θ'(1) = 0 (free end: no moment),
///     x'/L = cos θ, w'/L = sin θ (w the downward deflection).
/// The linear limit is w(L)/L = α/8 (the cantilever under uniform load, qL⁴/(8EI)). The large-deflection
/// problem is treated in, e.g., Frisch-Fay, Flexible Bars (Butterworths, 1962); the shooting method for the
/// end-loaded case goes back to Bisshopp & Drucker, Quart. Appl. Math. 3 (1945) 272–275.
///
/// Solved here by shooting on θ'(0): classical RK4 with a fixed step, bisection on θ'(1) = 0 (bracketed by
/// [0, α/2]: θ'(1) < 0 at θ'(0) = 0, and ≥ 0 at α/2 because cos θ ≤ 1), repeated with twice the steps until
/// the tip deflection changes by less than the tolerance.

namespace bendlab {

struct HeavyElastica {
  double alpha = 0.0;          ///< q L³ / EI
  double root_curvature = 0.0; ///< θ'(0)·L
  double tip_deflection = 0.0; ///< w(L)/L, downward
  double tip_abscissa = 0.0;   ///< x(L)/L
  double tip_angle = 0.0;      ///< θ(1), rad
  /// ∫₀¹ x(t)/L dt: the root moment balance θ'(0)·L = α ∫ x/L dt holds for the exact solution (moment of the
  /// weight about the clamp), a check independent of the differentiated equation.
  double mean_abscissa = 0.0;
  double error_estimate = 0.0; ///< |w(L)/L at the last two step counts|
  int steps = 0;               ///< RK4 steps of the final solve
};

/// Solves the heavy elastica for α in (0, 20] (beyond ≈ 20 the strip hangs nearly vertically and the problem
/// is not what the study measures) to a tip-deflection tolerance `tolerance` (relative to w(L)/L, > 0).
/// Throws ParameterError for α or tolerance outside their ranges.
HeavyElastica solve_heavy_elastica(double alpha, double tolerance = 1e-12);

}  // namespace bendlab
