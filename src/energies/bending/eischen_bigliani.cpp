#include <bendlab/energies/bending/eischen_bigliani.hpp>

namespace bendlab {

template class Term<EischenBiglianiBending>;

EischenBiglianiBending::Rest EischenBiglianiBending::make_rest(const Eigen::Matrix<double, 9, 1>& x,
                                                               const Params&) {
  const ThreadRestGeometry g = thread_rest_geometry(x);
  return Rest{g.mean_length, g.mean_length, straight_if_below(std::sqrt(turning_angle_squared<double>(g.a, g.b)))};
}

std::unique_ptr<TermBase> make_eischen_bigliani_term(const ModelContext& context) {
  const auto triples = grid_thread_triples(require_grid(context, "EB00"));
  const auto widths = thread_strip_widths(*context.grid, context.rest.V, triples);
  return make_strip_term<EischenBiglianiBending>("EB00", triples, widths, context);
}

}  // namespace bendlab
