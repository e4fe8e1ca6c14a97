#include <bendlab/solvers/line_search.hpp>

#include <algorithm>
#include <cmath>

#include <bendlab/common/error.hpp>

namespace bendlab {

LineSearchResult backtracking_armijo(const std::function<double(double)>& phi, double energy0, double slope,
                                     double c1, double rho, int max_steps, double alpha_max) {
  LineSearchResult result;
  if (!(alpha_max > 0.0)) return result;
  double alpha = std::min(1.0, alpha_max);
  for (int k = 0; k < max_steps; ++k, alpha *= rho) {
    double e;
    try {
      e = phi(alpha);
    } catch (const NumericalError&) {
      e = std::numeric_limits<double>::quiet_NaN();
    }
    ++result.evaluations;
    // A strict decrease as well: near round-off E0 + c1·α·slope rounds to E0, and accepting E = E0 would let
    // a wrong (uphill) direction creep on forever.
    if (std::isfinite(e) && e <= energy0 + c1 * alpha * slope && e < energy0) {
      result.success = true;
      result.alpha = alpha;
      result.energy = e;
      return result;
    }
  }
  return result;
}

}  // namespace bendlab
