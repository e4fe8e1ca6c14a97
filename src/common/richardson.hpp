#pragma once
/// \file
/// Richardson extrapolation of a mesh-refinement sequence with its observed order, and Roache's grid convergence
/// index as the error band of the finest value (P. J. Roache, "Perspective: a method for uniform reporting of
/// grid refinement studies", J. Fluids Eng. 116:405, 1994; I. B. Celik et al., J. Fluids Eng. 130:078001, 2008,
/// for unequal refinement ratios).

#include <cmath>
#include <optional>

namespace bendlab {

struct RichardsonFit {
  double order = 0.0;  ///< the observed order p of f(h) = f∞ + C·h^p
  double value = 0.0;  ///< f∞, the extrapolated value
  double gci = 0.0;    ///< 1.25·|f3 − f2| / ((h2/h3)^p − 1): the error band of the finest value f3
};

/// Fits f(h) = f∞ + C·h^p exactly through three (mesh size, value) pairs, coarsest first (h1 > h2 > h3 > 0; any
/// unit). Nothing when the sizes are not decreasing, when the two changes f2 − f1 and f3 − f2 differ in sign or
/// one is zero (oscillating or stalled: no order), or when the order lies outside [1e-3, 20].
inline std::optional<RichardsonFit> richardson_fit(double h1, double f1, double h2, double f2, double h3, double f3) {
  if (!(h1 > h2 && h2 > h3 && h3 > 0.0)) return std::nullopt;
  const double ratio = (f2 - f1) / (f3 - f2);
  if (!(ratio > 0.0) || !std::isfinite(ratio)) return std::nullopt;
  // (h1^p − h2^p)/(h2^p − h3^p) grows with p (from log(h1/h2)/log(h2/h3) at p → 0): bisection on its excess.
  const auto excess = [&](double p) {
    return (std::pow(h1, p) - std::pow(h2, p)) / (std::pow(h2, p) - std::pow(h3, p)) - ratio;
  };
  double lo = 1e-3, hi = 20.0;
  if (excess(lo) > 0.0 || excess(hi) < 0.0) return std::nullopt;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (excess(mid) < 0.0 ? lo : hi) = mid;
  }
  RichardsonFit fit;
  fit.order = 0.5 * (lo + hi);
  const double c = (f3 - f2) / (std::pow(h3, fit.order) - std::pow(h2, fit.order));
  fit.value = f3 - c * std::pow(h3, fit.order);
  fit.gci = 1.25 * std::abs(f3 - f2) / (std::pow(h2 / h3, fit.order) - 1.0);
  return fit;
}

}  // namespace bendlab
