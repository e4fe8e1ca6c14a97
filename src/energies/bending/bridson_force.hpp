#pragma once
/// \file
/// Bridson, Marino & Fedkiw bending forces ("Simulation of clothing with folds and wrinkles", SCA 2003, §4
/// "An accurate model for bending") — model id `BMF03`, a force model (core/force_term.hpp): it has no energy.
///
///     F_i = k s_e |E|²/(|N0| + |N1|) (sin(θ/2) − sin(θ0/2)) u_i,   i = 0…3,
///     u2 = |E| N0/|N0|², u3 = |E| N1/|N1|², u0 = −(1 − s2) u2 − (1 − s3) u3, u1 = −s2 u2 − s3 u3,
/// with the hinge (x0, x1, x2, x3) of mesh/topology.hpp (edge E = x1 − x0, apexes x2, x3), the face normals
/// N0 = E × (x2 − x0), N1 = (x3 − x0) × E of geometry.hpp's hinge_angle, s_j = (x_j − x0)·E/|E|², θ the signed
/// dihedral angle (hinge_angle; sin(θ/2) carries its sign) and θ0 its rest value. u = −∇θ, so F is restoring.
/// The weight |E|²/(|N0| + |N1|) is evaluated on the current geometry, so F is not the gradient of any energy.
/// Units: k in J (N·m), F in N. Calibration k = 4D (docs/models.md, BMF03: the small-angle surrogate is
/// k|Ē|²Δθ²/(8(Ā0 + Ā1)), the ARCSim form, D/6 × 24/8 of GH+03's weight).
/// Anisotropy: a per-hinge stiffness scale s_e by material direction (not verified against the paper's text, so
/// implemented as documented parameters): s_e = c_warp (1 − (ê·w)²) + c_weft (ê·w)², ê the rest edge direction,
/// w the warp direction (rest x axis): a fold line across the warp bends warp threads. Default c_warp = c_weft = 1.
/// Degenerate hinges: u_j = N_j|E|/|N_j|² grows like 1/h_j as an apex height h_j → 0; here |N_j| is clamped
/// below at 10⁻³|E|² (height ≥ 10⁻³|E|, as ARCSim's `distance()`), so the force stays finite; a current
/// triangle of exactly zero area has no Jacobian (NaN from √0), reported by ForceTerm as an error naming the
/// element. The force jumps where θ crosses ±π (sin(θ/2) changes sign with θ's atan2 branch).

#include <memory>

#include <bendlab/common/geometry.hpp>
#include <bendlab/energies/core/force_term.hpp>
#include <bendlab/energies/core/model.hpp>

namespace bendlab {

struct BridsonBendingForce {
  static constexpr int kNumVertices = 4;

  struct Params {
    double k_bend;          ///< k in J; 4D calibrates the small-angle response (docs/models.md, BMF03)
    double warp_scale = 1;  ///< c_warp, dimensionless: stiffness factor of hinges whose edge crosses the warp
    double weft_scale = 1;  ///< c_weft, dimensionless: factor of hinges whose edge runs along the warp
    Eigen::Vector3d warp = Eigen::Vector3d::UnitX();  ///< warp direction w in the rest state (unit)
    static Params from(const Material& m) { return {4.0 * m.bending_stiffness()}; }
  };

  struct Rest {
    double rest_angle;       ///< θ0, rad
    double stiffness_scale;  ///< s_e, dimensionless
  };

  /// Rest angle and anisotropy scale; throws bendlab::Error for a degenerate rest triangle (hinge_rest.hpp).
  static Rest make_rest(const Eigen::Matrix<double, 12, 1>& x, const Params& p);

  /// Smallest |N_j|/|E|² (apex height over edge length) the u-vectors and the weight use.
  static constexpr double kMinRelativeHeight = 1e-3;

  template <class T>
  static Eigen::Matrix<T, 12, 1> force(const Eigen::Matrix<T, 12, 1>& q, const Rest& rest, const Params& p) {
    const Vec3<T> x0 = q.template segment<3>(0);
    const Vec3<T> e = q.template segment<3>(3) - x0;
    const Vec3<T> a = q.template segment<3>(6) - x0;
    const Vec3<T> b = q.template segment<3>(9) - x0;
    const Vec3<T> n0 = cross(e, a);
    const Vec3<T> n1 = cross(b, e);
    const T e2 = squared_norm(e);
    const T le = sqrt(e2);
    const T min_area = kMinRelativeHeight * e2;  // |N| = h|E| at the clamped height
    const T a0 = clamped(norm(n0), min_area);
    const T a1 = clamped(norm(n1), min_area);
    const Vec3<T> u2 = n0 * (le / (a0 * a0));
    const Vec3<T> u3 = n1 * (le / (a1 * a1));
    const T s2 = dot(a, e) / e2;
    const T s3 = dot(b, e) / e2;
    const T theta = hinge_angle<T>(e, a, b);
    const T magnitude = (p.k_bend * rest.stiffness_scale) * (e2 / (a0 + a1)) *
                        (sin(0.5 * theta) - std::sin(0.5 * rest.rest_angle));
    Eigen::Matrix<T, 12, 1> f;
    f.template segment<3>(0) = (-(1.0 - s2) * magnitude) * u2 - ((1.0 - s3) * magnitude) * u3;
    f.template segment<3>(3) = (-s2 * magnitude) * u2 - (s3 * magnitude) * u3;
    f.template segment<3>(6) = magnitude * u2;
    f.template segment<3>(9) = magnitude * u3;
    return f;
  }

 private:
  template <class T>
  static T clamped(const T& area, const T& min_area) {
    return value_of(area) >= value_of(min_area) ? area : min_area;
  }
};

/// The `BMF03` force term over all interior edges of the context's mesh (isotropic: c_warp = c_weft = 1).
std::unique_ptr<ForceTermBase> make_bridson_force_term(const ModelContext& context);

}  // namespace bendlab
