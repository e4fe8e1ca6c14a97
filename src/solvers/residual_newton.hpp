#pragma once
/// \file
/// Newton's method on a residual that is not a gradient: r(x) = ∇E(x) − f(x) = 0 on the free DOFs, where f are
/// the non-conservative forces of force models (EnergyFunction::has_forces, energies/core/force_term.hpp). What
/// the time integrators solve when a force model is present (docs/solvers.md, "Force models").
///
/// Each step solves the non-symmetric system (∇²E − ∂f/∂x)_ff p = −r_f with Eigen's SparseLU (COLAMD ordering);
/// the step length comes from backtracking on the merit function m(x) = ½‖r_f(x)‖² (halving α from 1 until
/// m(x + αp) ≤ (1 − 2·10⁻⁴ α) m(x); the Newton direction has m' = −2m, so this is Armijo's condition on m).
/// As in Newton's line search, α starts at min(1, EnergyFunction::max_step) — no trial through an obstacle — and
/// a trial whose energy is not finite is refused.

#include <Eigen/Core>

#include <bendlab/solvers/dof_map.hpp>
#include <bendlab/solvers/energy_function.hpp>
#include <bendlab/solvers/solver_options.hpp>
#include <bendlab/solvers/solver_summary.hpp>

namespace bendlab {

/// Solves r(x) = ∇E(x) − f(x) = 0 over the free DOFs of `dofs`, starting from x (3·#V, m; fixed entries keep
/// their values) and overwriting it with the last accepted iterate. Stops when ‖r_f‖ ≤ max(gradient_tolerance ·
/// ‖r_f(x0)‖, absolute_gradient_tolerance) or max|p_i| ≤ step_tolerance · max|x_i| (Converged), after
/// max_iterations (IterationLimit), when no α ≥ 2⁻³⁰ decreases m (LineSearchFailed), when SparseLU fails
/// (LinearSolverFailed) or on a NumericalError at the start (NumericalError). The summary's "energy" fields hold
/// E(x) of the conservative part, its gradient-norm fields ‖r_f‖ (N).
SolverSummary residual_newton_solve(const EnergyFunction& energy, const DofMap& dofs, Eigen::VectorXd& x,
                                    const SolverOptions& options);

}  // namespace bendlab
