#pragma once
/// \file
/// StVK constant-strain triangle membrane (plane stress) — model id `stvk`.
///
/// \f[ W = h\,\bar A\,\big[\tfrac{\lambda}{2}(\operatorname{tr} G)^2 + \mu \operatorname{tr}(G^2)\big],\qquad
///     G = \tfrac12(F^\top F - I_2),\qquad F = [x_1 - x_0,\ x_2 - x_0]\,D_m^{-1} \f]
/// with the plane-stress constants λ = Eν/(1−ν²), μ = E/(2(1+ν)) (Pa), thickness h (m), rest area Ā (m²),
/// D_m the rest edge vectors in a 2-D frame of the rest triangle. W in J.
/// Stencil: one triangle (x0, x1, x2), DOF order (x0, y0, z0, x1, …). A function of C = FᵀF: differentiated in
/// its three entries, with C's derivatives in closed form (core/primitives.hpp, RightCauchyGreen).
/// Sign convention: the force on the vertices is −∇W.
/// Weaknesses: not a barrier — the energy stays bounded as a triangle collapses or inverts, and StVK softens
/// under strong compression (G → −½I costs less than moderate compression).
/// Reference: e.g. Bonet & Wood, Nonlinear Continuum Mechanics for FEA (St. Venant–Kirchhoff material).

#include <bendlab/common/geometry.hpp>
#include <bendlab/energies/core/model.hpp>
#include <bendlab/energies/core/residual_evaluator.hpp>
#include <bendlab/energies/core/primitives.hpp>
#include <bendlab/energies/membrane/triangle_rest.hpp>

namespace bendlab {

struct StVKTriangle {
  using Variables = RightCauchyGreen;

  using Params = PlaneStressParams;

  using Rest = TriangleRest;
  static Rest make_rest(const Eigen::Matrix<double, 9, 1>& x, const Params&) { return make_triangle_rest(x); }

  /// Sum of squares (core/residual_evaluator.hpp): W = ½|r|² with the 4 residuals (√J)
  /// r = √(hĀ)·(√(2μ) G11, √(2μ) G22, 2√μ G12, √|λ| tr G) — when λ ≥ 0 (ν ≥ 0). For λ < 0 the trace square is
  /// subtracted instead, and the term is not a sum of squares (is_sum_of_squares).
  static constexpr int kNumResiduals = 4;
  static bool is_sum_of_squares(const Params& p) { return p.lambda >= 0.0; }

  /// c = (C11, C22, C12).
  template <class T>
  static void residuals(const Eigen::Matrix<T, 3, 1>& c, const Rest& rest, const Params& p, T* r) {
    const double scale = std::sqrt(p.thickness * rest.area);
    const double shear = scale * std::sqrt(2.0 * p.mu);
    const T g11 = 0.5 * (c[0] - 1.0);
    const T g22 = 0.5 * (c[1] - 1.0);
    r[0] = shear * g11;                               // √(2μhĀ)·G11
    r[1] = shear * g22;                               // √(2μhĀ)·G22
    r[2] = (shear / std::sqrt(2.0)) * c[2];           // 2√(μhĀ)·G12, G12 = ½ C12
    r[3] = (scale * std::sqrt(std::abs(p.lambda))) * (g11 + g22);  // √(|λ|hĀ)·tr G
  }

  template <class T>
  static T energy(const Eigen::Matrix<T, 3, 1>& c, const Rest& rest, const Params& p) {
    T r[kNumResiduals];
    residuals<T>(c, rest, p, r);
    const T mu_part = half_squared_norm<3>(r);       // μhĀ tr(G²)
    const T lambda_part = 0.5 * (r[3] * r[3]);       // |λ|hĀ (tr G)²/2
    return p.lambda >= 0.0 ? mu_part + lambda_part : mu_part - lambda_part;
  }
};

extern template class Term<StVKTriangle>;

/// The `stvk` term over all faces of the context's rest mesh.
std::unique_ptr<TermBase> make_stvk_term(const ModelContext& context);

}  // namespace bendlab
