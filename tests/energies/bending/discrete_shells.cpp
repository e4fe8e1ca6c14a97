#include <bendlab/energies/bending/discrete_shells.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include <catch2/catch.hpp>

#include <bendlab/energies/calibration.hpp>
#include <bendlab/energies/registry.hpp>

#include "bending/fixtures.hpp"
#include "test_support.hpp"

using namespace bendlab;
using test::hinge;

namespace {

constexpr double kPi = std::numbers::pi;

DiscreteShells::Params params() { return DiscreteShells::Params::from(Material{}); }

}  // namespace

TEST_CASE("GH+03: derivatives pass the Taylor tests", "[energies][bending]") {
  std::mt19937 rng(1);
  SECTION("generic: curved rest, random deformed states") {
    const Eigen::VectorXd rest = test::perturbed(hinge(0.4), 1e-3, rng);
    const Objective objective = test::single_element_objective<DiscreteShells>(rest, params());
    for (int trial = 0; trial < 5; ++trial)
      test::require_derivatives_pass(objective, test::perturbed(rest, 3e-3, rng));
  }
  SECTION("flat hinge, theta = 0 exactly (flat rest, and curved rest)") {
    for (double rest_angle : {0.0, 0.5}) {
      const Objective objective = test::single_element_objective<DiscreteShells>(hinge(rest_angle), params());
      test::require_derivatives_pass(objective, hinge(0.0));
    }
  }
  SECTION("strongly folded hinge, |theta| near pi") {
    // Steps stay below the distance to the full fold (θ = π − 0.05): the wrapped (θ − θ̄)² has its kink there.
    // Near a full fold of a flat-rest hinge the energy is ~π² times its curvature scale and the steps start at
    // 0.01, so the round-off floor leaves ~2.25 decades for the h³ energy remainder (measured slope 2.998);
    // the Hessian is then covered over 5 decades by the gradient remainder rg, which keeps its 4-decade bound.
    DerivativeCheckOptions options;
    options.h_max = 0.01;
    options.min_decades_third_order = 2.0;
    for (double angle : {kPi - 0.05, -(kPi - 0.05)}) {
      const Objective objective = test::single_element_objective<DiscreteShells>(hinge(0.0), params());
      test::require_derivatives_pass(objective, hinge(angle), options);
      // Rest angle near π too: the difference stays small and smooth across the atan2 branch.
      const Objective near_pi = test::single_element_objective<DiscreteShells>(hinge(kPi - 0.02), params());
      test::require_derivatives_pass(near_pi, hinge(-(kPi - 0.02)), options);
    }
  }
}

TEST_CASE("GH+03: rigid-motion invariance", "[energies][bending]") {
  std::mt19937 rng(2);
  const Objective objective = test::single_element_objective<DiscreteShells>(hinge(0.3), params());
  test::require_rigid_motion_invariance(objective, test::perturbed(hinge(0.3), 3e-3, rng), rng);
  CHECK(objective.value(hinge(0.3)) == 0.0);
}

TEST_CASE("GH+03: one folded hinge has the closed-form energy", "[energies][bending]") {
  // E = k_B · 3|ē|²/(Ā0 + Ā1) · θ² with |ē| = ℓ, Ā0 = ½ℓ·0.9ℓ, Ā1 = ½ℓ·1.1ℓ (rest heights 0.9ℓ, 1.1ℓ).
  const double l = 0.01, kb = params().k_bend;
  const Objective objective = test::single_element_objective<DiscreteShells>(hinge(0.0), params());
  for (double alpha : {0.1, -0.7, 2.5}) {
    const double expected = kb * 3.0 * l * l / (0.5 * l * 0.9 * l + 0.5 * l * 1.1 * l) * alpha * alpha;
    CHECK(objective.value(hinge(alpha)) == Approx(expected).epsilon(1e-12));
  }
  // The fold through the atan2 branch does not flip the energy: θ = ±(π − δ) cost the same.
  CHECK(objective.value(hinge(kPi - 1e-3)) == Approx(objective.value(hinge(-(kPi - 1e-3)))).epsilon(1e-12));
}

TEST_CASE("GH+03: cylinder calibration converges to the Kirchhoff energy", "[energies][bending]") {
  // k_B = D/6 is exact on the equilateral lattice (docs/design.md, "Lattice identities"); the extrapolated ratio is
  // within 2e-3 of 1 (measured ≤ 3e-4: the O(ℓ²) geometric error), the observed order is 1 (the boundary strip).
  test::require_equilateral_calibration("GH+03", 2e-3);
}

TEST_CASE("GH+03: regular mesh rolled along x has ratio (n-1)/n exactly", "[energies][bending]") {
  // Analytic: on the regular (one-diagonal) n×n grid rolled about an axis parallel to y, only the n(n−1)
  // interior edges parallel to y bend, each by exactly θ = a/R (a = 1/n), with weight 3|ē|²/(Ā0+Ā1) = 3; every
  // cell stays planar. E = (D/6)·3·(a/R)²·n(n−1) = (D/(2R²))·(n−1)/n on the unit area.
  for (int n : {4, 8, 16}) {
    const CylinderCalibration c =
        cylinder_calibration(find_model("GH+03"), calibration_sheet("regular", n), Material{}, 0.5, 0.0);
    CHECK(c.ratio == Approx((n - 1.0) / n).epsilon(1e-10));
  }
}
