#include <bendlab/mesh/topology.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <map>
#include <set>
#include <string>

#include <catch2/catch.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/mesh/generators.hpp>

#include "test_support.hpp"

using namespace bendlab;
using Catch::Matchers::Contains;

namespace {

// Checks every documented property of `t` against brute-force recomputation from the faces.
void check_topology(const TriangleMesh& m, const MeshTopology& t) {
  const Faces& F = m.F;
  const int nv = m.num_vertices(), nf = m.num_faces();

  // Edges: i < j, strictly increasing, exactly the edges of the faces.
  std::map<std::pair<int, int>, std::vector<int>> faces_of_edge;
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      faces_of_edge[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  REQUIRE(t.edges.size() == faces_of_edge.size());
  REQUIRE(t.edge_faces.size() == t.edges.size());
  {
    auto it = faces_of_edge.begin();
    for (std::size_t e = 0; e < t.edges.size(); ++e, ++it) {
      REQUIRE(t.edges[e][0] < t.edges[e][1]);
      REQUIRE(t.edges[e][0] == it->first.first);
      REQUIRE(t.edges[e][1] == it->first.second);
    }
  }

  // face_edges[f][k] is the edge between corners k+1 and k+2.
  REQUIRE(t.face_edges.size() == static_cast<std::size_t>(nf));
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, (k + 1) % 3), b = F(f, (k + 2) % 3);
      const auto& edge = t.edges.at(t.face_edges[f][k]);
      REQUIRE(edge[0] == std::min(a, b));
      REQUIRE(edge[1] == std::max(a, b));
    }

  // edge_faces, boundary edges and hinges.
  std::vector<int> boundary, interior;
  for (std::size_t e = 0; e < t.edges.size(); ++e) {
    const auto [i, j] = t.edges[e];
    const auto& expected = faces_of_edge[{i, j}];
    const auto [fa, fb] = t.edge_faces[e];
    if (expected.size() == 1) {
      boundary.push_back(static_cast<int>(e));
      REQUIRE(fa == expected[0]);
      REQUIRE(fb == -1);
    } else {
      REQUIRE(expected.size() == 2);
      interior.push_back(static_cast<int>(e));
      REQUIRE(test::face_has_directed_edge(F, fa, i, j));
      REQUIRE(test::face_has_directed_edge(F, fb, j, i));
    }
  }
  REQUIRE(t.boundary_edges == boundary);
  REQUIRE(t.hinges.size() == interior.size());
  for (std::size_t h = 0; h < t.hinges.size(); ++h) {
    const Hinge& g = t.hinges[h];
    REQUIRE(g.edge == interior[h]);  // one per interior edge, in edge order
    REQUIRE(t.edges[g.edge][0] == std::min(g.v0, g.v1));
    REQUIRE(t.edges[g.edge][1] == std::max(g.v0, g.v1));
    REQUIRE(g.f0 != g.f1);
    // f0 = (v0, v1, v2) and f1 = (v1, v0, v3), cyclically as they appear in F.
    REQUIRE(test::face_has_directed_edge(F, g.f0, g.v0, g.v1));
    REQUIRE(test::face_has_directed_edge(F, g.f0, g.v1, g.v2));
    REQUIRE(test::face_has_directed_edge(F, g.f1, g.v1, g.v0));
    REQUIRE(test::face_has_directed_edge(F, g.f1, g.v0, g.v3));
    REQUIRE(g.v2 == test::third_vertex(F, g.f0, g.v0, g.v1));
    REQUIRE(g.v3 == test::third_vertex(F, g.f1, g.v0, g.v1));
  }

  // One-rings and vertex fans.
  std::vector<std::set<int>> faces_at(nv);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) faces_at[F(f, k)].insert(f);
  std::set<int> boundary_vertices;
  for (const int e : boundary) {
    boundary_vertices.insert(t.edges[e][0]);
    boundary_vertices.insert(t.edges[e][1]);
  }
  const auto is_boundary_edge = [&](int a, int b) {
    const auto it = faces_of_edge.find({std::min(a, b), std::max(a, b)});
    return it != faces_of_edge.end() && it->second.size() == 1;
  };
  REQUIRE(t.one_rings.size() == static_cast<std::size_t>(nv));
  REQUIRE(t.vertex_faces.size() == static_cast<std::size_t>(nv));
  REQUIRE(t.is_boundary_vertex.size() == static_cast<std::size_t>(nv));
  for (int v = 0; v < nv; ++v) {
    const auto& ring = t.one_rings[v];
    const auto& fan = t.vertex_faces[v];
    REQUIRE(std::set<int>(fan.begin(), fan.end()) == faces_at[v]);
    REQUIRE(fan.size() == faces_at[v].size());
    const bool on_boundary = boundary_vertices.count(v) > 0;
    REQUIRE(t.is_boundary_vertex[v] == on_boundary);
    if (fan.empty()) {
      REQUIRE(ring.empty());
      continue;
    }
    REQUIRE(ring.size() == fan.size() + (on_boundary ? 1 : 0));
    // Face k is (v, ring[k], ring[k+1]) counter-clockwise: consecutive neighbours form a face of the vertex.
    for (std::size_t k = 0; k < fan.size(); ++k) {
      const int a = ring[k], b = ring[(k + 1) % ring.size()];
      REQUIRE(test::face_has_directed_edge(F, fan[k], v, a));
      REQUIRE(test::face_has_directed_edge(F, fan[k], a, b));
    }
    if (on_boundary) {
      REQUIRE(is_boundary_edge(v, ring.front()));
      REQUIRE(is_boundary_edge(v, ring.back()));
    }
    REQUIRE(std::set<int>(ring.begin(), ring.end()).size() == ring.size());
  }

  // Boundary loops: cycles of boundary edges, each traversed in the direction it runs in its face.
  std::size_t loop_vertices = 0;
  std::set<std::pair<int, int>> used;
  for (const auto& loop : t.boundary_loops) {
    REQUIRE(loop.size() >= 3);
    loop_vertices += loop.size();
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const int a = loop[k], b = loop[(k + 1) % loop.size()];
      REQUIRE(is_boundary_edge(a, b));
      const int f = faces_of_edge.at({std::min(a, b), std::max(a, b)})[0];
      REQUIRE(test::face_has_directed_edge(F, f, a, b));
      REQUIRE(used.insert({std::min(a, b), std::max(a, b)}).second);
    }
  }
  REQUIRE(loop_vertices == boundary.size());
}

}  // namespace

TEST_CASE("build_topology: two triangles, every field by hand", "[mesh]") {
  TriangleMesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  m.F.resize(2, 3);
  m.F << 0, 1, 2,  //
      0, 2, 3;
  const MeshTopology t = build_topology(m.F, 4);

  const std::vector<std::array<int, 2>> edges = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {2, 3}};
  REQUIRE(t.edges == edges);
  // Edge (0, 2) runs 0 → 2 in face 1 and 2 → 0 in face 0.
  const std::vector<std::array<int, 2>> edge_faces = {{0, -1}, {1, 0}, {1, -1}, {0, -1}, {1, -1}};
  REQUIRE(t.edge_faces == edge_faces);
  const std::vector<std::array<int, 3>> face_edges = {{3, 1, 0}, {4, 2, 1}};
  REQUIRE(t.face_edges == face_edges);
  REQUIRE(t.hinges.size() == 1);
  const Hinge h = t.hinges[0];
  CHECK(h.v0 == 0);
  CHECK(h.v1 == 2);
  CHECK(h.v2 == 3);
  CHECK(h.v3 == 1);
  CHECK(h.f0 == 1);
  CHECK(h.f1 == 0);
  CHECK(h.edge == 1);
  REQUIRE(t.boundary_edges == std::vector<int>{0, 2, 3, 4});
  REQUIRE(t.boundary_loops.size() == 1);
  REQUIRE(t.boundary_loops[0] == std::vector<int>{0, 1, 2, 3});  // counter-clockwise, interior to the left
  REQUIRE(t.one_rings[0] == std::vector<int>{1, 2, 3});
  REQUIRE(t.vertex_faces[0] == std::vector<int>{0, 1});
  REQUIRE(t.one_rings[1] == std::vector<int>{2, 0});
  REQUIRE(t.one_rings[2] == std::vector<int>{3, 0, 1});
  REQUIRE(t.vertex_faces[2] == std::vector<int>{1, 0});
  REQUIRE(std::all_of(t.is_boundary_vertex.begin(), t.is_boundary_vertex.end(), [](bool b) { return b; }));
  check_topology(m, t);
}

TEST_CASE("build_topology: properties on generated meshes", "[mesh]") {
  struct Case {
    std::string name;
    TriangleMesh mesh;
    int euler;
    std::vector<std::size_t> loop_lengths;  // sorted
  };
  std::vector<Case> cases;
  for (const auto p : {TriangulationPattern::Regular, TriangulationPattern::Alternating,
                       TriangulationPattern::CrissCross, TriangulationPattern::Jittered})
    cases.push_back({"rectangle " + to_string(p), make_rectangle(2.0, 1.0, 7, 4, p), 1, {22}});
  cases.push_back({"rectangle 1x1", make_rectangle(1.0, 1.0, 1, 1), 1, {4}});
  // nx = round(1 / 0.2) = 5 columns, ny = round(1 / (0.2·√3/2)) = 6 rows: 2·(5 + 6) boundary edges.
  cases.push_back({"equilateral", make_equilateral_sheet(1.0, 1.0, 0.2), 1, {22}});
  cases.push_back({"disk", make_disk(1.0, 5), 1, {30}});
  cases.push_back({"disk 1 ring", make_disk(1.0, 1, 3), 1, {3}});
  cases.push_back({"cylinder", make_cylinder(0.5, 2.0, 12, 5), 0, {12, 12}});
  cases.push_back({"icosahedron", make_icosphere(1.0, 0), 2, {}});
  cases.push_back({"icosphere", make_icosphere(1.0, 3), 2, {}});
  cases.push_back({"torus", make_torus(1.0, 0.3, 16, 9), 0, {}});
  for (const auto& c : cases) {
    SECTION(c.name) {
      const MeshTopology t = build_topology(c.mesh.F, c.mesh.num_vertices());
      check_topology(c.mesh, t);
      REQUIRE(static_cast<int>(c.mesh.num_vertices() - t.edges.size() + c.mesh.num_faces()) == c.euler);
      REQUIRE(test::euler_characteristic(c.mesh) == c.euler);
      std::vector<std::size_t> lengths;
      for (const auto& loop : t.boundary_loops) lengths.push_back(loop.size());
      std::sort(lengths.begin(), lengths.end());
      REQUIRE(lengths == c.loop_lengths);
      // Interior edges = hinges; every face has three edges and every interior edge two faces.
      REQUIRE(2 * t.hinges.size() + t.boundary_edges.size() == 3 * static_cast<std::size_t>(c.mesh.num_faces()));
    }
  }
}

TEST_CASE("build_topology: one-rings turn counter-clockwise about +z on a flat sheet", "[mesh]") {
  const TriangleMesh m = make_rectangle(1.0, 1.0, 5, 5, TriangulationPattern::Jittered, 0.3, 7);
  const MeshTopology t = build_topology(m.F, m.num_vertices());
  int interior = 0;
  for (int v = 0; v < m.num_vertices(); ++v) {
    const auto& ring = t.one_rings[v];
    const std::size_t steps = t.is_boundary_vertex[v] ? ring.size() - 1 : ring.size();
    double total_angle = 0.0;
    for (std::size_t k = 0; k < steps; ++k) {
      const Eigen::Vector3d a = (m.V.row(ring[k]) - m.V.row(v)).transpose();
      const Eigen::Vector3d b = (m.V.row(ring[(k + 1) % ring.size()]) - m.V.row(v)).transpose();
      const Eigen::Vector3d n = a.cross(b);
      REQUIRE(n.z() > 0.0);  // each step turns counter-clockwise
      total_angle += std::atan2(n.z(), a.dot(b));
    }
    if (!t.is_boundary_vertex[v]) {
      ++interior;
      REQUIRE(total_angle == Approx(2.0 * std::numbers::pi));  // the ring goes once around
    }
  }
  REQUIRE(interior == 16);
}

TEST_CASE("build_topology: boundary loops run with the interior on the left", "[mesh]") {
  const TriangleMesh m = make_disk(2.0, 4);
  const MeshTopology t = build_topology(m.F, m.num_vertices());
  REQUIRE(t.boundary_loops.size() == 1);
  const auto& loop = t.boundary_loops[0];
  double twice_area = 0.0;  // shoelace formula: positive for a counter-clockwise polygon
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const auto a = m.V.row(loop[k]), b = m.V.row(loop[(k + 1) % loop.size()]);
    twice_area += a.x() * b.y() - a.y() * b.x();
  }
  REQUIRE(twice_area > 0.0);

  // Cylinder: the bottom loop (z = 0) turns counter-clockwise about +z, the top one clockwise.
  const TriangleMesh c = make_cylinder(1.0, 1.0, 8, 3);
  const MeshTopology tc = build_topology(c.F, c.num_vertices());
  REQUIRE(tc.boundary_loops.size() == 2);
  for (const auto& l : tc.boundary_loops) {
    const double z = c.V(l[0], 2);
    const Eigen::Vector3d a = c.V.row(l[0]).transpose(), b = c.V.row(l[1]).transpose();
    const double turn = a.cross(b).z();
    if (z == 0.0)
      REQUIRE(turn > 0.0);
    else
      REQUIRE(turn < 0.0);
  }
}

TEST_CASE("build_topology: unreferenced vertices get empty rings", "[mesh]") {
  TriangleMesh m = make_rectangle(1.0, 1.0, 2, 2);
  const MeshTopology t = build_topology(m.F, m.num_vertices() + 2);
  REQUIRE(t.one_rings.size() == 11);
  REQUIRE(t.one_rings[9].empty());
  REQUIRE(t.vertex_faces[10].empty());
  REQUIRE_FALSE(t.is_boundary_vertex[10]);
}

TEST_CASE("build_topology: invalid connectivity throws MeshError naming the element", "[mesh]") {
  SECTION("index out of range") {
    Faces F(1, 3);
    F << 0, 1, 5;
    REQUIRE_THROWS_AS(build_topology(F, 3), MeshError);
    REQUIRE_THROWS_WITH(build_topology(F, 3), Contains("face 0, corner 2") && Contains("vertex index 5"));
  }
  SECTION("repeated vertex") {
    Faces F(1, 3);
    F << 0, 1, 1;
    REQUIRE_THROWS_WITH(build_topology(F, 3), Contains("face 0") && Contains("vertex 1 twice"));
  }
  SECTION("edge with three faces") {
    Faces F(3, 3);
    F << 0, 1, 2,  //
        1, 0, 3,   //
        0, 1, 4;
    REQUIRE_THROWS_AS(build_topology(F, 5), MeshError);
    REQUIRE_THROWS_WITH(build_topology(F, 5), Contains("edge (0, 1)") && Contains("0, 1, 2"));
  }
  SECTION("inconsistent orientation") {
    Faces F(2, 3);
    F << 0, 1, 2,  //
        0, 1, 3;
    REQUIRE_THROWS_WITH(build_topology(F, 4), Contains("faces 0 and 1") && Contains("same direction"));
  }
  SECTION("two fans meeting at a vertex (bowtie)") {
    Faces F(2, 3);
    F << 0, 1, 2,  //
        0, 3, 4;
    REQUIRE_THROWS_WITH(build_topology(F, 5), Contains("vertex 0") && Contains("fan"));
  }
  SECTION("two closed fans at a vertex (two cones glued at the apex)") {
    // Two tetrahedra-like closed fans around vertex 0 (each a cone over a triangle), sharing only vertex 0.
    Faces F(8, 3);
    F << 0, 1, 2, 0, 2, 3, 0, 3, 1, 1, 3, 2,  // tetrahedron A
        0, 5, 4, 0, 6, 5, 0, 4, 6, 4, 5, 6;   // tetrahedron B
    REQUIRE_THROWS_WITH(build_topology(F, 7), Contains("vertex 0") && Contains("more than one fan"));
  }
}

TEST_CASE("build_topology: counts on a large sheet", "[mesh]") {
  // Speed is measured in bench/, not asserted here; this checks the counts at a size where index arithmetic
  // and sorting have to be right (80 000 faces). An n×n regular grid has 3n² − 2n interior edges.
  const int n = 200;
  const TriangleMesh m = make_rectangle(1.0, 1.0, n, n);
  const MeshTopology t = build_topology(m.F, m.num_vertices());
  REQUIRE(t.hinges.size() == static_cast<std::size_t>(3 * n * n - 2 * n));
  REQUIRE(t.boundary_edges.size() == static_cast<std::size_t>(4 * n));
  REQUIRE(t.boundary_loops.size() == 1);
  REQUIRE(t.boundary_loops[0].size() == static_cast<std::size_t>(4 * n));
}
