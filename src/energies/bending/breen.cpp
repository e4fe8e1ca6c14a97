#include <bendlab/energies/bending/breen.hpp>

#include <bendlab/energies/bending/thread_rest.hpp>

namespace bendlab {

template class Term<BreenBending>;

BreenBending::Rest BreenBending::make_rest(const Eigen::Matrix<double, 9, 1>& x, const Params&) {
  const ThreadRestGeometry g = thread_rest_geometry(x);
  const double kappa = std::sqrt(curvature_squared<double>(g.a, g.b));
  return Rest{g.mean_length, g.mean_length, straight_if_below(kappa * g.mean_length) / g.mean_length};
}

std::unique_ptr<TermBase> make_breen_term(const ModelContext& context) {
  const auto triples = grid_thread_triples(require_grid(context, "BHW94"));
  const auto widths = thread_strip_widths(*context.grid, context.rest.V, triples);
  return make_strip_term<BreenBending>("BHW94", triples, widths, context);
}

}  // namespace bendlab
