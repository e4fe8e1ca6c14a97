#include <bendlab/energies/bending/kl_director.hpp>

#include <algorithm>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/bending/hinge_rest.hpp>
#include <bendlab/energies/core/second_order.hpp>

namespace bendlab {

// Term<KLDirectorTan> and Term<KLDirectorSin> are instantiated in kl_director_{tan,sin}.cpp, one kernel per
// translation unit (see src/energies/CMakeLists.txt).

template <DirectorForm Form>
typename KLDirector<Form>::Rest KLDirector<Form>::make_rest(const Eigen::Matrix<double, 18, 1>& x, const Params& p,
                                                            std::array<Edge, 3> edge, std::array<double, 3> sign) {
  const Eigen::Vector3d q[3] = {x.segment<3>(0), x.segment<3>(3), x.segment<3>(6)};
  const Eigen::Vector3d a1 = q[1] - q[0], a2 = q[2] - q[0];
  require_nondegenerate_rest_face(a1, a2);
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
        director_coefficient<Form, double>(from, to, q[i], x.segment<3>(9 + 3 * i), 0.0, sign[i], edge[i],
                                           rest.clamp_normal[i]);
  }
  rest.stiffness = midedge_bending_stiffness(a1, a2, p);
  return rest;
}


// ---- MidedgeDirectorCoefficients: c_i and its derivatives over (e, a, b, φ) of edge i -----------------------

template <DirectorForm Form>
const std::array<std::array<typename MidedgeDirectorCoefficients<Form>::LocalTerm, 10>, 3>&
MidedgeDirectorCoefficients<Form>::local_map() {
  // Stencil points as base slots: q0 is the origin of z (−1: no term), q1 → 0, q2 → 3, p_i → 6 + 3i.
  static const auto map = [] {
    std::array<std::array<LocalTerm, kLocal>, 3> m{};
    const auto slot_of_corner = [](int k) { return k == 0 ? -1 : 3 * (k - 1); };
    for (int i = 0; i < 3; ++i) {
      const int from = slot_of_corner((i + 1) % 3), to = slot_of_corner((i + 2) % 3);
      const int points[3] = {to, slot_of_corner(i), 6 + 3 * i};  // e = x1 − x0, a = apex − x0, b = p_i − x0
      for (int v = 0; v < 3; ++v)
        for (int comp = 0; comp < 3; ++comp) {
          LocalTerm& t = m[i][3 * v + comp];
          t.count = 0;
          if (points[v] >= 0) t.index[t.count] = points[v] + comp, t.weight[t.count++] = 1.0;
          if (from >= 0) t.index[t.count] = from + comp, t.weight[t.count++] = -1.0;
        }
      m[i][9].count = 1;
      m[i][9].index[0] = 15 + i;
      m[i][9].weight[0] = 1.0;
    }
    return m;
  }();
  return map;
}

template <DirectorForm Form>
template <class Rest>
typename MidedgeDirectorCoefficients<Form>::Linearization MidedgeDirectorCoefficients<Form>::linearize(
    const BaseVector& z, const Rest& rest, bool second_order) {
  using S6 = SecondOrder<6>;
  Linearization lin;
  const auto& map = local_map();
  for (int i = 0; i < 3; ++i) {
    LocalVector local;
    for (int k = 0; k < kLocal; ++k) {
      const LocalTerm& t = map[i][k];
      local[k] = 0.0;
      for (int m = 0; m < t.count; ++m) local[k] += t.weight[m] * z[t.index[m]];
    }
    // h = |e × a|/|e| and (Clamped) the angle to n̄, with derivatives over (e, a) by the second-order scalar.
    Eigen::Matrix<S6, 3, 1> e, a;
    for (int c = 0; c < 3; ++c) e[c] = S6(local[c], c), a[c] = S6(local[3 + c], 3 + c);
    const Eigen::Matrix<S6, 3, 1> n = cross(e, a);
    const S6 length = norm(e);
    const S6 height = norm(n) / length;
    S6 alpha;  // the reference angle's part that depends on (e, a) only: 0, or the clamp angle
    const DirectorEdge kind = rest.edge[i];
    if (kind == DirectorEdge::Clamped) {
      const Eigen::Vector3d& nb = rest.clamp_normal[i];
      const Eigen::Matrix<S6, 3, 1> fixed(S6(nb.x()), S6(nb.y()), S6(nb.z()));
      alpha = atan2(dot(cross(n, fixed), e) / length, dot(n, fixed));
    }
    // ψ = θ/2 + α + σφ over the 10 local variables.
    LocalVector gpsi = LocalVector::Zero();
    LocalMatrix hpsi = LocalMatrix::Zero();
    double psi = alpha.a + rest.sign[i] * local[9];
    for (int k = 0; k < 6; ++k) gpsi[k] = alpha.g[k];
    gpsi[9] = rest.sign[i];
    if (kind == DirectorEdge::Interior) {
      const HingeAngle::Linearization theta = HingeAngle::linearize(local.head<9>(), rest, second_order);
      psi += 0.5 * theta.y[0];
      gpsi.head<9>() += 0.5 * theta.gradient;
      if (second_order) hpsi.topLeftCorner<9, 9>() = 0.5 * theta.hessian;
    }
    if (second_order)
      for (int k = 0; k < 6; ++k)
        for (int l = k; l < 6; ++l) hpsi(k, l) = hpsi(l, k) = hpsi(k, l) + alpha.h[S6::packed_index(k, l)];
    // c = 2 h f(ψ).
    double f, df, ddf;
    if constexpr (Form == DirectorForm::Tan) {
      f = std::tan(psi), df = 1.0 + f * f, ddf = 2.0 * f * df;
    } else {
      f = std::sin(psi), df = std::cos(psi), ddf = -f;
    }
    LocalVector gh = LocalVector::Zero();
    for (int k = 0; k < 6; ++k) gh[k] = height.g[k];
    lin.y[i] = 2.0 * height.a * f;
    lin.gradient[i] = (2.0 * f) * gh + (2.0 * height.a * df) * gpsi;
    lin.jacobian.row(i).setZero();
    for (int k = 0; k < kLocal; ++k)
      for (int m = 0; m < map[i][k].count; ++m)
        lin.jacobian(i, map[i][k].index[m]) += map[i][k].weight[m] * lin.gradient[i][k];
    if (!second_order) continue;
    LocalMatrix& hc = lin.hessian[i];
    for (int k = 0; k < kLocal; ++k)
      for (int l = k; l < kLocal; ++l) {
        const double hh = k < 6 && l < 6 ? height.h[S6::packed_index(k, l)] : 0.0;
        hc(k, l) = hc(l, k) = 2.0 * f * hh + 2.0 * df * (gh[k] * gpsi[l] + gpsi[k] * gh[l]) +
                              2.0 * height.a * (ddf * gpsi[k] * gpsi[l] + df * hpsi(k, l));
      }
  }
  return lin;
}

template <DirectorForm Form>
Eigen::Matrix<double, 3, 18> MidedgeDirectorCoefficients<Form>::jacobian_in_base(const Linearization& lin) {
  return lin.jacobian;
}

template <DirectorForm Form>
typename MidedgeDirectorCoefficients<Form>::BaseVector MidedgeDirectorCoefficients<Form>::gradient_in_base(
    const Linearization& lin, const Eigen::Vector3d& gy) {
  return lin.jacobian.transpose() * gy;
}

template <DirectorForm Form>
typename MidedgeDirectorCoefficients<Form>::BaseMatrix MidedgeDirectorCoefficients<Form>::hessian_in_base(
    const Linearization& lin, const Eigen::Vector3d& gy, const Eigen::Matrix3d& hy, bool project_psd) {
  const Eigen::Matrix<double, 3, 18>& j = lin.jacobian;
  BaseMatrix h = j.transpose() * hy * j;
  if (!project_psd) {
    const auto& map = local_map();
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < kLocal; ++k)
        for (int l = 0; l < kLocal; ++l) {
          const double v = gy[i] * lin.hessian[i](k, l);
          for (int m = 0; m < map[i][k].count; ++m)
            for (int n = 0; n < map[i][l].count; ++n)
              h(map[i][k].index[m], map[i][l].index[n]) += map[i][k].weight[m] * map[i][l].weight[n] * v;
        }
  }
  return 0.5 * (h + h.transpose());  // the sums above run in different orders above and below the diagonal
}

template struct MidedgeDirectorCoefficients<DirectorForm::Tan>;
template struct MidedgeDirectorCoefficients<DirectorForm::Sin>;
template MidedgeDirectorCoefficients<DirectorForm::Tan>::Linearization
MidedgeDirectorCoefficients<DirectorForm::Tan>::linearize(const BaseVector&, const KLDirectorTan::Rest&, bool);
template MidedgeDirectorCoefficients<DirectorForm::Sin>::Linearization
MidedgeDirectorCoefficients<DirectorForm::Sin>::linearize(const BaseVector&, const KLDirectorSin::Rest&, bool);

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
