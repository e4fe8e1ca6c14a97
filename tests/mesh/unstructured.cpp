#include <bendlab/mesh/unstructured.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <vector>

#include <catch2/catch.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/mesh/detail/delaunay.hpp>
#include <bendlab/mesh/shell_generators.hpp>
#include <bendlab/mesh/topology.hpp>
#include <bendlab/mesh/validate.hpp>

#include "test_support.hpp"

using namespace bendlab;
using Catch::Matchers::Contains;

namespace {

constexpr double kPi = std::numbers::pi;

// Triangle shape statistics computed from the edge lengths (independently of the generator).
struct Quality {
  double min_angle_degrees = 180.0;
  std::vector<double> aspect;  // longest edge / (2√3 · inradius): 1 for equilateral, sorted ascending
  double mean_edge = 0.0;
};

Quality quality(const TriangleMesh& m) {
  Quality q;
  std::set<std::pair<int, int>> edges;
  double edge_sum = 0.0;
  for (int f = 0; f < m.num_faces(); ++f) {
    double l[3];
    for (int k = 0; k < 3; ++k) l[k] = (m.V.row(m.F(f, (k + 1) % 3)) - m.V.row(m.F(f, (k + 2) % 3))).norm();
    for (int k = 0; k < 3; ++k) {
      const double b = l[(k + 1) % 3], c = l[(k + 2) % 3];
      q.min_angle_degrees =
          std::min(q.min_angle_degrees, std::acos((b * b + c * c - l[k] * l[k]) / (2 * b * c)) * 180.0 / kPi);
      const int u = m.F(f, (k + 1) % 3), v = m.F(f, (k + 2) % 3);
      if (edges.insert({std::min(u, v), std::max(u, v)}).second) edge_sum += l[k];
    }
    const double area = 0.5 * test::face_normal(m, f).norm(), inradius = 2.0 * area / (l[0] + l[1] + l[2]);
    q.aspect.push_back(std::max({l[0], l[1], l[2]}) / (2.0 * std::sqrt(3.0) * inradius));
  }
  std::sort(q.aspect.begin(), q.aspect.end());
  q.mean_edge = edge_sum / static_cast<double>(edges.size());
  return q;
}

double percentile(const std::vector<double>& sorted, double p) {
  return sorted[static_cast<std::size_t>(p * static_cast<double>(sorted.size() - 1))];
}

// Every face counter-clockwise (normal +z) in the z = 0 plane.
void require_flat_and_up(const TriangleMesh& m) {
  REQUIRE(m.V.col(2).cwiseAbs().maxCoeff() == 0.0);
  for (int f = 0; f < m.num_faces(); ++f) REQUIRE(test::face_normal(m, f).z() > 0.0);
}

// No vertex strictly inside any face's circumcircle (beyond rounding): the Delaunay property, brute force.
bool is_delaunay(const TriangleMesh& m, double tolerance) {
  for (int f = 0; f < m.num_faces(); ++f) {
    const Eigen::Vector2d a = m.V.row(m.F(f, 0)).head<2>(), b = m.V.row(m.F(f, 1)).head<2>(),
                          c = m.V.row(m.F(f, 2)).head<2>();
    const double d = 2.0 * (a.x() * (b.y() - c.y()) + b.x() * (c.y() - a.y()) + c.x() * (a.y() - b.y()));
    const Eigen::Vector2d center((a.squaredNorm() * (b.y() - c.y()) + b.squaredNorm() * (c.y() - a.y()) +
                                  c.squaredNorm() * (a.y() - b.y())) / d,
                                 (a.squaredNorm() * (c.x() - b.x()) + b.squaredNorm() * (a.x() - c.x()) +
                                  c.squaredNorm() * (b.x() - a.x())) / d);
    const double r = (a - center).norm();
    for (int v = 0; v < m.num_vertices(); ++v)
      if ((m.V.row(v).head<2>().transpose() - center).norm() < r * (1.0 - tolerance)) return false;
  }
  return true;
}

// Valence (number of neighbours) of every interior vertex.
std::map<int, int> interior_valence_histogram(const TriangleMesh& m) {
  const MeshTopology topo = build_topology(m.F, m.num_vertices());
  std::vector<int> valence(m.num_vertices(), 0);
  std::set<std::pair<int, int>> edges;
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int u = m.F(f, k), v = m.F(f, (k + 1) % 3);
      if (edges.insert({std::min(u, v), std::max(u, v)}).second) ++valence[u], ++valence[v];
    }
  std::map<int, int> histogram;
  for (int v = 0; v < m.num_vertices(); ++v)
    if (!topo.is_boundary_vertex[v]) ++histogram[valence[v]];
  return histogram;
}

const std::vector<int>& only_loop(const MeshTopology& topo) {
  REQUIRE(topo.boundary_loops.size() == 1);
  return topo.boundary_loops[0];
}

}  // namespace

TEST_CASE("delaunay_in_convex_polygon triangulates a cocircular grid deterministically", "[mesh]") {
  // A 4 × 4 square of boundary points around a 3 × 3 grid: every grid cell is a square, whose four corners are
  // cocircular, so each cell's diagonal is a tie that only the exact predicate and the insertion order decide.
  detail::Points2 P(12 + 9, 2);
  int row = 0;
  for (int i = 0; i < 4; ++i) P.row(row++) << i, 0;
  for (int j = 0; j < 4; ++j) P.row(row++) << 4, j;
  for (int i = 4; i > 0; --i) P.row(row++) << i, 4;
  for (int j = 4; j > 0; --j) P.row(row++) << 0, j;
  REQUIRE(row == 16);
  P.conservativeResize(16 + 9, 2);
  for (int j = 1; j <= 3; ++j)
    for (int i = 1; i <= 3; ++i) P.row(row++) << i, j;
  const Faces F = detail::delaunay_in_convex_polygon(P, 16);
  TriangleMesh m{Positions::Zero(P.rows(), 3), F};
  m.V.leftCols(2) = P;
  REQUIRE_NOTHROW(validate_mesh(m));
  REQUIRE(m.num_faces() == 2 * 9 + 16 - 2);  // Euler: F = 2·(interior) + (boundary) − 2
  REQUIRE(test::total_area(m) == Approx(16.0).epsilon(1e-15));
  require_flat_and_up(m);
  REQUIRE(is_delaunay(m, 1e-12));
  REQUIRE(detail::delaunay_in_convex_polygon(P, 16) == F);
}

TEST_CASE("delaunay_in_convex_polygon refuses duplicates and points outside", "[mesh]") {
  detail::Points2 P(5, 2);
  P << 0, 0, 1, 0, 1, 1, 0, 1, 0.5, 0.5;
  detail::Points2 dup(6, 2);
  dup << P, Eigen::RowVector2d(0.5, 0.5);
  REQUIRE_THROWS_WITH(detail::delaunay_in_convex_polygon(dup, 4), Contains("same grid point"));
  detail::Points2 outside(6, 2);
  outside << P, Eigen::RowVector2d(1.5, 0.5);
  REQUIRE_THROWS_WITH(detail::delaunay_in_convex_polygon(outside, 4), Contains("outside the polygon"));
  detail::Points2 on_boundary(6, 2);
  on_boundary << P, Eigen::RowVector2d(1.0, 0.25);
  REQUIRE_THROWS_WITH(detail::delaunay_in_convex_polygon(on_boundary, 4), Contains("on the boundary"));
  REQUIRE_THROWS_AS(detail::delaunay_in_convex_polygon(P.topRows(4), 4), PreconditionError);
}

TEST_CASE("make_unstructured_rectangle: exact outline, area, topology, orientation, Delaunay", "[mesh]") {
  const double w = 1.0, h = 0.6, a = 0.05;
  const TriangleMesh m = make_unstructured_rectangle(w, h, a, 1);
  REQUIRE_NOTHROW(validate_mesh(m));
  require_flat_and_up(m);
  REQUIRE(test::euler_characteristic(m) == 1);
  // Sum of positive triangle areas: rounding of ~1e-16 per face, 550 faces.
  REQUIRE(test::total_area(m) == Approx(w * h).epsilon(1e-13));
  const MeshTopology topo = build_topology(m.F, m.num_vertices());
  const std::vector<int>& loop = only_loop(topo);
  REQUIRE(loop.size() == 2u * (20 + 12));  // round(1/0.05) and round(0.6/0.05) segments per side
  std::set<std::pair<double, double>> corners;
  for (int v : loop) {
    const double x = m.V(v, 0), y = m.V(v, 1);
    REQUIRE(std::min({std::abs(x), std::abs(x - w), std::abs(y), std::abs(y - h)}) <= 1e-12 * w);
    if ((x == 0.0 || x == w) && (y == 0.0 || y == h)) corners.insert({x, y});
  }
  REQUIRE(corners.size() == 4);
  // Interior vertices are not on the outline (they keep half a Poisson radius from it).
  for (int v = 0; v < m.num_vertices(); ++v)
    if (!topo.is_boundary_vertex[v])
      REQUIRE(std::min({m.V(v, 0), w - m.V(v, 0), m.V(v, 1), h - m.V(v, 1)}) > 0.2 * a);
  // The last step is a Delaunay triangulation; the tolerance covers the 2^-30 rounding of its predicates.
  REQUIRE(is_delaunay(m, 1e-7));
}

TEST_CASE("make_unstructured_disk: boundary on the circle, evenly spaced, area of the inscribed polygon", "[mesh]") {
  const double R = 0.15, a = 0.01;
  const TriangleMesh m = make_unstructured_disk(R, a, 3);
  REQUIRE_NOTHROW(validate_mesh(m));
  require_flat_and_up(m);
  REQUIRE(test::euler_characteristic(m) == 1);
  const MeshTopology topo = build_topology(m.F, m.num_vertices());
  const std::vector<int>& loop = only_loop(topo);
  const int B = static_cast<int>(loop.size());
  REQUIRE(B == static_cast<int>(std::lround(2 * kPi * R / a)));  // 94
  const double chord = 2 * R * std::sin(kPi / B);
  for (int k = 0; k < B; ++k) {
    REQUIRE(std::abs(m.V.row(loop[k]).norm() - R) <= 1e-12 * R);
    REQUIRE((m.V.row(loop[k]) - m.V.row(loop[(k + 1) % B])).norm() == Approx(chord).epsilon(1e-12));
  }
  REQUIRE(chord == Approx(a).epsilon(0.01));
  // The inscribed B-gon, B/2 · R² sin(2π/B); rounding as for the rectangle.
  REQUIRE(test::total_area(m) == Approx(0.5 * B * R * R * std::sin(2 * kPi / B)).epsilon(1e-13));
  REQUIRE(is_delaunay(m, 1e-7));
}

TEST_CASE("unstructured meshes are well shaped: smallest angle, aspect ratios, mean edge", "[mesh]") {
  // Measured over seeds 1–8 (the INFO line): smallest angle 27.8–31.8° (rectangle), 27.4–34.0° (disk); aspect
  // ratio median ≤ 1.14, 99th percentile ≤ 1.56, largest ≤ 1.87; mean edge 0.997–1.017 × target. The bounds
  // leave room (7°, 0.1, 0.3), since cos/sin — and so every point after them — may differ in the last bits
  // between maths libraries, and the smallest angle is a tail statistic that moves by a few degrees per seed.
  for (unsigned seed = 1; seed <= 8; ++seed) {
    for (const bool disk : {false, true}) {
      const double a = disk ? 0.01 : 0.05;
      const TriangleMesh m =
          disk ? make_unstructured_disk(0.15, a, seed) : make_unstructured_rectangle(1.0, 0.6, a, seed);
      const Quality q = quality(m);
      INFO((disk ? "disk" : "rectangle") << " seed " << seed << ": min angle " << q.min_angle_degrees
                                         << ", aspect p99 " << percentile(q.aspect, 0.99) << ", max "
                                         << q.aspect.back() << ", mean edge / target " << q.mean_edge / a);
      CHECK(q.min_angle_degrees > 20.0);
      CHECK(percentile(q.aspect, 0.5) < 1.2);
      CHECK(percentile(q.aspect, 0.99) < 1.65);
      CHECK(q.aspect.back() < 2.2);
      CHECK(q.mean_edge / a == Approx(1.0).margin(0.1));
    }
  }
}

TEST_CASE("unstructured meshes are genuinely irregular", "[mesh]") {
  // A lattice has valence 6 at every interior vertex; these meshes have a spread, as a user's Delaunay mesh does.
  for (const TriangleMesh& m :
       {make_unstructured_rectangle(1.0, 0.6, 0.05, 1), make_unstructured_disk(0.15, 0.01, 1)}) {
    const std::map<int, int> histogram = interior_valence_histogram(m);
    int interior = 0;
    for (const auto& [valence, count] : histogram) interior += count;
    std::ostringstream text;
    for (const auto& [valence, count] : histogram) text << " " << valence << ": " << count;
    INFO(m.num_vertices() << " vertices, interior valence: count" << text.str());
    // Measured (seed 1): six distinct valences in both; valence 5: 25 %, 7: 21–22 %, 6: 50 % of the interior.
    REQUIRE(histogram.size() >= 4);
    REQUIRE(histogram.at(5) > interior / 10);
    REQUIRE(histogram.at(7) > interior / 10);
    REQUIRE(histogram.at(6) < 0.7 * interior);
  }
}

TEST_CASE("unstructured meshes are deterministic per seed", "[mesh]") {
  const TriangleMesh a = make_unstructured_rectangle(0.5, 0.3, 0.03, 7);
  const TriangleMesh b = make_unstructured_rectangle(0.5, 0.3, 0.03, 7);
  REQUIRE(a.V == b.V);
  REQUIRE(a.F == b.F);
  const TriangleMesh c = make_unstructured_rectangle(0.5, 0.3, 0.03, 8);
  REQUIRE((a.V.rows() != c.V.rows() || a.V != c.V));
  const TriangleMesh d1 = make_unstructured_disk(0.1, 0.01, 5), d2 = make_unstructured_disk(0.1, 0.01, 5);
  REQUIRE(d1.V == d2.V);
  REQUIRE(d1.F == d2.F);
  const TriangleMesh d3 = make_unstructured_disk(0.1, 0.01, 6);
  REQUIRE((d1.V.rows() != d3.V.rows() || d1.V != d3.V));
  // Same outline whatever the seed: the boundary vertices come first and do not depend on it.
  REQUIRE(d1.V.topRows(63) == d3.V.topRows(63));
}

TEST_CASE("unstructured meshes refine: half the edge length, about four times the vertices", "[mesh]") {
  // Interior vertices scale as 1/h², boundary ones as 1/h, so the ratio is a little under 4 at coarse sizes.
  // Measured: rectangle 0.05 → 0.025: 3.76–3.84; disk 0.01 → 0.005: 3.87–3.91. Band [3.6, 4.3].
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const double r_rect = double(make_unstructured_rectangle(1.0, 0.6, 0.025, seed).num_vertices()) /
                          make_unstructured_rectangle(1.0, 0.6, 0.05, seed).num_vertices();
    const double r_disk = double(make_unstructured_disk(0.15, 0.005, seed).num_vertices()) /
                          make_unstructured_disk(0.15, 0.01, seed).num_vertices();
    INFO("seed " << seed << ": rectangle " << r_rect << ", disk " << r_disk);
    CHECK(r_rect > 3.6);
    CHECK(r_rect < 4.3);
    CHECK(r_disk > 3.6);
    CHECK(r_disk < 4.3);
  }
}

TEST_CASE("unstructured vertex bounds hold and are not loose", "[mesh]") {
  const RadialSizing grading{0.09, 0.02, 0.25};
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const double rect = make_unstructured_rectangle(1.0, 0.6, 0.05, seed).num_vertices();
    const double disk = make_unstructured_disk(0.15, 0.01, seed).num_vertices();
    const double graded = make_unstructured_disk(0.15, 0.01, seed, grading).num_vertices();
    CHECK(rect <= unstructured_rectangle_vertex_bound(1.0, 0.6, 0.05));
    CHECK(rect > 0.5 * unstructured_rectangle_vertex_bound(1.0, 0.6, 0.05));
    CHECK(disk <= unstructured_disk_vertex_bound(0.15, 0.01));
    CHECK(disk > 0.5 * unstructured_disk_vertex_bound(0.15, 0.01));
    CHECK(graded <= unstructured_disk_vertex_bound(0.15, 0.01, grading));
    CHECK(graded > 0.5 * unstructured_disk_vertex_bound(0.15, 0.01, grading));
  }
}

TEST_CASE("the graded unstructured disk is finer near the focus circle", "[mesh]") {
  const double R = 0.15, h0 = 0.01, rho = 0.09;
  const RadialSizing grading{rho, 0.03, 0.25};
  REQUIRE(radial_edge_length(rho, h0, grading) == 0.0025);
  REQUIRE(radial_edge_length(rho + 0.015, h0, grading) == Approx(0.005));
  REQUIRE(radial_edge_length(0.0, h0, grading) == 0.01);
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const TriangleMesh m = make_unstructured_disk(R, h0, seed, grading);
    REQUIRE_NOTHROW(validate_mesh(m));
    require_flat_and_up(m);
    REQUIRE(test::euler_characteristic(m) == 1);
    // Mean edge length in bands by the distance of the edge's midpoint from the focus circle.
    double near_sum = 0, far_sum = 0;
    int near_count = 0, far_count = 0;
    std::set<std::pair<int, int>> edges;
    for (int f = 0; f < m.num_faces(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int u = m.F(f, k), v = m.F(f, (k + 1) % 3);
        if (!edges.insert({std::min(u, v), std::max(u, v)}).second) continue;
        const double r = 0.5 * (m.V.row(u) + m.V.row(v)).norm(), length = (m.V.row(u) - m.V.row(v)).norm();
        if (std::abs(r - rho) < 0.005) near_sum += length, ++near_count;
        if (r < rho - 0.035) far_sum += length, ++far_count;
      }
    const double near = near_sum / near_count, far = far_sum / far_count;
    const Quality q = quality(m);
    INFO("seed " << seed << ": " << m.num_vertices() << " vertices, mean edge near rho " << near << " m, far " << far
                 << " m, min angle " << q.min_angle_degrees << ", aspect median " << percentile(q.aspect, 0.5)
                 << ", p99 " << percentile(q.aspect, 0.99) << ", max " << q.aspect.back());
    // Targets: 0.0025 m within ratio·width = 7.5 mm of rho, 0.01 m beyond 30 mm; measured 0.00251 and 0.0102 m
    // (seed 2). 15 % and 10 %: the uniform meshes' mean edge is within 2 % of the target, the grading adds the
    // transition.
    CHECK(near == Approx(0.0025).epsilon(0.15));
    CHECK(far == Approx(h0).epsilon(0.1));
    CHECK(q.min_angle_degrees > 18.0);  // measured 26.3–29.9° over seeds 1–3 at this slope (1/3)
    CHECK(percentile(q.aspect, 0.99) < 1.7);
  }
}

TEST_CASE("unstructured generators refuse bad parameters with the valid range", "[mesh]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  REQUIRE_THROWS_WITH(make_unstructured_rectangle(0.0, 1.0, 0.1), Contains("width = 0") && Contains("[1e-280, 1e280]"));
  // A subnormal edge length (its unit scale would overflow) and lengths near the double range's ends.
  REQUIRE_THROWS_WITH(make_unstructured_rectangle(1e-309, 1e-309, 1e-310), Contains("width"));
  REQUIRE_THROWS_WITH(make_unstructured_disk(1e300, 1e299), Contains("radius"));
  REQUIRE_THROWS_WITH(make_unstructured_rectangle(1.0, nan, 0.1), Contains("height"));
  REQUIRE_THROWS_WITH(make_unstructured_rectangle(1.0, 0.5, 0.375), Contains("edge_length = 0.375") &&
                                                                       Contains("min(width, height)/2"));
  REQUIRE_THROWS_WITH(make_unstructured_rectangle(1.0, 1.0, -0.1), Contains("edge_length"));
  REQUIRE_THROWS_WITH(make_unstructured_rectangle(1.0, 1.0, 1e-5), Contains("vertices, more than"));
  REQUIRE_THROWS_WITH(make_unstructured_disk(-1.0, 0.1), Contains("radius = -1"));
  // Binary-exact values, since the messages print 17 digits.
  REQUIRE_THROWS_WITH(make_unstructured_disk(0.25, 0.25), Contains("edge_length = 0.25") && Contains("radius/2"));
  REQUIRE_THROWS_WITH(make_unstructured_disk(0.25, 0.0625, 1, RadialSizing{0.5, 0.25, 0.5}),
                      Contains("focus_radius = 0.5") && Contains("[0, radius = 0.25]"));
  REQUIRE_THROWS_WITH(make_unstructured_disk(0.25, 0.0625, 1, RadialSizing{0.125, 0.0625, 0.5}),
                      Contains("sizing.width = 0.0625") && Contains(">= 2·edge_length = 0.125"));
  REQUIRE_THROWS_WITH(make_unstructured_disk(0.25, 0.0625, 1, RadialSizing{0.125, 0.25, 0.0}),
                      Contains("sizing.ratio = 0") && Contains("[0.05, 1]"));
  REQUIRE_THROWS_AS(make_unstructured_disk(0.15, 0.01, 1, RadialSizing{0.09, nan, 0.5}), ParameterError);
}

TEST_CASE("the smallest unstructured meshes are valid", "[mesh]") {
  // Edge length at its upper limit: few interior points (or only the centroid), still a valid mesh.
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const TriangleMesh r = make_unstructured_rectangle(1.0, 1.0, 0.5, seed);
    REQUIRE_NOTHROW(validate_mesh(r));
    require_flat_and_up(r);
    REQUIRE(test::total_area(r) == Approx(1.0).epsilon(1e-14));
    const TriangleMesh d = make_unstructured_disk(1.0, 0.5, seed);
    REQUIRE_NOTHROW(validate_mesh(d));
    require_flat_and_up(d);
    REQUIRE(test::euler_characteristic(d) == 1);
  }
}

TEST_CASE("unstructured meshes do not depend on the unit of length", "[mesh]") {
  // The generators work in units of a power of two near the edge length, so scaling every length by 2^10 scales
  // the mesh exactly, and lengths near the ends of the double range neither overflow nor underflow.
  const TriangleMesh m = make_unstructured_rectangle(1.0, 0.6, 0.05, 1);
  const TriangleMesh big = make_unstructured_rectangle(1024.0, 0.6 * 1024.0, 0.05 * 1024.0, 1);
  REQUIRE(big.F == m.F);
  REQUIRE(big.V == 1024.0 * m.V);
  const RadialSizing grading{0.09, 0.03, 0.25}, grading_mm{90.0 * 1024, 30.0 * 1024, 0.25};
  const TriangleMesh d = make_unstructured_disk(0.15, 0.01, 1, grading);
  const TriangleMesh d_mm = make_unstructured_disk(150.0 * 1024, 10.0 * 1024, 1, grading_mm);
  // 1000·1024 is not a power of two, so here the points differ by rounding; the mesh's connectivity does not.
  REQUIRE(d_mm.F == d.F);
  REQUIRE((d_mm.V / (1000.0 * 1024) - d.V).cwiseAbs().maxCoeff() < 1e-12);
  for (const double unit : {1e-200, 1e200}) {
    const TriangleMesh r = make_unstructured_rectangle(unit, 0.6 * unit, 0.05 * unit, 1);
    REQUIRE_NOTHROW(validate_mesh(r));
    REQUIRE(r.F == m.F);
    TriangleMesh in_units = r;  // areas of 1e-400 underflow: check the orientation in units of `unit`
    in_units.V /= unit;
    require_flat_and_up(in_units);
  }
}

// Hidden (run by name: test_mesh "[.unstructured-large]" -s): the numbers of docs/scenes.md, "Unstructured meshes",
// at ~100 000 vertices, with the generation time. Kept out of the default run for its ~5 s.
TEST_CASE("make_unstructured_rectangle: fixed points are vertices exactly there, and the mesh stays well shaped",
          "[mesh]") {
  const double w = 1.0, h = 0.6, a = 0.05;
  const std::vector<Eigen::Vector2d> fixed = {{0.5, 0.3}, {0.1234567, 0.5123}, {0.9, 0.04}};
  const TriangleMesh m = make_unstructured_rectangle(w, h, a, 1, fixed);
  REQUIRE_NOTHROW(validate_mesh(m));
  require_flat_and_up(m);
  REQUIRE(test::total_area(m) == Approx(w * h).epsilon(1e-13));
  const int nb = 2 * (20 + 12);  // the boundary comes first, then the fixed points (the header's numbering)
  for (std::size_t k = 0; k < fixed.size(); ++k) {
    REQUIRE(m.V(nb + static_cast<int>(k), 0) == fixed[k].x());
    REQUIRE(m.V(nb + static_cast<int>(k), 1) == fixed[k].y());
  }
  REQUIRE(is_delaunay(m, 1e-7));
  // The same bound as the meshes without fixed points (the quality test above; measured 32.1°): the sampling
  // grows around them as around the outline.
  CHECK(quality(m).min_angle_degrees > 20.0);
  // Refused: too close to the outline (< a/2) or to another fixed point (< a), naming the point.
  REQUIRE_THROWS_WITH(make_unstructured_rectangle(w, h, a, 1, {{0.02, 0.3}}), Contains("fixed_points[0]"));
  REQUIRE_THROWS_WITH(make_unstructured_rectangle(w, h, a, 1, {{0.5, 0.3}, {0.53, 0.3}}),
                      Contains("fixed_points[0] and [1]"));
}

TEST_CASE("unstructured shell surfaces: on their surfaces, outward, closed seams, fixed and boundary vertices",
          "[mesh]") {
  // Cylinder R = 0.4, L = 1.5, edge 0.1, seam at −π/2, two fixed points at angle 0 and π on the middle circle.
  const double R = 0.4, L = 1.5, a = 0.1;
  const TriangleMesh c = make_unstructured_cylinder(R, L, a, -0.5 * kPi, {{0.0, 0.75}, {kPi, 0.75}});
  REQUIRE_NOTHROW(validate_mesh(c));
  REQUIRE(test::euler_characteristic(c) == 0);  // an annulus: the seam is closed
  const MeshTopology ct = build_topology(c.F, c.num_vertices());
  REQUIRE(ct.boundary_loops.size() == 2);
  for (const std::vector<int>& loop : ct.boundary_loops)
    for (int v : loop) REQUIRE((c.V(v, 2) == 0.0 || c.V(v, 2) == L));
  for (int v = 0; v < c.num_vertices(); ++v) REQUIRE(c.V.row(v).head<2>().norm() == Approx(R).epsilon(1e-14));
  for (int f = 0; f < c.num_faces(); ++f) {
    const Eigen::Vector3d centroid = test::face_centroid(c, f);
    REQUIRE(test::face_normal(c, f).dot(Eigen::Vector3d(centroid.x(), centroid.y(), 0.0)) > 0.0);
  }
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(R, 0.0, 0.75), Eigen::Vector3d(-R, 0.0, 0.75)}) {
    double nearest = 1.0;
    for (int v = 0; v < c.num_vertices(); ++v) nearest = std::min(nearest, (c.V.row(v).transpose() - p).norm());
    REQUIRE(nearest < 1e-15);
  }
  CHECK(quality(c).min_angle_degrees > 20.0);  // measured 31.3°: the weld keeps the rectangle's triangles
  REQUIRE_THROWS_WITH(make_unstructured_cylinder(R, L, a, 0.0, {{0.0, 0.75}}), Contains("unrolled"));

  // Band R = 10, 18° hole, 32 around, seam at 45°: the equator and the rim have 32 vertices each, at azimuths
  // 45° + k·11.25°, exactly on their circles; everything on the sphere.
  const double r = 10.0, hole = 18.0 * kPi / 180.0;
  const int n = 32;
  const TriangleMesh b = make_unstructured_spherical_band(r, hole, n, 0.25 * kPi);
  REQUIRE_NOTHROW(validate_mesh(b));
  REQUIRE(test::euler_characteristic(b) == 0);
  const MeshTopology bt = build_topology(b.F, b.num_vertices());
  REQUIRE(bt.boundary_loops.size() == 2);
  for (const std::vector<int>& loop : bt.boundary_loops) {
    REQUIRE(loop.size() == static_cast<std::size_t>(n));
    const bool equator = b.V(loop[0], 2) == 0.0;
    for (int v : loop) {
      if (equator) REQUIRE(b.V(v, 2) == 0.0);
      else REQUIRE(b.V(v, 2) == Approx(r * std::cos(hole)).epsilon(1e-15));
      const double steps = (std::atan2(b.V(v, 1), b.V(v, 0)) - 0.25 * kPi) / (2.0 * kPi / n);
      REQUIRE(std::abs(steps - std::round(steps)) < 1e-12);
    }
  }
  for (int v = 0; v < b.num_vertices(); ++v) REQUIRE(b.V.row(v).norm() == Approx(r).epsilon(1e-14));
  for (int f = 0; f < b.num_faces(); ++f) REQUIRE(test::face_normal(b, f).dot(test::face_centroid(b, f)) > 0.0);
  // Mercator's map is conformal, so the Delaunay strip's angles survive (to first order in the edge length):
  // measured 32.6°.
  CHECK(quality(b).min_angle_degrees > 20.0);
  REQUIRE_THROWS_WITH(make_unstructured_spherical_band(r, hole, 6, 0.0), Contains("n_around"));

  // Panel: the Scordelis–Lo roof's surface, on the cylinder about y, outward (+z at the crown).
  const TriangleMesh p = make_unstructured_cylindrical_panel(25.0, 50.0, 40.0 * kPi / 180.0, 2.5);
  REQUIRE_NOTHROW(validate_mesh(p));
  REQUIRE(test::euler_characteristic(p) == 1);
  for (int v = 0; v < p.num_vertices(); ++v) REQUIRE(std::hypot(p.V(v, 0), p.V(v, 2)) == Approx(25.0).epsilon(1e-14));
  for (int f = 0; f < p.num_faces(); ++f) {
    const Eigen::Vector3d centroid = test::face_centroid(p, f);
    REQUIRE(test::face_normal(p, f).dot(Eigen::Vector3d(centroid.x(), 0.0, centroid.z())) > 0.0);
  }
  CHECK(quality(p).min_angle_degrees > 20.0);  // measured 29.6° (an isometry of the rectangle's mesh)
}

TEST_CASE("unstructured meshes at 100 000 vertices: quality and time", "[.unstructured-large]") {
  struct Case {
    const char* name;
    std::function<TriangleMesh()> make;
  };
  const Case cases[] = {
      {"rectangle 1 x 1 m, 3.4 mm", [] { return make_unstructured_rectangle(1.0, 1.0, 0.0034, 1); }},
      {"disk R 0.15 m, 0.85 mm", [] { return make_unstructured_disk(0.15, 0.00085, 1); }},
      {"graded disk R 0.15 m, 1.1 mm, {0.09, 0.0033, 0.25}",
       [] { return make_unstructured_disk(0.15, 0.0011, 1, RadialSizing{0.09, 0.0033, 0.25}); }},
  };
  for (const Case& c : cases) {
    const auto t0 = std::chrono::steady_clock::now();
    const TriangleMesh m = c.make();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const Quality q = quality(m);
    WARN(c.name << ": " << m.num_vertices() << " vertices in " << seconds << " s; min angle "
                << q.min_angle_degrees << " deg, aspect median " << percentile(q.aspect, 0.5) << ", p99 "
                << percentile(q.aspect, 0.99) << ", max " << q.aspect.back());
    REQUIRE_NOTHROW(validate_mesh(m));
    CHECK(q.min_angle_degrees > 20.0);
    CHECK(percentile(q.aspect, 0.99) < 1.65);
  }
}
