#include <bendlab/energies/bending/umbrella.hpp>

#include <cmath>

namespace bendlab {

template class RingTerm<Umbrella>;

Umbrella::Params Umbrella::Params::from(const Material& m, double mean_edge_length) {
  return {8.0 * std::sqrt(3.0) * m.bending_stiffness() / (mean_edge_length * mean_edge_length)};
}

Umbrella::Rest Umbrella::make_rest(const OneRing<double>& ring, const Params&) {
  require_nondegenerate_ring(ring);
  return Rest{normal_umbrella(ring)};
}

std::unique_ptr<TermBase> make_umbrella_term(const ModelContext& context) {
  const Eigen::VectorXd rest = as_dof_vector(context.rest.V);
  double sum = 0.0;
  for (const auto& [i, j] : context.topology.edges) sum += (rest.segment<3>(3 * j) - rest.segment<3>(3 * i)).norm();
  const double mean_edge = context.topology.edges.empty() ? 1.0 : sum / context.topology.edges.size();
  return std::make_unique<RingTerm<Umbrella>>("Tau95", context.topology, ring_vertices(context.topology), rest,
                                              Umbrella::Params::from(context.material, mean_edge));
}

}  // namespace bendlab
