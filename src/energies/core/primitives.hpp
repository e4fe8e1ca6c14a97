#pragma once
/// \file
/// Geometric primitives as reduced variables: nonlinear functions y = Y(z) of a linear variable set z = J q
/// (variables.hpp) whose first and second derivatives are known in closed form. An energy that depends on q only
/// through such a primitive names it as its `Variables` and is written as ψ(y): the core then differentiates
/// only ψ, in the primitive's one to three variables, and forms the element derivatives by the chain rule
///   ∇_z E = Jyᵀ ∇ψ,   ∇²_z E = Jyᵀ ∇²ψ Jy + Σ_k ∂ψ/∂y_k ∇²_z y_k,
/// then pulls them back from z to q with the linear Variables' structured pull-back (two-level differentiation).
///
/// Why closed forms here, in the core, and nowhere else: forward-mode AD of θ(z) or C(z) costs what the whole
/// energy costs (docs/performance.md), while these two primitives are shared by most models of the catalogue
/// (every hinge model whose energy is a function of θ alone; membranes written in the right Cauchy–Green tensor).
/// Their derivatives are derived once, here, and checked against AD of `from_base` to round-off
/// (tests/energies/core/primitives.cpp); the models stay single-source.
///
/// A primitive type P provides
///   - `using Base` — the linear Variables type of z, and the sizes kNumVertices, kNumVariables (of y) — these,
///     with the BaseVector/BaseMatrix types, by deriving from `PrimitiveOver<Base, K>`;
///   - `template <class T, class Rest> static Eigen::Matrix<T, K, 1> from_base(z, rest)` — y(z), templated, the
///     definition that the closed forms must agree with (InBaseVariables, element_energy.hpp, differentiates it);
///   - `struct Linearization` with member `y`, and `linearize(z, rest, second_order)` — y and its derivatives at z
///     (the second derivatives only when `second_order`);
///   - `gradient_in_base(lin, gy)`, `jacobian_in_base(lin)` and `hessian_in_base(lin, gy, hy, project_psd)` —
///     the chain rule above in z. With `project_psd` the returned ∇²_z E must be PSD, given a PSD ∇²ψ = hy.

#include <cmath>

#include <Eigen/Core>

#include <bendlab/common/geometry.hpp>
#include <bendlab/energies/core/variables.hpp>

namespace bendlab {

/// The members every primitive declares, derived from its linear base variables `B` (variables.hpp) and its
/// number of reduced variables: the stencil size is B's, and the base vector and matrix have B's dimension.
template <class B, int NumVariables>
struct PrimitiveOver {
  using Base = B;
  static constexpr int kNumVertices = B::kNumVertices;
  static constexpr int kNumScalars = num_scalars_of<B>();  ///< scalar unknowns of the stencil (dof_layout.hpp)
  static constexpr int kNumVariables = NumVariables;
  static constexpr bool kIsIdentity = false;
  using BaseVector = Eigen::Matrix<double, B::kNumVariables, 1>;
  using BaseMatrix = Eigen::Matrix<double, B::kNumVariables, B::kNumVariables>;
};

/// The signed dihedral angle θ of a hinge (geometry.hpp, hinge_angle) as the single reduced variable, over the
/// edge vectors z = (e, a, b) = (x1 − x0, x2 − x0, x3 − x0).
///
/// Derivatives (Bridson, Marino & Fedkiw, SCA 2003, §4, for the gradient; the Hessian by differentiating that
/// gradient once more): ∂θ/∂a = −|e| N0/|N0|², ∂θ/∂b = −|e| N1/|N1|² (N0 = e × a, N1 = b × e: the unit normals
/// over the apex heights), ∂θ/∂e = −s_a ∂θ/∂a − s_b ∂θ/∂b with s = (apex·e)/|e|² the apexes' projections onto
/// the edge. Undefined (non-finite) for a degenerate current triangle, as θ itself.
///
/// PSD: the curvature term ψ′∇²θ is indefinite wherever ψ′ ≠ 0, and has no cheap eigen-system; with
/// `project_psd` it is dropped, leaving the Gauss–Newton matrix max(ψ″, 0)∇θ∇θᵀ (exact where ψ′ = 0, e.g.
/// at the rest angle of the quadratic hinge energies; a hinge's exact Hessian is indefinite everywhere else).
struct HingeAngle : PrimitiveOver<EdgeVectorsFromFirst<4>, 1> {

  template <class T, class Rest>
  static Eigen::Matrix<T, 1, 1> from_base(const Eigen::Matrix<T, 9, 1>& z, const Rest&) {
    return Eigen::Matrix<T, 1, 1>(
        hinge_angle<T>(z.template segment<3>(0), z.template segment<3>(3), z.template segment<3>(6)));
  }

  struct Linearization {
    Eigen::Matrix<double, 1, 1> y;  ///< θ, rad
    BaseVector gradient;            ///< ∂θ/∂z, 1/m
    BaseMatrix hessian;             ///< ∂²θ/∂z², 1/m² (set only by a second-order linearization)
  };

  template <class Rest>
  static Linearization linearize(const BaseVector& z, const Rest& rest, bool second_order) {
    using Eigen::Matrix3d;
    using Eigen::Vector3d;
    Linearization lin;
    lin.y = from_base<double>(z, rest);
    const Vector3d e = z.segment<3>(0), a = z.segment<3>(3), b = z.segment<3>(6);
    const Vector3d n0 = e.cross(a), n1 = b.cross(e);
    const double le2 = e.squaredNorm(), le = std::sqrt(le2);
    const double m0 = n0.squaredNorm(), m1 = n1.squaredNorm();
    const Vector3d ga = (-le / m0) * n0, gb = (-le / m1) * n1;
    const double sa = a.dot(e) / le2, sb = b.dot(e) / le2;
    lin.gradient << -sa * ga - sb * gb, ga, gb;
    if (!second_order) return lin;

    // d(u/|u|²)/du = (I − 2ûûᵀ)/|u|²; ∂N0/∂a = [e]×, ∂N0/∂e = −[a]×, ∂N1/∂b = −[e]×, ∂N1/∂e = [b]×.
    const auto d_over_squared_norm = [](const Vector3d& u, double m) {
      return Matrix3d((Matrix3d::Identity() - (2.0 / m) * u * u.transpose()) / m);
    };
    const Matrix3d p0 = d_over_squared_norm(n0, m0), p1 = d_over_squared_norm(n1, m1);
    const Matrix3d ex = cross_matrix(e);
    const Vector3d eh = e / le;
    const Matrix3d haa = -le * p0 * ex;
    const Matrix3d hbb = le * p1 * ex;
    const Matrix3d hae = -(n0 / m0) * eh.transpose() + le * p0 * cross_matrix(a);  // ∂(∂θ/∂a)/∂e
    const Matrix3d hbe = -(n1 / m1) * eh.transpose() - le * p1 * cross_matrix(b);  // ∂(∂θ/∂b)/∂e
    const Vector3d dsa_de = (a - 2.0 * sa * e) / le2, dsb_de = (b - 2.0 * sb * e) / le2;
    const Matrix3d hea = -ga * e.transpose() / le2 - sa * haa;  // ∂(∂θ/∂e)/∂a
    const Matrix3d heb = -gb * e.transpose() / le2 - sb * hbb;
    const Matrix3d hee = -ga * dsa_de.transpose() - sa * hae - gb * dsb_de.transpose() - sb * hbe;
    // Each off-diagonal block once, mirrored; the diagonal blocks are symmetric in exact arithmetic only.
    BaseMatrix& h = lin.hessian;
    h.block<3, 3>(0, 0) = 0.5 * (hee + hee.transpose());
    h.block<3, 3>(3, 3) = 0.5 * (haa + haa.transpose());
    h.block<3, 3>(6, 6) = 0.5 * (hbb + hbb.transpose());
    h.block<3, 3>(0, 3) = hea;
    h.block<3, 3>(3, 0) = hea.transpose();
    h.block<3, 3>(0, 6) = heb;
    h.block<3, 3>(6, 0) = heb.transpose();
    h.block<3, 3>(3, 6).setZero();  // θ has no a–b coupling: N0 depends on a only, N1 on b only
    h.block<3, 3>(6, 3).setZero();
    return lin;
  }

  static Eigen::Matrix<double, 1, 9> jacobian_in_base(const Linearization& lin) { return lin.gradient.transpose(); }

  static BaseVector gradient_in_base(const Linearization& lin, const Eigen::Matrix<double, 1, 1>& gy) {
    return gy[0] * lin.gradient;
  }

  static BaseMatrix hessian_in_base(const Linearization& lin, const Eigen::Matrix<double, 1, 1>& gy,
                                    const Eigen::Matrix<double, 1, 1>& hy, bool project_psd) {
    // Entry by entry over the upper triangle, mirrored: Eigen's scaled outer product folds the scalar into one
    // factor, which makes (i, j) and (j, i) round differently, and assembled Hessians must be exactly symmetric.
    const double curvature = project_psd ? 0.0 : gy[0];
    BaseMatrix h;
    for (int j = 0; j < 9; ++j)
      for (int i = 0; i <= j; ++i)
        h(i, j) = h(j, i) = hy(0, 0) * (lin.gradient[i] * lin.gradient[j]) + curvature * lin.hessian(i, j);
    return h;
  }

 private:
  /// [v]×, with [v]× u = v × u.
  static Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& v) {
    Eigen::Matrix3d m;
    m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
    return m;
  }
};

/// The right Cauchy–Green tensor C = FᵀF of a triangle (2×2, symmetric) as reduced variables
/// y = (C11, C22, C12), over the deformation gradient z = F = (f1, f2) (DeformationGradient: its Rest provides
/// dm_inverse). C11 = f1·f1, C22 = f2·f2, C12 = f1·f2, dimensionless; the Green strain is G = (C − I)/2.
/// Every isotropic or orthotropic membrane energy is a function of C; a model whose energy needs det C to full
/// relative precision near collapse (det C from |f1 × f2|², as the neo-Hookean model) should stay on F.
///
/// Derivatives: ∂C11/∂f1 = 2f1, ∂C22/∂f2 = 2f2, ∂C12/∂(f1, f2) = (f2, f1); the second derivatives are constant,
/// so the curvature term is M ⊗ I₃ with M = [[2 ∂ψ/∂C11, ∂ψ/∂C12], [∂ψ/∂C12, 2 ∂ψ/∂C22]] (twice the second
/// Piola–Kirchhoff stress of ψ, up to the area factor).
/// PSD: with `project_psd`, M is replaced by its PSD projection (closed-form 2×2 eigen-system); with a PSD hy the
/// sum is PSD. It equals the exact Hessian whenever M is PSD (the triangle is in tension).
struct RightCauchyGreen : PrimitiveOver<DeformationGradient, 3> {

  template <class T, class Rest>
  static Eigen::Matrix<T, 3, 1> from_base(const Eigen::Matrix<T, 6, 1>& z, const Rest&) {
    const Vec3<T> f1 = z.template head<3>(), f2 = z.template tail<3>();
    return Eigen::Matrix<T, 3, 1>(dot(f1, f1), dot(f2, f2), dot(f1, f2));
  }

  struct Linearization {
    Eigen::Vector3d y;  ///< (C11, C22, C12)
    BaseVector f;       ///< F = (f1, f2)
  };

  template <class Rest>
  static Linearization linearize(const BaseVector& z, const Rest& rest, bool /*second_order*/) {
    return {from_base<double>(z, rest), z};
  }

  /// ∂y/∂z (3 × 6): rows C11, C22, C12.
  static Eigen::Matrix<double, 3, 6> jacobian_in_base(const Linearization& lin) {
    const auto f1 = lin.f.head<3>(), f2 = lin.f.tail<3>();
    Eigen::Matrix<double, 3, 6> j;
    j.row(0) << 2.0 * f1.transpose(), Eigen::RowVector3d::Zero();
    j.row(1) << Eigen::RowVector3d::Zero(), 2.0 * f2.transpose();
    j.row(2) << f2.transpose(), f1.transpose();
    return j;
  }

  static BaseVector gradient_in_base(const Linearization& lin, const Eigen::Vector3d& gy) {
    const auto f1 = lin.f.head<3>(), f2 = lin.f.tail<3>();
    BaseVector g;
    g << 2.0 * gy[0] * f1 + gy[2] * f2, 2.0 * gy[1] * f2 + gy[2] * f1;
    return g;
  }

  static BaseMatrix hessian_in_base(const Linearization& lin, const Eigen::Vector3d& gy, const Eigen::Matrix3d& hy,
                                    bool project_psd) {
    // Jᵀ hy J block by block, with J's columns (2f1, 0), (0, 2f2), (f2, f1): sums of symmetric terms on the
    // diagonal blocks, so that H is exactly symmetric without a symmetrisation pass.
    const Eigen::Vector3d f1 = lin.f.head<3>(), f2 = lin.f.tail<3>();
    const Eigen::Matrix3d f11 = f1 * f1.transpose(), f22 = f2 * f2.transpose(), f12 = f1 * f2.transpose();
    const Eigen::Matrix3d f12_sym = f12 + f12.transpose();
    BaseMatrix h;
    h.block<3, 3>(0, 0) = (4.0 * hy(0, 0)) * f11 + (2.0 * hy(0, 2)) * f12_sym + hy(2, 2) * f22;
    h.block<3, 3>(3, 3) = (4.0 * hy(1, 1)) * f22 + (2.0 * hy(1, 2)) * f12_sym + hy(2, 2) * f11;
    h.block<3, 3>(0, 3) =
        (4.0 * hy(0, 1)) * f12 + (2.0 * hy(0, 2)) * f11 + (2.0 * hy(1, 2)) * f22 + hy(2, 2) * f12.transpose();
    h.block<3, 3>(3, 0) = h.block<3, 3>(0, 3).transpose();
    Eigen::Matrix2d m;
    m << 2.0 * gy[0], gy[2], gy[2], 2.0 * gy[1];
    if (project_psd) m = project_to_psd_2x2(m);
    for (int c = 0; c < 3; ++c) {
      h(c, c) += m(0, 0);
      h(3 + c, 3 + c) += m(1, 1);
      h(c, 3 + c) += m(0, 1);
      h(3 + c, c) += m(0, 1);
    }
    return h;
  }

  /// The nearest PSD matrix to the symmetric 2×2 matrix m (negative eigenvalues set to 0), in closed form.
  static Eigen::Matrix2d project_to_psd_2x2(const Eigen::Matrix2d& m) {
    const double mean = 0.5 * (m(0, 0) + m(1, 1));
    const double radius = std::hypot(0.5 * (m(0, 0) - m(1, 1)), m(0, 1));
    const double low = mean - radius, high = mean + radius;
    if (low >= 0.0) return m;
    if (high <= 0.0) return Eigen::Matrix2d::Zero();
    // One positive eigenvalue: keep high·vvᵀ. Of the two (equivalent) eigenvector formulas take the longer one,
    // which is the one away from cancellation.
    Eigen::Vector2d v0(m(0, 1), high - m(0, 0)), v1(high - m(1, 1), m(0, 1));
    const Eigen::Vector2d v = v0.squaredNorm() >= v1.squaredNorm() ? v0 : v1;
    return (high / v.squaredNorm()) * (v * v.transpose());
  }
};

}  // namespace bendlab
