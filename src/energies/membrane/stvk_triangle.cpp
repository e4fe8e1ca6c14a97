#include <bendlab/energies/membrane/stvk_triangle.hpp>

namespace bendlab {

template class Term<StVKTriangle>;

std::unique_ptr<TermBase> make_stvk_term(const ModelContext& context) {
  return std::make_unique<Term<StVKTriangle>>("stvk", face_stencils(context.rest), as_dof_vector(context.rest.V),
                                              StVKTriangle::Params::from(context.material));
}

}  // namespace bendlab
