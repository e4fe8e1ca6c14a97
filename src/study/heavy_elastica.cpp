#include <bendlab/study/heavy_elastica.hpp>

#include <array>
#include <cmath>

#include <bendlab/common/error.hpp>

namespace bendlab {

namespace {
// State (θ, θ', x, w, ∫x) along t ∈ [0, 1].
using State = std::array<double, 5>;

State rate(double alpha, double t, const State& y) {
  return {y[1], -alpha * (1.0 - t) * std::cos(y[0]), std::cos(y[0]), std::sin(y[0]), y[2]};
}

State integrate(double alpha, double root_curvature, int steps) {
  State y{0.0, root_curvature, 0.0, 0.0, 0.0};
  const double h = 1.0 / steps;
  const auto axpy = [](const State& a, double s, const State& b) {
    State c;
    for (std::size_t i = 0; i < c.size(); ++i) c[i] = a[i] + s * b[i];
    return c;
  };
  for (int k = 0; k < steps; ++k) {
    const double t = k * h;
    const State k1 = rate(alpha, t, y);
    const State k2 = rate(alpha, t + 0.5 * h, axpy(y, 0.5 * h, k1));
    const State k3 = rate(alpha, t + 0.5 * h, axpy(y, 0.5 * h, k2));
    const State k4 = rate(alpha, t + h, axpy(y, h, k3));
    for (std::size_t i = 0; i < y.size(); ++i) y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  }
  return y;
}

// Bisection on θ'(1)(κ0) = 0 over [0, α/2], to the resolution of doubles.
HeavyElastica shoot(double alpha, int steps) {
  double lo = 0.0, hi = 0.5 * alpha;
  for (int i = 0; i < 200 && hi - lo > 4e-16 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (integrate(alpha, mid, steps)[1] < 0.0 ? lo : hi) = mid;
  }
  const double k0 = 0.5 * (lo + hi);
  const State y = integrate(alpha, k0, steps);
  HeavyElastica e;
  e.alpha = alpha;
  e.root_curvature = k0;
  e.tip_angle = y[0];
  e.tip_abscissa = y[2];
  e.tip_deflection = y[3];
  e.mean_abscissa = y[4];
  e.steps = steps;
  return e;
}
}  // namespace

HeavyElastica solve_heavy_elastica(double alpha, double tolerance) {
  if (!(alpha > 0.0 && alpha <= 20.0))
    throw ParameterError(detail::concat("solve_heavy_elastica: alpha = q L^3/EI = ", alpha, " must be in (0, 20]"));
  if (!(tolerance > 0.0 && tolerance < 1.0))
    throw ParameterError(detail::concat("solve_heavy_elastica: tolerance = ", tolerance, " must be in (0, 1)"));
  HeavyElastica previous = shoot(alpha, 100);
  // RK4 is fourth order: each doubling divides the error by ≈ 16, so the change between two step counts
  // bounds the error of the finer one (by 1/15 of it) once in the asymptotic range.
  for (int steps = 200; steps <= 200000; steps *= 2) {
    HeavyElastica current = shoot(alpha, steps);
    current.error_estimate = std::abs(current.tip_deflection - previous.tip_deflection);
    if (current.error_estimate <= tolerance * current.tip_deflection) return current;
    previous = current;
  }
  throw NumericalError(detail::concat("solve_heavy_elastica: no convergence to ", tolerance, " at alpha = ", alpha));
}

}  // namespace bendlab
