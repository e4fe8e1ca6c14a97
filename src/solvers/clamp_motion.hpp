#pragma once
/// \file
/// Prescribed rigid motion of a clamp over a load parameter: the clamped vertices move as one rigid body,
///   x_i(t) = p + R(â, θ(t)) (X_i − p) + u(t),   t ∈ [0, 1],
/// X_i their rest positions (m), p the pivot (m), R the rotation by θ(t) (rad) about the unit axis â (right-hand
/// rule), u(t) the translation (m). Between load steps (or time steps) `apply_clamp_motion` writes x_i(t) into the
/// fixed DOFs of x; the solvers then minimise over the free DOFs (dof_map.hpp) with the clamp held there.
/// What a clamp is for each model family (which vertices to hold): docs/solvers.md, "Constraints".

#include <functional>
#include <vector>

#include <Eigen/Core>

namespace bendlab {

struct ClampMotion {
  /// â: the rotation axis (normalised on use; must be nonzero when θ(t) ≠ 0). Default +z.
  Eigen::Vector3d axis{0.0, 0.0, 1.0};
  /// p: the point the rotation is about, in the rest configuration, m. Default the origin.
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();
  /// θ(t) in rad; empty: no rotation.
  std::function<double(double)> angle;
  /// u(t) in m; empty: no translation.
  std::function<Eigen::Vector3d(double)> translation;

  /// x(t) of the rest point X (m). Throws ParameterError for t outside [0, 1], a non-finite θ or u, or a zero axis
  /// with θ(t) ≠ 0.
  Eigen::Vector3d position(const Eigen::Vector3d& rest_point, double t) const;
};

/// The motion that turns by t·angle (rad) about `axis` through `pivot` (m) and translates by t·translation (m):
/// a linear ramp from the rest pose (t = 0) to the final pose (t = 1).
ClampMotion linear_clamp_motion(const Eigen::Vector3d& axis, double angle, const Eigen::Vector3d& pivot,
                                const Eigen::Vector3d& translation);

/// Writes x_i(t) (ClampMotion::position) of each clamped vertex `vertices[i]` into x (3·#V DOFs, m), from its rest
/// position `rest_positions.row(i)` (#vertices by 3, m). Only those vertices' DOFs change; hold them fixed in the
/// solver's DofMap (vertex_dofs(vertices)). Throws ParameterError for mismatched sizes, a vertex outside x, or
/// the errors of ClampMotion::position.
void apply_clamp_motion(const ClampMotion& motion, const std::vector<int>& vertices,
                        const Eigen::MatrixXd& rest_positions, double t, Eigen::VectorXd& x);

/// The rest positions (#vertices by 3, m) of `vertices` from a 3·#V rest DOF vector: the `rest_positions`
/// argument of apply_clamp_motion. Throws ParameterError for a vertex outside it.
Eigen::MatrixXd clamp_rest_positions(const std::vector<int>& vertices, const Eigen::VectorXd& rest);

}  // namespace bendlab
