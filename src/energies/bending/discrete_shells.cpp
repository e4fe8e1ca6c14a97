#include <bendlab/energies/bending/discrete_shells.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/bending/hinge_rest.hpp>

namespace bendlab {

template class Term<DiscreteShells>;

DiscreteShells::Rest DiscreteShells::make_rest(const Eigen::Matrix<double, 12, 1>& x, const Params&) {
  const HingeRestGeometry g = hinge_rest_geometry(x);
  return Rest{g.angle, 3.0 * g.edge_length * g.edge_length / (g.area0 + g.area1)};
}

std::unique_ptr<TermBase> make_discrete_shells_term(const ModelContext& context) {
  return std::make_unique<Term<DiscreteShells>>("GH+03", hinge_stencils(context.topology),
                                                as_dof_vector(context.rest.V),
                                                DiscreteShells::Params::from(context.material));
}

}  // namespace bendlab
