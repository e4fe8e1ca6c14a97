#include <bendlab/energies/bending/choi_ko.hpp>

#include <cmath>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/bending/thread_rest.hpp>

namespace bendlab {

template class Term<ChoiKoBending>;

ChoiKoBending::Rest ChoiKoBending::make_rest(const Eigen::Matrix<double, 6, 1>& x, const Params&) {
  const double l = (x.segment<3>(3) - x.segment<3>(0)).norm();
  if (!(l > 0.0) || !std::isfinite(l))
    throw Error(detail::concat("rest flexion spring length ", l, " m must be finite and > 0"));
  return Rest{l, 0.5 * l};
}

std::unique_ptr<TermBase> make_choi_ko_term(const ModelContext& context) {
  const QuadGrid& grid = require_grid(context, "CK02");
  // Pair k joins the ends of thread triple k, whose middle node gives the strip width.
  const auto widths = thread_strip_widths(grid, context.rest.V, grid_thread_triples(grid));
  return make_strip_term<ChoiKoBending>("CK02", grid_skip_one_pairs(grid), widths, context);
}

}  // namespace bendlab
