#include <bendlab/energies/bending/eberhardt.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include <catch2/catch.hpp>

#include <bendlab/energies/model_check.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/topology.hpp>

#include "bending/fixtures.hpp"
#include "test_support.hpp"

using namespace bendlab;

namespace {
constexpr double kPi = std::numbers::pi;
EberhardtBending::Params params() { return EberhardtBending::Params::from(Material{}); }
Objective element(const Eigen::VectorXd& rest) {
  return test::single_element_objective<EberhardtBending>(rest, params());
}
}  // namespace

TEST_CASE("turning_angle_squared equals atan2(|a x b|, a.b)^2 on both sides of its series switch",
          "[energies][bending][common]") {
  // The series branch (s = tan²(φ/2) < 1e-3, φ < 0.063) is truncated at relative error < s⁶/13 ≈ 1e-19, and the
  // atan branch is exact: both must agree with the reference angle to a few ε: 1e-14 relative.
  for (double phi : {1e-9, 1e-4, 0.03, 0.0632, 0.0633, 0.1, 1.0, 2.0, 3.1}) {
    const Eigen::VectorXd x = test::thread(phi, 0.01, 0.017);
    const Vec3<double> a = x.segment<3>(3) - x.segment<3>(0), b = x.segment<3>(6) - x.segment<3>(3);
    const double reference = std::atan2(a.cross(b).norm(), a.dot(b));
    CHECK(turning_angle_squared<double>(a, b) == Approx(reference * reference).epsilon(1e-14));
  }
  const Vec3<double> a(1.0, 0.0, 0.0);
  CHECK(turning_angle_squared<double>(a, a) == 0.0);
}

TEST_CASE("EWS96: derivatives pass the Taylor tests", "[energies][bending]") {
  std::mt19937 rng(1);
  const Objective straight = element(test::thread(0.0));
  SECTION("straight thread (phi = 0 exactly), and generic states") {
    test::require_derivatives_pass(straight, test::thread(0.0));
    for (int trial = 0; trial < 5; ++trial)
      test::require_derivatives_pass(straight, test::perturbed(test::thread(0.3, 0.01, 0.013), 2e-3, rng));
  }
  SECTION("strongly bent, phi = 2.5 and 3.0; near the series switch, phi = 0.063") {
    for (double phi : {2.5, 3.0, 0.063}) test::require_derivatives_pass(straight, test::thread(phi));
  }
  SECTION("rest-curved thread, away from straight") {
    const Objective curved = element(test::thread(0.5, 0.01, 0.012));
    for (int trial = 0; trial < 3; ++trial)
      test::require_derivatives_pass(curved, test::perturbed(test::thread(0.8, 0.01, 0.012), 1e-3, rng));
  }
  SECTION("the grid term on the derivative-check sheet") {
    test::require_grid_term_derivatives("EWS96");
  }
}

TEST_CASE("EWS96: rigid-motion invariance, zero at rest", "[energies][bending]") {
  std::mt19937 rng(2);
  const Objective objective = element(test::thread(0.0));
  test::require_rigid_motion_invariance(objective, test::perturbed(test::thread(0.4), 2e-3, rng), rng);
  CHECK(objective.value(test::thread(0.0)) == 0.0);
}

TEST_CASE("EWS96: U = c/2 phi^2, whatever the spacing", "[energies][bending]") {
  const double c = params().c;
  CHECK(c == Approx(Material{}.bending_stiffness()).epsilon(1e-15));
  for (double phi : {0.01, 0.7, 2.9})
    for (double a1 : {0.01, 0.03})
      CHECK(element(test::thread(0.0, 0.01, a1)).value(test::thread(phi, 0.01, a1)) ==
            Approx(0.5 * c * phi * phi).epsilon(1e-13));
  // Rest-curved: the unsigned deviation (φ − φ̄)², including through straight, where it is φ̄² (the kink).
  const Objective curved = element(test::thread(0.5));
  CHECK(curved.value(test::thread(0.8)) == Approx(0.5 * c * 0.09).epsilon(1e-13));
  CHECK(curved.value(test::thread(0.0)) == Approx(0.5 * c * 0.25).epsilon(1e-13));
  CHECK(curved.value(test::thread(-0.5)) == Approx(0.0).margin(1e-15 * c));  // the sign of φ is not seen
}

TEST_CASE("EWS96: calibration on the quad grid", "[energies][bending]") {
  // Bent about a grid axis, each of the n+1 threads across the bend turns by φ = a/R exactly at its n−1 interior
  // nodes, and c = D does not weight the boundary threads' half strips: E = (D/2)(a/R)²(n+1)(n−1), i.e. the ratio
  // is (n² − 1)/n² exactly. Non-square cells (2 m × 1 m, n × n) are miscalibrated by the aspect ratio: threads
  // along x turn by φ = 2a/R over cells of area 2a², so the ratio is 2(n² − 1)/n² (the weakness EB00 fixes).
  for (int n : {4, 8, 16}) {
    CHECK(test::grid_calibration("EWS96", n, 0.0) == Approx((n * n - 1.0) / (n * n)).epsilon(1e-12));
    CHECK(test::grid_calibration("EWS96", n, 0.5 * kPi) == Approx((n * n - 1.0) / (n * n)).epsilon(1e-12));
    CHECK(test::grid_calibration("EWS96", n, 0.0, 2.0) == Approx(2.0 * (n * n - 1.0) / (n * n)).epsilon(1e-12));
  }
  // At 45°: cos⁴ + sin⁴ = ½ (docs/design.md, "Lattice identities").
  const double r32 = test::grid_calibration("EWS96", 32, 0.25 * kPi), r64 = test::grid_calibration("EWS96", 64, 0.25 * kPi);
  CHECK(2.0 * r64 - r32 == Approx(0.5).margin(2e-3));
}

TEST_CASE("EWS96: a mesh without a quad grid is refused", "[energies][bending]") {
  const TriangleMesh sheet = make_equilateral_sheet(0.03, 0.03, 0.01);
  const MeshTopology topology = build_topology(sheet.F, sheet.num_vertices());
  CHECK_THROWS_WITH(find_model("EWS96").make(ModelContext{sheet, topology, Material{}}),
                    "model EWS96 needs a structured quad grid (a rectangle from make_rectangle); this mesh has none");
}
