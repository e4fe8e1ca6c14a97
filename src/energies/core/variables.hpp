#pragma once
/// \file
/// Reduced variables of an element energy: a constant linear map y = J q from the stencil's DOFs q — 3N position
/// DOFs of its N vertices, then M scalar unknowns (edge directors, dof_layout.hpp) when the type has
/// `kNumScalars = M` — to the few variables y that the energy really depends on. The core differentiates the energy ψ(y) in the
/// small space and forms g = Jᵀ∇ψ, H = Jᵀ∇²ψ J; PSD projection then acts on ∇²ψ, and Jᵀ P J is PSD by
/// construction. An energy names one of these types as its `Variables`.
///
/// A Variables type may also provide `reduce(rest, q)`, `pull_back_gradient(rest, gy)` and
/// `pull_back_hessian(rest, hy, h)`, which form J q, Jᵀ gy and Jᵀ Hy J from the structure of J instead of dense
/// products (J is mostly zeros and ±1); the
/// core uses them when present and the dense products otherwise. For a symmetric Hy they must return an exactly
/// symmetric H, as assembled Hessians must be. reduce_linear / pull_back_gradient_linear / pull_back_hessian_linear
/// below choose between the two.
///
/// Nonlinear reduced variables (a dihedral angle, the Cauchy–Green tensor) are built on top of these:
/// primitives.hpp.

#include <Eigen/Core>

namespace bendlab {

/// M, the number of scalar unknowns in a Variables type's stencil (0 unless it declares kNumScalars).
template <class V>
constexpr int num_scalars_of() {
  if constexpr (requires { V::kNumScalars; }) {
    return V::kNumScalars;
  } else {
    return 0;
  }
}

/// 3N + M: the stencil DOFs of a Variables type.
template <class V>
constexpr int num_dofs_of() {
  return 3 * V::kNumVertices + num_scalars_of<V>();
}

/// All 3N stencil coordinates, y = q (J = I). For energies that depend on absolute positions (gravity,
/// obstacles) or that have no cheaper description.
template <int N>
struct AllPositions {
  static constexpr int kNumVertices = N;
  static constexpr int kNumVariables = 3 * N;
  static constexpr bool kIsIdentity = true;

  template <class Rest>
  static Eigen::Matrix<double, kNumVariables, 3 * N> jacobian(const Rest&) {
    return Eigen::Matrix<double, kNumVariables, 3 * N>::Identity();
  }
};

/// Edge vectors from the first vertex, y = (x1 − x0, …, x_{N−1} − x0): 3(N−1) variables. Any energy written in
/// them is translation invariant by construction (a hinge: 9 instead of 12 variables).
template <int N>
struct EdgeVectorsFromFirst {
  static constexpr int kNumVertices = N;
  static constexpr int kNumVariables = 3 * (N - 1);
  static constexpr bool kIsIdentity = false;

  template <class Rest>
  static Eigen::Matrix<double, kNumVariables, 3 * N> jacobian(const Rest&) {
    Eigen::Matrix<double, kNumVariables, 3 * N> j = Eigen::Matrix<double, kNumVariables, 3 * N>::Zero();
    for (int i = 1; i < N; ++i)
      for (int c = 0; c < 3; ++c) {
        j(3 * (i - 1) + c, 3 * i + c) = 1.0;
        j(3 * (i - 1) + c, c) = -1.0;
      }
    return j;
  }

  /// y = J q without forming J: the differences x_i − x0.
  template <class Rest>
  static Eigen::Matrix<double, kNumVariables, 1> reduce(const Rest&, const Eigen::Matrix<double, 3 * N, 1>& q) {
    Eigen::Matrix<double, kNumVariables, 1> y;
    for (int i = 1; i < N; ++i) y.template segment<3>(3 * (i - 1)) = q.template segment<3>(3 * i) - q.template head<3>();
    return y;
  }

  /// Jᵀ gy: vertex i ≥ 1 takes block i − 1 of gy, vertex 0 minus their sum.
  template <class Rest>
  static Eigen::Matrix<double, 3 * N, 1> pull_back_gradient(const Rest&,
                                                            const Eigen::Matrix<double, kNumVariables, 1>& gy) {
    Eigen::Matrix<double, 3 * N, 1> g;
    g.template tail<kNumVariables>() = gy;
    g.template head<3>().setZero();
    for (int i = 0; i < N - 1; ++i) g.template head<3>() -= gy.template segment<3>(3 * i);
    return g;
  }

  /// Jᵀ Hy J: block (i, j) for i, j ≥ 1 is Hy's block (i − 1, j − 1); row and column 0 take minus the sums.
  template <class Rest>
  static void pull_back_hessian(const Rest&, const Eigen::Matrix<double, kNumVariables, kNumVariables>& hy,
                                Eigen::Matrix<double, 3 * N, 3 * N>& h) {
    h.template bottomRightCorner<kNumVariables, kNumVariables>() = hy;
    Eigen::Matrix3d h00 = Eigen::Matrix3d::Zero();
    for (int j = 0; j < N - 1; ++j) {
      Eigen::Matrix3d column = Eigen::Matrix3d::Zero();
      for (int i = 0; i < N - 1; ++i) column -= hy.template block<3, 3>(3 * i, 3 * j);
      h.template block<3, 3>(0, 3 + 3 * j) = column;
      h.template block<3, 3>(3 + 3 * j, 0) = column.transpose();
      h00 -= column;
    }
    // The sums behind h00 run in different orders above and below its diagonal: symmetrise.
    h.template topLeftCorner<3, 3>() = 0.5 * (h00 + h00.transpose());
  }
};

/// The deformation gradient of a triangle, F = [x1 − x0, x2 − x0] · Dm⁻¹ (3×2), as y = (F.col(0), F.col(1)):
/// 6 variables instead of 9. The energy's Rest must provide `Eigen::Matrix2d dm_inverse`, the inverse of the
/// rest edge vectors in a 2-D frame of the rest triangle (geometry.hpp, triangle_frame_coordinates).
struct DeformationGradient {
  static constexpr int kNumVertices = 3;
  static constexpr int kNumVariables = 6;
  static constexpr bool kIsIdentity = false;

  template <class Rest>
  static Eigen::Matrix<double, 6, 9> jacobian(const Rest& rest) {
    const Eigen::Matrix2d& b = rest.dm_inverse;
    Eigen::Matrix<double, 6, 9> j = Eigen::Matrix<double, 6, 9>::Zero();
    // F(c, k) = Σ_m (x_{m+1} − x0)_c · B(m, k), stored at y[3k + c].
    for (int k = 0; k < 2; ++k)
      for (int c = 0; c < 3; ++c) {
        j(3 * k + c, 3 * 1 + c) = b(0, k);
        j(3 * k + c, 3 * 2 + c) = b(1, k);
        j(3 * k + c, c) = -(b(0, k) + b(1, k));
      }
    return j;
  }

  /// y = J q without forming J: F's columns f_k = B(0, k)(x1 − x0) + B(1, k)(x2 − x0).
  template <class Rest>
  static Eigen::Matrix<double, 6, 1> reduce(const Rest& rest, const Eigen::Matrix<double, 9, 1>& q) {
    const Eigen::Matrix2d& b = rest.dm_inverse;
    const Eigen::Vector3d u = q.segment<3>(3) - q.head<3>(), v = q.segment<3>(6) - q.head<3>();
    Eigen::Matrix<double, 6, 1> y;
    y << b(0, 0) * u + b(1, 0) * v, b(0, 1) * u + b(1, 1) * v;
    return y;
  }

  /// J = D ⊗ I₃ with D = (−(B₀ + B₁); B₀; B₁), B_m the rows of Dm⁻¹: vertex i's gradient is Σ_k D(i, k) ∂ψ/∂F_k.
  template <class Rest>
  static Eigen::Matrix<double, 9, 1> pull_back_gradient(const Rest& rest, const Eigen::Matrix<double, 6, 1>& gy) {
    const Eigen::Matrix<double, 3, 2> d = vertex_weights(rest.dm_inverse);
    Eigen::Matrix<double, 9, 1> g;
    for (int i = 0; i < 3; ++i) g.segment<3>(3 * i) = d(i, 0) * gy.head<3>() + d(i, 1) * gy.tail<3>();
    return g;
  }

  /// Block (i, j) of Jᵀ Hy J is Σ_kl D(i, k) D(j, l) Hy_kl (3×3 blocks Hy_kl of the two columns of F).
  template <class Rest>
  static void pull_back_hessian(const Rest& rest, const Eigen::Matrix<double, 6, 6>& hy,
                                Eigen::Matrix<double, 9, 9>& h) {
    const Eigen::Matrix<double, 3, 2> d = vertex_weights(rest.dm_inverse);
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j) {
        const Eigen::Matrix3d block =
            d(i, 0) * d(j, 0) * hy.block<3, 3>(0, 0) + d(i, 1) * d(j, 1) * hy.block<3, 3>(3, 3) +
            d(i, 0) * d(j, 1) * hy.block<3, 3>(0, 3) + d(i, 1) * d(j, 0) * hy.block<3, 3>(3, 0);
        if (j == i) {
          // Hy_01 and Hy_10 enter a diagonal block in different orders: symmetrise it.
          h.block<3, 3>(3 * i, 3 * i) = 0.5 * (block + block.transpose());
        } else {
          h.block<3, 3>(3 * i, 3 * j) = block;
          h.block<3, 3>(3 * j, 3 * i) = block.transpose();
        }
      }
  }

 private:
  /// D: row i holds vertex i's weights of the two columns of F (∂F_k/∂x_i = D(i, k)·I₃).
  static Eigen::Matrix<double, 3, 2> vertex_weights(const Eigen::Matrix2d& b) {
    Eigen::Matrix<double, 3, 2> d;
    d.row(0) = -(b.row(0) + b.row(1));
    d.row(1) = b.row(0);
    d.row(2) = b.row(1);
    return d;
  }
};

/// Edge vectors from the first vertex and M scalar unknowns, y = (x1 − x0, …, x_{N−1} − x0, s0, …, s_{M−1}):
/// 3(N−1) + M variables, for energies of N vertices and M edge directors (bending/kl_director.hpp). Translation
/// invariant in the positions by construction; the scalars pass through unchanged.
template <int N, int M>
struct EdgeVectorsAndScalars {
  static constexpr int kNumVertices = N;
  static constexpr int kNumScalars = M;
  static constexpr int kNumPositionVariables = 3 * (N - 1);
  static constexpr int kNumVariables = kNumPositionVariables + M;
  static constexpr int kNumDofs = 3 * N + M;
  static constexpr bool kIsIdentity = false;
  using Positions = EdgeVectorsFromFirst<N>;

  template <class Rest>
  static Eigen::Matrix<double, kNumVariables, kNumDofs> jacobian(const Rest& rest) {
    Eigen::Matrix<double, kNumVariables, kNumDofs> j = Eigen::Matrix<double, kNumVariables, kNumDofs>::Zero();
    j.template topLeftCorner<kNumPositionVariables, 3 * N>() = Positions::jacobian(rest);
    j.template bottomRightCorner<M, M>().setIdentity();
    return j;
  }

  template <class Rest>
  static Eigen::Matrix<double, kNumVariables, 1> reduce(const Rest& rest, const Eigen::Matrix<double, kNumDofs, 1>& q) {
    Eigen::Matrix<double, kNumVariables, 1> y;
    y.template head<kNumPositionVariables>() = Positions::reduce(rest, q.template head<3 * N>());
    y.template tail<M>() = q.template tail<M>();
    return y;
  }

  template <class Rest>
  static Eigen::Matrix<double, kNumDofs, 1> pull_back_gradient(const Rest& rest,
                                                               const Eigen::Matrix<double, kNumVariables, 1>& gy) {
    Eigen::Matrix<double, kNumDofs, 1> g;
    g.template head<3 * N>() = Positions::pull_back_gradient(rest, gy.template head<kNumPositionVariables>());
    g.template tail<M>() = gy.template tail<M>();
    return g;
  }

  /// [Jpᵀ Hpp Jp, Jpᵀ Hps; Hsp Jp, Hss] with Jp the edge-vector map: exactly symmetric for a symmetric Hy.
  template <class Rest>
  static void pull_back_hessian(const Rest& rest, const Eigen::Matrix<double, kNumVariables, kNumVariables>& hy,
                                Eigen::Matrix<double, kNumDofs, kNumDofs>& h) {
    Eigen::Matrix<double, 3 * N, 3 * N> hpp;
    Positions::pull_back_hessian(rest, hy.template topLeftCorner<kNumPositionVariables, kNumPositionVariables>(), hpp);
    h.template topLeftCorner<3 * N, 3 * N>() = hpp;
    for (int k = 0; k < M; ++k) {
      const Eigen::Matrix<double, 3 * N, 1> column =
          Positions::pull_back_gradient(rest, hy.template block<kNumPositionVariables, 1>(0, kNumPositionVariables + k));
      h.template block<3 * N, 1>(0, 3 * N + k) = column;
      h.template block<1, 3 * N>(3 * N + k, 0) = column.transpose();
    }
    h.template bottomRightCorner<M, M>() = hy.template bottomRightCorner<M, M>();
  }
};

/// y = J q for a linear Variables type L (any of the above): its structured `reduce` when it has one.
template <class L, class Rest>
Eigen::Matrix<double, L::kNumVariables, 1> reduce_linear(const Eigen::Matrix<double, num_dofs_of<L>(), 1>& q,
                                                         const Rest& rest) {
  if constexpr (L::kIsIdentity) {
    return q;
  } else if constexpr (requires { L::reduce(rest, q); }) {
    return L::reduce(rest, q);
  } else {
    return L::jacobian(rest) * q;
  }
}

/// Jᵀ gy for a linear Variables type L: its structured pull-back when it has one, the dense product otherwise.
template <class L, class Rest>
Eigen::Matrix<double, num_dofs_of<L>(), 1> pull_back_gradient_linear(
    const Rest& rest, const Eigen::Matrix<double, L::kNumVariables, 1>& gy) {
  if constexpr (L::kIsIdentity) {
    return gy;
  } else if constexpr (requires { L::pull_back_gradient(rest, gy); }) {
    return L::pull_back_gradient(rest, gy);
  } else {
    return L::jacobian(rest).transpose() * gy;
  }
}

/// H = Jᵀ Hy J for a linear Variables type L, exactly symmetric for a symmetric Hy.
template <class L, class Rest>
void pull_back_hessian_linear(const Rest& rest, const Eigen::Matrix<double, L::kNumVariables, L::kNumVariables>& hy,
                              Eigen::Matrix<double, num_dofs_of<L>(), num_dofs_of<L>()>& h) {
  if constexpr (L::kIsIdentity) {
    h = hy;
  } else if constexpr (requires { L::pull_back_hessian(rest, hy, h); }) {
    L::pull_back_hessian(rest, hy, h);
  } else {
    const auto j = L::jacobian(rest);
    h.noalias() = j.transpose() * hy * j;
    h = 0.5 * (h + h.transpose()).eval();  // the triple product is symmetric only up to round-off
  }
}

}  // namespace bendlab
