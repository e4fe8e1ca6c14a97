#pragma once
/// \file
/// Discrete shells hinge bending (Grinspun, Hirani, Desbrun & Schröder, "Discrete shells", SCA 2003, §3) —
/// model id `GH+03`.
///
/// \f[ E = k_B \sum_e \frac{3\,|\bar e|^2}{\bar A_0 + \bar A_1}\,(\theta_e - \bar\theta_e)^2 \f]
/// θ_e the signed dihedral angle of hinge e (geometry.hpp, hinge_angle), θ̄_e its rest value, |ē| the rest edge
/// length, Ā0, Ā1 the rest areas of its two triangles. E in J; k_B in J.
/// Calibration: k_B = D/6 (D = E h³/(12(1−ν²)) in N·m). On an equilateral lattice the energy per unit area is
/// k_B(3κ1² + 3κ2² − 2κ1κ2) (docs/design.md, "Lattice identities"), i.e. D/(2R²) on a cylinder of radius R in every
/// direction; on other triangulations the constant differs — measured per pattern in docs/models.md.
/// Stencil: hinge (x0, x1, x2, x3), edge x0–x1, apexes x2, x3 (mesh/topology.hpp). A function of θ alone: the
/// core differentiates it in θ and takes θ's derivatives in closed form (core/primitives.hpp, HingeAngle).
/// Weaknesses: effective Poisson ratio −1/3 (wrong Gaussian-curvature response); triangulation dependent
/// (3× too stiff at 45° on right-triangle meshes; an O(1) bias on irregular meshes that does not vanish under
/// refinement); θ is undefined for a degenerate current triangle; a hinge folded through ±π wraps (θ − θ̄ is
/// taken in (−π, π]).

#include <bendlab/common/geometry.hpp>
#include <bendlab/energies/core/model.hpp>
#include <bendlab/energies/core/residual_evaluator.hpp>
#include <bendlab/energies/core/primitives.hpp>

namespace bendlab {

struct DiscreteShells {
  using Variables = HingeAngle;

  struct Params {
    double k_bend;  ///< k_B in J; D/6 calibrates the equilateral lattice
    static Params from(const Material& m) { return {m.bending_stiffness() / 6.0}; }
  };

  struct Rest {
    double rest_angle;  ///< θ̄, rad
    double weight;      ///< 3|ē|²/(Ā0 + Ā1), dimensionless
  };

  static Rest make_rest(const Eigen::Matrix<double, 12, 1>& x, const Params&);

  /// Sum of squares (core/residual_evaluator.hpp): E_e = ½ r², one residual r = √(2 k_B w)·(θ − θ̄) (√J),
  /// w = 3|ē|²/(Ā0 + Ā1), θ − θ̄ wrapped into (−π, π] (r jumps where a fold crosses ±π; r² does not). y = (θ).
  static constexpr int kNumResiduals = 1;

  template <class T>
  static void residuals(const Eigen::Matrix<T, 1, 1>& y, const Rest& rest, const Params& p, T* r) {
    r[0] = std::sqrt(2.0 * p.k_bend * rest.weight) * wrap_angle(y[0] - rest.rest_angle);
  }

  template <class T>
  static T energy(const Eigen::Matrix<T, 1, 1>& y, const Rest& rest, const Params& p) {
    T r[kNumResiduals];
    residuals<T>(y, rest, p, r);
    return half_squared_norm<kNumResiduals>(r);
  }
};

extern template class Term<DiscreteShells>;

/// The `GH+03` term over all interior edges of the context's mesh.
std::unique_ptr<TermBase> make_discrete_shells_term(const ModelContext& context);

}  // namespace bendlab
