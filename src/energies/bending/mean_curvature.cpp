#include <bendlab/energies/bending/mean_curvature.hpp>

namespace bendlab {

template class RingTerm<MeanCurvature>;

MeanCurvature::Rest MeanCurvature::make_rest(const OneRing<double>& ring, const Params&) {
  require_nondegenerate_ring(ring);
  const double area = mixed_area_ring(ring);
  return Rest{area, curvature(ring, area)};
}

std::unique_ptr<TermBase> make_mean_curvature_term(const ModelContext& context) {
  return std::make_unique<RingTerm<MeanCurvature>>("MDSB03", context.topology, ring_vertices(context.topology),
                                                   as_dof_vector(context.rest.V),
                                                   MeanCurvature::Params::from(context.material));
}

}  // namespace bendlab
