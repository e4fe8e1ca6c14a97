// The sphere-cap geometry problem's map (src/study/sphere_cap_problem.hpp).
#include <cmath>

#include <catch2/catch.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/calibration.hpp>
#include <bendlab/mesh/face_areas.hpp>
#include <bendlab/study/sphere_cap_problem.hpp>

using namespace bendlab;

TEST_CASE("map onto sphere: every vertex on the sphere, total area preserved", "[study]") {
  const double radius = 1.0;  // a strongly curved cap, so that a non-equal-area map would show
  for (const std::string pattern : {"regular", "criss-cross", "equilateral"}) {
    const TriangleMesh flat = calibration_sheet(pattern, 64);
    const TriangleMesh cap{map_onto_sphere(flat.V, radius), flat.F};
    const Eigen::RowVector3d centre = flat.V.colwise().mean() + Eigen::RowVector3d(0, 0, radius);
    for (int v = 0; v < cap.num_vertices(); ++v) REQUIRE(std::abs((cap.V.row(v) - centre).norm() - radius) < 1e-12);
    // The chordal triangles fall short of the spherical area by a relative O((h/R)²) ≈ 2.4e-4 at h = 1/64
    // (the exact spherical area equals the rest area for an equal-area map): 1e-3 holds that, while a map
    // that is not equal-area fails — the vertical projection's area element 1/cos φ, sin φ = ρ/R, exceeds 1.15
    // wherever ρ > R/2, i.e. on most of this sheet.
    const double ratio = face_areas(cap).sum() / face_areas(flat).sum();
    CHECK(std::abs(ratio - 1.0) < 1e-3);
  }
}

TEST_CASE("map onto sphere: points farther than the diameter are refused", "[study]") {
  const TriangleMesh flat = calibration_sheet("regular", 4);
  CHECK_THROWS_AS(map_onto_sphere(flat.V, 0.3), ParameterError);  // corners at 0.71 m > 2R = 0.6 m
  CHECK_THROWS_AS(map_onto_sphere(flat.V, -1.0), ParameterError);
}
