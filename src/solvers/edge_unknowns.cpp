#include <bendlab/solvers/edge_unknowns.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/solvers/dof_map.hpp>
#include <bendlab/solvers/energy_function.hpp>
#include <bendlab/solvers/newton.hpp>

namespace bendlab {

SolverOptions scalar_unknown_options() {
  SolverOptions options;
  options.psd = PsdStrategy::DiagonalShift;
  options.gradient_tolerance = 1e-10;
  options.absolute_gradient_tolerance = 1e-14;
  return options;
}

SolverSummary minimise_scalar_unknowns(const Objective& objective, Eigen::VectorXd& x,
                                       const std::vector<int>& held_scalars, const SolverOptions& options) {
  const DofLayout& layout = objective.layout();
  BENDLAB_REQUIRE(x.size() == layout.num_dofs(), "minimise_scalar_unknowns: x has ", x.size(),
                  " entries, the objective ", layout.num_dofs());
  if (layout.num_scalars == 0) {
    SolverSummary summary;
    summary.status = SolverStatus::Converged;
    summary.usable = true;
    summary.backend = "newton";
    summary.message = "no scalar unknowns";
    summary.initial_energy = summary.final_energy = objective.value(x);
    return summary;
  }
  std::vector<int> fixed(layout.num_position_dofs());
  for (int i = 0; i < layout.num_position_dofs(); ++i) fixed[i] = i;
  for (int k : held_scalars) {
    BENDLAB_REQUIRE(k >= 0 && k < layout.num_scalars, "minimise_scalar_unknowns: held scalar ", k,
                    " is outside 0..", layout.num_scalars - 1);
    fixed.push_back(layout.num_position_dofs() + k);
  }
  return newton_solve(ObjectiveFunction(objective), DofMap(layout.num_dofs(), std::move(fixed)), x, options);
}

}  // namespace bendlab
