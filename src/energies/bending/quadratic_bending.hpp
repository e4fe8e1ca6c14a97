#pragma once
/// \file
/// Quadratic (isometric) bending of Bergou, Wardetzky, Harmon, Zorin & Grinspun ("A quadratic bending model for
/// inextensible surfaces", SGP 2006) — model id `BWH+06`.
///
/// \f[ E = \sum_e \frac{k}{2}\, \frac{3}{\bar A_0 + \bar A_1}\, \Big|\sum_{i=0}^{3} \bar K_{e,i}\, x_i\Big|^2
///       = \tfrac12\, x^\top Q\, x, \quad
///     Q = k \sum_e \frac{3}{\bar A_0 + \bar A_1}\, \bar K_e \bar K_e^\top \otimes I_3, \quad
///     \bar K_e = (\cot\alpha_1 + \cot\beta_1,\ \cot\alpha_0 + \cot\beta_0,
///                 -\cot\alpha_0 - \cot\alpha_1,\ -\cot\beta_0 - \cot\beta_1) \f]
/// with the rest interior angles α0, α1 of face (x0, x1, x2) at x0, x1 and β0, β1 of face (x1, x0, x3) at x0, x1.
/// ΣK̄ = 0, so E depends on the edge vectors only; K̄ annihilates any affine image of the flat rest hinge
/// (rigid motions and in-plane stretches cost nothing), and for a hinge folded isometrically by θ,
/// |Σ K̄_i x_i| = 2|ē| sin(|θ|/2), so E = (k/2)·3|ē|²(2 sin(θ/2))²/(Ā0 + Ā1) ≈ ½ × GH+03 with k_B = k.
/// Units: k in J, cotangents dimensionless, E in J. Calibration: k = D/3 (twice GH+03's D/6).
/// Evaluation: E is exactly quadratic in x, so the registry builds a QuadraticTerm (core/quadratic_term.hpp),
/// which assembles Q once from this energy by Jets at the rest state and then evaluates ½xᵀQx, Qx and Q.
/// Stencil: hinge (x0, x1, x2, x3) (mesh/topology.hpp); 9 edge-vector variables.
/// Rest state: flat only; make_rest refuses a rest hinge bent by more than 1e-6 rad (ParameterError naming the
/// element). For a curved rest hinge K̄ could be built from the rest angles all the same, but the rest
/// state would then have energy E(x̄) > 0 and a non-zero force; E stays rotation invariant (|R v| = |v|). The variant
/// |v(x) − v(x̄)|² would vanish at rest but is not rotation invariant. Neither is a curved-rest model; see Garg
/// et al., "Cubic shells", SCA 2007.
/// Weaknesses: only valid for (near-)isometric deformations of a flat sheet — stretching changes the energy
/// (E is not a function of the dihedral angle alone); as GH+03 otherwise (ν_eff = −1/3 on (E), triangulation
/// dependence).

#include <array>

#include <bendlab/common/geometry.hpp>
#include <bendlab/energies/core/model.hpp>
#include <bendlab/energies/core/quadratic_term.hpp>
#include <bendlab/energies/core/variables.hpp>

namespace bendlab {

struct QuadraticBending {
  using Variables = EdgeVectorsFromFirst<4>;

  struct Params {
    double k;  ///< J; D/3 calibrates the equilateral lattice
    static Params from(const Material& m) { return {m.bending_stiffness() / 3.0}; }
  };

  struct Rest {
    std::array<double, 3> weights;  ///< K̄1, K̄2, K̄3 (K̄0 = −ΣK̄i), dimensionless
    double area_weight;             ///< 3/(Ā0 + Ā1), 1/m²
  };

  static Rest make_rest(const Eigen::Matrix<double, 12, 1>& x, const Params&);

  /// y = (e, a, b) = (x1 − x0, x2 − x0, x3 − x0); v = K̄1 e + K̄2 a + K̄3 b = Σ K̄i xi.
  template <class T>
  static T energy(const Eigen::Matrix<T, 9, 1>& y, const Rest& rest, const Params& p) {
    T sum = lift<T>(0.0);
    for (int c = 0; c < 3; ++c)
      sum += square(rest.weights[0] * y[c] + rest.weights[1] * y[3 + c] + rest.weights[2] * y[6 + c]);
    return (0.5 * p.k * rest.area_weight) * sum;
  }
};

extern template class Term<QuadraticBending>;
extern template class QuadraticTerm<QuadraticBending>;

/// The `BWH+06` term over all interior edges of the context's mesh: a QuadraticTerm (Hessian assembled once).
std::unique_ptr<TermBase> make_quadratic_bending_term(const ModelContext& context);

}  // namespace bendlab
