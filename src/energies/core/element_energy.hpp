#pragma once
/// \file
/// The element-energy concept, and value / gradient / Hessian of one element from its single templated source.
///
/// An element energy `E` is a type with
///   - `using Variables = ...;`  one of variables.hpp (AllPositions<N>, EdgeVectorsFromFirst<N>,
///                                DeformationGradient, EdgeVectorsAndScalars: linear, y = J q) or of
///                                primitives.hpp (HingeAngle, RightCauchyGreen: nonlinear, with closed-form
///                                derivatives): the stencil — N vertices and M scalar unknowns (M = 0 unless
///                                the type says kNumScalars) — and the reduced variables y;
///   - `struct Params` (per-term constants, SI units) and `struct Rest` (per-element constants from the rest state);
///   - `static Rest make_rest(const Eigen::Matrix<double, 3N + M, 1>& rest_stencil, const Params&)`, which throws
///     bendlab::Error for an unusable rest element (the Term adds the element index to the message);
///   - `template <class T> static T energy(const Eigen::Matrix<T, K, 1>& y, const Rest&, const Params&)`, the
///     energy in joules as a function of the K reduced variables, written by the rules of scalar.hpp.
/// Nothing else is written per model: everything below derives from `energy`.

#include <concepts>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <bendlab/common/scalar.hpp>
#include <bendlab/energies/core/second_order.hpp>
#include <bendlab/energies/core/variables.hpp>

namespace bendlab {

template <class E>
concept ElementEnergy = requires(const typename E::Rest& rest, const typename E::Params& params,
                                 const Eigen::Matrix<double, num_dofs_of<typename E::Variables>(), 1>& q,
                                 const Eigen::Matrix<double, E::Variables::kNumVariables, 1>& y) {
  { E::Variables::kNumVertices } -> std::convertible_to<int>;
  { E::Variables::kNumVariables } -> std::convertible_to<int>;
  { E::make_rest(q, params) } -> std::same_as<typename E::Rest>;
  { E::template energy<double>(y, rest, params) } -> std::same_as<double>;
};

/// Compile-time sizes of an element energy.
template <class E>
struct ElementTraits {
  static constexpr int kNumVertices = E::Variables::kNumVertices;
  static constexpr int kNumScalars = num_scalars_of<typename E::Variables>();
  static constexpr int kNumDofs = num_dofs_of<typename E::Variables>();
  static constexpr int kNumVariables = E::Variables::kNumVariables;
  /// Jet width: padded to a multiple of 4 (Eigen vectorises the derivative part; measured ~2× faster than odd
  /// widths with this toolchain).
  static constexpr int kJetWidth = (kNumVariables + 3) / 4 * 4;
  using DofVector = Eigen::Matrix<double, kNumDofs, 1>;
  using DofMatrix = Eigen::Matrix<double, kNumDofs, kNumDofs>;
  using VariableVector = Eigen::Matrix<double, kNumVariables, 1>;
  using VariableMatrix = Eigen::Matrix<double, kNumVariables, kNumVariables>;
  using Jacobian = Eigen::Matrix<double, kNumVariables, kNumDofs>;
};

/// Replaces the symmetric matrix H by its nearest positive semidefinite matrix (negative eigenvalues set to 0).
/// A Cholesky factorization is tried first: it succeeds exactly when H is (numerically) positive definite, and
/// then H is its own projection and the eigen-decomposition, several times the factorization's cost, is skipped.
template <int K>
void project_to_psd(Eigen::Matrix<double, K, K>& h) {
  if (Eigen::LLT<Eigen::Matrix<double, K, K>>(h).info() == Eigen::Success) return;
  if (h.isZero(0.0)) return;  // the Hessian of a linear energy (gravity): PSD, and the factorization fails on it
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, K, K>> eig(h);
  if (eig.eigenvalues().minCoeff() >= 0.0) return;
  const auto clamped = eig.eigenvalues().cwiseMax(0.0);
  h = eig.eigenvectors() * clamped.asDiagonal() * eig.eigenvectors().transpose();
}

/// A Variables type that is a nonlinear primitive over linear base variables (primitives.hpp).
template <class V>
concept PrimitiveVariables = requires { typename V::Base; };

/// Value, gradient and (optionally) Hessian of one element, from the stencil DOFs q (3N positions in metres, then
/// the M scalars).
///
/// Linear Variables (variables.hpp): ψ is differentiated in y = J q and pulled back by J. Primitive Variables
/// (primitives.hpp): q → z = J q (linear) → y = Y(z) (closed-form derivatives) → ψ(y) (AD): ψ is differentiated
/// in y, the primitive's chain rule gives the derivatives in z, and J pulls them back to q.
template <ElementEnergy E>
struct ElementEvaluator {
  using Tr = ElementTraits<E>;
  using Rest = typename E::Rest;
  using Params = typename E::Params;
  using V = typename E::Variables;

  /// Energy (J) at q.
  static double value(const typename Tr::DofVector& q, const Rest& rest, const Params& params) {
    return E::template energy<double>(reduce(q, rest), rest, params);
  }

  /// Energy (J) at q and its gradient (J/m) with respect to q; forward-mode Jets over the reduced variables.
  static double gradient(const typename Tr::DofVector& q, const Rest& rest, const Params& params,
                         typename Tr::DofVector& g) {
    typename Tr::VariableVector gy;
    if constexpr (PrimitiveVariables<V>) {
      using Base = typename V::Base;
      const auto lin = V::linearize(reduce_linear<Base>(q, rest), rest, false);
      const double energy = psi_gradient(lin.y, rest, params, gy);
      g = pull_back_gradient_linear<Base>(rest, V::gradient_in_base(lin, gy));
      return energy;
    } else {
      const double energy = psi_gradient(reduce(q, rest), rest, params, gy);
      g = pull_back_gradient_linear<V>(rest, gy);
      return energy;
    }
  }

  /// Energy, gradient and Hessian (J/m²) at q. With `project_psd`, the Hessian of the energy in its reduced
  /// variables is projected to PSD before the pull-back, so the returned H is PSD (for primitive variables,
  /// the primitive's curvature term is made PSD as its type documents).
  ///
  /// ψ is evaluated once with the second-order scalar of second_order.hpp over the reduced variables: value,
  /// gradient and the upper triangle of ∇²ψ together, each mixed derivative computed once, so ∇²ψ is exactly
  /// symmetric. Measured 3–4× faster than nested Jets (kept in bench/strategies.hpp for comparison;
  /// docs/performance.md).
  static double hessian(const typename Tr::DofVector& q, const Rest& rest, const Params& params,
                        typename Tr::DofVector& g, typename Tr::DofMatrix& h, bool project_psd = false) {
    typename Tr::VariableVector gy;
    typename Tr::VariableMatrix hy;
    if constexpr (PrimitiveVariables<V>) {
      using Base = typename V::Base;
      const auto lin = V::linearize(reduce_linear<Base>(q, rest), rest, true);
      const double energy = psi_hessian(lin.y, rest, params, gy, hy);
      if (project_psd) project_to_psd<Tr::kNumVariables>(hy);
      g = pull_back_gradient_linear<Base>(rest, V::gradient_in_base(lin, gy));
      pull_back_hessian_linear<Base>(rest, V::hessian_in_base(lin, gy, hy, project_psd), h);
      return energy;
    } else {
      const double energy = psi_hessian(reduce(q, rest), rest, params, gy, hy);
      if (project_psd) project_to_psd<Tr::kNumVariables>(hy);
      g = pull_back_gradient_linear<V>(rest, gy);
      pull_back_hessian_linear<V>(rest, hy, h);
      return energy;
    }
  }

  /// The reduced variables y at q.
  static typename Tr::VariableVector reduce(const typename Tr::DofVector& q, const Rest& rest) {
    if constexpr (PrimitiveVariables<V>) {
      return V::template from_base<double>(reduce_linear<typename V::Base>(q, rest), rest);
    } else {
      return reduce_linear<V>(q, rest);
    }
  }

 private:
  /// ψ(y) and ∇ψ by Jets.
  static double psi_gradient(const typename Tr::VariableVector& y, const Rest& rest, const Params& params,
                             typename Tr::VariableVector& gy) {
    using Jet = ceres::Jet<double, Tr::kJetWidth>;
    Eigen::Matrix<Jet, Tr::kNumVariables, 1> yj;
    for (int i = 0; i < Tr::kNumVariables; ++i) yj[i] = Jet(y[i], i);
    const Jet r = E::template energy<Jet>(yj, rest, params);
    gy = r.v.template head<Tr::kNumVariables>();
    return r.a;
  }

  /// ψ(y), ∇ψ and ∇²ψ (exactly symmetric) by the second-order scalar.
  static double psi_hessian(const typename Tr::VariableVector& y, const Rest& rest, const Params& params,
                            typename Tr::VariableVector& gy, typename Tr::VariableMatrix& hy) {
    using Scalar = SecondOrder<Tr::kNumVariables>;
    Eigen::Matrix<Scalar, Tr::kNumVariables, 1> ys;
    for (int i = 0; i < Tr::kNumVariables; ++i) ys[i] = Scalar(y[i], i);
    const Scalar r = E::template energy<Scalar>(ys, rest, params);
    for (int i = 0, k = 0; i < Tr::kNumVariables; ++i) {
      gy[i] = r.g[i];
      for (int j = i; j < Tr::kNumVariables; ++j, ++k) hy(i, j) = hy(j, i) = r.h[k];
    }
    return r.a;
  }
};

/// The energy E written in the base variables of its primitive: ψ(Y(z)) with z = J q. Differentiating it by
/// AD is what the primitive's closed forms replace; tests/energies/core/primitives.cpp and bench/ use it as the
/// reference and the measured alternative.
template <ElementEnergy E>
  requires PrimitiveVariables<typename E::Variables>
struct InBaseVariables {
  using Variables = typename E::Variables::Base;
  using Params = typename E::Params;
  using Rest = typename E::Rest;
  static Rest make_rest(const Eigen::Matrix<double, num_dofs_of<Variables>(), 1>& q, const Params& params) {
    return E::make_rest(q, params);
  }
  template <class T>
  static T energy(const Eigen::Matrix<T, Variables::kNumVariables, 1>& z, const Rest& rest, const Params& params) {
    return E::template energy<T>(E::Variables::template from_base<T>(z, rest), rest, params);
  }
};

}  // namespace bendlab
