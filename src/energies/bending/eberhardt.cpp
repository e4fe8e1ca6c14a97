#include <bendlab/energies/bending/eberhardt.hpp>

namespace bendlab {

template class Term<EberhardtBending>;

EberhardtBending::Rest EberhardtBending::make_rest(const Eigen::Matrix<double, 9, 1>& x, const Params&) {
  const ThreadRestGeometry g = thread_rest_geometry(x);
  return Rest{straight_if_below(std::sqrt(turning_angle_squared<double>(g.a, g.b)))};
}

std::unique_ptr<TermBase> make_eberhardt_term(const ModelContext& context) {
  return std::make_unique<Term<EberhardtBending>>("EWS96", grid_thread_triples(require_grid(context, "EWS96")),
                                                  as_dof_vector(context.rest.V),
                                                  EberhardtBending::Params::from(context.material));
}

}  // namespace bendlab
