#pragma once
/// \file
/// Face areas of a triangle mesh.

#include <bendlab/mesh/triangle_mesh.hpp>

namespace bendlab {

/// The area of every face (#F values, m²): ½|(x1 − x0) × (x2 − x0)|.
inline Eigen::VectorXd face_areas(const TriangleMesh& mesh) {
  Eigen::VectorXd areas(mesh.num_faces());
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Eigen::Vector3d u = (mesh.V.row(mesh.F(f, 1)) - mesh.V.row(mesh.F(f, 0))).transpose();
    const Eigen::Vector3d v = (mesh.V.row(mesh.F(f, 2)) - mesh.V.row(mesh.F(f, 0))).transpose();
    areas[f] = 0.5 * u.cross(v).norm();
  }
  return areas;
}

}  // namespace bendlab
