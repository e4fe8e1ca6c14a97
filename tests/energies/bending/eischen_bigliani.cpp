#include <bendlab/energies/bending/eischen_bigliani.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include <catch2/catch.hpp>

#include <bendlab/energies/bending/eberhardt.hpp>
#include <bendlab/energies/model_check.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/topology.hpp>

#include "bending/fixtures.hpp"
#include "test_support.hpp"

using namespace bendlab;

namespace {
constexpr double kPi = std::numbers::pi;
EischenBiglianiBending::Params params() { return EischenBiglianiBending::Params::from(Material{}); }
Objective element(const Eigen::VectorXd& rest) {
  return test::single_element_objective<EischenBiglianiBending>(rest, params());
}
}  // namespace

TEST_CASE("EB00: derivatives pass the Taylor tests", "[energies][bending]") {
  std::mt19937 rng(1);
  const Objective straight = element(test::thread(0.0, 0.01, 0.014));
  SECTION("straight thread (phi = 0 exactly), and generic states") {
    test::require_derivatives_pass(straight, test::thread(0.0, 0.01, 0.014));
    for (int trial = 0; trial < 5; ++trial)
      test::require_derivatives_pass(straight, test::perturbed(test::thread(0.3, 0.01, 0.014), 2e-3, rng));
  }
  SECTION("strongly bent, phi = 2.5 and 3.0") {
    for (double phi : {2.5, 3.0}) test::require_derivatives_pass(straight, test::thread(phi, 0.01, 0.014));
  }
  SECTION("the grid term on the derivative-check sheet") {
    test::require_grid_term_derivatives("EB00");
  }
}

TEST_CASE("EB00: rigid-motion invariance, zero at rest", "[energies][bending]") {
  std::mt19937 rng(2);
  const Objective objective = element(test::thread(0.0));
  test::require_rigid_motion_invariance(objective, test::perturbed(test::thread(0.4), 2e-3, rng), rng);
  CHECK(objective.value(test::thread(0.0)) == 0.0);
}

TEST_CASE("EB00: U = EI/2 phi^2 / l, and EWS96's energy on square cells", "[energies][bending]") {
  // A bare triple assumes square cells (w = ℓ̄), so EI/ℓ̄ = D and U = ½ D φ², EWS96's energy.
  const double d = params().bending_stiffness;
  for (double phi : {0.01, 0.7, 2.9})
    for (double a1 : {0.01, 0.03}) {
      const Eigen::VectorXd rest = test::thread(0.0, 0.01, a1), x = test::thread(phi, 0.01, a1);
      const double u = element(rest).value(x);
      CHECK(u == Approx(0.5 * d * phi * phi).epsilon(1e-13));
      CHECK(u == Approx(test::single_element_objective<EberhardtBending>(rest, EberhardtBending::Params::from(Material{}))
                            .value(x))
                     .epsilon(1e-13));
    }
}

TEST_CASE("EB00: calibration on the quad grid, square and non-square cells", "[energies][bending]") {
  // Bent about a grid axis, φ = a/R at every interior node, EI = D·w with the strips tiling the width, ℓ̄ = a:
  // E = (D/(2R²))·(n − 1)/n exactly — also for 2 m × 1 m sheets of n × n non-square cells (unlike EWS96).
  for (int n : {4, 8, 16})
    for (double width : {1.0, 2.0}) {
      CHECK(test::grid_calibration("EB00", n, 0.0, width) == Approx((n - 1.0) / n).epsilon(1e-12));
      CHECK(test::grid_calibration("EB00", n, 0.5 * kPi, width) == Approx((n - 1.0) / n).epsilon(1e-12));
    }
  const double r32 = test::grid_calibration("EB00", 32, 0.25 * kPi), r64 = test::grid_calibration("EB00", 64, 0.25 * kPi);
  CHECK(2.0 * r64 - r32 == Approx(0.5).margin(2e-3));
}

TEST_CASE("EB00: a mesh without a quad grid is refused", "[energies][bending]") {
  const TriangleMesh sheet = make_equilateral_sheet(0.03, 0.03, 0.01);
  const MeshTopology topology = build_topology(sheet.F, sheet.num_vertices());
  CHECK_THROWS_WITH(find_model("EB00").make(ModelContext{sheet, topology, Material{}}),
                    "model EB00 needs a structured quad grid (a rectangle from make_rectangle); this mesh has none");
}
