#pragma once
/// \file
/// Compressible neo-Hookean constant-strain triangle membrane — model id `neohookean`.
///
/// \f[ W = h\,\bar A\,\Big[\tfrac{\mu}{2}\big(\operatorname{tr} C - 2 - \ln\det C\big)
///        + \tfrac{\lambda}{8}\big(\ln\det C\big)^2\Big],\qquad C = F^\top F,\quad
///     F = [x_1 - x_0,\ x_2 - x_0]\,D_m^{-1} \f]
/// the 2-D compressible neo-Hookean law (e.g. Bonet & Wood, Nonlinear Continuum Mechanics for FEA, §6.4.3, with
/// J = √det C the area ratio), with the plane-stress constants λ = Eν/(1−ν²), μ = E/(2(1+ν)) (Pa) of `stvk`:
/// at small strain W → hĀ[λ/2 (tr ε)² + μ tr ε²], the same linear membrane as `stvk`, so the two are
/// interchangeable for small strains and differ only at large ones.
/// Stencil: one triangle (x0, x1, x2); differentiated through F (6 variables), rest data as `stvk`.
/// Why it is here: unlike StVK it is a barrier against collapse — W → +∞ as the area ratio J → 0 (−μ ln J and
/// λ/2 (ln J)² both grow), so a Newton line search cannot flatten a triangle to zero area, and StVK's softening
/// under strong compression is absent. det C is evaluated as |f1 × f2|², never negative by round-off, so a
/// collapsed triangle gives W = +∞ (an infeasible state the line search backs off from), never NaN.
/// An "inverted" triangle of a membrane in 3-D is a reflected one: J > 0 and W finite, as for any rigid motion.
/// Weaknesses: compressible plane stress without the thickness stretch solved for (h stays constant); not a sum
/// of squares (ceres-lm cannot use it).

#include <bendlab/common/geometry.hpp>
#include <bendlab/energies/core/model.hpp>
#include <bendlab/energies/core/variables.hpp>
#include <bendlab/energies/membrane/triangle_rest.hpp>

namespace bendlab {

struct NeoHookeanTriangle {
  using Variables = DeformationGradient;

  using Params = PlaneStressParams;

  using Rest = TriangleRest;
  static Rest make_rest(const Eigen::Matrix<double, 9, 1>& x, const Params&) { return make_triangle_rest(x); }

  template <class T>
  static T energy(const Eigen::Matrix<T, 6, 1>& f, const Rest& rest, const Params& p) {
    using std::log;
    using std::log1p;
    const Vec3<T> f1 = f.template head<3>();
    const Vec3<T> f2 = f.template tail<3>();
    // Green strain G = ½(C − I): tr C − 2 = 2 tr G and det C = 1 + a with a = 2 tr G + 4 det G.
    const T g11 = 0.5 * (dot(f1, f1) - 1.0), g22 = 0.5 * (dot(f2, f2) - 1.0), g12 = 0.5 * dot(f1, f2);
    const T trace_g = g11 + g22;
    const T det_c_from_cross = squared_norm(cross(f1, f2));
    // Near rest, tr C − 2 − ln det C cancels to O(|G|²): written in G with log1p its round-off is O(ε|G|), as
    // small as StVK's, instead of O(ε) (which broke Taylor tests at isometric states). Far from rest (det C <
    // ½) the cross-product form is used: it is exactly 0 for a collapsed triangle, so W = +∞, never NaN. The
    // two forms are the same function, so the switch is smooth.
    const T log_det_c = value_of(det_c_from_cross) < 0.5 ? log(det_c_from_cross)
                                               : log1p(2.0 * trace_g + 4.0 * (g11 * g22 - g12 * g12));
    return (p.thickness * rest.area) *
           (0.5 * p.mu * (2.0 * trace_g - log_det_c) + (0.125 * p.lambda) * (log_det_c * log_det_c));
  }
};

extern template class Term<NeoHookeanTriangle>;

/// The `neohookean` term over all faces of the context's rest mesh.
std::unique_ptr<TermBase> make_neo_hookean_term(const ModelContext& context);

}  // namespace bendlab
