#include <bendlab/energies/shell/loop_patch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <utility>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/shell/loop_basis.hpp>

namespace bendlab {

namespace {

constexpr int kMaxLevels = 12;   // 2⁻¹² of the face: far below any quadrature point's distance to a corner
constexpr int kMaxValence = 12;  // the largest valence the term's stencil buckets are sized for

// A small control net around one face: faces over local vertices, each local vertex a linear combination (a row
// of `weights`) of the stencil's mesh vertices. `valid` is false for a vertex whose subdivision rule would need
// faces outside the net; such vertices are never part of the patch that is finally evaluated.
struct ControlNet {
  std::vector<std::array<int, 3>> faces;
  Eigen::MatrixXd weights;  // #local vertices × #stencil vertices
  std::vector<char> valid;
};

MeshTopology net_topology(const ControlNet& net) {
  Faces f(static_cast<int>(net.faces.size()), 3);
  for (int i = 0; i < f.rows(); ++i) f.row(i) << net.faces[i][0], net.faces[i][1], net.faces[i][2];
  return build_topology(f, static_cast<int>(net.weights.rows()));
}

// The position of `x` in the cyclic triple `face`.
int corner_of(const Faces& faces, int face, int x) {
  for (int k = 0; k < 3; ++k)
    if (faces(face, k) == x) return k;
  throw PreconditionError(detail::concat("vertex ", x, " is not a corner of face ", face));
}

// The control net of `face`: every face incident to one of its corners, plus, at each corner on the mesh boundary,
// a point-reflected ghost vertex across each of its two boundary edges and a face joining them (header).
// `stencil` receives the mesh vertices (sorted); local vertex k < stencil.size() is stencil[k]; ghosts follow.
ControlNet initial_net(const TriangleMesh& mesh, const MeshTopology& topology, int face, std::vector<int>& stencil,
                       int& local_face) {
  const Faces& F = mesh.F;
  std::vector<int> faces;
  for (int k = 0; k < 3; ++k) {
    const int c = F(face, k);
    const int valence = static_cast<int>(topology.one_rings[c].size()) + (topology.is_boundary_vertex[c] ? 2 : 0);
    if (valence > kMaxValence)
      throw MeshError(detail::concat("COS00: corner ", c, " of face ", face, " has valence ", valence,
                                     " (with boundary ghosts); Loop patches support valence <= ", kMaxValence,
                                     " (remesh, or split the vertex)"));
    faces.insert(faces.end(), topology.vertex_faces[c].begin(), topology.vertex_faces[c].end());
  }
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  stencil.clear();
  for (int g : faces)
    for (int k = 0; k < 3; ++k) stencil.push_back(F(g, k));
  std::sort(stencil.begin(), stencil.end());
  stencil.erase(std::unique(stencil.begin(), stencil.end()), stencil.end());
  const auto local = [&](int x) {
    return static_cast<int>(std::lower_bound(stencil.begin(), stencil.end(), x) - stencil.begin());
  };

  ControlNet net;
  for (int g : faces) {
    if (g == face) local_face = static_cast<int>(net.faces.size());
    net.faces.push_back({local(F(g, 0)), local(F(g, 1)), local(F(g, 2))});
  }
  const int ns = static_cast<int>(stencil.size());
  std::vector<Eigen::RowVectorXd> rows;
  for (int k = 0; k < ns; ++k) rows.push_back(Eigen::RowVectorXd::Unit(ns, k));
  // Ghost across the boundary edge p → q (mesh indices, as the edge runs in its face) with apex a; one per edge,
  // shared by the two corners that may need it. Its face (q, p, g) continues the orientation across the edge.
  std::map<std::pair<int, int>, int> ghosts;
  const auto ghost = [&](int p, int q, int a) {
    const auto found = ghosts.find({p, q});
    if (found != ghosts.end()) return found->second;
    const int g = static_cast<int>(rows.size());
    rows.push_back(rows[local(p)] + rows[local(q)] - rows[local(a)]);
    net.faces.push_back({local(q), local(p), g});
    ghosts[{p, q}] = g;
    return g;
  };
  for (int k = 0; k < 3; ++k) {
    const int c = F(face, k);
    if (!topology.is_boundary_vertex[c]) continue;
    const std::vector<int>& fan = topology.vertex_faces[c];
    if (fan.size() + 1 != topology.one_rings[c].size())
      throw MeshError(detail::concat("COS00: boundary vertex ", c, " (corner of face ", face, ") is not a simple ",
                                     "fan: it touches more than one boundary loop"));
    // The first fan face holds the outgoing boundary edge c → next, the last the incoming edge previous → c.
    const int fo = fan.front(), fi = fan.back();
    const int ko = corner_of(F, fo, c), ki = corner_of(F, fi, c);
    const int g_out = ghost(c, F(fo, (ko + 1) % 3), F(fo, (ko + 2) % 3));
    const int g_in = ghost(F(fi, (ki + 2) % 3), c, F(fi, (ki + 1) % 3));
    net.faces.push_back({local(c), g_in, g_out});
  }
  net.weights.resize(static_cast<int>(rows.size()), ns);
  for (std::size_t r = 0; r < rows.size(); ++r) net.weights.row(static_cast<int>(r)) = rows[r];
  net.valid.assign(rows.size(), 1);
  return net;
}

// The 12 control vertices of the regular patch of net face f = (a, b, c) in basis order (kLoopPatchLattice), or
// nothing when a corner is on the net's boundary, has valence ≠ 6, or a control vertex is not valid.
std::optional<std::array<int, 12>> regular_patch(const MeshTopology& t, const ControlNet& net,
                                                 const std::array<int, 3>& f) {
  for (int c : f)
    if (t.is_boundary_vertex[c] || t.one_rings[c].size() != 6) return std::nullopt;
  // The neighbour k steps counter-clockwise after `from` in the ring of `centre`.
  const auto after = [&](int centre, int from, int k) {
    const std::vector<int>& ring = t.one_rings[centre];
    const int pos = static_cast<int>(std::find(ring.begin(), ring.end(), from) - ring.begin());
    return ring[(pos + k) % 6];
  };
  const int a = f[0], b = f[1], c = f[2];
  std::array<int, 12> p;
  p[3] = a;
  p[6] = b;
  p[7] = c;
  // Ring of a = (0,0) from b = (1,0), counter-clockwise: (0,1) = c, (−1,1), (−1,0), (0,−1), (1,−1).
  p[4] = after(a, b, 2);
  p[1] = after(a, b, 3);
  p[0] = after(a, b, 4);
  p[2] = after(a, b, 5);
  // Ring of b = (1,0) from a: (1,−1), (2,−1), (2,0), (1,1), (0,1) = c.
  p[5] = after(b, a, 2);
  p[9] = after(b, a, 3);
  p[10] = after(b, a, 4);
  // Ring of c = (0,1) from a: (1,0) = b, (1,1), (0,2), (−1,2), (−1,1).
  p[11] = after(c, a, 3);
  p[8] = after(c, a, 4);
  if (after(a, b, 1) != c || after(b, a, 1) != p[2] || after(b, a, 5) != c || after(c, a, 1) != b ||
      after(c, a, 2) != p[10] || after(c, a, 5) != p[4])
    throw PreconditionError("COS00: the rings of a valence-6 face do not close into a lattice (inconsistent "
                            "orientation of the control net)");
  for (int i : p)
    if (!net.valid[i]) return std::nullopt;
  return p;
}

// The weight β of Loop's vertex rule at valence n (subdivide).
double loop_beta(double n) {
  return (5.0 / 8.0 - std::pow(3.0 / 8.0 + 0.25 * std::cos(2.0 * std::numbers::pi / n), 2)) / n;
}

// The valence of a mesh vertex in its closed control-net fan: a boundary vertex gains its two ghosts.
int closed_valence(const MeshTopology& topology, int vertex) {
  return static_cast<int>(topology.one_rings[vertex].size()) + (topology.is_boundary_vertex[vertex] ? 2 : 0);
}

// One Loop subdivision step of the net (Loop 1987): vertex points (1 − nβ)x + βΣ neighbours with
// β = (5/8 − (3/8 + cos(2π/n)/4)²)/n, edge points 3/8 (ends) + 1/8 (apexes); each face splits into four,
// child 4f + k: the corner children at a, b, c (k = 0, 1, 2) and the central one (k = 3).
ControlNet subdivide(const ControlNet& net, const MeshTopology& t) {
  const int nv = static_cast<int>(net.weights.rows());
  const int ne = static_cast<int>(t.edges.size());
  ControlNet out;
  out.weights.setZero(nv + ne, net.weights.cols());
  out.valid.assign(nv + ne, 0);
  for (int v = 0; v < nv; ++v) {
    if (!net.valid[v] || t.is_boundary_vertex[v]) continue;
    const std::vector<int>& ring = t.one_rings[v];
    if (!std::all_of(ring.begin(), ring.end(), [&](int r) { return net.valid[r] != 0; })) continue;
    const double n = static_cast<double>(ring.size());
    const double beta = loop_beta(n);
    out.weights.row(v) = (1.0 - n * beta) * net.weights.row(v);
    for (int r : ring) out.weights.row(v) += beta * net.weights.row(r);
    out.valid[v] = 1;
  }
  const auto apex = [&](int f, int i, int j) {
    for (int x : net.faces[f])
      if (x != i && x != j) return x;
    return -1;
  };
  for (int e = 0; e < ne; ++e) {
    const auto [i, j] = t.edges[e];
    const auto [fa, fb] = t.edge_faces[e];
    if (fb < 0) continue;
    const int k = apex(fa, i, j), l = apex(fb, i, j);
    if (!(net.valid[i] && net.valid[j] && net.valid[k] && net.valid[l])) continue;
    out.weights.row(nv + e) = 0.375 * (net.weights.row(i) + net.weights.row(j)) +
                              0.125 * (net.weights.row(k) + net.weights.row(l));
    out.valid[nv + e] = 1;
  }
  for (std::size_t f = 0; f < net.faces.size(); ++f) {
    const auto [a, b, c] = net.faces[f];
    const int m_bc = nv + t.face_edges[f][0], m_ca = nv + t.face_edges[f][1], m_ab = nv + t.face_edges[f][2];
    out.faces.push_back({a, m_ab, m_ca});
    out.faces.push_back({m_ab, b, m_bc});
    out.faces.push_back({m_ca, m_bc, c});
    out.faces.push_back({m_bc, m_ca, m_ab});
  }
  return out;
}

}  // namespace

LimitPointWeights loop_limit_point(const TriangleMesh& mesh, const MeshTopology& topology, int face, double v,
                                   double w) {
  if (face < 0 || face >= mesh.num_faces())
    throw MeshError(detail::concat("COS00: face ", face, " does not exist (valid 0..", mesh.num_faces() - 1, ")"));
  constexpr double kSlack = 1e-12;  // round-off of a barycentric coordinate computed by the caller
  if (!(v >= -kSlack && w >= -kSlack && v + w <= 1.0 + kSlack))
    throw MeshError(detail::concat("COS00: point (v, w) = (", v, ", ", w, ") of face ", face,
                                   " is outside the triangle v >= 0, w >= 0, v + w <= 1"));
  // An irregular corner is never in a regular patch: subdividing towards it would only multiply the net by 4 per
  // level (to ~10⁸ faces at the last level) before failing.
  for (int k = 0; k < 3; ++k) {
    const bool at_corner = (k == 0 && v == 0.0 && w == 0.0) || (k == 1 && v == 1.0 && w == 0.0) ||
                           (k == 2 && v == 0.0 && w == 1.0);
    if (at_corner && closed_valence(topology, mesh.F(face, k)) != 6)
      throw MeshError(detail::concat("COS00: the point (", v, ", ", w, ") of face ", face, " is its irregular corner ",
                                     mesh.F(face, k), " (valence ", closed_valence(topology, mesh.F(face, k)),
                                     "), where the parametric derivatives are singular; its limit position is "
                                     "loop_vertex_limit_position's"));
  }
  LimitPointWeights result;
  int current = 0;
  ControlNet net = initial_net(mesh, topology, face, result.vertices, current);
  double scale = 1.0;  // d(child parameter)/d(face parameter) along each axis
  for (int level = 0; level <= kMaxLevels; ++level) {
    const MeshTopology t = net_topology(net);
    if (const std::optional<std::array<int, 12>> patch = regular_patch(t, net, net.faces[current])) {
      const LoopBasis basis = loop_box_spline_basis(v, w);
      Eigen::Matrix<double, 6, 12> m;
      m.row(0) = basis.value.transpose();
      m.row(1) = scale * basis.first.col(0).transpose();
      m.row(2) = scale * basis.first.col(1).transpose();
      for (int k = 0; k < 3; ++k) m.row(3 + k) = (scale * scale) * basis.second.col(k).transpose();
      Eigen::MatrixXd control(12, net.weights.cols());
      for (int i = 0; i < 12; ++i) control.row(i) = net.weights.row((*patch)[i]);
      result.weights = m * control;
      // Derivative weights sum to 0 analytically (Σ N_I = 1); make it exact so the derivatives are exactly
      // translation invariant: they become Σ_{k≥1} w_k (x_k − x_0).
      for (int r = 1; r < 6; ++r)
        result.weights(r, 0) = -result.weights.row(r).tail(result.weights.cols() - 1).sum();
      result.subdivision_levels = level;
      return result;
    }
    if (level == kMaxLevels) break;
    net = subdivide(net, t);
    int child;
    if (1.0 - 2.0 * v >= 0.0 && 1.0 - 2.0 * w >= 0.0 && 2.0 * (v + w) - 1.0 >= 0.0) {
      child = 3;  // central child (m_bc, m_ca, m_ab): parameter (1 − 2v, 1 − 2w), derivatives × (−2)
      v = 1.0 - 2.0 * v;
      w = 1.0 - 2.0 * w;
      scale *= -2.0;
    } else if (v + w <= 0.5) {
      child = 0;
      v *= 2.0;
      w *= 2.0;
      scale *= 2.0;
    } else if (v >= 0.5) {
      child = 1;
      v = 2.0 * v - 1.0;
      w *= 2.0;
      scale *= 2.0;
    } else {
      child = 2;
      v *= 2.0;
      w = 2.0 * w - 1.0;
      scale *= 2.0;
    }
    current = 4 * current + child;
  }
  throw MeshError(detail::concat("COS00: the point of face ", face, " is within 2^-", kMaxLevels,
                                 " of an irregular vertex; no regular patch contains it (use a quadrature point "
                                 "inside the face)"));
}

LimitPositionWeights loop_vertex_limit_position(const TriangleMesh& mesh, const MeshTopology& topology, int vertex) {
  if (vertex < 0 || vertex >= mesh.num_vertices() || topology.vertex_faces[vertex].empty())
    throw MeshError(detail::concat("COS00: vertex ", vertex, " does not exist or has no face"));
  // The control net of any face at the vertex holds its whole closed fan (initial_net: every face at each corner,
  // and the ghosts of a boundary corner).
  LimitPositionWeights result;
  int unused = 0;
  const ControlNet net = initial_net(mesh, topology, topology.vertex_faces[vertex].front(), result.vertices, unused);
  const MeshTopology t = net_topology(net);
  const int centre = static_cast<int>(std::lower_bound(result.vertices.begin(), result.vertices.end(), vertex) -
                                      result.vertices.begin());
  if (t.is_boundary_vertex[centre])
    throw PreconditionError("COS00: the control net of a vertex does not close its fan (a bug)");
  const std::vector<int>& ring = t.one_rings[centre];
  const double n = static_cast<double>(ring.size());
  const double chi = 1.0 / (n + 3.0 / (8.0 * loop_beta(n)));
  result.weights = (1.0 - n * chi) * net.weights.row(centre);
  for (int r : ring) result.weights += chi * net.weights.row(r);
  return result;
}

}  // namespace bendlab
