#pragma once
/// \file
/// Following equilibria of E_int(x) − λ fᵀx as the load factor λ changes (f a dead load, e.g. gravity, from
/// constant_load): load stepping, and arc-length continuation through limit points.
///
/// Load stepping solves min E_int − λ_k fᵀx for λ_k = λ_end·k/K, k = 1..K, each started from the secant
/// prediction 2x_k − x_{k−1} (falling back to x_k when that solve does not converge).
/// Past a limit point (snap-through) the next minimum lies on another branch, so the solution jumps there.
///
/// Arc-length continuation (Riks 1979; Crisfield 1981, "A fast incremental/iterative solution procedure that
/// handles snap-through"): unknowns (x, λ), equations r = ∇E_int(x) − λ f = 0 on the free DOFs plus the
/// spherical constraint ‖Δx‖² + ψ² Δλ² = Δl² on the increment of each step. Predictor along the tangent
/// K t = f (K the exact, unprojected Hessian: its indefiniteness past the limit point is the point), with the
/// sign of Δλ chosen so the path does not turn back (Δx_prevᵀ t + ψ²Δλ_prev > 0); Newton–Raphson corrector with
/// Crisfield's quadratic for δλ, the root closer to the previous increment. K is factorized by LDLᵀ, which
/// works for indefinite K away from exact singularity.

#include <functional>
#include <vector>

#include <Eigen/Core>

#include <bendlab/solvers/dof_map.hpp>
#include <bendlab/solvers/energy_function.hpp>
#include <bendlab/solvers/solver_options.hpp>

namespace bendlab {

/// One equilibrium on a load path.
struct EquilibriumPoint {
  double load_factor = 0.0;  ///< λ
  Eigen::VectorXd x;         ///< full DOF vector, m
  int iterations = 0;        ///< Newton (or corrector) iterations that found it
  bool converged = false;
  SolverStatus status = SolverStatus::Converged;  ///< load stepping: the step's solver status
  /// Load stepping: wall time of the step's solves and their linear-solve part (s), both attempts when the
  /// secant predictor's solve failed and the step was solved again from the last point (`iterations` then
  /// counts both too: the cost of the step, not of its last attempt).
  double seconds = 0.0;
  double linear_solver_seconds = 0.0;
};

/// Load stepping from x (λ = 0 state) to λ_end in `steps` equal increments; returns the K points and leaves x at
/// the last one. Stops early (the failing point is the last returned, not converged) when a step's solve is not
/// usable. `per_step` (optional) is called after each step.
std::vector<EquilibriumPoint> load_stepping(const EnergyFunction& internal, const Eigen::VectorXd& load,
                                            const DofMap& dofs, Eigen::VectorXd& x, double lambda_end, int steps,
                                            const SolverOptions& options = {},
                                            const std::function<void(const EquilibriumPoint&)>& per_step = {});

struct ArcLengthOptions {
  /// Δl, the first step's arc length, in m (the ‖Δx‖ part dominates). > 0. Default 0.01.
  double arc_length = 0.01;
  /// ψ in m per unit λ: the weight of the load increment in the constraint. < 0 means automatic: ψ = ‖t₀‖, the
  /// linear displacement per unit load factor, so both parts of the constraint weigh alike. 0 is the
  /// cylindrical arc length. Default −1.
  double psi = -1.0;
  /// Steps of the path. Default 100.
  int max_steps = 100;
  /// Stop once λ ≥ lambda_max (after the step that crosses it). Default 1.
  double lambda_max = 1.0;
  /// Stop once λ < lambda_min (the path turned back below it). Default −1e300 (never).
  double lambda_min = -1e300;
  /// Corrector iterations per step before the step is retried with Δl/2. Default 20.
  int max_corrections = 20;
  /// Corrector converged when ‖r‖ ≤ tolerance·‖f‖·max(|λ|, |Δλ₁|), Δλ₁ the first predictor's load increment
  /// (a floor, so that near λ = 0 the test is not below the gradient's round-off). Default 1e-8.
  double tolerance = 1e-8;
  /// Corrector also converged when its correction has max|δx_i| ≤ step_tolerance·max|x_i| (free DOFs), i.e.
  /// the positions are fixed to round-off. Default 1e-12.
  double step_tolerance = 1e-12;
  /// Δl ← Δl·clamp(desired_corrections / iterations, 0.5, 2) after each step. Default 4.
  int desired_corrections = 4;
  /// Largest Δl, m (0 = 10× the first). Default 0.
  double max_arc_length = 0.0;
  /// Halvings of Δl allowed per step before giving up. Default 8.
  int max_cutbacks = 8;
  void validate() const;
};

/// Arc-length continuation from the equilibrium (x0, λ0) (x0 must satisfy ∇E_int(x0) = λ0 f on the free DOFs);
/// returns the points of the path, starting with (x0, λ0). Ends early when a step fails after max_cutbacks
/// (the last point is then the last converged one).
std::vector<EquilibriumPoint> arc_length_continuation(const EnergyFunction& internal, const Eigen::VectorXd& load,
                                                      const DofMap& dofs, const Eigen::VectorXd& x0, double lambda0,
                                                      const ArcLengthOptions& options = {});

}  // namespace bendlab
