#pragma once
/// \file
/// Sums of squares: element energies that are E_e = ½ |r_e(y)|², written once as a residual vector r_e.
///
/// An element energy `E` (element_energy.hpp) is a *residual energy* when it also has
///   - `static constexpr int kNumResiduals;`  the length R of r_e;
///   - `template <class T> static void residuals(const Eigen::Matrix<T, K, 1>& y, const Rest&, const Params&,
///     T* r)`, writing the R residuals (units √J) of the K reduced variables y, by the rules of scalar.hpp;
/// and, optionally,
///   - `static bool is_sum_of_squares(const Params&)`: false for parameters under which the energy is not
///     ½|r|² (StVK with λ < 0 subtracts its trace residual's square). Absent means always true.
/// The model's `energy` must be `half_squared_norm<E::kNumResiduals>(r)` of those same residuals (or, where
/// is_sum_of_squares is false, a signed sum of the same squares), so that value and residuals cannot disagree.
///
/// `ResidualEvaluator<E>` gives r_e and the Jacobian ∂r_e/∂q with respect to the element's stencil DOFs q (3N,
/// metres), by forward-mode Jets over the reduced variables and the chain rule through ∂y/∂q (variables.hpp,
/// primitives.hpp), as ElementEvaluator does for gradients. Least-squares solvers (Gauss–Newton, Levenberg–Marquardt:
/// solvers/ceres_lm_backend.hpp) use them; Term exposes them through TermBase::num_residuals and
/// TermBase::element_residuals.

#include <Eigen/Core>

#include <bendlab/energies/core/element_energy.hpp>

namespace bendlab {

template <class E>
concept ResidualEnergy =
    ElementEnergy<E> && requires(const typename E::Rest& rest, const typename E::Params& params,
                                 const Eigen::Matrix<double, E::Variables::kNumVariables, 1>& y, double* r) {
      { E::kNumResiduals } -> std::convertible_to<int>;
      E::template residuals<double>(y, rest, params, r);
    };

/// ½ Σ_i r_i² of R residuals: the energy of a residual energy.
template <int R, class T>
T half_squared_norm(const T* r) {
  T sum = r[0] * r[0];
  for (int i = 1; i < R; ++i) sum = sum + r[i] * r[i];
  return 0.5 * sum;
}

/// Residuals and their Jacobian for one element of a residual energy E.
template <ResidualEnergy E>
struct ResidualEvaluator {
  using Tr = ElementTraits<E>;
  static constexpr int kNumResiduals = E::kNumResiduals;
  using ResidualVector = Eigen::Matrix<double, kNumResiduals, 1>;
  using ResidualJacobian = Eigen::Matrix<double, kNumResiduals, Tr::kNumDofs, Eigen::RowMajor>;

  /// Whether the term's energy with these parameters is ½|r|² (E::is_sum_of_squares, true when absent).
  static bool qualifies(const typename E::Params& params) {
    if constexpr (requires { { E::is_sum_of_squares(params) } -> std::convertible_to<bool>; }) {
      return E::is_sum_of_squares(params);
    } else {
      return true;
    }
  }

  /// The residuals r (R entries, √J) of the element at its stencil DOFs q (3N, m) and, when `jacobian` is not
  /// null, ∂r/∂q (R × 3N, row-major, √J/m). Non-finite inputs give non-finite outputs; nothing throws.
  static void evaluate(const typename Tr::DofVector& q, const typename E::Rest& rest,
                       const typename E::Params& params, double* r, double* jacobian) {
    using V = typename E::Variables;
    if (jacobian == nullptr) {
      E::template residuals<double>(ElementEvaluator<E>::reduce(q, rest), rest, params, r);
      return;
    }
    // y and ∂y/∂q: the constant J of linear variables, or the primitive's ∂y/∂z times J of its base.
    typename Tr::VariableVector y;
    Eigen::Matrix<double, Tr::kNumVariables, Tr::kNumDofs> dy_dq;
    if constexpr (PrimitiveVariables<V>) {
      using Base = typename V::Base;
      const auto lin = V::linearize(reduce_linear<Base>(q, rest), rest, false);
      y = lin.y;
      if constexpr (Base::kIsIdentity) {
        dy_dq = V::jacobian_in_base(lin);
      } else {
        dy_dq.noalias() = V::jacobian_in_base(lin) * Base::jacobian(rest);
      }
    } else {
      y = reduce_linear<V>(q, rest);
      if constexpr (V::kIsIdentity) {
        dy_dq.setIdentity();
      } else {
        dy_dq = V::jacobian(rest);
      }
    }
    using Jet = ceres::Jet<double, Tr::kJetWidth>;
    Eigen::Matrix<Jet, Tr::kNumVariables, 1> yj;
    for (int i = 0; i < Tr::kNumVariables; ++i) yj[i] = Jet(y[i], i);
    Jet rj[kNumResiduals];
    E::template residuals<Jet>(yj, rest, params, rj);
    Eigen::Matrix<double, kNumResiduals, Tr::kNumVariables> jy;
    for (int i = 0; i < kNumResiduals; ++i) {
      r[i] = rj[i].a;
      jy.row(i) = rj[i].v.template head<Tr::kNumVariables>().transpose();
    }
    Eigen::Map<ResidualJacobian> j(jacobian);
    j.noalias() = jy * dy_dq;
  }
};

}  // namespace bendlab
