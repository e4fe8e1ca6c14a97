#include <bendlab/solvers/clamp_motion.hpp>

#include <cmath>

#include <Eigen/Geometry>

#include <bendlab/common/error.hpp>

namespace bendlab {

Eigen::Vector3d ClampMotion::position(const Eigen::Vector3d& rest_point, double t) const {
  if (!(t >= 0.0 && t <= 1.0))
    throw ParameterError(detail::concat("ClampMotion: load parameter t = ", t, " must be in [0, 1]"));
  const double theta = angle ? angle(t) : 0.0;
  const Eigen::Vector3d u = translation ? translation(t) : Eigen::Vector3d::Zero();
  if (!std::isfinite(theta) || !u.allFinite())
    throw ParameterError(detail::concat("ClampMotion at t = ", t, ": angle ", theta, " rad and translation (",
                                        u.transpose(), ") m must be finite"));
  Eigen::Vector3d x = rest_point - pivot;
  if (theta != 0.0) {
    const double n = axis.norm();
    if (!(n > 0.0 && std::isfinite(n)))
      throw ParameterError(detail::concat("ClampMotion: axis (", axis.transpose(), ") must be a nonzero finite "
                                          "vector when the angle (", theta, " rad at t = ", t, ") is not 0"));
    x = Eigen::AngleAxisd(theta, axis / n) * x;
  }
  return pivot + x + u;
}

ClampMotion linear_clamp_motion(const Eigen::Vector3d& axis, double angle, const Eigen::Vector3d& pivot,
                                const Eigen::Vector3d& translation) {
  ClampMotion m;
  m.axis = axis;
  m.pivot = pivot;
  m.angle = [angle](double t) { return t * angle; };
  m.translation = [translation](double t) -> Eigen::Vector3d { return t * translation; };
  return m;
}

namespace {
void check_vertices(const std::vector<int>& vertices, long num_dofs, const char* what) {
  for (std::size_t i = 0; i < vertices.size(); ++i)
    if (vertices[i] < 0 || 3L * vertices[i] + 2 >= num_dofs)
      throw ParameterError(detail::concat(what, ": clamped vertex ", vertices[i], " (entry ", i,
                                          ") outside a DOF vector of ", num_dofs / 3, " vertices"));
}
}  // namespace

void apply_clamp_motion(const ClampMotion& motion, const std::vector<int>& vertices,
                        const Eigen::MatrixXd& rest_positions, double t, Eigen::VectorXd& x) {
  if (rest_positions.rows() != static_cast<long>(vertices.size()) || rest_positions.cols() != 3)
    throw ParameterError(detail::concat("apply_clamp_motion: rest_positions is ", rest_positions.rows(), " by ",
                                        rest_positions.cols(), ", must be ", vertices.size(), " by 3"));
  check_vertices(vertices, x.size(), "apply_clamp_motion");
  for (std::size_t i = 0; i < vertices.size(); ++i)
    x.segment<3>(3 * vertices[i]) = motion.position(rest_positions.row(static_cast<long>(i)).transpose(), t);
}

Eigen::MatrixXd clamp_rest_positions(const std::vector<int>& vertices, const Eigen::VectorXd& rest) {
  check_vertices(vertices, rest.size(), "clamp_rest_positions");
  Eigen::MatrixXd p(static_cast<long>(vertices.size()), 3);
  for (std::size_t i = 0; i < vertices.size(); ++i) p.row(static_cast<long>(i)) = rest.segment<3>(3 * vertices[i]);
  return p;
}

}  // namespace bendlab
