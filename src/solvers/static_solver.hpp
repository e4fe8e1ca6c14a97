#pragma once
/// \file
/// One entry point for static equilibrium: dispatches on SolverOptions::backend to Newton, NLopt or Ceres, all
/// on the same EnergyFunction and DofMap and all reporting the same SolverSummary.

#include <Eigen/Core>

#include <bendlab/solvers/dof_map.hpp>
#include <bendlab/solvers/energy_function.hpp>
#include <bendlab/solvers/solver_options.hpp>

namespace bendlab {

/// min over the free DOFs of `energy`, from x (fixed entries prescribed); x holds the result (the last good
/// state whatever the status).
SolverSummary solve_static(const EnergyFunction& energy, const DofMap& dofs, Eigen::VectorXd& x,
                           const SolverOptions& options = {});

}  // namespace bendlab
