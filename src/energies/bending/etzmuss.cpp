#include <bendlab/energies/bending/etzmuss.hpp>

namespace bendlab {

template class RingTerm<Etzmuss>;

Etzmuss::Rest Etzmuss::make_rest(const OneRing<double>& ring, const Params&) {
  require_nondegenerate_ring(ring);
  Rest rest;
  // Face k = (x_i, x_{j_k}, x_{j_{k+1}}): edge i–j_k is opposite the angle at j_{k+1}, edge i–j_{k+1} opposite
  // the angle at j_k (the per-face terms of cotangent_laplacian_ring, kept per neighbour).
  for (int k = 0; k < ring.num_faces(); ++k) {
    const detail::CornerTerms<double> t = detail::corner_terms(ring.center, ring.first(k), ring.second(k));
    rest.weights[static_cast<std::size_t>(k)] += 0.5 * t.cot_b;
    rest.weights[static_cast<std::size_t>((k + 1) % ring.valence())] += 0.5 * t.cot_a;
  }
  rest.area = barycentric_area_ring(ring);
  rest.rest_curvature = curvature(ring, rest);
  return rest;
}

std::unique_ptr<TermBase> make_etzmuss_term(const ModelContext& context) {
  return std::make_unique<RingTerm<Etzmuss>>("EKS03", context.topology, ring_vertices(context.topology),
                                             as_dof_vector(context.rest.V), Etzmuss::Params::from(context.material));
}

}  // namespace bendlab
