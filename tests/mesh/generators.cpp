#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/shell_generators.hpp>

#include <cmath>
#include <numbers>
#include <limits>
#include <set>

#include <catch2/catch.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/mesh/topology.hpp>
#include <bendlab/mesh/validate.hpp>

#include "test_support.hpp"

using namespace bendlab;
using Catch::Matchers::Contains;

namespace {

bool has_edge(const Faces& F, int a, int b) {
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if ((F(f, k) == a && F(f, (k + 1) % 3) == b) || (F(f, k) == b && F(f, (k + 1) % 3) == a)) return true;
  return false;
}

double min_angle_degrees(const TriangleMesh& m) {
  double smallest = 180.0;
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d p = m.V.row(m.F(f, k)), a = m.V.row(m.F(f, (k + 1) % 3)), b = m.V.row(m.F(f, (k + 2) % 3));
      const Eigen::Vector3d u = a - p, v = b - p;
      smallest = std::min(smallest, std::atan2(u.cross(v).norm(), u.dot(v)) * 180.0 / std::numbers::pi);
    }
  return smallest;
}

void require_flat_and_up(const TriangleMesh& m) {
  REQUIRE(m.V.col(2).cwiseAbs().maxCoeff() == 0.0);
  for (int f = 0; f < m.num_faces(); ++f) REQUIRE(test::face_normal(m, f).z() > 0.0);
  const Eigen::Vector3d n = test::sum_of_face_normals(m);
  REQUIRE(n.z() == Approx(2.0 * test::total_area(m)));
  REQUIRE(std::abs(n.x()) < 1e-12);
  REQUIRE(std::abs(n.y()) < 1e-12);
}

}  // namespace

TEST_CASE("TriangulationPattern names round-trip", "[mesh]") {
  for (const auto p : {TriangulationPattern::Regular, TriangulationPattern::Alternating,
                       TriangulationPattern::CrissCross, TriangulationPattern::Jittered})
    REQUIRE(pattern_from_string(to_string(p)) == p);
  REQUIRE(to_string(TriangulationPattern::CrissCross) == "criss-cross");
  REQUIRE_THROWS_AS(pattern_from_string("diagonal"), ParameterError);
  REQUIRE_THROWS_WITH(pattern_from_string("diagonal"),
                      Contains("\"diagonal\"") && Contains("\"regular\"") && Contains("\"alternating\"") &&
                          Contains("\"criss-cross\"") && Contains("\"jittered\""));
}

TEST_CASE("make_rectangle: nodes, counts, normals for every pattern", "[mesh]") {
  const double W = 2.0, H = 0.7;
  const int nx = 5, ny = 3;
  for (const auto p : {TriangulationPattern::Regular, TriangulationPattern::Alternating,
                       TriangulationPattern::CrissCross, TriangulationPattern::Jittered}) {
    SECTION(to_string(p)) {
      const TriangleMesh m = make_rectangle(W, H, nx, ny, p);
      const bool cc = p == TriangulationPattern::CrissCross;
      REQUIRE(m.num_vertices() == (nx + 1) * (ny + 1) + (cc ? nx * ny : 0));
      REQUIRE(m.num_faces() == (cc ? 4 : 2) * nx * ny);
      REQUIRE_NOTHROW(validate_mesh(m));
      require_flat_and_up(m);
      REQUIRE(test::total_area(m) == Approx(W * H).epsilon(1e-12));
      REQUIRE(test::euler_characteristic(m) == 1);
      // Grid node (i, j) is vertex j·(nx+1) + i; corners exactly where they belong in every pattern.
      REQUIRE(m.V.row(0) == Eigen::RowVector3d(0, 0, 0));
      REQUIRE(m.V.row(nx) == Eigen::RowVector3d(W, 0, 0));
      REQUIRE(m.V.row(ny * (nx + 1)) == Eigen::RowVector3d(0, H, 0));
      REQUIRE(m.V.row((ny + 1) * (nx + 1) - 1) == Eigen::RowVector3d(W, H, 0));
      if (p != TriangulationPattern::Jittered)
        for (int j = 0; j <= ny; ++j)
          for (int i = 0; i <= nx; ++i) {
            REQUIRE(m.V(j * (nx + 1) + i, 0) == Approx(W * i / nx));
            REQUIRE(m.V(j * (nx + 1) + i, 1) == Approx(H * j / ny));
          }
    }
  }
}

TEST_CASE("make_rectangle: the diagonals of each pattern", "[mesh]") {
  const int nx = 4, ny = 3;
  const auto node = [&](int i, int j) { return j * (nx + 1) + i; };
  const TriangleMesh regular = make_rectangle(1.0, 1.0, nx, ny, TriangulationPattern::Regular);
  const TriangleMesh alternating = make_rectangle(1.0, 1.0, nx, ny, TriangulationPattern::Alternating);
  const TriangleMesh criss = make_rectangle(1.0, 1.0, nx, ny, TriangulationPattern::CrissCross);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = node(i, j), b = node(i + 1, j), c = node(i + 1, j + 1), d = node(i, j + 1);
      REQUIRE(has_edge(regular.F, a, c));
      REQUIRE_FALSE(has_edge(regular.F, b, d));
      const bool even = (i + j) % 2 == 0;
      REQUIRE(has_edge(alternating.F, a, c) == even);
      REQUIRE(has_edge(alternating.F, b, d) == !even);
      // Criss-cross: the centre vertex, appended after the grid, joined to the four corners, no diagonal.
      const int centre = (nx + 1) * (ny + 1) + j * nx + i;
      REQUIRE(criss.V(centre, 0) == Approx((i + 0.5) / nx));
      REQUIRE(criss.V(centre, 1) == Approx((j + 0.5) / ny));
      for (const int corner : {a, b, c, d}) REQUIRE(has_edge(criss.F, corner, centre));
      REQUIRE_FALSE(has_edge(criss.F, a, c));
      REQUIRE_FALSE(has_edge(criss.F, b, d));
    }
  // A jittered rectangle has the regular connectivity.
  REQUIRE(make_rectangle(1.0, 1.0, nx, ny, TriangulationPattern::Jittered).F == regular.F);
}

TEST_CASE("make_rectangle: jitter moves nodes within bounds and keeps the outline", "[mesh]") {
  const double W = 3.0, H = 2.0, jitter = 0.3;
  const int nx = 12, ny = 8;
  const double dx = W / nx, dy = H / ny;
  const TriangleMesh base = make_rectangle(W, H, nx, ny);
  const TriangleMesh m = make_rectangle(W, H, nx, ny, TriangulationPattern::Jittered, jitter, 42);
  int moved_x = 0, moved_y = 0;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const int v = j * (nx + 1) + i;
      const double ox = m.V(v, 0) - base.V(v, 0), oy = m.V(v, 1) - base.V(v, 1);
      REQUIRE(std::abs(ox) <= jitter * dx + 1e-15);
      REQUIRE(std::abs(oy) <= jitter * dy + 1e-15);
      if (i == 0 || i == nx) REQUIRE(ox == 0.0);  // left and right edges keep x
      if (j == 0 || j == ny) REQUIRE(oy == 0.0);  // bottom and top edges keep y
      moved_x += ox != 0.0;
      moved_y += oy != 0.0;
    }
  // Interior and bottom/top nodes move in x; interior and left/right nodes in y.
  REQUIRE(moved_x == (nx - 1) * (ny + 1));
  REQUIRE(moved_y == (ny - 1) * (nx + 1));
  REQUIRE(test::total_area(m) == Approx(W * H).epsilon(1e-12));  // outline unchanged
  require_flat_and_up(m);

  // Reproducible from the seed, different for another seed, and jitter 0 gives the regular mesh.
  REQUIRE(make_rectangle(W, H, nx, ny, TriangulationPattern::Jittered, jitter, 42).V == m.V);
  REQUIRE(make_rectangle(W, H, nx, ny, TriangulationPattern::Jittered, jitter, 43).V != m.V);
  REQUIRE(make_rectangle(W, H, nx, ny, TriangulationPattern::Jittered, 0.0, 42).V == base.V);
}

TEST_CASE("make_rectangle: strong jitter still gives valid, positively oriented triangles", "[mesh]") {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const TriangleMesh m = make_rectangle(1.0, 1.0, 10, 10, TriangulationPattern::Jittered, 0.449, seed);
    REQUIRE_NOTHROW(validate_mesh(m));
    for (int f = 0; f < m.num_faces(); ++f)
      REQUIRE(test::face_normal(m, f).z() >= 0.1 * (0.1 * 0.1) - 1e-15);  // a tenth of the unjittered 2·area
  }
}

TEST_CASE("make_rectangle: invalid arguments name the parameter and the valid range", "[mesh]") {
  using P = TriangulationPattern;
  REQUIRE_THROWS_AS(make_rectangle(-1.0, 1.0, 2, 2), ParameterError);
  REQUIRE_THROWS_WITH(make_rectangle(-1.0, 1.0, 2, 2), Contains("width") && Contains("> 0"));
  REQUIRE_THROWS_WITH(make_rectangle(1.0, std::numeric_limits<double>::quiet_NaN(), 2, 2),
                      Contains("height") && Contains("finite"));
  REQUIRE_THROWS_WITH(make_rectangle(1.0, std::numeric_limits<double>::infinity(), 2, 2), Contains("height"));
  REQUIRE_THROWS_WITH(make_rectangle(1.0, 1.0, 0, 2), Contains("nx = 0") && Contains(">= 1"));
  REQUIRE_THROWS_WITH(make_rectangle(1.0, 1.0, 2, -3), Contains("ny = -3") && Contains(">= 1"));
  REQUIRE_THROWS_WITH(make_rectangle(1.0, 1.0, 2, 2, P::Jittered, 0.45), Contains("jitter") && Contains("0.45"));
  REQUIRE_THROWS_WITH(make_rectangle(1.0, 1.0, 2, 2, P::Jittered, -0.1), Contains("jitter"));
  REQUIRE_THROWS_WITH(make_rectangle(1.0, 1.0, 100000, 100000), Contains("int"));
}

TEST_CASE("quad_grid_view, thread triples and skip-one pairs", "[mesh]") {
  const int nx = 4, ny = 3;
  const QuadGrid g = quad_grid_view(nx, ny);
  REQUIRE(g.nx == nx);
  REQUIRE(g.ny == ny);
  REQUIRE(g.node.size() == 20);
  REQUIRE(g.at(0, 0) == 0);
  REQUIRE(g.at(3, 2) == 2 * 5 + 3);
  REQUIRE(g.at(4, 3) == 19);
  REQUIRE_THROWS_AS(g.at(5, 0), PreconditionError);
  REQUIRE_THROWS_AS(g.at(0, -1), PreconditionError);
  REQUIRE_THROWS_AS(quad_grid_view(0, 3), ParameterError);

  const auto triples = grid_thread_triples(g);
  REQUIRE(triples.size() == static_cast<std::size_t>((ny + 1) * (nx - 1) + (nx + 1) * (ny - 1)));
  // Rows first, i fastest; then columns, j fastest.
  REQUIRE(triples[0] == std::array<int, 3>{0, 1, 2});
  REQUIRE(triples[1] == std::array<int, 3>{1, 2, 3});
  REQUIRE(triples[2] == std::array<int, 3>{2, 3, 4});
  REQUIRE(triples[3] == std::array<int, 3>{5, 6, 7});
  const std::size_t first_column = (ny + 1) * (nx - 1);
  REQUIRE(triples[first_column] == std::array<int, 3>{0, 5, 10});
  REQUIRE(triples[first_column + 1] == std::array<int, 3>{5, 10, 15});
  REQUIRE(triples[first_column + 2] == std::array<int, 3>{1, 6, 11});

  // On the rectangle the grid describes, each triple is three collinear, equally spaced nodes along x or y.
  const TriangleMesh m = make_rectangle(2.0, 1.5, nx, ny, TriangulationPattern::CrissCross);
  std::set<std::array<int, 3>> unique(triples.begin(), triples.end());
  REQUIRE(unique.size() == triples.size());
  for (std::size_t t = 0; t < triples.size(); ++t) {
    const auto [a, b, c] = triples[t];
    const Eigen::RowVector3d mid = 0.5 * (m.V.row(a) + m.V.row(c));
    REQUIRE((m.V.row(b) - mid).norm() < 1e-15);
    const Eigen::RowVector3d d = m.V.row(c) - m.V.row(a);
    if (t < first_column)
      REQUIRE(d.isApprox(Eigen::RowVector3d(2 * 2.0 / nx, 0, 0)));
    else
      REQUIRE(d.isApprox(Eigen::RowVector3d(0, 2 * 1.5 / ny, 0)));
  }

  const auto pairs = grid_skip_one_pairs(g);
  REQUIRE(pairs.size() == triples.size());
  for (std::size_t t = 0; t < pairs.size(); ++t) {
    REQUIRE(pairs[t][0] == triples[t][0]);
    REQUIRE(pairs[t][1] == triples[t][2]);
  }

  // A single row of cells has no triples along the columns.
  REQUIRE(grid_thread_triples(quad_grid_view(3, 1)).size() == 2 * 2);
}

TEST_CASE("make_equilateral_sheet: equilateral, covering what it documents", "[mesh]") {
  const double W = 1.0, H = 0.8, a = 0.1, h = a * std::sqrt(3.0) / 2.0;
  const TriangleMesh m = make_equilateral_sheet(W, H, a);
  const int nx = 10, ny = static_cast<int>(std::round(H / h));  // 9
  REQUIRE(ny == 9);
  REQUIRE(m.num_vertices() == (nx + 1) * (ny + 1));
  REQUIRE(m.num_faces() == 2 * nx * ny);
  REQUIRE_NOTHROW(validate_mesh(m));
  require_flat_and_up(m);
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k)
      REQUIRE((m.V.row(m.F(f, k)) - m.V.row(m.F(f, (k + 1) % 3))).norm() == Approx(a).epsilon(1e-12));
  REQUIRE(test::total_area(m) == Approx(nx * a * ny * h).epsilon(1e-12));
  REQUIRE(m.V.col(0).minCoeff() == 0.0);
  REQUIRE(m.V.col(0).maxCoeff() == Approx(nx * a + a / 2));
  REQUIRE(m.V.col(1).maxCoeff() == Approx(ny * h));
  REQUIRE(m.V(nx + 1, 0) == Approx(a / 2));  // row 1 is shifted by half an edge
  REQUIRE(test::euler_characteristic(m) == 1);

  const TriangleMesh tiny = make_equilateral_sheet(0.01, 0.01, 1.0);  // at least one cell each way
  REQUIRE(tiny.num_faces() == 2);
  REQUIRE_THROWS_WITH(make_equilateral_sheet(1.0, 1.0, 0.0), Contains("edge_length"));
}

TEST_CASE("make_disk: counts, boundary on the circle, area, triangle quality", "[mesh]") {
  const double R = 1.5;
  for (const int rings : {1, 2, 5, 12}) {
    const int s = 6;
    const TriangleMesh m = make_disk(R, rings, s);
    REQUIRE(m.num_vertices() == 1 + s * rings * (rings + 1) / 2);
    REQUIRE(m.num_faces() == s * rings * rings);
    REQUIRE_NOTHROW(validate_mesh(m));
    require_flat_and_up(m);
    REQUIRE(test::euler_characteristic(m) == 1);
    const int n = s * rings;  // outer ring
    for (int v = m.num_vertices() - n; v < m.num_vertices(); ++v) REQUIRE(m.V.row(v).norm() == Approx(R));
    // The flat mesh's area is that of the inscribed n-gon, exactly.
    REQUIRE(test::total_area(m) == Approx(0.5 * n * R * R * std::sin(2 * std::numbers::pi / n)).epsilon(1e-12));
    REQUIRE(min_angle_degrees(m) > 40.0);
  }
  REQUIRE(test::total_area(make_disk(1.0, 40)) == Approx(std::numbers::pi).epsilon(1e-3));
  REQUIRE_NOTHROW(validate_mesh(make_disk(1.0, 7, 3)));
  REQUIRE_THROWS_WITH(make_disk(1.0, 0), Contains("num_rings"));
  REQUIRE_THROWS_WITH(make_disk(1.0, 3, 2), Contains("num_segments0") && Contains(">= 3"));
  REQUIRE_THROWS_WITH(make_disk(-2.0, 3), Contains("radius"));
}

TEST_CASE("grade_disk_radially: rings crowd towards the focus circle, outline, ring order and focus ring stay",
          "[mesh]") {
  // 15 cm disk, 20 rings of 7.5 mm, focus 9 cm (ring 12), p = 2: ring k moves to R·g(k/20) with s0 = 0.6, so the
  // first ring outside the focus sits at 0.09 + 0.06·(0.05/0.4)² = 0.0909375 m and the first inside at
  // 0.09 − 0.09·(0.05/0.6)² = 0.089375 m; the rim and the centre stay. Radii are closed forms of the ring
  // radii, so they hold to round-off (1e-15 m on 0.15 m: ~50 ulp).
  const double R = 0.15;
  const TriangleMesh uniform = make_disk(R, 20, 8);
  const TriangleMesh graded = grade_disk_radially(uniform, 0.09, 2.0);
  REQUIRE(graded.num_vertices() == uniform.num_vertices());
  REQUIRE((graded.F.array() == uniform.F.array()).all());
  REQUIRE_NOTHROW(validate_mesh(graded));
  require_flat_and_up(graded);
  const auto ring_radius = [&](int k) { return graded.V.row(1 + 8 * (k - 1) * k / 2).norm(); };
  CHECK(ring_radius(12) == Approx(0.09).margin(1e-15));
  CHECK(ring_radius(13) == Approx(0.0909375).margin(1e-15));
  CHECK(ring_radius(11) == Approx(0.089375).margin(1e-15));
  CHECK(ring_radius(20) == Approx(R).margin(1e-15));
  CHECK(graded.V.row(0).norm() == 0.0);
  for (int k = 2; k <= 20; ++k) CHECK(ring_radius(k) > ring_radius(k - 1));
  // Each vertex moves along its own ray (the angle is kept).
  for (int v = 1; v < graded.num_vertices(); ++v)
    CHECK(graded.V.row(v).normalized().dot(uniform.V.row(v).normalized()) == Approx(1.0).margin(1e-15));
  // p = 1 is the identity.
  CHECK((grade_disk_radially(uniform, 0.09, 1.0).V - uniform.V).cwiseAbs().maxCoeff() < 1e-16);
  CHECK_THROWS_WITH(grade_disk_radially(uniform, 0.2, 2.0), Contains("focus_radius") && Contains("(0, 0.15"));
  CHECK_THROWS_WITH(grade_disk_radially(uniform, 0.09, 0.5), Contains("exponent") && Contains(">= 1"));
}

TEST_CASE("make_cylinder: on the cylinder, outward normals, two boundary loops", "[mesh]") {
  const double r = 0.4, L = 2.5;
  const int na = 16, nl = 7;
  const TriangleMesh m = make_cylinder(r, L, na, nl);
  REQUIRE(m.num_vertices() == na * (nl + 1));
  REQUIRE(m.num_faces() == 2 * na * nl);
  REQUIRE_NOTHROW(validate_mesh(m));
  REQUIRE(test::euler_characteristic(m) == 0);
  for (int v = 0; v < m.num_vertices(); ++v) REQUIRE(m.V.row(v).head<2>().norm() == Approx(r));
  REQUIRE(m.V.col(2).minCoeff() == 0.0);
  REQUIRE(m.V.col(2).maxCoeff() == L);
  for (int f = 0; f < m.num_faces(); ++f) {
    const Eigen::Vector3d c = test::face_centroid(m, f);
    REQUIRE(test::face_normal(m, f).dot(Eigen::Vector3d(c.x(), c.y(), 0.0)) > 0.0);
  }
  const MeshTopology t = build_topology(m.F, m.num_vertices());
  REQUIRE(t.boundary_loops.size() == 2);
  for (const auto& loop : t.boundary_loops) {
    REQUIRE(loop.size() == static_cast<std::size_t>(na));
    const double z = m.V(loop[0], 2);
    REQUIRE((z == 0.0 || z == L));
    for (const int v : loop) REQUIRE(m.V(v, 2) == z);  // each loop is one end circle
  }
  REQUIRE_THROWS_WITH(make_cylinder(1.0, 1.0, 2, 1), Contains("n_around"));
  REQUIRE_THROWS_WITH(make_cylinder(1.0, 0.0, 3, 1), Contains("length"));
}

TEST_CASE("make_jittered_cylinder / spherical band: the structured meshes moved on their surfaces", "[mesh]") {
  const double r = 0.4, L = 2.5, hole = 0.3;
  const int na = 16, nl = 6;
  const TriangleMesh cylinder = make_cylinder(r, L, na, nl), band = make_spherical_band(r, hole, na, nl);
  // jitter = 0: the structured meshes themselves (angles computed as 2π·(i/n) instead of 2π·i/n: 1e-15 apart).
  const TriangleMesh c0 = make_jittered_cylinder(r, L, na, nl, 0.0);
  const TriangleMesh b0 = make_jittered_spherical_band(r, hole, na, nl, 0.0);
  REQUIRE(c0.F == cylinder.F);
  REQUIRE(b0.F == band.F);
  REQUIRE((c0.V - cylinder.V).cwiseAbs().maxCoeff() < 1e-14);
  REQUIRE((b0.V - band.V).cwiseAbs().maxCoeff() < 1e-14);
  const TriangleMesh c = make_jittered_cylinder(r, L, na, nl), b = make_jittered_spherical_band(r, hole, na, nl);
  REQUIRE(c.F == cylinder.F);
  REQUIRE_NOTHROW(validate_mesh(c));
  REQUIRE_NOTHROW(validate_mesh(b));
  double moved = 0.0;
  for (int v = 0; v < c.num_vertices(); ++v) {
    REQUIRE(c.V.row(v).head<2>().norm() == Approx(r).epsilon(1e-12));
    REQUIRE(b.V.row(v).norm() == Approx(r).epsilon(1e-12));
    moved = std::max(moved, (c.V.row(v) - cylinder.V.row(v)).norm());
  }
  // Irregular: nodes moved by a visible fraction of the cell (jitter 0.15 of a cell of 2πr/16 ≈ 0.157 around).
  REQUIRE(moved > 0.05 * 2.0 * std::numbers::pi * r / na);
  // The boundary rings stay in their planes (z = 0, L; the equator and the rim's polar angle).
  for (int i = 0; i < na; ++i) {
    REQUIRE(c.V(i, 2) == 0.0);
    REQUIRE(c.V(nl * na + i, 2) == L);
    REQUIRE(std::abs(b.V(i, 2)) < 1e-15);
    REQUIRE(b.V(nl * na + i, 2) == Approx(r * std::cos(hole)).epsilon(1e-12));
  }
  // Every face keeps its orientation (outward normals) after the seam weld.
  for (int f = 0; f < c.num_faces(); ++f) {
    const Eigen::Vector3d centroid = test::face_centroid(c, f);
    REQUIRE(test::face_normal(c, f).dot(Eigen::Vector3d(centroid.x(), centroid.y(), 0.0)) > 0.0);
    REQUIRE(test::face_normal(b, f).dot(test::face_centroid(b, f)) > 0.0);
  }
  REQUIRE_THROWS_WITH(make_jittered_cylinder(r, L, na, nl, 0.2), Contains("jitter"));
  REQUIRE_THROWS_WITH(make_jittered_spherical_band(r, 2.0, na, nl), Contains("hole_angle"));
}

TEST_CASE("make_icosphere: on the sphere, outward, volume converges", "[mesh]") {
  const double r = 0.75, exact = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  double previous_error = std::numeric_limits<double>::infinity();
  for (int s = 0; s <= 5; ++s) {
    const TriangleMesh m = make_icosphere(r, s);
    REQUIRE(m.num_faces() == 20 * (1 << (2 * s)));
    REQUIRE(m.num_vertices() == 10 * (1 << (2 * s)) + 2);
    REQUIRE(test::euler_characteristic(m) == 2);
    REQUIRE_NOTHROW(validate_mesh(m));
    for (int v = 0; v < m.num_vertices(); ++v) REQUIRE(m.V.row(v).norm() == Approx(r).epsilon(1e-14));
    for (int f = 0; f < m.num_faces(); ++f)
      REQUIRE(test::face_normal(m, f).dot(test::face_centroid(m, f)) > 0.0);
    const double volume = test::signed_volume(m);
    REQUIRE(volume > 0.0);
    REQUIRE(volume < exact);  // inscribed
    const double error = (exact - volume) / exact;
    REQUIRE(error < 0.4 * previous_error);  // about 4x smaller per level (error ∝ edge²)
    previous_error = error;
  }
  REQUIRE(previous_error < 2e-3);
  REQUIRE(min_angle_degrees(make_icosphere(1.0, 4)) > 50.0);
  REQUIRE_THROWS_WITH(make_icosphere(1.0, 11), Contains("subdivisions") && Contains("0 to 10"));
  REQUIRE_THROWS_WITH(make_icosphere(0.0, 1), Contains("radius"));
}

TEST_CASE("make_torus: outward, volume converges to 2 pi^2 R r^2", "[mesh]") {
  const double R = 1.2, r = 0.35, exact = 2.0 * std::numbers::pi * std::numbers::pi * R * r * r;
  double previous_error = std::numeric_limits<double>::infinity();
  for (const int n : {8, 16, 32, 64}) {
    const TriangleMesh m = make_torus(R, r, 2 * n, n);
    REQUIRE(m.num_faces() == 2 * 2 * n * n);
    REQUIRE(m.num_vertices() == 2 * n * n);
    REQUIRE(test::euler_characteristic(m) == 0);
    REQUIRE_NOTHROW(validate_mesh(m));
    for (int f = 0; f < m.num_faces(); ++f) {
      const Eigen::Vector3d c = test::face_centroid(m, f);
      const Eigen::Vector3d tube_centre = R * Eigen::Vector3d(c.x(), c.y(), 0.0).normalized();
      REQUIRE(test::face_normal(m, f).dot(c - tube_centre) > 0.0);
    }
    const double volume = test::signed_volume(m);
    REQUIRE(volume > 0.0);
    const double error = std::abs(exact - volume) / exact;
    REQUIRE(error < 0.4 * previous_error);
    previous_error = error;
  }
  REQUIRE(previous_error < 3e-3);
  REQUIRE_THROWS_WITH(make_torus(0.3, 0.5, 8, 8), Contains("major_radius") && Contains("minor_radius"));
  REQUIRE_THROWS_WITH(make_torus(1.0, 0.5, 8, 2), Contains("n_minor"));
}

TEST_CASE("make_annulus: counts, rings on their circles, area, one diagonal everywhere, two loops", "[mesh]") {
  const double r0 = 0.085, R = 0.15;
  for (const auto& [rings, segments] : {std::pair{1, 3}, std::pair{4, 16}, std::pair{13, 40}}) {
    const TriangleMesh m = make_annulus(r0, R, rings, segments);
    REQUIRE(m.num_vertices() == (rings + 1) * segments);
    REQUIRE(m.num_faces() == 2 * rings * segments);
    REQUIRE_NOTHROW(validate_mesh(m));
    require_flat_and_up(m);
    REQUIRE(test::euler_characteristic(m) == 0);
    const MeshTopology topology = build_topology(m.F, m.num_vertices());
    REQUIRE(topology.boundary_loops.size() == 2);
    for (int j = 0; j <= rings; ++j)
      for (int i = 0; i < segments; ++i)
        REQUIRE(m.V.row(j * segments + i).norm() == Approx(r0 + (R - r0) * j / rings).epsilon(1e-14));
    // The flat mesh is the outer n-gon minus the inner one, exactly.
    const double ngon = 0.5 * segments * std::sin(2 * std::numbers::pi / segments);
    REQUIRE(test::total_area(m) == Approx(ngon * (R * R - r0 * r0)).epsilon(1e-12));
    // Every cell (j, i)–(j+1, i+1) is cut along the same diagonal: the lattice is the same everywhere.
    for (int j = 0; j < rings; ++j)
      for (int i = 0; i < segments; ++i) {
        const int a = j * segments + i, d = (j + 1) * segments + (i + 1) % segments;
        REQUIRE(has_edge(m.F, a, d));
        REQUIRE_FALSE(has_edge(m.F, a + segments, j * segments + (i + 1) % segments));
      }
  }
  // grade_disk_radially crowds an annulus's rings towards a circle as it does a disk's (the Cusick mesh).
  const TriangleMesh graded = grade_disk_radially(make_annulus(0.08, R, 7, 24), 0.09, 2.0);
  REQUIRE_NOTHROW(validate_mesh(graded));
  CHECK(graded.V.row(24).norm() == Approx(0.09).margin(1e-15));  // ring 1 lies on the focus circle and stays
  REQUIRE_THROWS_WITH(make_annulus(0.2, 0.1, 3, 8), Contains("outer_radius") && Contains("inner_radius"));
  REQUIRE_THROWS_WITH(make_annulus(0.0, 0.1, 3, 8), Contains("inner_radius"));
  REQUIRE_THROWS_WITH(make_annulus(0.05, 0.1, 0, 8), Contains("num_rings"));
  REQUIRE_THROWS_WITH(make_annulus(0.05, 0.1, 3, 2), Contains("num_segments") && Contains(">= 3"));
}
