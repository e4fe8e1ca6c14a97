#pragma once
/// \file
/// NLopt's gradient-based local optimizers on an EnergyFunction's free DOFs: LD_LBFGS, LD_TNEWTON_PRECOND_RESTART
/// and LD_MMA (SolverBackend::Nlopt*). NLopt has no gradient-norm test, so the objective callback applies ours
/// (SolverOptions::gradient_tolerance) and stops NLopt with nlopt::forced_stop when it passes; NLopt's own
/// relative function tolerance is function_tolerance, its evaluation limit 20·max_iterations.

#include <Eigen/Core>

#include <bendlab/solvers/dof_map.hpp>
#include <bendlab/solvers/energy_function.hpp>
#include <bendlab/solvers/solver_options.hpp>

namespace bendlab {

/// Minimises `energy` over the free DOFs with the NLopt algorithm of options.backend (which must be one of the
/// Nlopt* values, else ParameterError). x: start on entry, best state found on return (lowest finite energy
/// with a finite gradient). One record per improving evaluation (NLopt has no iteration callback).
SolverSummary nlopt_solve(const EnergyFunction& energy, const DofMap& dofs, Eigen::VectorXd& x,
                          const SolverOptions& options);

}  // namespace bendlab
