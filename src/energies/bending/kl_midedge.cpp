#include <bendlab/energies/bending/kl_midedge.hpp>

#include <algorithm>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/bending/hinge_rest.hpp>

namespace bendlab {

template class Term<KLMidedge>;

namespace {

// II = Σ_i c_i B_i in the basis (a1, a2) (kl_midedge.hpp).
Eigen::Matrix2d coefficient_basis(int i) {
  Eigen::Matrix2d b = Eigen::Matrix2d::Zero();
  if (i == 0) b.setOnes();
  if (i == 1) b(0, 0) = 1.0;
  if (i == 2) b(1, 1) = 1.0;
  return b;
}

// K_ij = Ā Q(κ_i, κ_j), κ_i = Dm⁻ᵀ B_i Dm⁻¹ the curvature of c = e_i in the (warp, n × warp) frame of the face,
// Q the bilinear form of OrthotropicBending's density.
Eigen::Matrix3d orthotropic_stiffness(const Eigen::Vector3d& a1, const Eigen::Vector3d& a2, double area,
                                      const OrthotropicBending& law) {
  const Eigen::Vector3d n = a1.cross(a2).normalized();
  const Eigen::Vector3d projected = law.warp - law.warp.dot(n) * n;
  if (!(projected.norm() > 1e-6 * law.warp.norm()))
    throw Error("the warp direction is normal to the rest face (or zero); give a warp direction in the sheet");
  const Eigen::Vector3d e1 = projected.normalized(), e2 = n.cross(e1);
  Eigen::Matrix2d dm;
  dm << e1.dot(a1), e1.dot(a2), e2.dot(a1), e2.dot(a2);
  const Eigen::Matrix2d dm_inverse = dm.inverse();
  Eigen::Matrix2d k[3];
  for (int i = 0; i < 3; ++i) k[i] = dm_inverse.transpose() * coefficient_basis(i) * dm_inverse;
  Eigen::Matrix3d stiffness;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const Eigen::Matrix2d& x = k[i];
      const Eigen::Matrix2d& y = k[j];
      stiffness(i, j) = area * (law.d11 * x(0, 0) * y(0, 0) + law.d12 * (x(0, 0) * y(1, 1) + x(1, 1) * y(0, 0)) +
                                law.d22 * x(1, 1) * y(1, 1) + 4.0 * law.d66 * x(0, 1) * y(0, 1));
    }
  return stiffness;
}

}  // namespace

void require_nondegenerate_rest_face(const Eigen::Vector3d& a1, const Eigen::Vector3d& a2) {
  const double area = 0.5 * a1.cross(a2).norm();
  // The threshold of the hinge and StVK rests: below it Ī⁻¹ has entries ~1/(ε-scale height).
  const double longest = std::max({a1.squaredNorm(), a2.squaredNorm(), (a2 - a1).squaredNorm()});
  if (!(area > 1e-10 * longest))
    throw Error(detail::concat("rest face is degenerate (area ", area, " m^2 <= 1e-10 x longest edge^2)"));
}

Eigen::Matrix3d midedge_bending_stiffness(const Eigen::Vector3d& a1, const Eigen::Vector3d& a2,
                                          const KLMidedge::Params& p) {
  const double area = 0.5 * a1.cross(a2).norm();
  if (p.orthotropic) return orthotropic_stiffness(a1, a2, area, *p.orthotropic);
  // K_ij = Ā D [ν tr(Ī⁻¹B_i) tr(Ī⁻¹B_j) + (1−ν) tr(Ī⁻¹B_i Ī⁻¹B_j)], so ½δᵀKδ = Ā (D/2)[ν(tr M)² + (1−ν)tr M²].
  Eigen::Matrix2d metric;
  metric << a1.dot(a1), a1.dot(a2), a1.dot(a2), a2.dot(a2);
  const Eigen::Matrix2d inverse_metric = metric.inverse();
  Eigen::Matrix2d m[3];
  for (int i = 0; i < 3; ++i) m[i] = inverse_metric * coefficient_basis(i);
  const double nu = p.poisson_ratio;
  Eigen::Matrix3d stiffness;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      stiffness(i, j) =
          area * p.bending_stiffness * (nu * m[i].trace() * m[j].trace() + (1.0 - nu) * (m[i] * m[j]).trace());
  return stiffness;
}

KLMidedge::Rest KLMidedge::make_rest(const Eigen::Matrix<double, 18, 1>& x, const Params& p,
                                     std::array<bool, 3> free_edge) {
  const Eigen::Vector3d q[3] = {x.segment<3>(0), x.segment<3>(3), x.segment<3>(6)};
  const Eigen::Vector3d a1 = q[1] - q[0], a2 = q[2] - q[0];
  require_nondegenerate_rest_face(a1, a2);
  Rest rest;
  rest.free_edge = free_edge;
  for (int i = 0; i < 3; ++i) {
    rest.rest_coefficient[i] = 0.0;
    if (free_edge[i]) continue;
    Eigen::Matrix<double, 12, 1> hinge;
    hinge << q[(i + 1) % 3], q[(i + 2) % 3], q[i], x.segment<3>(9 + 3 * i);
    hinge_rest_geometry(hinge);  // rejects a degenerate neighbour face
    rest.rest_coefficient[i] = midedge_coefficient<double>(q[(i + 1) % 3], q[(i + 2) % 3], q[i], hinge.tail<3>());
  }
  rest.stiffness = midedge_bending_stiffness(a1, a2, p);
  // Minimise out each free director: one step of Gaussian elimination per free edge (together the Schur
  // complement of K on the interior edges). K_bb > 0 because Ψ is positive definite for D > 0, −1 < ν < 1.
  for (int b = 0; b < 3; ++b) {
    if (!free_edge[b]) continue;
    const Eigen::Vector3d column = rest.stiffness.col(b);
    rest.stiffness -= column * column.transpose() / column[b];
    rest.stiffness.row(b).setZero();
    rest.stiffness.col(b).setZero();
  }
  return rest;
}

MidedgeStencils midedge_stencils(const TriangleMesh& mesh, const MeshTopology& topology) {
  MidedgeStencils out;
  out.stencils.resize(mesh.num_faces());
  out.free_edge.resize(mesh.num_faces());
  for (int f = 0; f < mesh.num_faces(); ++f) {
    std::array<int, 6>& s = out.stencils[f];
    for (int k = 0; k < 3; ++k) s[k] = mesh.F(f, k);
    for (int k = 0; k < 3; ++k) {
      const int from = s[(k + 1) % 3], to = s[(k + 2) % 3];
      const std::array<int, 2>& faces = topology.edge_faces[topology.face_edges[f][k]];
      const int g = faces[0] == f ? faces[1] : faces[0];
      out.free_edge[f][k] = g < 0;
      s[3 + k] = s[k];
      if (g < 0) continue;
      bool found = false;
      for (int m = 0; m < 3 && !found; ++m)
        if (mesh.F(g, m) == to && mesh.F(g, (m + 1) % 3) == from) {
          s[3 + k] = mesh.F(g, (m + 2) % 3);
          found = true;
        }
      if (!found)
        throw MeshError(detail::concat("KL-midedge: faces ", f, " and ", g, " share edge ", from, "-", to,
                                       " but are not consistently oriented; orient the mesh"));
    }
  }
  return out;
}

std::unique_ptr<TermBase> make_kl_midedge_term(const ModelContext& context) {
  return make_kl_midedge_term_with(context, KLMidedge::Params::from(context.material));
}

std::unique_ptr<TermBase> make_kl_midedge_term_with(const ModelContext& context, const KLMidedge::Params& params) {
  const MidedgeStencils m = midedge_stencils(context.rest, context.topology);
  const Eigen::VectorXd x = as_dof_vector(context.rest.V);
  std::vector<KLMidedge::Rest> rests;
  rests.reserve(m.stencils.size());
  for (std::size_t f = 0; f < m.stencils.size(); ++f) {
    Eigen::Matrix<double, 18, 1> q;
    for (int k = 0; k < 6; ++k) q.segment<3>(3 * k) = x.segment<3>(3 * m.stencils[f][k]);
    try {
      rests.push_back(KLMidedge::make_rest(q, params, m.free_edge[f]));
    } catch (const Error& error) {
      const std::array<int, 6>& v = m.stencils[f];
      throw MeshError(detail::concat("KL-midedge: element ", f, " (face ", f, ", vertices ", v[0], ", ", v[1], ", ",
                                     v[2], "; neighbouring apexes ", v[3], ", ", v[4], ", ", v[5], "): ",
                                     error.what()));
    }
  }
  return std::make_unique<Term<KLMidedge>>("KL-midedge", m.stencils, std::move(rests), context.rest.num_vertices(),
                                           params);
}

}  // namespace bendlab
