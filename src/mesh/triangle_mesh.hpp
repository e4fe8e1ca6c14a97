#pragma once
/// \file
/// The triangle mesh of bendlab: rest (or current) vertex positions and triangles, as Eigen matrices.

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace bendlab {

/// #V by 3 vertex positions, one row per vertex, in metres. Row-major so that the rows, flattened, are the DOF
/// vector x = (x0, y0, z0, x1, y1, z1, ...) that energies and solvers work on (see `as_dof_vector`).
using Positions = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

/// #F by 3 vertex indices (0-based), one row per triangle, counter-clockwise seen from the side the normal
/// (x1 − x0) × (x2 − x0) points to.
using Faces = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

/// A triangle mesh: positions V (#V by 3) and faces F (#F by 3). A plain aggregate; `validate_mesh` checks it.
struct TriangleMesh {
  Positions V;
  Faces F;

  int num_vertices() const { return static_cast<int>(V.rows()); }
  int num_faces() const { return static_cast<int>(F.rows()); }
};

/// The positions as one flat DOF vector of length 3·#V (a copy).
inline Eigen::VectorXd as_dof_vector(const Positions& V) {
  return Eigen::Map<const Eigen::VectorXd>(V.data(), V.size());
}

/// The inverse of `as_dof_vector`: a 3·#V DOF vector as #V by 3 positions (a copy).
inline Positions as_positions(const Eigen::VectorXd& x) {
  return Eigen::Map<const Positions>(x.data(), x.size() / 3, 3);
}

/// The first `num_vertices` positions of an unknown vector whose position block comes first (a copy): the
/// positions of a state that also holds other unknowns (edge directors, energies/core/dof_layout.hpp).
inline Positions as_positions(const Eigen::VectorXd& x, int num_vertices) {
  return Eigen::Map<const Positions>(x.data(), num_vertices, 3);
}

}  // namespace bendlab
