#pragma once
/// \file
/// The Hessian strategies that the core's choice was measured against (bench/element_derivatives.cpp,
/// docs/performance.md), each computing the same element Hessian from the model's single templated energy:
///   - nested_jet_full:    ceres::Jet<Jet<double, W>, W> over all 3N stencil DOFs (the textbook approach);
///   - nested_jet_reduced: nested Jets over the reduced variables y = J q, then Jᵀ ∇²ψ J as a dense product;
///   - hessian_vector:     one Hessian-vector product H d by Jet<Jet<double, W>, 1> (forward over forward in a
///                         single direction), the unit of work of a matrix-free Newton–CG solve.
///   - second_order:       the second-order scalar of core/second_order.hpp over the reduced variables (value,
///                         gradient and the packed upper triangle of ∇²ψ in one pass) and a pull-back that uses
///                         the structure of J (pull_back below) instead of dense products.
/// The core's ElementEvaluator::hessian (nested Jets over the reduced variables, dense pull-back) is benchmarked
/// directly.

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <bendlab/energies/core/element_energy.hpp>
#include <bendlab/energies/core/second_order.hpp>

namespace bendlab::bench {

/// Nested Jets over all 3N DOFs, the reduced variables formed from Jets (y = J q is linear).
template <class E>
double nested_jet_full(const typename ElementTraits<E>::DofVector& q, const typename E::Rest& rest,
                       const typename E::Params& params, typename ElementTraits<E>::DofVector& g,
                       typename ElementTraits<E>::DofMatrix& h) {
  using Tr = ElementTraits<E>;
  constexpr int kW = (Tr::kNumDofs + 3) / 4 * 4;
  using Inner = ceres::Jet<double, kW>;
  using Outer = ceres::Jet<Inner, kW>;
  Eigen::Matrix<Outer, Tr::kNumDofs, 1> qj;
  for (int i = 0; i < Tr::kNumDofs; ++i) {
    qj[i] = Outer(Inner(q[i], i));
    qj[i].v[i] = Inner(1.0);
  }
  const typename Tr::Jacobian j = E::Variables::jacobian(rest);
  Eigen::Matrix<Outer, Tr::kNumVariables, 1> yj;
  for (int m = 0; m < Tr::kNumVariables; ++m) {
    yj[m] = lift<Outer>(0.0);
    for (int i = 0; i < Tr::kNumDofs; ++i)
      if (j(m, i) != 0.0) yj[m] = yj[m] + j(m, i) * qj[i];
  }
  const Outer r = E::template energy<Outer>(yj, rest, params);
  for (int i = 0; i < Tr::kNumDofs; ++i) {
    g[i] = r.a.v[i];
    for (int k = 0; k < Tr::kNumDofs; ++k) h(i, k) = r.v[i].v[k];
  }
  h = 0.5 * (h + h.transpose()).eval();
  return r.a.a;
}

/// Nested Jets over the reduced variables, then the dense pull-back Jᵀ ∇²ψ J (the core before this change).
template <class E>
double nested_jet_reduced(const typename ElementTraits<E>::DofVector& q, const typename E::Rest& rest,
                          const typename E::Params& params, typename ElementTraits<E>::DofVector& g,
                          typename ElementTraits<E>::DofMatrix& h) {
  using Tr = ElementTraits<E>;
  using Inner = ceres::Jet<double, Tr::kJetWidth>;
  using Outer = ceres::Jet<Inner, Tr::kJetWidth>;
  const typename Tr::Jacobian j = E::Variables::jacobian(rest);
  const typename Tr::VariableVector y = j * q;
  Eigen::Matrix<Outer, Tr::kNumVariables, 1> yj;
  for (int i = 0; i < Tr::kNumVariables; ++i) {
    yj[i] = Outer(Inner(y[i], i));
    yj[i].v[i] = Inner(1.0);
  }
  const Outer r = E::template energy<Outer>(yj, rest, params);
  typename Tr::VariableVector gy;
  typename Tr::VariableMatrix hy;
  for (int i = 0; i < Tr::kNumVariables; ++i) {
    gy[i] = r.a.v[i];
    for (int k = 0; k < Tr::kNumVariables; ++k) hy(i, k) = r.v[i].v[k];
  }
  hy = 0.5 * (hy + hy.transpose()).eval();
  g = j.transpose() * gy;
  h.noalias() = j.transpose() * hy * j;
  return r.a.a;
}

/// The Hessian-vector product H d (J/m²·m) and the energy, by one forward-over-forward pass in direction d.
template <class E>
double hessian_vector(const typename ElementTraits<E>::DofVector& q, const typename ElementTraits<E>::DofVector& d,
                      const typename E::Rest& rest, const typename E::Params& params,
                      typename ElementTraits<E>::DofVector& hd) {
  using Tr = ElementTraits<E>;
  using Inner = ceres::Jet<double, Tr::kJetWidth>;
  using Outer = ceres::Jet<Inner, 1>;
  const typename Tr::Jacobian j = E::Variables::jacobian(rest);
  const typename Tr::VariableVector y = j * q, dy = j * d;
  Eigen::Matrix<Outer, Tr::kNumVariables, 1> yj;
  for (int i = 0; i < Tr::kNumVariables; ++i) {
    yj[i] = Outer(Inner(y[i], i));
    yj[i].v[0] = Inner(dy[i]);
  }
  const Outer r = E::template energy<Outer>(yj, rest, params);
  const typename Tr::VariableVector hdy = r.v[0].v.template head<Tr::kNumVariables>();
  hd = j.transpose() * hdy;
  return r.a.a;
}

/// g = Jᵀ gy, H = Jᵀ Hy J for the hinge's edge vectors y = (x1 − x0, x2 − x0, x3 − x0): vertices 1–3 take gy
/// and Hy as they are, vertex 0 minus their sums. Exactly symmetric (the (0, 0) block is symmetrised: its sums
/// run in different orders above and below the diagonal), as assembled Hessians must be.
template <class Rest>
void pull_back(EdgeVectorsFromFirst<4>, const Rest&, const Eigen::Matrix<double, 9, 1>& gy,
               const Eigen::Matrix<double, 9, 9>& hy, Eigen::Matrix<double, 12, 1>& g,
               Eigen::Matrix<double, 12, 12>& h) {
  h.bottomRightCorner<9, 9>() = hy;
  Eigen::Matrix3d h00 = Eigen::Matrix3d::Zero();
  for (int j = 0; j < 3; ++j) {
    const Eigen::Matrix3d column = -(hy.block<3, 3>(0, 3 * j) + hy.block<3, 3>(3, 3 * j) + hy.block<3, 3>(6, 3 * j));
    h.block<3, 3>(0, 3 + 3 * j) = column;
    h.block<3, 3>(3 + 3 * j, 0) = column.transpose();
    h00 -= column;
  }
  h.topLeftCorner<3, 3>() = 0.5 * (h00 + h00.transpose());
  g.segment<9>(3) = gy;
  g.head<3>() = -(gy.segment<3>(0) + gy.segment<3>(3) + gy.segment<3>(6));
}

/// g = Jᵀ gy, H = Jᵀ Hy J for y = F = Ds Dm⁻¹: J = D ⊗ I₃ with D = (−(B₀ + B₁); B₀; B₁) from the rows B_m of
/// Dm⁻¹, so block (i, j) of H is Σ_kl D(i,k) D(j,l) Hy_kl. Exactly symmetric (diagonal blocks symmetrised).
template <class Rest>
void pull_back(DeformationGradient, const Rest& rest, const Eigen::Matrix<double, 6, 1>& gy,
               const Eigen::Matrix<double, 6, 6>& hy, Eigen::Matrix<double, 9, 1>& g,
               Eigen::Matrix<double, 9, 9>& h) {
  const Eigen::Matrix2d& b = rest.dm_inverse;
  Eigen::Matrix<double, 3, 2> d;
  d.row(0) = -(b.row(0) + b.row(1));
  d.row(1) = b.row(0);
  d.row(2) = b.row(1);
  for (int i = 0; i < 3; ++i) {
    g.segment<3>(3 * i) = d(i, 0) * gy.head<3>() + d(i, 1) * gy.tail<3>();
    for (int j = i; j < 3; ++j) {
      const Eigen::Matrix3d block = d(i, 0) * d(j, 0) * hy.block<3, 3>(0, 0) + d(i, 1) * d(j, 1) * hy.block<3, 3>(3, 3) +
                                    d(i, 0) * d(j, 1) * hy.block<3, 3>(0, 3) + d(i, 1) * d(j, 0) * hy.block<3, 3>(3, 0);
      if (j == i) {
        h.block<3, 3>(3 * i, 3 * i) = 0.5 * (block + block.transpose());
      } else {
        h.block<3, 3>(3 * i, 3 * j) = block;
        h.block<3, 3>(3 * j, 3 * i) = block.transpose();
      }
    }
  }
}

/// project_to_psd (element_energy.hpp) with a Cholesky factorization first: it succeeds exactly when H is
/// positive definite, and then H is left as it is without the eigen-decomposition.
template <int K>
void project_to_psd_cholesky_first(Eigen::Matrix<double, K, K>& h) {
  if (Eigen::LLT<Eigen::Matrix<double, K, K>>(h).info() == Eigen::Success) return;
  project_to_psd<K>(h);
}

/// The second-order scalar over the reduced variables with the structured pull-back; PSD projection of ∇²ψ when
/// `project` (project_to_psd_cholesky_first).
template <class E>
double second_order(const typename ElementTraits<E>::DofVector& q, const typename E::Rest& rest,
                    const typename E::Params& params, typename ElementTraits<E>::DofVector& g,
                    typename ElementTraits<E>::DofMatrix& h, bool project = false) {
  using Tr = ElementTraits<E>;
  constexpr int kK = Tr::kNumVariables;
  using S = SecondOrder<kK>;
  const typename Tr::VariableVector y = ElementEvaluator<E>::reduce(q, rest);
  Eigen::Matrix<S, kK, 1> ys;
  for (int i = 0; i < kK; ++i) ys[i] = S(y[i], i);
  const S r = E::template energy<S>(ys, rest, params);
  typename Tr::VariableVector gy;
  typename Tr::VariableMatrix hy;
  for (int i = 0, k = 0; i < kK; ++i) {
    gy[i] = r.g[i];
    for (int j = i; j < kK; ++j, ++k) hy(i, j) = hy(j, i) = r.h[k];
  }
  if (project) project_to_psd_cholesky_first<kK>(hy);
  pull_back(typename E::Variables{}, rest, gy, hy, g, h);
  return r.a;
}

}  // namespace bendlab::bench
