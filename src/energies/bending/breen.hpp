#pragma once
/// \file
/// Breen, House & Wozny thread bending (D. E. Breen, D. H. House, M. J. Wozny, "Predicting the drape of woven
/// cloth using interacting particles", SIGGRAPH 1994; Kawabata-fitted version in Textile Res. J. 64(11), 1994)
/// — model id `BHW94`, linear moment law, or optionally the bilinear ("biphasic") law below.
///
/// \f[ \kappa^2 = \frac{4\,|a \times b|^2}{|a|^2\,|b|^2\,|a + b|^2}, \qquad
///     U = \tfrac12\, D\, \bar\ell\, w\, (\kappa - \bar\kappa)^2 \f]
/// per node and thread: a = x0 − x−, b = x+ − x0 along a grid line, κ the curvature of the circle through the
/// three nodes (Menger curvature, 2 sin φ/|x+ − x−|, exact for unequal spacing), ℓ̄ = ½(|ā| + |b̄|) the rest length
/// of thread the node stands for, w the rest width of the strip of sheet the thread carries (thread_rest.hpp),
/// D in N·m, κ in 1/m, U in J. This is U = ℓ̄ ∫₀^κ M dκ' for the strip's moment M = D w κ.
/// Calibration: D itself. On a square grid of spacing a bent about a grid axis U = ½ D a² κ² per interior node,
/// exactly the Kirchhoff density D/(2R²) per cell (docs/design.md, "Lattice identities", (Q)).
/// Biphasic law (Params::transition_curvature finite): Kawabata bending curves show a steep initial branch, then
/// a linear one; the paper fitted its energy to such curves, with a fitting function not verified here. This is
/// a bilinear stand-in for it, per unit width, for the curvature deviation δ = |κ − κ̄|:
/// \f[ M = B_0\,\delta\ (\delta \le \kappa_0), \qquad M = B_0\kappa_0 + B_1(\delta - \kappa_0)\ (\delta > \kappa_0),
///     \qquad U = \bar\ell\, w \int_0^\delta M\,d\kappa' \f]
/// B0 = D (N·m), B1 (N·m), κ0 (1/m). The first branch is written in δ² (smooth at δ = 0; no smoothed |κ|
/// needed), the second only runs where δ > κ0 > 0, where √ is smooth. U is C¹ (M continuous) but not C² at
/// δ = κ0: the Hessian jumps there from B0 to B1 (the law's kink, not smoothed). B1 = B0 is the linear law.
/// Stencil: grid thread triple (x−, x0, x+) (mesh/generators.hpp, grid_thread_triples); 6 edge-vector variables.
/// Rest: straight threads (κ̄ = 0) give the smooth κ²; rest-curved threads use |κ| − κ̄, which has a kink where the
/// thread passes through straight (unsigned_deviation_squared).
/// Weaknesses: an orthotropic plate with ν = 0 and no twist stiffness — half as stiff at 45° to the grid, blind
/// to twist; κ → ∞ as a thread folds back on itself (a + b → 0): a barrier, undefined at the full fold.

#include <limits>

#include <bendlab/common/geometry.hpp>
#include <bendlab/energies/core/model.hpp>
#include <bendlab/energies/bending/thread_rest.hpp>
#include <bendlab/energies/core/variables.hpp>

namespace bendlab {

struct BreenBending {
  using Variables = EdgeVectorsFromFirst<3>;

  struct Params {
    double bending_stiffness;  ///< D, N·m; with the biphasic law B0, the initial (steep) slope of M(κ)
    /// κ0 in 1/m, > 0: where the biphasic law's second branch starts. Default +∞: the linear law.
    double transition_curvature = std::numeric_limits<double>::infinity();
    double post_transition_stiffness = 0.0;  ///< B1 in N·m, ≥ 0: the slope of M(κ) beyond κ0 (biphasic only)
    static Params from(const Material& m) { return {m.bending_stiffness()}; }
    /// Throws ParameterError naming the field out of range (D > 0 finite, κ0 > 0, B1 ≥ 0 finite).
    void validate() const;
  };

  struct Rest {
    double mean_length;     ///< ℓ̄, m
    double strip_width;     ///< w, m (ℓ̄ without a grid: square cells)
    double rest_curvature;  ///< κ̄, 1/m (0 for a straight rest thread)
  };

  static Rest make_rest(const Eigen::Matrix<double, 9, 1>& x, const Params&);

  /// κ² of the circle through x−, x0, x+ given a = x0 − x−, b = x+ − x0; 1/m².
  template <class T>
  static T curvature_squared(const Vec3<T>& a, const Vec3<T>& b) {
    return 4.0 * squared_norm(cross(a, b)) / (squared_norm(a) * squared_norm(b) * squared_norm(Vec3<T>(a + b)));
  }

  /// ∫₀^δ M dκ' (J/m², per unit length and width) given δ² (1/m²): ½B0δ², or, beyond κ0,
  /// B0κ0(½κ0 + (δ − κ0)) + ½B1(δ − κ0)².
  template <class T>
  static T moment_integral(const T& deviation_squared, const Params& p) {
    const double k0 = p.transition_curvature, b0 = p.bending_stiffness;
    if (!(value_of(deviation_squared) > k0 * k0)) return (0.5 * b0) * deviation_squared;
    const T excess = sqrt(deviation_squared) - k0;
    return b0 * k0 * (0.5 * k0 + excess) + (0.5 * p.post_transition_stiffness) * square(excess);
  }

  /// y = (x0 − x−, x+ − x−).
  template <class T>
  static T energy(const Eigen::Matrix<T, 6, 1>& y, const Rest& rest, const Params& p) {
    const Vec3<T> a = y.template segment<3>(0);
    const Vec3<T> b = y.template segment<3>(3) - a;
    return (rest.mean_length * rest.strip_width) *
           moment_integral(unsigned_deviation_squared(curvature_squared(a, b), rest.rest_curvature), p);
  }
};

extern template class Term<BreenBending>;

/// The `BHW94` term over every thread triple of the context's quad grid; ParameterError without a grid.
std::unique_ptr<TermBase> make_breen_term(const ModelContext& context);

}  // namespace bendlab
