#include <bendlab/energies/membrane/triangle_rest.hpp>

#include <algorithm>

#include <Eigen/Geometry>

#include <bendlab/common/error.hpp>
#include <bendlab/common/geometry.hpp>

namespace bendlab {

TriangleRest make_triangle_rest(const Eigen::Matrix<double, 9, 1>& x) {
  const Eigen::Vector3d u = x.segment<3>(3) - x.segment<3>(0);
  const Eigen::Vector3d v = x.segment<3>(6) - x.segment<3>(0);
  const double area = 0.5 * u.cross(v).norm();
  const double longest = std::max({u.squaredNorm(), v.squaredNorm(), (v - u).squaredNorm()});
  if (!(area > 1e-10 * longest))
    throw Error(detail::concat("rest triangle is degenerate (area ", area, " m^2 <= 1e-10 x longest edge^2 = ",
                               1e-10 * longest, "); remove or repair the sliver"));
  return TriangleRest{triangle_frame_coordinates(u, v).inverse(), area};
}

}  // namespace bendlab
