#include <bendlab/energies/bending/kl_director.hpp>

#include <algorithm>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/bending/hinge_rest.hpp>

namespace bendlab {

// Term<KLDirectorTan> and Term<KLDirectorSin> are instantiated in kl_director_{tan,sin}.cpp, one kernel per
// translation unit (see src/energies/CMakeLists.txt).

template <DirectorForm Form>
typename KLDirector<Form>::Rest KLDirector<Form>::make_rest(const Eigen::Matrix<double, 18, 1>& x, const Params& p,
                                                            std::array<Edge, 3> edge, std::array<double, 3> sign) {
  const Eigen::Vector3d q[3] = {x.segment<3>(0), x.segment<3>(3), x.segment<3>(6)};
  const Eigen::Vector3d a1 = q[1] - q[0], a2 = q[2] - q[0];
  const double area = 0.5 * a1.cross(a2).norm();
  // The threshold of KL-midedge's rest (kl_midedge.cpp): below it Ī⁻¹ has entries ~1/(ε-scale height).
  const double longest = std::max({a1.squaredNorm(), a2.squaredNorm(), (a2 - a1).squaredNorm()});
  if (!(area > 1e-10 * longest))
    throw Error(detail::concat("rest face is degenerate (area ", area, " m^2 <= 1e-10 x longest edge^2)"));
  Rest rest;
  rest.edge = edge;
  rest.sign = sign;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d& from = q[(i + 1) % 3];
    const Eigen::Vector3d& to = q[(i + 2) % 3];
    // n̄ as the energy computes the face normal, (x1 − x0) × (apex − x0), normalised.
    rest.clamp_normal[i] = (to - from).cross(q[i] - from).normalized();
    if (edge[i] == Edge::Interior) {
      Eigen::Matrix<double, 12, 1> hinge;
      hinge << from, to, q[i], x.segment<3>(9 + 3 * i);
      hinge_rest_geometry(hinge);  // rejects a degenerate neighbour face
    }
    rest.rest_coefficient[i] =
        coefficient<double>(from, to, q[i], x.segment<3>(9 + 3 * i), 0.0, sign[i], edge[i], rest.clamp_normal[i]);
  }
  rest.stiffness = midedge_bending_stiffness(a1, a2, p);
  return rest;
}

template struct KLDirector<DirectorForm::Tan>;
template struct KLDirector<DirectorForm::Sin>;

DofLayout director_layout(const TriangleMesh& mesh, const MeshTopology& topology) {
  return DofLayout{mesh.num_vertices(), static_cast<int>(topology.edges.size())};
}

namespace {

template <DirectorForm Form>
std::unique_ptr<TermBase> make_term(const ModelContext& context, const KLMidedge::Params& params, const char* id) {
  using Model = KLDirector<Form>;
  const MidedgeStencils m = midedge_stencils(context.rest, context.topology);
  const Eigen::VectorXd x = as_dof_vector(context.rest.V);
  std::vector<typename Term<Model>::Stencil> stencils(m.stencils.size());
  std::vector<typename Model::Rest> rests;
  rests.reserve(m.stencils.size());
  std::vector<bool> clamped(context.topology.edges.size(), false);
  if (context.clamped_edges)
    for (int edge : *context.clamped_edges) {
      if (edge < 0 || edge >= static_cast<int>(clamped.size()) || context.topology.edge_faces[edge][1] >= 0)
        throw MeshError(detail::concat(id, ": clamped edge ", edge, " is not a boundary edge of the mesh (",
                                       clamped.size(), " edges); a clamp holds boundary edges"));
      clamped[edge] = true;
    }
  for (std::size_t f = 0; f < m.stencils.size(); ++f) {
    typename Term<Model>::Stencil& s = stencils[f];
    std::copy(m.stencils[f].begin(), m.stencils[f].end(), s.begin());
    std::array<double, 3> sign;
    std::array<typename Model::Edge, 3> kind;
    for (int k = 0; k < 3; ++k) {
      const int edge = context.topology.face_edges[f][k];
      s[6 + k] = edge;
      kind[k] = !m.free_edge[f][k] ? Model::Edge::Interior : clamped[edge] ? Model::Edge::Clamped : Model::Edge::Free;
      // The face runs edge k from corner k+1 to corner k+2; MeshTopology::edges stores (i, j) with i < j.
      sign[k] = m.stencils[f][(k + 1) % 3] < m.stencils[f][(k + 2) % 3] ? 1.0 : -1.0;
    }
    Eigen::Matrix<double, 18, 1> q;
    for (int k = 0; k < 6; ++k) q.segment<3>(3 * k) = x.segment<3>(3 * m.stencils[f][k]);
    try {
      rests.push_back(Model::make_rest(q, params, kind, sign));
    } catch (const Error& error) {
      const std::array<int, 6>& v = m.stencils[f];
      throw MeshError(detail::concat(id, ": element ", f, " (face ", f, ", vertices ", v[0], ", ", v[1], ", ", v[2],
                                     "; neighbouring apexes ", v[3], ", ", v[4], ", ", v[5], "): ", error.what()));
    }
  }
  return std::make_unique<Term<Model>>(id, std::move(stencils), std::move(rests),
                                       director_layout(context.rest, context.topology), params);
}

}  // namespace

std::unique_ptr<TermBase> make_kl_director_term_with(const ModelContext& context, DirectorForm form,
                                                     const KLMidedge::Params& params) {
  if (form == DirectorForm::Tan) return make_term<DirectorForm::Tan>(context, params, "KL-director-tan");
  return make_term<DirectorForm::Sin>(context, params, "KL-director-sin");
}

std::unique_ptr<TermBase> make_kl_director_term(const ModelContext& context, DirectorForm form) {
  return make_kl_director_term_with(context, form, KLMidedge::Params::from(context.material));
}

}  // namespace bendlab
