#pragma once
/// \file
/// Newton's method for static equilibrium, min_x E(x) over the free DOFs of a DofMap:
///   1. H_ff p = −g_f, with H the element-projected Hessian (PsdStrategy::ProjectElements) or the exact one
///      plus an adaptive shift τI (PsdStrategy::DiagonalShift); either way τ grows until the factorization
///      succeeds and p is a descent direction (g_fᵀp < 0);
///   2. backtracking Armijo line search on E(x + αp), stepping back from +inf/NaN trial states;
///   3. stop on the relative gradient norm, on a predicted decrease below round-off, or at the iteration limit.
/// The symbolic factorization is done once (the Hessian's pattern never changes) and reused by every iteration.

#include <Eigen/Core>

#include <bendlab/solvers/dof_map.hpp>
#include <bendlab/solvers/energy_function.hpp>
#include <bendlab/solvers/solver_options.hpp>
#include <bendlab/solvers/solver_summary.hpp>

namespace bendlab {

/// Minimises `energy` over the free DOFs of `dofs`, starting from x (full DOF vector, metres; its fixed entries
/// are the prescribed values and stay unchanged). On return x holds the last good iterate — whatever the status
/// (see SolverSummary::usable). Reads the Newton fields of `options` (options.backend is ignored here; use
/// solve_static to dispatch). Throws ParameterError for invalid options, PreconditionError for size mismatches;
/// numerical trouble is reported in the summary, never thrown.
SolverSummary newton_solve(const EnergyFunction& energy, const DofMap& dofs, Eigen::VectorXd& x,
                           const SolverOptions& options = {});

}  // namespace bendlab
