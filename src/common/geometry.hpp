#pragma once
/// \file
/// Shared geometry of all energies and discrete operators, templated on the scalar type (double, Jet, SecondOrder), written once:
/// vector algebra without Eigen reductions (see scalar.hpp for why), the signed dihedral angle of a hinge,
/// triangle areas, cotangents and rest frames. Units: lengths in metres, angles in radians.

#include <numbers>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

#include <bendlab/common/scalar.hpp>

namespace bendlab {

template <class T>
using Vec3 = Eigen::Matrix<T, 3, 1>;

template <class T>
T dot(const Vec3<T>& a, const Vec3<T>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

template <class T>
Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
  return Vec3<T>(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]);
}

template <class T>
T squared_norm(const Vec3<T>& a) {
  return dot(a, a);
}

template <class T>
T norm(const Vec3<T>& a) {
  return sqrt(squared_norm(a));
}

/// Signed dihedral (turning) angle θ ∈ (−π, π] of the hinge given by its edge vector e = x1 − x0 and the apex
/// vectors a = x2 − x0, b = x3 − x0 (stencil and orientation: mesh/topology.hpp, Hinge).
///
/// θ = atan2((N0 × N1)·ê, N0·N1) with the unnormalised normals N0 = e × a of face (x0, x1, x2) and
/// N1 = b × e of face (x1, x0, x3). θ = 0 for a flat hinge, θ > 0 for a fold away from the side the normals
/// point to (a convex edge of a closed mesh with outward normals). atan2 rather than acos: acos is unsigned and
/// its derivative is infinite at θ = 0, the rest state of flat cloth.
/// Undefined (NaN) only when a triangle is degenerate (N0 = 0 or N1 = 0) or e = 0.
template <class T>
T hinge_angle(const Vec3<T>& e, const Vec3<T>& a, const Vec3<T>& b) {
  const Vec3<T> n0 = cross(e, a);
  const Vec3<T> n1 = cross(b, e);
  const T sin_part = dot(cross(n0, n1), e) / norm(e);  // |N0||N1| sin θ
  const T cos_part = dot(n0, n1);                      // |N0||N1| cos θ
  return atan2(sin_part, cos_part);
}

/// The hinge angle of four vertex positions (x0, x1 the edge; x2, x3 the apexes).
template <class T>
T hinge_angle(const Vec3<T>& x0, const Vec3<T>& x1, const Vec3<T>& x2, const Vec3<T>& x3) {
  return hinge_angle<T>(x1 - x0, x2 - x0, x3 - x0);
}

/// An angle difference wrapped into (−π, π]. The shift is a constant, so derivatives pass through unchanged;
/// this keeps (θ − θ̄)² continuous when a fold crosses the atan2 branch at ±π.
template <class T>
T wrap_angle(const T& angle) {
  constexpr double kPi = std::numbers::pi;
  const double v = value_of(angle);
  if (v > kPi) return angle - 2.0 * kPi;
  if (v <= -kPi) return angle + 2.0 * kPi;
  return angle;
}

/// φ², the squared turning angle φ ∈ [0, π) between consecutive segments a = x0 − x− and b = x+ − x0 of a
/// polyline (φ = 0 when straight), smooth everywhere except at a full fold-back (φ = π) and a zero-length segment.
/// φ = atan2(|a × b|, a·b) itself has a NaN derivative at the straight state (the norm of a zero vector), which
/// is the rest state of a thread; instead, with t = tan(φ/2) = |a × b|/(|a||b| + a·b) and s = t², which is
/// smooth, φ² = 4 s g(s)² with g(s) = atan(√s)/√s, an analytic function of s: its Taylor series
/// 1 − s/3 + s²/5 − … below s = 1e-3 (truncated after s⁵: relative error < s⁶/13 ≈ 1e-19), atan(√s)/√s above.
/// Shared by the thread models EWS96 and EB00 (energies/bending/).
template <class T>
T turning_angle_squared(const Vec3<T>& a, const Vec3<T>& b) {
  using std::atan;
  const T s = squared_norm(cross(a, b)) / square(norm(a) * norm(b) + dot(a, b));
  T g;
  if (value_of(s) < 1e-3) {
    g = 1.0 - s * (1.0 / 3.0 - s * (1.0 / 5.0 - s * (1.0 / 7.0 - s * (1.0 / 9.0 - s * (1.0 / 11.0)))));
  } else {
    const T u = sqrt(s);
    g = atan(u) / u;
  }
  return 4.0 * s * square(g);
}

/// First and second fundamental forms of a parametrised surface r(ξ1, ξ2) at one point, from its tangents
/// a1 = r,1, a2 = r,2 and second derivatives r,11, r,12, r,22 (m per unit parameter^k):
/// a_αβ = a_α·a_β (m²) and b_αβ = r,αβ·n̂ (m), n̂ = a1 × a2/|a1 × a2|. b is positive where the surface bends
/// towards n̂. Undefined (NaN) when a1 ∥ a2.
template <class T>
struct FundamentalForms {
  T a11, a12, a22;  ///< metric
  T b11, b12, b22;  ///< curvature
};

template <class T>
FundamentalForms<T> fundamental_forms(const Vec3<T>& a1, const Vec3<T>& a2, const Vec3<T>& r11, const Vec3<T>& r12,
                                      const Vec3<T>& r22) {
  const Vec3<T> n = cross(a1, a2);
  const T inverse_length = 1.0 / norm(n);
  return {dot(a1, a1), dot(a1, a2), dot(a2, a2), dot(r11, n) * inverse_length, dot(r12, n) * inverse_length,
          dot(r22, n) * inverse_length};
}

/// Area of the triangle spanned by edge vectors u = x1 − x0 and v = x2 − x0.
template <class T>
T triangle_area(const Vec3<T>& u, const Vec3<T>& v) {
  return 0.5 * norm(cross(u, v));
}

/// Cotangent of the angle between vectors u and v, cot = (u·v)/|u × v|, without trigonometric calls.
template <class T>
T cotangent(const Vec3<T>& u, const Vec3<T>& v) {
  return dot(u, v) / norm(cross(u, v));
}

/// The 2×2 matrix Dm of a triangle's edge vectors u = X1 − X0, v = X2 − X0 in an orthonormal frame of its own
/// plane (first axis along u): the rest "material" coordinates of a constant-strain triangle. det Dm = 2·area > 0.
inline Eigen::Matrix2d triangle_frame_coordinates(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  const Eigen::Vector3d t1 = u.normalized();
  const Eigen::Vector3d n = u.cross(v);
  const Eigen::Vector3d t2 = n.cross(u).normalized();
  Eigen::Matrix2d dm;
  dm << t1.dot(u), t1.dot(v), t2.dot(u), t2.dot(v);
  return dm;
}

}  // namespace bendlab
