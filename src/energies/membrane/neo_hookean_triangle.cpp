#include <bendlab/energies/membrane/neo_hookean_triangle.hpp>

namespace bendlab {

template class Term<NeoHookeanTriangle>;

std::unique_ptr<TermBase> make_neo_hookean_term(const ModelContext& context) {
  return std::make_unique<Term<NeoHookeanTriangle>>("neohookean", face_stencils(context.rest),
                                                    as_dof_vector(context.rest.V),
                                                    NeoHookeanTriangle::Params::from(context.material));
}

}  // namespace bendlab
