#pragma once
/// \file
/// Reduced variables of an element energy: a constant linear map y = J q from the stencil's 3N position DOFs q
/// to the few variables y that the energy really depends on. The core differentiates the energy ψ(y) in the
/// small space and forms g = Jᵀ∇ψ, H = Jᵀ∇²ψ J; PSD projection then acts on ∇²ψ, and Jᵀ P J is PSD by
/// construction. An energy names one of these types as its `Variables`.

#include <Eigen/Core>

namespace bendlab {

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
};

}  // namespace bendlab
