#pragma once
/// \file
/// Volino, Courchesne & Magnenat-Thalmann circle-curvature hinge bending (P. Volino, M. Courchesne,
/// N. Magnenat-Thalmann, "Versatile and efficient techniques for simulating cloth and other deformable objects",
/// SIGGRAPH 1995) — model id `VCMT95`. A reconstruction (the paper text was not available; docs/models.md says
/// what was checked): the paper's curvature is that of the circle tangent to both triangle planes at distance d from
/// the shared edge, r = d / tan(|θ|/2), capped at a maximum curvature.
///
/// \f[ \kappa = \frac{\tan(\theta/2)}{d}, \quad d = c\,\min(\bar h_0, \bar h_1), \quad
///     \kappa_c = \kappa_{\max} \tanh(\kappa/\kappa_{\max}), \quad
///     E = \sum_e \tfrac12\, k_v\, \bar A_e\, (\kappa_c - \bar\kappa_c)^2, \quad \bar A_e = (\bar A_0 + \bar A_1)/3 \f]
/// θ the signed hinge angle (geometry.hpp), h̄j the rest apex heights, Āj the rest triangle areas. The signed κ
/// makes rest-curved hinges possible; for a flat rest state (κ̄ = 0) the energy equals the paper's even
/// ½kv Āe κ(|θ|)². The cap is smooth (tanh) rather than a clamp, so the energy is C^∞ wherever tan(θ/2) is
/// finite; κ_c ≈ κ(1 − κ²/(3κ_max²)) below the cap. Units: d in m, κ in 1/m, k_v in J (= N·m), E in J.
/// Calibration: on the equilateral lattice (h = √3ℓ/2) θ ≈ 2dκ gives Σ ½kv Āe κ² = kv√3/(36c²)·θ² per hinge, so
/// kv = 12c²D matches the GH+03/BW98 lattice weight D/√3 (docs/design.md, "Lattice identities").
/// Stencil: hinge (x0, x1, x2, x3) (mesh/topology.hpp); one variable, θ (core/primitives.hpp, HingeAngle).
/// Weaknesses: the paper's c and cap are not verified (c = 1/3 and κ_max = 1/thickness are this library's
/// choices); tan(θ/2) is infinite at a full fold θ = ±π, where the energy is undefined (NaN derivative exactly
/// there) and the capped κ jumps from +κ_max to −κ_max, so the energy is discontinuous across the fold; on other
/// lattices the calibration differs as for GH+03.

#include <bendlab/common/geometry.hpp>
#include <bendlab/energies/core/model.hpp>
#include <bendlab/energies/core/primitives.hpp>

namespace bendlab {

struct VolinoBending {
  using Variables = HingeAngle;

  struct Params {
    double distance_factor = 1.0 / 3.0;  ///< c: d = c·min(h̄0, h̄1), dimensionless (1/3: the centroids' distance)
    double k_v;                          ///< J; 12c²D calibrates the equilateral lattice
    double max_curvature;                ///< κ_max in 1/m; default 1/thickness (no sheet bends tighter)
    static Params from(const Material& m) {
      Params p;
      p.k_v = 12.0 * p.distance_factor * p.distance_factor * m.bending_stiffness();
      p.max_curvature = 1.0 / m.thickness;
      return p;
    }
  };

  struct Rest {
    double inverse_distance;  ///< 1/d, 1/m
    double area;              ///< Āe = (Ā0 + Ā1)/3, m²
    double rest_curvature;    ///< κ̄_c, 1/m
  };

  static Rest make_rest(const Eigen::Matrix<double, 12, 1>& x, const Params&);

  /// The capped signed curvature κ_c of a hinge of angle θ.
  template <class T>
  static T capped_curvature(const T& theta, double inverse_distance, const Params& p) {
    using std::tanh;
    return p.max_curvature * tanh(tan(0.5 * theta) * (inverse_distance / p.max_curvature));
  }

  /// y = (θ).
  template <class T>
  static T energy(const Eigen::Matrix<T, 1, 1>& y, const Rest& rest, const Params& p) {
    return (0.5 * p.k_v * rest.area) * square(capped_curvature(y[0], rest.inverse_distance, p) - rest.rest_curvature);
  }
};

extern template class Term<VolinoBending>;

/// The `VCMT95` term over all interior edges of the context's mesh.
std::unique_ptr<TermBase> make_volino_term(const ModelContext& context);

}  // namespace bendlab
