#pragma once
/// \file
/// The scalar unknowns of an objective (the edge directors of the director shells, dof_layout.hpp) solved for at
/// given positions. A deformed OBJ, a start state or a mesh transfer carries positions only; the directors that
/// belong to them are the minimisers of the energy with the positions held — a Newton solve on the scalar block,
/// which is small (one unknown per edge, each coupled to the four edges of its two faces) and convex near the
/// solution.

#include <vector>

#include <Eigen/Core>

#include <bendlab/energies/core/objective.hpp>
#include <bendlab/solvers/solver_options.hpp>
#include <bendlab/solvers/solver_summary.hpp>

namespace bendlab {

/// The default options of minimise_scalar_unknowns: Newton, exact Hessian with a diagonal shift, relative
/// gradient tolerance 1e-10, absolute floor 1e-14 J/rad (a start at the minimum needs no iteration).
SolverOptions scalar_unknown_options();

/// Minimises `objective` over its scalar unknowns with every position in x held, and the scalars listed in
/// `held_scalars` (indices k ∈ [0, S), e.g. the directors of clamped edges) held at their values in x; the
/// others start from x's values. On return x's scalar block holds the result (its positions are untouched).
/// With no scalar unknowns nothing is solved and the summary says converged. Newton with `options` (by default
/// scalar_unknown_options: the exact Hessian plus a diagonal shift when needed). Throws PreconditionError for a
/// wrong size or an index out of range.
SolverSummary minimise_scalar_unknowns(const Objective& objective, Eigen::VectorXd& x,
                                       const std::vector<int>& held_scalars = {},
                                       const SolverOptions& options = scalar_unknown_options());


}  // namespace bendlab
