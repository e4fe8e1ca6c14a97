#pragma once
/// \file
/// Derivative verification for any Objective (and so any term or single element): Taylor tests and central
/// differences. Public API, so that users check their own energies exactly as the library checks its own.
///
/// Along a random direction d (entries uniform in [−L, L], L the length scale) and steps h = h_max·10^(−k/4):
///  - gradient Taylor test:  r1(h) = |E(x+hd) − E(x) − h ∇E·d|                 must fall like h²;
///  - Hessian Taylor test:   r2(h) = |E(x+hd) − E(x) − h ∇E·d − ½h² dᵀ∇²E d|   must fall like h³;
///  - Hessian via gradient:  rg(h) = ‖∇E(x+hd) − ∇E(x) − h ∇²E d‖              must fall like h².
/// A wrong derivative leaves an O(h) (gradient) or O(h²) (Hessian) term, i.e. slope 1 or 2 instead of 2 or 3.
/// Slopes are least-squares fits of log r against log h over the steps whose remainder lies above the
/// floating-point floor (`floor_factor`·ε·Σ|E_e|); a slope above the expected order passes (the next Taylor term
/// vanishing, e.g. by symmetry at a flat hinge), and so does a remainder that is at round-off for every h (the
/// model is exact: E is linear, or quadratic for r2 and rg).
/// An objective with force terms (force_term.hpp) is checked as well on its forces f and Jacobian J = ∂f/∂x:
///  - force Taylor test:     rf(h) = ‖f(x+hd) − f(x) − h J d‖                    must fall like h²,
/// plus central differences of f along coordinates against the columns of J.

#include <string>
#include <vector>

#include <Eigen/Core>

#include <bendlab/energies/core/objective.hpp>

namespace bendlab {

struct DerivativeCheckOptions {
  /// Length scale L in metres of the perturbation direction; ≤ 0 means automatic: 2.45·(RMS distance of the
  /// vertices from their centroid)/√#V, about one edge length for a sheet (and for a single element).
  double length_scale = -1.0;
  /// Scale of the perturbation of a scalar unknown (an edge director, dof_layout.hpp), in its own unit (rad),
  /// used where positions use the length scale. Default 1: the largest director perturbation is h_max = 0.1 rad,
  /// well inside the tan form's pole at π/2 from the states the checks use.
  double scalar_scale = 1.0;
  /// Largest step, as a multiple of the direction (so the largest perturbation is h_max·L). Default 0.1.
  double h_max = 0.1;
  /// Number of steps, 4 per decade. Default 21: five decades, 1e-1 … 1e-6.
  int num_steps = 21;
  /// Seed of the random direction.
  unsigned seed = 1;
  /// Remainders below floor_factor·ε·max(Σ_e|E_e(x)|, Σ_e|E_e(x+hd)|) are round-off and excluded from fits
  /// (the gradient remainder uses ε·max(‖∇E(x)‖, ‖∇E(x+hd)‖) the same way). Default 100: one element energy
  /// of ~100 operations carries a few ε of relative error, and the errors of a sum of elements stay within ε
  /// times the sum of their magnitudes.
  double floor_factor = 100.0;
  /// The slope must be at least order − slope_tolerance. Default 0.25: a missing derivative term changes the
  /// slope by a whole order, while the next Taylor terms bend a fitted slope by less than 0.2 over h ≤ 0.1·L.
  double slope_tolerance = 0.25;
  /// Minimum span of the fitted steps, in decades, for the h² tests (gradient, Hessian via gradient). Default 4.
  double min_decades = 4.0;
  /// Minimum span for the h³ energy test. Default 1: its remainder ~(h/L)³·E' meets the double-precision floor
  /// 100·ε·Σ|E_e| early whenever the energy is large compared with its variation (a hinge folded near π: ~1.5
  /// decades), so only one decade (5 steps) is guaranteed to exist. That still separates a correct Hessian
  /// (slope 3) from a wrong one (slope 2: a factor 10 per decade); the Hessian is verified over ≥ 4 decades by
  /// the gradient remainder rg as well.
  double min_decades_third_order = 1.0;
  /// Coordinates compared by central differences (all when the objective has no more DOFs than this, otherwise
  /// this many chosen at random).
  int max_central_difference_coordinates = 60;
  /// Central-difference step, as a fraction of L. Default 1e-5: the truncation error (h²) and the round-off
  /// error (ε/h) of a central difference balance near ε^(1/3) ≈ 6e-6.
  double central_difference_step = 1e-5;
  /// Tolerance of the central-difference check, relative to max(max|∇E|, max|∇²E d|) — the second is the
  /// gradient change over a displacement of one length scale, so that stationary points (∇E = 0) are judged on
  /// the scale of the energy's curvature. Default 1e-5: from the balance above the error is ≈ ε^(2/3) ≈ 4e-11
  /// relative for smooth energies of unit scale; 1e-5 leaves room for stiff ones and still catches any wrong
  /// derivative term, which is O(1) relative.
  double central_difference_tolerance = 1e-5;
};

/// One Taylor remainder sequence and its fit.
struct TaylorSeries {
  std::string name;             ///< "gradient", "hessian", "hessian-via-gradient"
  double expected_order = 0.0;  ///< 2 or 3
  std::vector<double> h;        ///< steps (multiples of the direction)
  std::vector<double> remainder;
  std::vector<bool> used;       ///< above the round-off floor, so part of the fit
  double slope = 0.0;           ///< fitted order (NaN when fewer than two steps are above the floor)
  double decades = 0.0;         ///< span of the used steps, log10(h_max_used / h_min_used)
  bool exact = false;           ///< every remainder at round-off: the derivative is exact to precision
  bool passed = false;
};

/// The result of `check_derivatives`.
struct DerivativeCheckReport {
  double energy = 0.0;          ///< E(x), J
  double gradient_norm = 0.0;   ///< ‖∇E(x)‖, J/m
  double length_scale = 0.0;    ///< L used, m
  TaylorSeries gradient;        ///< r1
  TaylorSeries hessian;         ///< r2
  TaylorSeries hessian_gradient;///< rg
  double central_difference_error = 0.0;  ///< max |CD − ∇E_i| / max|∇E| over the compared coordinates
  int central_difference_coordinates = 0;
  bool central_difference_passed = false;
  bool has_forces = false;      ///< the objective has force terms: the fields below are set
  double force_norm = 0.0;      ///< ‖f(x)‖, N
  TaylorSeries force_jacobian;  ///< rf
  double force_central_difference_error = 0.0;  ///< max |CD of f − J e_i| / max(|f|, |J d|) over the coordinates
  bool passed = false;          ///< all of the above passed
  /// A readable table of all remainders and fits.
  std::string log() const;
};

/// Runs the Taylor tests and the central-difference check of `objective` at x (3·#V DOFs, metres).
DerivativeCheckReport check_derivatives(const Objective& objective, const Eigen::VectorXd& x,
                                        const DerivativeCheckOptions& options = {});

}  // namespace bendlab
