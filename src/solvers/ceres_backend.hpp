#pragma once
/// \file
/// Ceres' line-search minimizer (ceres::GradientProblemSolver) on an EnergyFunction's free DOFs: LBFGS, BFGS and
/// nonlinear CG directions (SolverBackend::Ceres*), Wolfe line search (what Ceres recommends for (L)BFGS). Ceres
/// cannot take a user Hessian, hence our Newton. An iteration callback applies the shared gradient test
/// (SolverOptions::gradient_tolerance); Ceres' own function_tolerance is SolverOptions::function_tolerance. An
/// evaluation that is +inf or NaN returns false to Ceres, whose line search then steps back. Ceres' console
/// output is off (minimizer_progress_to_stdout = false, logging SILENT, glog below ERROR during the solve).

#include <Eigen/Core>

#include <bendlab/solvers/dof_map.hpp>
#include <bendlab/solvers/energy_function.hpp>
#include <bendlab/solvers/solver_options.hpp>

namespace bendlab {

/// Minimises `energy` over the free DOFs with Ceres (options.backend must be one of the Ceres* values, else
/// ParameterError). x: start on entry, best state found on return.
SolverSummary ceres_solve(const EnergyFunction& energy, const DofMap& dofs, Eigen::VectorXd& x,
                          const SolverOptions& options);

}  // namespace bendlab
