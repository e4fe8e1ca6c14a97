#include <bendlab/energies/bending/baraff_witkin.hpp>

#include <bendlab/energies/bending/hinge_rest.hpp>

namespace bendlab {

template class Term<BaraffWitkinBending>;

BaraffWitkinBending::Rest BaraffWitkinBending::make_rest(const Eigen::Matrix<double, 12, 1>& x, const Params&) {
  return Rest{hinge_rest_geometry(x).angle};  // also rejects degenerate rest triangles
}

std::unique_ptr<TermBase> make_baraff_witkin_term(const ModelContext& context) {
  return std::make_unique<Term<BaraffWitkinBending>>("BW98", hinge_stencils(context.topology),
                                                     as_dof_vector(context.rest.V),
                                                     BaraffWitkinBending::Params::from(context.material));
}

}  // namespace bendlab
