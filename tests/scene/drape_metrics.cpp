#include <cmath>

#include <Eigen/Geometry>

#include <catch2/catch.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/mesh/face_areas.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/topology.hpp>
#include <bendlab/scene/drape_metrics.hpp>

using namespace bendlab;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

TEST_CASE("projected_area: a flat rectangle's shadow is its area", "[scene]") {
  const TriangleMesh mesh = make_rectangle(0.3, 0.2, 7, 5, TriangulationPattern::CrissCross);
  // Every scan line crosses the rectangle's full width; only the interval arithmetic rounds: a few ε relative.
  CHECK(projected_area(mesh) == Approx(0.3 * 0.2).epsilon(1e-12));
}

TEST_CASE("projected_area: a flat disk mesh's shadow is the sum of its triangle areas", "[scene]") {
  const TriangleMesh mesh = make_disk(0.15, 12);
  const double area = face_areas(mesh).sum();
  // Midpoint rule in y on 2000 lines: the width profile of a convex polygon has kinks at its vertices and steep
  // ends; the error is O(Δy^1.5)·R² ≈ (2R/2000/R)^1.5 ≈ 3e-5 relative. 1e-4 leaves a factor 3.
  CHECK(projected_area(mesh) == Approx(area).epsilon(1e-4));
  // A finer scan is closer (the error falls with Δy).
  CHECK(std::abs(projected_area(mesh, 8000) - area) < std::abs(projected_area(mesh, 500) - area));
}

TEST_CASE("projected_area: overlapping layers count once (the union)", "[scene]") {
  // Rotated by a generic angle so that no edge is horizontal: a horizontal edge makes the width profile jump,
  // and a jump costs O(Δy) (projected_area's doc); without jumps the midpoint rule's error is O(Δy²) at each
  // kink, ≈ 1e-7 here, so 1e-6 relative.
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  auto rotated = [&](TriangleMesh m) {
    m.V = m.V * rotation.transpose();
    return m;
  };
  // Two unit squares, the second shifted by (0.5, 0.5) and lifted: union area 2 − 0.25 = 1.75 m².
  const TriangleMesh a = make_rectangle(1.0, 1.0, 4, 4);
  TriangleMesh both;
  both.V.resize(2 * a.num_vertices(), 3);
  both.F.resize(2 * a.num_faces(), 3);
  both.V << a.V, a.V.rowwise() + Eigen::RowVector3d(0.5, 0.5, 0.1);
  both.F << a.F, a.F.array() + a.num_vertices();
  CHECK(projected_area(rotated(both)) == Approx(1.75).epsilon(1e-6));
  // A sheet folded in half along x = 0.5 (the right half laid back over the left) shadows half its area.
  TriangleMesh folded = a;
  for (int v = 0; v < folded.num_vertices(); ++v)
    if (folded.V(v, 0) > 0.5) folded.V(v, 2) = 0.01 * (folded.V(v, 0) - 0.5), folded.V(v, 0) = 1.0 - folded.V(v, 0);
  CHECK(projected_area(rotated(folded)) == Approx(0.5).epsilon(1e-6));
}

TEST_CASE("count_nodes: a rim r = a + b cos(n phi) has n nodes", "[scene]") {
  for (int n = 3; n <= 12; ++n) {
    Eigen::VectorXd profile(360);
    for (int k = 0; k < 360; ++k) profile[k] = 0.12 + 0.02 * std::cos(n * 2.0 * kPi * k / 360.0 + 0.3);
    CHECK(count_nodes(profile) == n);
  }
  SECTION("a flat rim and ripples below the prominence floor have none") {
    Eigen::VectorXd flat = Eigen::VectorXd::Constant(360, 0.15);
    CHECK(count_nodes(flat) == 0);
    for (int k = 0; k < 360; ++k) flat[k] += 2e-4 * std::cos(7 * 2.0 * kPi * k / 360.0);  // 0.4 mm < 1 mm floor
    CHECK(count_nodes(flat) == 0);
  }
  SECTION("two big nodes and one small bump: the bump is below 10 % of the range") {
    Eigen::VectorXd profile(360);
    for (int k = 0; k < 360; ++k) {
      const double phi = 2.0 * kPi * k / 360.0;
      profile[k] = 0.12 + 0.03 * std::cos(2 * phi) + 0.001 * std::exp(-std::pow((phi - kPi / 2) / 0.1, 2));
    }
    CHECK(count_nodes(profile) == 2);
  }
}

TEST_CASE("rim_radius_profile and drape_coefficient on the flat specimen", "[scene]") {
  const TriangleMesh mesh = make_disk(0.15, 10);
  const MeshTopology topology = build_topology(mesh.F, mesh.num_vertices());
  REQUIRE(topology.boundary_loops.size() == 1);
  const Eigen::VectorXd profile = rim_radius_profile(mesh.V, topology.boundary_loops[0], Eigen::Vector2d::Zero());
  // The rim vertices lie on the circle (60 of them at 6° spacing): 360 bins, most filled by interpolation along
  // chords, which lie inside the circle by at most R(1 − cos 3°) ≈ 2e-4 m.
  CHECK(profile.maxCoeff() == Approx(0.15).epsilon(1e-12));
  CHECK(profile.minCoeff() > 0.15 * std::cos(kPi / 60.0) - 1e-12);
  CHECK(count_nodes(profile) == 0);
  const double a = projected_area(mesh);
  CHECK(drape_coefficient(a, 0.2 * a, a) == Approx(1.0).epsilon(1e-15));
  CHECK(drape_coefficient(0.2 * a, 0.2 * a, a) == Approx(0.0).margin(1e-15));
  CHECK_THROWS_AS(drape_coefficient(a, a, a), ParameterError);
  // An annulus specimen with no whole face inside the support: A_disk = 0 is valid, a negative one is not.
  CHECK(drape_coefficient(0.5 * a, 0.0, a) == Approx(0.5).epsilon(1e-15));
  CHECK_THROWS_AS(drape_coefficient(a, -1e-9, a), ParameterError);
  CHECK_THROWS_AS(rim_radius_profile(mesh.V, {0, 1}, Eigen::Vector2d::Zero()), ParameterError);
}

TEST_CASE("outer_boundary_loop: an annulus's rim is its outer loop, in either order", "[scene]") {
  // Two rings of 12 vertices (r = 0.1 and 0.15 m; make_annulus numbers the outer ring n … 2n − 1) joined by one
  // strip of triangles: two boundary loops of equal length, so only their distance from the centre tells the rim
  // from the inner edge.
  const int n = 12;
  const TriangleMesh annulus = make_annulus(0.1, 0.15, 1, n);
  const MeshTopology topology = build_topology(annulus.F, annulus.num_vertices());
  REQUIRE(topology.boundary_loops.size() == 2);
  std::vector<std::vector<int>> loops = topology.boundary_loops;
  for (int order = 0; order < 2; ++order) {
    const std::vector<int>& rim = loops[outer_boundary_loop(annulus.V, loops, Eigen::Vector2d::Zero())];
    REQUIRE(rim.size() == static_cast<std::size_t>(n));
    for (int v : rim) CHECK(v >= n);  // the outer ring's vertices are n … 2n − 1
    std::swap(loops[0], loops[1]);
  }
  CHECK_THROWS_AS(outer_boundary_loop(annulus.V, {}, Eigen::Vector2d::Zero()), ParameterError);
}
