#include <bendlab/energies/bending/volino.hpp>

#include <algorithm>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/bending/hinge_rest.hpp>

namespace bendlab {

template class Term<VolinoBending>;

VolinoBending::Rest VolinoBending::make_rest(const Eigen::Matrix<double, 12, 1>& x, const Params& p) {
  if (!(p.distance_factor > 0.0 && p.max_curvature > 0.0))
    throw ParameterError(detail::concat("VCMT95: distance_factor = ", p.distance_factor, " and max_curvature = ",
                                        p.max_curvature, " must be > 0"));
  const HingeRestGeometry g = hinge_rest_geometry(x);
  const double inverse_distance = 1.0 / (p.distance_factor * std::min(g.height0, g.height1));
  return Rest{inverse_distance, (g.area0 + g.area1) / 3.0, capped_curvature(g.angle, inverse_distance, p)};
}

std::unique_ptr<TermBase> make_volino_term(const ModelContext& context) {
  return std::make_unique<Term<VolinoBending>>("VCMT95", hinge_stencils(context.topology),
                                               as_dof_vector(context.rest.V),
                                               VolinoBending::Params::from(context.material));
}

}  // namespace bendlab
