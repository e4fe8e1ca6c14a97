#pragma once
/// \file
/// Choi & Ko flexion springs with the post-buckling circular arc (K.-J. Choi, H.-S. Ko, "Stable but responsive
/// cloth", SIGGRAPH 2002, §4) — model id `CK02`.
///
/// A spring between grid nodes two apart along a grid line, d = |x2 − x0|, rest length L = |x̄2 − x̄0|:
/// \f[ d < L:\quad \frac{\sin s}{s} = \frac dL,\ \ \kappa = \frac{2s}{L},\ \ E = \tfrac12 k_b L \kappa^2 = \frac{2k_b s^2}{L};
///     \qquad d \ge L:\quad E = \tfrac12 k_s (d - L)^2 \f]
/// In compression the spring is taken to buckle at once into a circular arc of length L whose chord is d (no
/// compressed straight phase); s ∈ (0, π) is half the arc's turning angle. In tension it is a linear spring.
/// k_b = (D/2)·w (J·m), k_s = (E h)·w/L (N/m), with w the rest width of the strip of sheet the thread carries
/// (thread_rest.hpp), D in N·m, E h in N/m, E in J.
/// s² is found from the relative shortening u = 1 − d/L by Newton in t = s² on the series of 1 − sin(√t)/√t
/// (arc_parameter_squared), smooth through u → 0 where s = √t is not (tests check sin s/s = d/L to 1e-15 and
/// the derivatives). CK02 fit κ(d) by a polynomial instead; its coefficients are not used.
/// Calibration: k_b = D·w/2. Bent about a grid axis with radius R, a spring spans an arc 2a (a the spacing) whose
/// chord gives s = a/R, κ = 1/R: E = ½(D a/2)(2a)/R² = (D/(2R²))·a², one spring per node per direction; the ½
/// because two flexion springs overlap at every point of a line.
/// The energy has a kink at d = L — C⁰, not C¹: its slope is −12 k_b/L² just below (E ≈ 12 k_b (L − d)/L²) and 0
/// above. It is not smoothed (it is the model: the force jumps as the spring buckles), so a flat rest sheet sits on
/// the kink of every spring; Newton methods see a jump in the force there.
/// Stencil: grid skip-one pair (x0, x2) (mesh/generators.hpp, grid_skip_one_pairs); 3 edge-vector variables.
/// Rest: any (L is the rest chord); a rest-curved thread bends further only by compressing the chord.
/// Weaknesses: as BHW94 (ν = 0, no twist, half as stiff at 45° — before the shear springs' buckling, which are a
/// membrane matter and not part of this term); the kink; the tension branch double-counts stretching when a
/// membrane term is also used (set stretch_rigidity = 0 then).

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <bendlab/common/geometry.hpp>
#include <bendlab/energies/core/model.hpp>
#include <bendlab/energies/core/variables.hpp>

namespace bendlab {

struct ChoiKoBending {
  using Variables = EdgeVectorsFromFirst<2>;

  struct Params {
    double bending_per_width;  ///< k_b / w = D/2, J
    double stretch_rigidity;   ///< k_s L / w = E h, N/m (0: no tension branch)
    static Params from(const Material& m) { return {0.5 * m.bending_stiffness(), m.youngs_modulus * m.thickness}; }
  };

  struct Rest {
    double rest_length;  ///< L, m
    double strip_width;  ///< w, m (L/2 without a grid: square cells)
  };

  static Rest make_rest(const Eigen::Matrix<double, 6, 1>& x, const Params&);

  /// h(t) = 1 − sin(√t)/√t and h'(t) for t = s² ∈ [0, π²], by the Taylor series in t,
  /// h(t) = Σ_{k≥1} (−1)^{k+1} t^k/(2k+1)!, summed to k = 16 (the first omitted term is below 1e-21 at t = π²;
  /// the largest term is ≤ 1.7, so the sum carries a few ulps). In t the series is entire and h'(0) = 1/6 ≠ 0, so
  /// the inverse t(h) is smooth at h = 0 (the straight spring), where s = √t is not.
  template <class T>
  static void one_minus_sinc_of_root(const T& t, T& h, T& dh) {
    constexpr int kTerms = 16;
    constexpr auto c = [] {  // c[k] = (−1)^{k+1}/(2k+1)!
      std::array<double, kTerms + 1> out{};
      double factorial = 1.0;
      for (int k = 1; k <= kTerms; ++k) {
        factorial *= (2.0 * k) * (2.0 * k + 1.0);
        out[k] = (k % 2 == 1 ? 1.0 : -1.0) / factorial;
      }
      return out;
    }();
    h = t * 0.0 + c[kTerms];
    dh = t * 0.0 + kTerms * c[kTerms];
    for (int k = kTerms - 1; k >= 1; --k) {
      h = h * t + c[k];
      dh = dh * t + k * c[k];
    }
    h = h * t;
  }

  /// t = s², s ∈ [0, π) the half turning angle of the arc with sin s/s = 1 − u, for the relative shortening
  /// u = 1 − d/L ∈ (0, 1]. Solved in t (not s) so that nothing cancels as u → 0: issue 8 — the former Newton
  /// iteration on sin s − (d/L)s divided by cos s − d/L, which cancels to 0/0 at d/L = 1 − 2⁻⁵³ and gave a NaN
  /// gradient on the rolled jittered grid. The double root comes from safeguarded Newton (bisection when a step
  /// leaves the bracket [0, π²]); then two Newton steps in T from that constant give the derivatives: each step
  /// squares the error in the perturbation of u, so value, first and second derivatives are those of the exact
  /// root (implicit function theorem) to round-off.
  template <class T>
  static T arc_parameter_squared(const T& u) {
    const double target = value_of(u), pi2 = std::numbers::pi * std::numbers::pi;
    double lo = 0.0, hi = pi2, t = std::min(6.0 * target, pi2);  // h(t) ≤ t/6: 6u is left of the root
    for (int k = 0; k < 100; ++k) {
      double h, dh;
      one_minus_sinc_of_root(t, h, dh);
      (h < target ? lo : hi) = t;
      double next = t - (h - target) / dh;
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      const bool done = std::abs(next - t) <= 4e-16 * t;  // 2 ulps: round-off may make it oscillate by one
      t = next;
      if (done) break;
    }
    T h, dh;
    one_minus_sinc_of_root(u * 0.0 + t, h, dh);  // at a constant: h, dh carry no derivatives
    T tt = t - (h - u) / dh;
    one_minus_sinc_of_root(tt, h, dh);
    return tt - (h - u) / dh;
  }

  /// y = x2 − x0.
  template <class T>
  static T energy(const Eigen::Matrix<T, 3, 1>& y, const Rest& rest, const Params& p) {
    const double l = rest.rest_length;
    const T d = norm(Vec3<T>(y));
    if (value_of(d) >= l) return (0.5 * p.stretch_rigidity * rest.strip_width / l) * square(d - l);
    return (2.0 * p.bending_per_width * rest.strip_width / l) * arc_parameter_squared((l - d) / l);
  }
};

extern template class Term<ChoiKoBending>;

/// The `CK02` term over every skip-one pair of the context's quad grid; ParameterError without a grid.
std::unique_ptr<TermBase> make_choi_ko_term(const ModelContext& context);

}  // namespace bendlab
