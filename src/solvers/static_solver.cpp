#include <bendlab/solvers/static_solver.hpp>

#include <bendlab/solvers/ceres_backend.hpp>
#include <bendlab/solvers/ceres_lm_backend.hpp>
#include <bendlab/solvers/newton.hpp>
#include <bendlab/solvers/nlopt_backend.hpp>

namespace bendlab {

SolverSummary solve_static(const EnergyFunction& energy, const DofMap& dofs, Eigen::VectorXd& x,
                           const SolverOptions& options) {
  require_conservative(energy, "static solve");
  SolverSummary s;
  switch (options.backend) {
    case SolverBackend::Newton: s = newton_solve(energy, dofs, x, options); break;
    case SolverBackend::NloptLbfgs:
    case SolverBackend::NloptTruncatedNewton:
    case SolverBackend::NloptMma: s = nlopt_solve(energy, dofs, x, options); break;
    case SolverBackend::CeresLbfgs:
    case SolverBackend::CeresBfgs:
    case SolverBackend::CeresNonlinearCg: s = ceres_solve(energy, dofs, x, options); break;
    case SolverBackend::CeresLevenbergMarquardt: s = ceres_lm_solve(energy, dofs, x, options); break;
  }
  // A solve that stopped unconverged before accepting one iteration returns the start: nothing was found, and
  // treating it as usable would let the stability check call the start (residual 1e12 N, say) a minimum.
  if (!s.converged() && s.iterations == 0 && s.usable) {
    s.usable = false;
    s.message += "; no iteration was accepted, so the returned state is the start (not usable)";
  }
  return s;
}

}  // namespace bendlab
