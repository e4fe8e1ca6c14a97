#include <bendlab/energies/bending/hinge_rest.hpp>

#include <algorithm>

#include <bendlab/common/error.hpp>
#include <bendlab/common/geometry.hpp>

namespace bendlab {

namespace {
double checked_area(const Eigen::Vector3d& e, const Eigen::Vector3d& a, const char* which) {
  const double area = 0.5 * e.cross(a).norm();
  const double longest = std::max({e.squaredNorm(), a.squaredNorm(), (a - e).squaredNorm()});
  if (!(area > 1e-10 * longest))
    throw Error(detail::concat("rest triangle ", which, " of the hinge is degenerate (area ", area,
                               " m^2 <= 1e-10 x longest edge^2)"));
  return area;
}
}  // namespace

HingeRestGeometry hinge_rest_geometry(const Eigen::Matrix<double, 12, 1>& x) {
  const Eigen::Vector3d e = x.segment<3>(3) - x.segment<3>(0);
  const Eigen::Vector3d a = x.segment<3>(6) - x.segment<3>(0);
  const Eigen::Vector3d b = x.segment<3>(9) - x.segment<3>(0);
  HingeRestGeometry g;
  g.edge_length = e.norm();
  g.area0 = checked_area(e, a, "(x0, x1, x2)");
  g.area1 = checked_area(e, b, "(x1, x0, x3)");
  g.height0 = 2.0 * g.area0 / g.edge_length;
  g.height1 = 2.0 * g.area1 / g.edge_length;
  g.angle = hinge_angle<double>(e, a, b);
  return g;
}

}  // namespace bendlab
