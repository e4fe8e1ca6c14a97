#pragma once
/// \file
/// Baraff & Witkin bend condition (D. Baraff, A. Witkin, "Large steps in cloth simulation", SIGGRAPH 1998, §4.3)
/// — model id `BW98`.
///
/// \f[ E = \sum_e \tfrac12\, k\, (\theta_e - \bar\theta_e)^2 \f]
/// θ_e the signed dihedral angle of hinge e (geometry.hpp, hinge_angle; the paper's atan2 of sin θ = (n̂A × n̂B)·ê
/// and cos θ = n̂A·n̂B is the same angle), θ̄_e its rest value (the paper has θ̄ = 0; Vega and SPG use the rest
/// angle, as here). E in J; k in J — no geometric weight, so the energy per unit area does not depend on the
/// resolution of a uniform lattice, but does depend on the lattice type.
/// Calibration: k = 2D/√3 (D in N·m): on the equilateral lattice Σ_e θ_e² per unit area is (√3/2)/R² on a
/// cylinder of radius R in every direction (docs/design.md, "Lattice identities"; checked by the calibration test), so
/// the density is (√3/4)k/R² = D/(2R²). (On right-triangle meshes bent about a grid axis the same sum is 1/R², so
/// k = D would calibrate there; the catalogue keeps the equilateral constant, as for GH+03.)
/// Stencil: hinge (x0, x1, x2, x3), edge x0–x1, apexes x2, x3 (mesh/topology.hpp); one variable, θ
/// (core/primitives.hpp, HingeAngle).
/// Weaknesses: inconsistent on irregular meshes (no area or length weight); effective ν as GH+03 on (E)
/// (−1/3); θ undefined for a degenerate current triangle; θ − θ̄ wraps at ±π (kink at a full fold).

#include <bendlab/common/geometry.hpp>
#include <bendlab/energies/core/model.hpp>
#include <bendlab/energies/core/residual_evaluator.hpp>
#include <bendlab/energies/core/primitives.hpp>

namespace bendlab {

struct BaraffWitkinBending {
  using Variables = HingeAngle;

  struct Params {
    double k;  ///< J; 2D/√3 calibrates the equilateral lattice
    static Params from(const Material& m) { return {2.0 * m.bending_stiffness() / std::sqrt(3.0)}; }
  };

  struct Rest {
    double rest_angle;  ///< θ̄, rad
  };

  static Rest make_rest(const Eigen::Matrix<double, 12, 1>& x, const Params&);

  /// Sum of squares (core/residual_evaluator.hpp): E_e = ½ r², one residual r = √k·(θ − θ̄) (√J), θ − θ̄
  /// wrapped into (−π, π] (so r jumps by 2π√k where a fold crosses ±π; r² does not). y = (θ).
  static constexpr int kNumResiduals = 1;

  template <class T>
  static void residuals(const Eigen::Matrix<T, 1, 1>& y, const Rest& rest, const Params& p, T* r) {
    r[0] = std::sqrt(p.k) * wrap_angle(y[0] - rest.rest_angle);
  }

  template <class T>
  static T energy(const Eigen::Matrix<T, 1, 1>& y, const Rest& rest, const Params& p) {
    T r[kNumResiduals];
    residuals<T>(y, rest, p, r);
    return half_squared_norm<kNumResiduals>(r);
  }
};

extern template class Term<BaraffWitkinBending>;

/// The `BW98` term over all interior edges of the context's mesh.
std::unique_ptr<TermBase> make_baraff_witkin_term(const ModelContext& context);

}  // namespace bendlab
