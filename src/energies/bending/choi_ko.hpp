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
/// s is found by six Newton steps on sin s − (d/L)s from a start to the right of the root (the smaller of π/(1+d/L)
/// and the root of the quartic Taylor bound of sin s/s), where the concave residual makes Newton monotone; the
/// Jets differentiate through the iterations, which converge with the iterate (tests check sin s/s = d/L to 1e-15
/// and the derivatives). CK02 fit κ(d) by a polynomial instead; its coefficients are not used.
/// Calibration: k_b = D·w/2. Bent about a grid axis with radius R, a spring spans an arc 2a (a the spacing) whose
/// chord gives s = a/R, κ = 1/R: E = ½(D a/2)(2a)/R² = (D/(2R²))·a², one spring per node per direction; the ½
/// because two flexion springs overlap at every point of a line (../shared/MODELS.md §1).
/// The energy has a kink at d = L — C⁰, not C¹: its slope is −12 k_b/L² just below (E ≈ 12 k_b (L − d)/L²) and 0
/// above. It is not smoothed (it is the model: the force jumps as the spring buckles), so a flat rest sheet sits on
/// the kink of every spring; Newton methods see a jump in the force there.
/// Stencil: grid skip-one pair (x0, x2) (mesh/generators.hpp, grid_skip_one_pairs); 3 edge-vector variables.
/// Rest: any (L is the rest chord); a rest-curved thread bends further only by compressing the chord.
/// Weaknesses: as BHW94 (ν = 0, no twist, half as stiff at 45° — before the shear springs' buckling, which are a
/// membrane matter and not part of this term); the kink; the tension branch double-counts stretching when a
/// membrane term is also used (set stretch_rigidity = 0 then).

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

  /// s ∈ (0, π) with sin s / s = r, for r = d/L ∈ (0, 1).
  template <class T>
  static T arc_parameter(const T& r) {
    T s = std::numbers::pi / (1.0 + r);  // one Newton step from π: right of the root
    if (value_of(r) > 0.2) {
      // sin s/s ≤ 1 − s²/6 + s⁴/120, so the smaller root u of 1 − u/6 + u²/120 = r bounds s² from above;
      // u = 10 − √(100 − 120(1 − r)), written without the cancellation near r = 1.
      const T x = 120.0 * (1.0 - r);
      const T bound = sqrt(x / (10.0 + sqrt(100.0 - x)));
      if (value_of(bound) < value_of(s)) s = bound;
    }
    for (int k = 0; k < 6; ++k) s = s - (sin(s) - r * s) / (cos(s) - r);
    return s;
  }

  /// y = x2 − x0.
  template <class T>
  static T energy(const Eigen::Matrix<T, 3, 1>& y, const Rest& rest, const Params& p) {
    const double l = rest.rest_length;
    const T d = norm(Vec3<T>(y));
    if (value_of(d) >= l) return (0.5 * p.stretch_rigidity * rest.strip_width / l) * square(d - l);
    return (2.0 * p.bending_per_width * rest.strip_width / l) * square(arc_parameter(d / l));
  }
};

extern template class Term<ChoiKoBending>;

/// The `CK02` term over every skip-one pair of the context's quad grid; ParameterError without a grid.
std::unique_ptr<TermBase> make_choi_ko_term(const ModelContext& context);

}  // namespace bendlab
