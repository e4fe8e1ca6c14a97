#include <bendlab/mesh/topology.hpp>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>

#include <bendlab/common/error.hpp>
#include <bendlab/mesh/detail/build_topology.hpp>

namespace bendlab {
namespace {

// Half-edge h = 3·f + k is the edge of face f opposite corner k; it runs from corner k+1 to corner k+2.
inline int next3(int k) { return k == 2 ? 0 : k + 1; }
inline int prev3(int k) { return k == 0 ? 2 : k - 1; }

MeshProblem make_problem(MeshProblemKind kind, std::string message, std::vector<int> faces, int vertex = -1) {
  return MeshProblem{kind, std::move(message), std::move(faces), vertex};
}

std::string face_string(const Faces& F, int f) {
  return detail::concat("face ", f, " = (", F(f, 0), ", ", F(f, 1), ", ", F(f, 2), ")");
}

// Offsets of a counting sort: offsets[key] .. offsets[key + 1] is the bucket of `key`.
std::vector<int> bucket_offsets(const std::vector<int>& counts) {
  std::vector<int> offsets(counts.size() + 1, 0);
  for (std::size_t i = 0; i < counts.size(); ++i) offsets[i + 1] = offsets[i] + counts[i];
  return offsets;
}

}  // namespace

namespace detail {

std::optional<MeshProblem> build_topology_or_problem(const Faces& F, int num_vertices, MeshTopology& out) {
  BENDLAB_REQUIRE(num_vertices >= 0, "num_vertices = ", num_vertices, " must be >= 0");
  BENDLAB_REQUIRE(F.rows() <= std::numeric_limits<int>::max() / 3, "#F = ", F.rows(),
                  " exceeds the supported maximum of ", std::numeric_limits<int>::max() / 3, " faces");
  const int nf = static_cast<int>(F.rows());
  const int nv = num_vertices;
  out = MeshTopology{};

  // Index checks first: everything below indexes arrays with these values.
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int v = F(f, k);
      if (v < 0 || v >= nv)
        return make_problem(MeshProblemKind::IndexOutOfRange,
                            concat("face ", f, ", corner ", k, " has vertex index ", v,
                                   "; valid vertex indices are 0 to ", nv - 1, " (the mesh has ", nv, " vertices)"),
                            {f});
    }
    for (int k = 0; k < 3; ++k) {
      if (F(f, k) == F(f, next3(k)))
        return make_problem(MeshProblemKind::RepeatedVertex,
                            concat(face_string(F, f), " uses vertex ", F(f, k),
                                   " twice; a triangle needs three distinct vertex indices"),
                            {f}, F(f, k));
    }
  }

  // --- Edges: bucket the half-edges by their smaller vertex (counting sort), then sort each small bucket by the
  // larger vertex. Edges then come out in lexicographic (i, j) order without a global O(3F log 3F) sort.
  std::vector<int> counts(static_cast<std::size_t>(nv), 0);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) ++counts[std::min(F(f, next3(k)), F(f, prev3(k)))];
  const std::vector<int> offsets = bucket_offsets(counts);
  // Each entry packs (larger vertex, half-edge id) so that one integer sort orders by the larger vertex and keeps
  // the faces of an edge in increasing face order.
  std::vector<std::uint64_t> keys(static_cast<std::size_t>(3) * nf);
  {
    std::vector<int> fill(offsets.begin(), offsets.end() - 1);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) {
        const int a = F(f, next3(k)), b = F(f, prev3(k));
        const int lo = std::min(a, b), hi = std::max(a, b);
        keys[fill[lo]++] = (static_cast<std::uint64_t>(hi) << 32) | static_cast<std::uint32_t>(3 * f + k);
      }
  }

  out.face_edges.assign(static_cast<std::size_t>(nf), {-1, -1, -1});
  out.edges.reserve(static_cast<std::size_t>(3) * nf / 2 + 2);
  out.edge_faces.reserve(out.edges.capacity());
  for (int lo = 0; lo < nv; ++lo) {
    const auto first = keys.begin() + offsets[lo], last = keys.begin() + offsets[lo + 1];
    std::sort(first, last);
    for (auto g = first; g != last;) {
      const int hi = static_cast<int>(*g >> 32);
      auto g_end = g;
      while (g_end != last && static_cast<int>(*g_end >> 32) == hi) ++g_end;
      const int e = static_cast<int>(out.edges.size());
      const auto n = g_end - g;

      if (n > 2) {
        std::vector<int> faces;
        for (auto it = g; it != g_end; ++it) faces.push_back(static_cast<int>((*it & 0xffffffffu) / 3));
        std::string list;
        for (std::size_t i = 0; i < faces.size(); ++i) list += (i ? ", " : "") + std::to_string(faces[i]);
        return make_problem(MeshProblemKind::NonManifoldEdge,
                            concat("edge (", lo, ", ", hi, ") is shared by ", n, " faces (", list,
                                   "); in a manifold mesh an edge has one face (boundary) or two (interior)"),
                            std::move(faces));
      }
      // For each half-edge of the group: its face, its corner, whether it runs lo → hi.
      int face[2] = {-1, -1}, corner[2] = {-1, -1};
      bool forward[2] = {false, false};
      for (int i = 0; i < n; ++i) {
        const int h = static_cast<int>(g[i] & 0xffffffffu);
        face[i] = h / 3;
        corner[i] = h % 3;
        forward[i] = F(face[i], next3(corner[i])) == lo;
        out.face_edges[face[i]][corner[i]] = e;
      }
      out.edges.push_back({lo, hi});
      if (n == 1) {
        out.edge_faces.push_back({face[0], -1});
        out.boundary_edges.push_back(e);
      } else {
        if (forward[0] == forward[1]) {
          const int from = forward[0] ? lo : hi, to = forward[0] ? hi : lo;
          return make_problem(
              MeshProblemKind::InconsistentOrientation,
              concat("faces ", face[0], " and ", face[1], " both traverse their shared edge ", from, " -> ", to,
                     " in the same direction (", face_string(F, face[0]), ", ", face_string(F, face[1]),
                     "); neighbouring faces must traverse a shared edge in opposite directions "
                     "(consistent orientation): reverse one of them"),
              {face[0], face[1]});
        }
        const int a = forward[0] ? 0 : 1, b = 1 - a;  // a: the face in which the edge runs lo → hi
        out.edge_faces.push_back({face[a], face[b]});
        out.hinges.push_back(Hinge{lo, hi, F(face[a], corner[a]), F(face[b], corner[b]), face[a], face[b], e});
      }
      g = g_end;
    }
  }
  keys = {};

  // --- Vertex fans. Walk around each vertex from face to face across edges: O(valence) per vertex, and a
  // vertex whose walk does not reach all its faces has more than one fan.
  std::fill(counts.begin(), counts.end(), 0);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) ++counts[F(f, k)];
  const std::vector<int> corner_offsets = bucket_offsets(counts);
  std::vector<int> corners(static_cast<std::size_t>(3) * nf);
  {
    std::vector<int> fill(corner_offsets.begin(), corner_offsets.end() - 1);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) corners[fill[F(f, k)]++] = 3 * f + k;
  }
  const auto is_boundary_edge = [&](int e) { return out.edge_faces[e][1] == -1; };
  const auto other_face = [&](int e, int f) {
    return out.edge_faces[e][0] == f ? out.edge_faces[e][1] : out.edge_faces[e][0];
  };

  out.one_rings.resize(static_cast<std::size_t>(nv));
  out.vertex_faces.resize(static_cast<std::size_t>(nv));
  out.is_boundary_vertex.assign(static_cast<std::size_t>(nv), false);
  std::vector<int> boundary_next(static_cast<std::size_t>(nv), -1);  // v → its successor along the boundary
  for (int v = 0; v < nv; ++v) {
    const int c_begin = corner_offsets[v], c_end = corner_offsets[v + 1];
    const int valence = c_end - c_begin;
    if (valence == 0) continue;

    // In face (v, a, b) the edge v → a is on the boundary exactly when the fan about v starts there.
    int start = corners[c_begin];
    int num_starts = 0;
    int second_start_face = -1;
    for (int c = c_begin; c < c_end; ++c) {
      const int f = corners[c] / 3, k = corners[c] % 3;
      if (is_boundary_edge(out.face_edges[f][prev3(k)])) {
        if (num_starts == 0)
          start = corners[c];
        else if (num_starts == 1)
          second_start_face = f;
        ++num_starts;
      }
    }
    if (num_starts > 1)
      return make_problem(
          MeshProblemKind::NonManifoldVertex,
          concat("vertex ", v, " is where ", num_starts,
                 " separate fans of faces meet (for example the fans through faces ", start / 3, " and ",
                 second_start_face,
                 ", which touch only at this vertex); in a manifold mesh the faces around a vertex form one fan "
                 "(a full disk inside, a half-disk on the boundary)"),
          {start / 3, second_start_face}, v);

    std::vector<int>& ring = out.one_rings[v];
    std::vector<int>& fan = out.vertex_faces[v];
    ring.reserve(static_cast<std::size_t>(valence) + 1);
    fan.reserve(static_cast<std::size_t>(valence));
    int c = start;
    ring.push_back(F(c / 3, next3(c % 3)));
    for (;;) {
      const int f = c / 3, k = c % 3;
      fan.push_back(f);
      ring.push_back(F(f, prev3(k)));
      if (static_cast<int>(fan.size()) > valence) break;  // cannot happen on a consistent mesh; stops the walk
      // Across the edge (b, v), opposite corner k+1, lies the next face counter-clockwise.
      const int g = other_face(out.face_edges[f][next3(k)], f);
      if (g == -1) break;
      const int kg = F(g, 0) == v ? 0 : (F(g, 1) == v ? 1 : 2);
      c = 3 * g + kg;
      if (c == start) {
        ring.pop_back();  // closed fan: the last neighbour is the first
        break;
      }
    }
    if (static_cast<int>(fan.size()) != valence) {
      std::vector<int> reached(fan);
      std::sort(reached.begin(), reached.end());
      int missed = -1;
      for (int i = c_begin; i < c_end && missed < 0; ++i)
        if (!std::binary_search(reached.begin(), reached.end(), corners[i] / 3)) missed = corners[i] / 3;
      return make_problem(
          MeshProblemKind::NonManifoldVertex,
          concat("vertex ", v, ": its ", valence, " faces form more than one fan (the fan through face ", start / 3,
                 " does not reach face ", missed,
                 "; they touch only at this vertex); in a manifold mesh the faces around a vertex form one fan "
                 "(a full disk inside, a half-disk on the boundary)"),
          {start / 3, missed}, v);
    }
    if (num_starts == 1) {
      out.is_boundary_vertex[v] = true;
      boundary_next[v] = ring.front();
    }
  }

  // --- Boundary loops, each started at the tail of its lowest-numbered boundary edge.
  std::vector<bool> on_loop(static_cast<std::size_t>(nv), false);
  for (const int e : out.boundary_edges) {
    const auto [i, j] = out.edges[e];
    const int tail = boundary_next[i] == j ? i : j;
    if (on_loop[tail]) continue;
    std::vector<int> loop;
    int v = tail;
    do {
      BENDLAB_REQUIRE(v >= 0 && !on_loop[v] && loop.size() <= out.boundary_edges.size(),
                      "boundary walk from vertex ", tail, " broke at vertex ", v);
      on_loop[v] = true;
      loop.push_back(v);
      v = boundary_next[v];
    } while (v != tail);
    out.boundary_loops.push_back(std::move(loop));
  }
  return std::nullopt;
}

}  // namespace detail

MeshTopology build_topology(const Faces& F, int num_vertices) {
  MeshTopology topology;
  if (auto problem = detail::build_topology_or_problem(F, num_vertices, topology)) throw MeshError(problem->message);
  return topology;
}

}  // namespace bendlab
