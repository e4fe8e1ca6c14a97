#include <Eigen/SparseCore>
#include <algorithm>
#include <bendlab/common/error.hpp>
#include <bendlab/mesh/curvature.hpp>
#include <bendlab/mesh/validate.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace bendlab {

namespace {

Eigen::Vector3d position(const TriangleMesh& mesh, int v) { return mesh.V.row(v).transpose(); }

// The checks every mesh-level operator starts with. Degenerate faces are refused rather than guarded: a cotangent
// of a zero-area face is infinite, and any finite stand-in would be a silent wrong answer.
void check_mesh(const TriangleMesh& mesh, const char* function) {
  const int nv = mesh.num_vertices();
  for (int v = 0; v < nv; ++v)
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(mesh.V(v, c)))
        throw MeshError(detail::concat(function, ": vertex ", v, " has a non-finite coordinate (", mesh.V(v, 0), ", ",
                                       mesh.V(v, 1), ", ", mesh.V(v, 2), "); curvature needs finite positions"));
  for (int f = 0; f < mesh.num_faces(); ++f) {
    for (int k = 0; k < 3; ++k)
      if (mesh.F(f, k) < 0 || mesh.F(f, k) >= nv)
        throw MeshError(detail::concat(function, ": face ", f, " refers to vertex ", mesh.F(f, k),
                                       ", outside the valid range [0, ", nv, ")"));
    const Eigen::Vector3d x0 = position(mesh, mesh.F(f, 0)), x1 = position(mesh, mesh.F(f, 1)),
                          x2 = position(mesh, mesh.F(f, 2));
    const double longest = std::max({(x1 - x0).squaredNorm(), (x2 - x1).squaredNorm(), (x0 - x2).squaredNorm()});
    const double twice_area = (x1 - x0).cross(x2 - x0).norm();
    if (!(twice_area > kZeroAreaTolerance * longest))
      throw MeshError(detail::concat(function, ": face ", f, " (vertices ", mesh.F(f, 0), ", ", mesh.F(f, 1), ", ",
                                     mesh.F(f, 2), ") is degenerate: |(x1 - x0) x (x2 - x0)| = ", twice_area,
                                     " <= ", kZeroAreaTolerance, " * (longest edge)^2 = ", kZeroAreaTolerance * longest,
                                     "; its cotangents and Voronoi areas are undefined. Remove or repair the face"));
  }
}

void check_topology(const TriangleMesh& mesh, const MeshTopology& topology, const char* function) {
  BENDLAB_REQUIRE(topology.one_rings.size() == static_cast<std::size_t>(mesh.num_vertices()) &&
                      topology.is_boundary_vertex.size() == static_cast<std::size_t>(mesh.num_vertices()),
                  function, ": the topology has ", topology.one_rings.size(), " vertices but the mesh ",
                  mesh.num_vertices(), "; pass build_topology(mesh.F, mesh.num_vertices())");
}

// The one-ring of vertex v as positions; `storage` holds the neighbours the returned view points to.
OneRing<double> gather_ring(const TriangleMesh& mesh, const MeshTopology& topology, int v,
                            std::vector<Eigen::Vector3d>& storage) {
  const std::vector<int>& ring = topology.one_rings[static_cast<std::size_t>(v)];
  storage.resize(ring.size());
  for (std::size_t k = 0; k < ring.size(); ++k) storage[k] = position(mesh, ring[k]);
  return OneRing<double>{position(mesh, v), std::span<const Eigen::Vector3d>(storage),
                         !topology.is_boundary_vertex[static_cast<std::size_t>(v)]};
}

bool has_ring(const MeshTopology& topology, int v) {
  return topology.one_rings[static_cast<std::size_t>(v)].size() >= 2;
}

}  // namespace

Eigen::SparseMatrix<double> cotangent_laplacian(const TriangleMesh& mesh) {
  check_mesh(mesh, "cotangent_laplacian");
  const int nv = mesh.num_vertices();
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(static_cast<std::size_t>(mesh.num_faces()) * 12);
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      // Corner k's angle is opposite the edge (k+1, k+2): it contributes ½ cot to that edge's weight.
      const int i = mesh.F(f, k), a = mesh.F(f, (k + 1) % 3), b = mesh.F(f, (k + 2) % 3);
      const detail::CornerTerms<double> t =
          detail::corner_terms<double>(position(mesh, i), position(mesh, a), position(mesh, b));
      // t.cot_a is the angle at a, opposite edge i–b; counted once per face for edge i–b.
      const double w = 0.5 * t.cot_a;
      triplets.emplace_back(i, b, -w);
      triplets.emplace_back(b, i, -w);
      triplets.emplace_back(i, i, w);
      triplets.emplace_back(b, b, w);
    }
  Eigen::SparseMatrix<double> L(nv, nv);
  L.setFromTriplets(triplets.begin(), triplets.end());
  return L;
}

Eigen::VectorXd mixed_voronoi_areas(const TriangleMesh& mesh) {
  check_mesh(mesh, "mixed_voronoi_areas");
  Eigen::VectorXd area = Eigen::VectorXd::Zero(mesh.num_vertices());
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int i = mesh.F(f, k);
      area[i] += detail::corner_terms<double>(position(mesh, i), position(mesh, mesh.F(f, (k + 1) % 3)),
                                              position(mesh, mesh.F(f, (k + 2) % 3)))
                     .mixed_area;
    }
  return area;
}

Eigen::VectorXd barycentric_areas(const TriangleMesh& mesh) {
  check_mesh(mesh, "barycentric_areas");
  Eigen::VectorXd area = Eigen::VectorXd::Zero(mesh.num_vertices());
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Eigen::Vector3d x0 = position(mesh, mesh.F(f, 0));
    const double third =
        triangle_area<double>(position(mesh, mesh.F(f, 1)) - x0, position(mesh, mesh.F(f, 2)) - x0) / 3.0;
    for (int k = 0; k < 3; ++k) area[mesh.F(f, k)] += third;
  }
  return area;
}

Eigen::VectorXd angle_defects(const TriangleMesh& mesh, const MeshTopology& topology) {
  check_mesh(mesh, "angle_defects");
  check_topology(mesh, topology, "angle_defects");
  Eigen::VectorXd defect = Eigen::VectorXd::Zero(mesh.num_vertices());
  std::vector<Eigen::Vector3d> storage;
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (has_ring(topology, v)) defect[v] = angle_defect_ring(gather_ring(mesh, topology, v, storage));
  return defect;
}

Positions vertex_normals(const TriangleMesh& mesh, const MeshTopology& topology) {
  check_mesh(mesh, "vertex_normals");
  check_topology(mesh, topology, "vertex_normals");
  Positions normals = Positions::Zero(mesh.num_vertices(), 3);
  std::vector<Eigen::Vector3d> storage;
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (has_ring(topology, v)) normals.row(v) = unit_normal_ring(gather_ring(mesh, topology, v, storage)).transpose();
  return normals;
}

Positions umbrella_operator(const TriangleMesh& mesh, const MeshTopology& topology) {
  check_mesh(mesh, "umbrella_operator");
  check_topology(mesh, topology, "umbrella_operator");
  Positions u = Positions::Zero(mesh.num_vertices(), 3);
  std::vector<Eigen::Vector3d> storage;
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (has_ring(topology, v)) u.row(v) = umbrella_ring(gather_ring(mesh, topology, v, storage)).transpose();
  return u;
}

VertexCurvature compute_curvature(const TriangleMesh& mesh, const MeshTopology& topology) {
  check_mesh(mesh, "compute_curvature");
  check_topology(mesh, topology, "compute_curvature");
  const int nv = mesh.num_vertices();
  VertexCurvature c;
  c.interior.assign(static_cast<std::size_t>(nv), false);
  for (Eigen::VectorXd* field : {&c.mean, &c.gaussian, &c.k1, &c.k2, &c.mixed_area, &c.angle_defect})
    *field = Eigen::VectorXd::Zero(nv);
  for (Positions* field : {&c.mean_curvature_normal, &c.normal, &c.direction1, &c.direction2})
    *field = Positions::Zero(nv, 3);

  std::vector<Eigen::Vector3d> storage;
  for (int v = 0; v < nv; ++v) {
    if (!has_ring(topology, v)) continue;
    const OneRing<double> ring = gather_ring(mesh, topology, v, storage);
    c.mixed_area[v] = mixed_area_ring(ring);
    c.angle_defect[v] = angle_defect_ring(ring);
    c.normal.row(v) = unit_normal_ring(ring).transpose();
    if (!ring.closed) continue;  // boundary: flagged, curvature fields stay 0 (see the header)
    const RingCurvature<double> r = ring_curvature(ring);
    c.interior[static_cast<std::size_t>(v)] = true;
    c.mean[v] = r.mean;
    c.gaussian[v] = r.gaussian;
    c.k1[v] = r.k1;
    c.k2[v] = r.k2;
    c.mean_curvature_normal.row(v) = r.mean_curvature_normal.transpose();
    c.direction1.row(v) = r.direction1.transpose();
    c.direction2.row(v) = r.direction2.transpose();
  }
  return c;
}

CurvatureSummary summarize_curvature(const VertexCurvature& curvature, const TriangleMesh& mesh,
                                     const MeshTopology& topology) {
  check_topology(mesh, topology, "summarize_curvature");
  const int nv = mesh.num_vertices();
  BENDLAB_REQUIRE(curvature.interior.size() == static_cast<std::size_t>(nv) && curvature.mean.size() == nv,
                  "summarize_curvature: the curvature has ", curvature.mean.size(), " vertices but the mesh ", nv,
                  "; pass compute_curvature(mesh, topology)");
  CurvatureSummary s;
  s.num_vertices = nv;
  s.num_boundary_loops = static_cast<int>(topology.boundary_loops.size());
  int referenced = 0;
  for (int v = 0; v < nv; ++v) {
    const std::size_t sv = static_cast<std::size_t>(v);
    if (topology.one_rings[sv].empty()) {
      ++s.num_unreferenced;
      continue;
    }
    ++referenced;
    if (topology.is_boundary_vertex[sv]) {
      ++s.num_boundary;
      s.boundary_turning += curvature.angle_defect[v];
    }
    s.total_area += curvature.mixed_area[v];
  }
  s.euler_characteristic = referenced - static_cast<int>(topology.edges.size()) + mesh.num_faces();

  const auto stats = [&](const Eigen::VectorXd& f) {
    CurvatureSummary::Stats st;
    st.min = std::numeric_limits<double>::infinity();
    st.max = -std::numeric_limits<double>::infinity();
    double sum = 0.0, sum2 = 0.0, weighted = 0.0, area = 0.0;
    int n = 0;
    for (int v = 0; v < nv; ++v) {
      if (!curvature.interior[static_cast<std::size_t>(v)]) continue;
      st.min = std::min(st.min, f[v]);
      st.max = std::max(st.max, f[v]);
      sum += f[v];
      sum2 += f[v] * f[v];
      weighted += curvature.mixed_area[v] * f[v];
      area += curvature.mixed_area[v];
      ++n;
    }
    if (n == 0) return CurvatureSummary::Stats{};  // no interior vertex: all zero, num_interior says why
    st.mean = sum / n;
    st.rms = std::sqrt(sum2 / n);
    st.area_weighted_mean = weighted / area;
    return st;
  };
  for (int v = 0; v < nv; ++v)
    if (curvature.interior[static_cast<std::size_t>(v)]) {
      ++s.num_interior;
      s.integrated_gaussian += curvature.angle_defect[v];
    }
  s.mean_curvature = stats(curvature.mean);
  s.gaussian_curvature = stats(curvature.gaussian);
  s.gauss_bonnet_residual =
      s.integrated_gaussian + s.boundary_turning - 2.0 * std::numbers::pi * s.euler_characteristic;
  return s;
}

}  // namespace bendlab
