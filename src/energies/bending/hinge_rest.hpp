#pragma once
/// \file
/// Rest-state geometry of a hinge, shared by every hinge model: edge length, the two triangle areas and heights,
/// the rest dihedral angle. Rejects degenerate rest triangles.

#include <Eigen/Core>

namespace bendlab {

struct HingeRestGeometry {
  double edge_length;     ///< |ē|, m
  double area0, area1;    ///< Ā0 of (x0, x1, x2), Ā1 of (x1, x0, x3), m²
  double height0, height1;///< apex heights 2Āj/|ē|, m
  double angle;           ///< θ̄, rad, in (−π, π]
};

/// The rest geometry of the hinge (x0, x1, x2, x3) given as 12 coordinates. Throws bendlab::Error when a triangle
/// is degenerate: area ≤ 1e-10 × (longest edge)², below which the angle loses all digits.
HingeRestGeometry hinge_rest_geometry(const Eigen::Matrix<double, 12, 1>& x);

}  // namespace bendlab
