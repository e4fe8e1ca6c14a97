#pragma once
/// \file
/// The rest data of a constant-strain membrane triangle (stvk, neohookean): the inverse of its rest edge vectors
/// in a 2-D frame of the rest triangle, and its rest area. Shared so that every membrane model reads its rest
/// triangle — and refuses a sliver — the same way.

#include <Eigen/Core>

namespace bendlab {

struct TriangleRest {
  Eigen::Matrix2d dm_inverse;  ///< D_m⁻¹, the inverse of the rest edge vectors in the rest triangle's frame, 1/m
  double area;                 ///< Ā, rest area, m²
};

/// The rest data of the triangle x = (x0, x1, x2) (9 coordinates, m). Throws bendlab::Error when the triangle is a
/// sliver, area ≤ 1e-10 × (longest edge)²: below that D_m⁻¹ has entries ~1/(round-off height) and the strain loses
/// all its digits.
TriangleRest make_triangle_rest(const Eigen::Matrix<double, 9, 1>& x);

}  // namespace bendlab
