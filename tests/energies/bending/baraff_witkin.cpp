#include <bendlab/energies/bending/baraff_witkin.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include <catch2/catch.hpp>

#include "bending/fixtures.hpp"
#include "test_support.hpp"

using namespace bendlab;

namespace {
constexpr double kPi = std::numbers::pi;
BaraffWitkinBending::Params params() { return BaraffWitkinBending::Params::from(Material{}); }
Objective element(const Eigen::VectorXd& rest) {
  return test::single_element_objective<BaraffWitkinBending>(rest, params());
}
}  // namespace

TEST_CASE("BW98: derivatives pass the Taylor tests", "[energies][bending]") {
  std::mt19937 rng(1);
  SECTION("generic: curved rest, random deformed states") {
    const Eigen::VectorXd rest = test::perturbed(test::hinge(0.4), 1e-3, rng);
    for (int trial = 0; trial < 5; ++trial)
      test::require_derivatives_pass(element(rest), test::perturbed(rest, 3e-3, rng));
  }
  SECTION("flat hinge, theta = 0 exactly (flat and curved rest)") {
    for (double rest_angle : {0.0, 0.5}) test::require_derivatives_pass(element(test::hinge(rest_angle)), test::hinge(0.0));
  }
  SECTION("strongly folded, |theta| = pi - 0.05, and across the branch") {
    // As GH+03: steps below the distance to the kink of the wrapped (θ − θ̄)² at a full fold; the h³ energy
    // remainder then has ~2.25 decades above round-off, the gradient-based Hessian remainder keeps 4.
    DerivativeCheckOptions options;
    options.h_max = 0.01;
    options.min_decades_third_order = 2.0;
    for (double angle : {kPi - 0.05, -(kPi - 0.05)}) {
      test::require_derivatives_pass(element(test::hinge(0.0)), test::hinge(angle), options);
      test::require_derivatives_pass(element(test::hinge(kPi - 0.02)), test::hinge(-(kPi - 0.02)), options);
    }
  }
}

TEST_CASE("BW98: rigid-motion invariance, zero at rest", "[energies][bending]") {
  std::mt19937 rng(2);
  const Objective objective = element(test::hinge(0.3));
  test::require_rigid_motion_invariance(objective, test::perturbed(test::hinge(0.3), 3e-3, rng), rng);
  CHECK(objective.value(test::hinge(0.3)) == 0.0);
}

TEST_CASE("BW98: one folded hinge has E = k/2 theta^2, independent of its size", "[energies][bending]") {
  const double k = params().k;
  CHECK(k == Approx(2.0 * Material{}.bending_stiffness() / std::sqrt(3.0)).epsilon(1e-15));
  for (double l : {0.01, 1.0})
    for (double alpha : {0.1, -0.7, 2.5})
      CHECK(element(test::hinge(0.0, l)).value(test::hinge(alpha, l)) == Approx(0.5 * k * alpha * alpha).epsilon(1e-12));
}

TEST_CASE("BW98: cylinder calibration converges on the equilateral lattice", "[energies][bending]") {
  // k = 2D/√3 from Σθ² per unit area = (√3/2)/R² on (E) (docs/design.md, "Lattice identities"); measured extrapolations
  // within 3e-4 of 1, the O(ℓ²) geometric error of the rolled lattice.
  test::require_equilateral_calibration("BW98", 2e-3);
}

TEST_CASE("BW98: regular grid rolled along x has ratio (2/sqrt 3)(n-1)/n exactly", "[energies][bending]") {
  // Analytic: only the n(n−1) interior edges parallel to the axis bend, each by θ = a/R (a = 1/n), so
  // E = (k/2)(a/R)² n(n−1) = (D/(2R²))·(2/√3)(n−1)/n: on right-triangle meshes bent about a grid axis k = D would
  // calibrate (confirmed), the equilateral constant is 2/√3 ≈ 1.155 too stiff there.
  for (int n : {4, 8, 16}) {
    const CylinderCalibration c =
        cylinder_calibration(find_model("BW98"), calibration_sheet("regular", n), Material{}, 0.5, 0.0);
    CHECK(c.ratio == Approx(2.0 / std::sqrt(3.0) * (n - 1.0) / n).epsilon(1e-10));
  }
}
