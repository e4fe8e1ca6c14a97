#pragma once
/// \file
/// The Hessian strategies that the core's choice was measured against (bench/element_derivatives.cpp,
/// docs/performance.md), each computing the same element Hessian from the model's single templated energy:
///   - nested_jet_full:    ceres::Jet<Jet<double, W>, W> over all 3N stencil DOFs (the textbook approach);
///   - nested_jet_reduced: nested Jets over the reduced variables y = J q, then Jᵀ ∇²ψ J as a dense product
///                         (the core until the second-order scalar replaced it);
///   - hessian_vector:     one Hessian-vector product H d by Jet<Jet<double, W>, 1> (forward over forward in a
///                         single direction), the unit of work of a matrix-free Newton–CG solve.
///   - second_order_base:  the second-order scalar over the linear base variables of a primitive (edge vectors,
///                         F), i.e. AD through θ(z) or C(z) instead of their closed forms (the core before the
///                         primitives of core/primitives.hpp).
/// For a model on primitive variables every strategy differentiates the whole energy ψ(Y(z)) (InBaseVariables,
/// element_energy.hpp), primitive included. The core's ElementEvaluator::hessian is benchmarked directly.

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <bendlab/energies/core/element_energy.hpp>

namespace bendlab::bench {

/// The model's energy over linear variables: the model itself, or the model in its primitive's base variables.
template <class Model>
struct LinearFormOf {
  using type = Model;
};
template <class Model>
  requires PrimitiveVariables<typename Model::Variables>
struct LinearFormOf<Model> {
  using type = InBaseVariables<Model>;
};
template <class Model>
using LinearForm = typename LinearFormOf<Model>::type;

/// The second-order scalar over the linear (base) variables, with their structured pull-back.
template <class Model>
double second_order_base(const typename ElementTraits<Model>::DofVector& q, const typename Model::Rest& rest,
                         const typename Model::Params& params, typename ElementTraits<Model>::DofVector& g,
                         typename ElementTraits<Model>::DofMatrix& h) {
  return ElementEvaluator<LinearForm<Model>>::hessian(q, rest, params, g, h);
}

/// Nested Jets over all 3N DOFs, the reduced variables formed from Jets (y = J q is linear).
template <class Model>
double nested_jet_full(const typename ElementTraits<Model>::DofVector& q, const typename Model::Rest& rest,
                       const typename Model::Params& params, typename ElementTraits<Model>::DofVector& g,
                       typename ElementTraits<Model>::DofMatrix& h) {
  using E = LinearForm<Model>;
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
template <class Model>
double nested_jet_reduced(const typename ElementTraits<Model>::DofVector& q, const typename Model::Rest& rest,
                          const typename Model::Params& params, typename ElementTraits<Model>::DofVector& g,
                          typename ElementTraits<Model>::DofMatrix& h) {
  using E = LinearForm<Model>;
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
template <class Model>
double hessian_vector(const typename ElementTraits<Model>::DofVector& q, const typename ElementTraits<Model>::DofVector& d,
                      const typename Model::Rest& rest, const typename Model::Params& params,
                      typename ElementTraits<Model>::DofVector& hd) {
  using E = LinearForm<Model>;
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

/// The PSD projection without the Cholesky test that project_to_psd (element_energy.hpp) runs first: what an
/// indefinite matrix costs, and what the test saves on a definite one.
template <int K>
void project_to_psd_eigen_only(Eigen::Matrix<double, K, K>& h) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, K, K>> eig(h);
  if (eig.eigenvalues().minCoeff() >= 0.0) return;
  h = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).asDiagonal() * eig.eigenvectors().transpose();
}

}  // namespace bendlab::bench
