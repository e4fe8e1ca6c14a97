#pragma once
/// \file
/// What the constant-strain membrane triangles (stvk, neohookean) share: the plane-stress constants they read from
/// the material, and the rest data of a triangle — the inverse of its rest edge vectors in a 2-D frame of the
/// rest triangle, and its rest area — so that every membrane model reads its rest triangle, and refuses a sliver,
/// the same way.

#include <Eigen/Core>

#include <bendlab/energies/core/material.hpp>

namespace bendlab {

/// Plane-stress constants of an isotropic membrane (SI).
struct PlaneStressParams {
  double lambda;     ///< plane-stress Lamé λ = Eν/(1−ν²), Pa
  double mu;         ///< shear modulus μ = E/(2(1+ν)), Pa
  double thickness;  ///< h, m
  static PlaneStressParams from(const Material& m) { return {m.lame_lambda(), m.lame_mu(), m.thickness}; }
};

struct TriangleRest {
  Eigen::Matrix2d dm_inverse;  ///< D_m⁻¹, the inverse of the rest edge vectors in the rest triangle's frame, 1/m
  double area;                 ///< Ā, rest area, m²
};

/// The rest data of the triangle x = (x0, x1, x2) (9 coordinates, m). Throws bendlab::Error when the triangle is a
/// sliver, area ≤ 1e-10 × (longest edge)²: below that D_m⁻¹ has entries ~1/(round-off height) and the strain loses
/// all its digits.
TriangleRest make_triangle_rest(const Eigen::Matrix<double, 9, 1>& x);

}  // namespace bendlab
