#pragma once
/// \file
/// Ceres' trust-region Levenberg–Marquardt (ceres::Solver, TRUST_REGION / LEVENBERG_MARQUARDT) on a
/// sum-of-squares problem: E(x) = Σ_terms Σ_e ½|r_e(x)|², the residuals r_e written once per model as templates
/// (energies/core/residual_evaluator.hpp; today stvk with λ ≥ 0, BW98, GH+03). SolverBackend::CeresLevenbergMarquardt.
///
/// Problem: one parameter block per vertex (its 3 coordinates, metres) that some element reads; one residual block
/// per element, whose cost function asks the term for r_e and ∂r_e/∂q (forward-mode Jets over the model's
/// reduced variables, pulled back to the stencil DOFs). Fixed DOFs (DofMap) are not penalties: a vertex whose three
/// DOFs are fixed is a constant parameter block (SetParameterBlockConstant), a partly fixed vertex gets a
/// ceres::SubsetManifold that holds its fixed coordinates. Ceres' cost ½Σ|r_e|² is the energy E, and its gradient
/// Jᵀr on the free DOFs is g_f, so the shared stopping test (SolverOptions::gradient_tolerance on ‖g_f‖₂) is
/// applied by an iteration callback to Ceres' own gradient norm; Ceres' function_tolerance is
/// SolverOptions::function_tolerance (|Δcost|/cost) and its parameter_tolerance SolverOptions::step_tolerance
/// (‖Δx‖ ≤ step_tolerance·(‖x‖ + step_tolerance)); Ceres' gradient_tolerance is 0 (our test instead).
/// Options read: max_iterations (Ceres iterations, successful or not), the three tolerances, log, callback,
/// lm_linear_solver, lm_initial_trust_region_radius, lm_num_threads. Ceres' console output is off.
///
/// Why a hand-written ceres::CostFunction rather than ceres::AutoDiffCostFunction: the solver only sees type-erased
/// terms (TermBase), so it cannot instantiate the model's templates itself; the terms differentiate in their
/// reduced variables (6 for a StVK triangle, 9 for a hinge, instead of 9 and 12 stencil DOFs), as the core does for
/// gradients and Hessians; and the Jet code of each model stays compiled once, in the model's own TU.
///
/// Refusals (ParameterError, before any work): an EnergyFunction that is not a plain Objective
/// (ObjectiveFunction) — a dead load λf is linear in x, a time step's inertia is not exposed as residuals —; and an
/// Objective with a term that is not a sum of squares (gravity is linear; stvk with ν < 0 subtracts a square),
/// the message naming those terms and the back ends that do take the problem.

#include <Eigen/Core>

#include <bendlab/solvers/dof_map.hpp>
#include <bendlab/solvers/energy_function.hpp>
#include <bendlab/solvers/solver_options.hpp>

namespace bendlab {

/// Minimises the sum-of-squares `energy` over the free DOFs of `dofs` with Ceres' Levenberg–Marquardt. x: start
/// on entry (fixed entries prescribed), the last accepted state on return (the trust region accepts only
/// decreasing steps, so it is the best one). Throws ParameterError when the problem is not a sum of squares (see
/// above) or options.backend is not CeresLevenbergMarquardt.
SolverSummary ceres_lm_solve(const EnergyFunction& energy, const DofMap& dofs, Eigen::VectorXd& x,
                             const SolverOptions& options);

}  // namespace bendlab
