#include <bendlab/energies/membrane/stvk_triangle.hpp>

#include <bendlab/common/error.hpp>

namespace bendlab {

template class Term<StVKTriangle>;

StVKTriangle::Rest StVKTriangle::make_rest(const Eigen::Matrix<double, 9, 1>& x, const Params&) {
  const Eigen::Vector3d u = x.segment<3>(3) - x.segment<3>(0);
  const Eigen::Vector3d v = x.segment<3>(6) - x.segment<3>(0);
  const double area = 0.5 * u.cross(v).norm();
  const double longest = std::max({u.squaredNorm(), v.squaredNorm(), (v - u).squaredNorm()});
  // Relative threshold: below it Dm⁻¹ has entries ~1/(ε-scale height) and the strain loses all digits.
  if (!(area > 1e-10 * longest))
    throw Error(detail::concat("rest triangle is degenerate (area ", area, " m^2 <= 1e-10 x longest edge^2 = ",
                               1e-10 * longest, "); remove or repair the sliver"));
  return Rest{triangle_frame_coordinates(u, v).inverse(), area};
}

std::unique_ptr<TermBase> make_stvk_term(const ModelContext& context) {
  return std::make_unique<Term<StVKTriangle>>("stvk", face_stencils(context.rest), as_dof_vector(context.rest.V),
                                              StVKTriangle::Params::from(context.material));
}

}  // namespace bendlab
