#include <bendlab/energies/bending/breen.hpp>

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
BreenBending::Params params() { return BreenBending::Params::from(Material{}); }
Objective element(const Eigen::VectorXd& rest) { return test::single_element_objective<BreenBending>(rest, params()); }
}  // namespace

TEST_CASE("BHW94: derivatives pass the Taylor tests", "[energies][bending]") {
  std::mt19937 rng(1);
  const Objective straight = element(test::thread(0.0));
  SECTION("straight thread (phi = 0 exactly), and generic states") {
    test::require_derivatives_pass(straight, test::thread(0.0));
    for (int trial = 0; trial < 5; ++trial)
      test::require_derivatives_pass(straight, test::perturbed(test::thread(0.3, 0.01, 0.013), 2e-3, rng));
  }
  SECTION("strongly bent: phi = 2.5 (kappa large, not yet folded back)") {
    test::require_derivatives_pass(straight, test::thread(2.5));
  }
  SECTION("rest-curved thread, away from straight") {
    const Objective curved = element(test::thread(0.5, 0.01, 0.012));
    for (int trial = 0; trial < 3; ++trial)
      test::require_derivatives_pass(curved, test::perturbed(test::thread(0.8, 0.01, 0.012), 1e-3, rng));
  }
  SECTION("the grid term on the derivative-check sheet (what `bendlab check-derivatives` runs)") {
    test::require_grid_term_derivatives("BHW94");
  }
}

TEST_CASE("BHW94: rigid-motion invariance, zero at rest", "[energies][bending]") {
  std::mt19937 rng(2);
  const Objective objective = element(test::thread(0.0));
  test::require_rigid_motion_invariance(objective, test::perturbed(test::thread(0.4), 2e-3, rng), rng);
  CHECK(objective.value(test::thread(0.0)) == 0.0);
}

TEST_CASE("BHW94: three nodes on a circle have kappa = 1/R exactly", "[energies][bending]") {
  // Menger curvature: the circle through the three nodes, for any spacing. Nodes at angles −α0, 0, α1 on a circle
  // of radius R: U = ½ D ℓ̄ w / R² with ℓ̄ = w = ½(|ā| + |b̄|) (a bare triple assumes square cells).
  const double r = 0.05, d = params().bending_stiffness;
  for (auto [a0, a1] : {std::pair{0.2, 0.2}, std::pair{0.1, 0.35}}) {
    Eigen::VectorXd x(9);
    x << r * std::sin(-a0), 0, r * (1 - std::cos(a0)), 0, 0, 0, r * std::sin(a1), 0, r * (1 - std::cos(a1));
    Eigen::VectorXd rest(9);
    rest << -2 * r * std::sin(a0 / 2), 0, 0, 0, 0, 0, 2 * r * std::sin(a1 / 2), 0, 0;  // same chords, straight
    const double l = r * (std::sin(a0 / 2) + std::sin(a1 / 2));
    CHECK(element(rest).value(x) == Approx(0.5 * d * l * l / (r * r)).epsilon(1e-12));
  }
}

TEST_CASE("BHW94: calibration on the quad grid", "[energies][bending]") {
  // Bent about a grid axis, every interior node of the n threads across the bend has κ = 1/R exactly (the rolled
  // nodes lie on the circle) and the strips tile the sheet's width, while the two end nodes of each thread carry
  // no triple: E = (D/(2R²))·(n − 1)/n exactly — also on a 2 m × 1 m sheet of non-square cells, which the strip
  // widths handle. At 45° both thread families are helices of curvature cos²45°/R: the ratio tends to
  // cos⁴ + sin⁴ = ½ (../shared/MODELS.md §1), at first order in 1/n as the boundary term.
  for (int n : {4, 8, 16}) {
    CHECK(test::grid_calibration("BHW94", n, 0.0) == Approx((n - 1.0) / n).epsilon(1e-12));
    CHECK(test::grid_calibration("BHW94", n, 0.5 * kPi) == Approx((n - 1.0) / n).epsilon(1e-12));
    CHECK(test::grid_calibration("BHW94", n, 0.0, 2.0) == Approx((n - 1.0) / n).epsilon(1e-12));
  }
  const double r32 = test::grid_calibration("BHW94", 32, 0.25 * kPi), r64 = test::grid_calibration("BHW94", 64, 0.25 * kPi);
  CHECK(2.0 * r64 - r32 == Approx(0.5).margin(2e-3));
}

TEST_CASE("BHW94: a mesh without a quad grid is refused", "[energies][bending]") {
  const TriangleMesh sheet = make_equilateral_sheet(0.03, 0.03, 0.01);
  const MeshTopology topology = build_topology(sheet.F, sheet.num_vertices());
  CHECK_THROWS_WITH(find_model("BHW94").make(ModelContext{sheet, topology, Material{}}),
                    "model BHW94 needs a structured quad grid (a rectangle from make_rectangle); this mesh has none");
}
