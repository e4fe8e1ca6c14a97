#include <bendlab/energies/bending/quadratic_bending.hpp>

#include <bendlab/energies/bending/hinge_rest.hpp>

#include <cmath>

#include <bendlab/common/error.hpp>

namespace bendlab {

template class Term<QuadraticBending>;
template class QuadraticTerm<QuadraticBending>;

QuadraticBending::Rest QuadraticBending::make_rest(const Eigen::Matrix<double, 12, 1>& x, const Params&) {
  const HingeRestGeometry g = hinge_rest_geometry(x);  // rejects degenerate rest triangles
  // A curved rest hinge would have E(x̄) > 0 and a rest force (header): refuse it rather than return a model
  // whose rest state is not an equilibrium. 1e-6 rad is far above the round-off of a flat mesh's angle (~1e-15)
  // and far below any intended rest curvature.
  if (std::abs(g.angle) > 1e-6)
    throw ParameterError(detail::concat("BWH+06 needs a flat rest state; this rest hinge is bent by ", g.angle,
                                        " rad (use GH+03, KL-midedge or COS00 for curved rest shapes)"));
  const Eigen::Vector3d e = x.segment<3>(3) - x.segment<3>(0);
  const Eigen::Vector3d a = x.segment<3>(6) - x.segment<3>(0);
  const Eigen::Vector3d b = x.segment<3>(9) - x.segment<3>(0);
  // Interior angles at x0 and x1: the ones at x1 are measured from −e (x0 − x1), not +e, which would flip their
  // cotangents (the affine-annihilation test of tests/energies/bending/quadratic_bending.cpp checks the signs).
  const double cot_a0 = cotangent<double>(e, a), cot_a1 = cotangent<double>(-e, a - e);
  const double cot_b0 = cotangent<double>(e, b), cot_b1 = cotangent<double>(-e, b - e);
  return Rest{{cot_a0 + cot_b0, -(cot_a0 + cot_a1), -(cot_b0 + cot_b1)}, 3.0 / (g.area0 + g.area1)};
}

std::unique_ptr<TermBase> make_quadratic_bending_term(const ModelContext& context) {
  return std::make_unique<QuadraticTerm<QuadraticBending>>("BWH+06", hinge_stencils(context.topology),
                                                           as_dof_vector(context.rest.V),
                                                           QuadraticBending::Params::from(context.material));
}

}  // namespace bendlab
