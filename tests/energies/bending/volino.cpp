#include <bendlab/energies/bending/volino.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include <catch2/catch.hpp>

#include "bending/fixtures.hpp"
#include "test_support.hpp"

using namespace bendlab;

namespace {
constexpr double kPi = std::numbers::pi;
VolinoBending::Params params() { return VolinoBending::Params::from(Material{}); }
Objective element(const Eigen::VectorXd& rest) { return test::single_element_objective<VolinoBending>(rest, params()); }
// The fixture hinge: d = c·min(h̄0, h̄1) = (1/3)·0.9ℓ, Āe = (0.45 + 0.55)ℓ²/3.
constexpr double kL = 0.01;
constexpr double kD = 0.9 * kL / 3.0;
constexpr double kArea = kL * kL / 3.0;
}  // namespace

TEST_CASE("VCMT95: derivatives pass the Taylor tests", "[energies][bending]") {
  std::mt19937 rng(1);
  SECTION("generic: curved rest, random deformed states") {
    const Eigen::VectorXd rest = test::perturbed(test::hinge(0.4), 1e-3, rng);
    for (int trial = 0; trial < 5; ++trial)
      test::require_derivatives_pass(element(rest), test::perturbed(rest, 3e-3, rng));
  }
  SECTION("flat hinge, theta = 0 exactly (flat and curved rest)") {
    for (double rest_angle : {0.0, 0.5}) test::require_derivatives_pass(element(test::hinge(rest_angle)), test::hinge(0.0));
  }
  SECTION("at the cap and strongly folded") {
    // κ = κ_max where tan(θ/2) = κ_max d = 6, θ ≈ 2.82: the tanh transition. At θ = π − 0.05, κ ≈ 4.5 κ_max, deep
    // in the saturated cap, where the energy is nearly flat; steps of 0.01 stay off the fold at π (where
    // tan(θ/2) is infinite). The energy is large there compared with its curvature, so the h³ remainder meets
    // round-off early, as for GH+03 near π: 2 decades for it, 4 for the gradient-based Hessian remainder.
    DerivativeCheckOptions options;
    options.h_max = 0.01;
    options.min_decades_third_order = 2.0;
    for (double angle : {2.0 * std::atan(6.0), kPi - 0.05, -(kPi - 0.05)})
      test::require_derivatives_pass(element(test::hinge(0.0)), test::hinge(angle), options);
  }
}

TEST_CASE("VCMT95: rigid-motion invariance, zero at rest", "[energies][bending]") {
  std::mt19937 rng(2);
  const Objective objective = element(test::hinge(0.3));
  test::require_rigid_motion_invariance(objective, test::perturbed(test::hinge(0.3), 3e-3, rng), rng);
  CHECK(objective.value(test::hinge(0.3)) == 0.0);
}

TEST_CASE("VCMT95: one folded hinge has the closed-form circle-curvature energy", "[energies][bending]") {
  const VolinoBending::Params p = params();
  CHECK(p.k_v == Approx(12.0 / 9.0 * Material{}.bending_stiffness()).epsilon(1e-15));  // kv = 12c²D, c = 1/3
  CHECK(p.max_curvature == Approx(1.0 / Material{}.thickness).epsilon(1e-15));
  const Objective objective = element(test::hinge(0.0));
  for (double alpha : {0.1, -0.7, 2.5}) {
    // Circle tangent to both faces at distance d from the edge: κ = tan(|θ|/2)/d, then the tanh cap.
    const double kappa = std::tan(std::abs(alpha) / 2.0) / kD;
    const double capped = p.max_curvature * std::tanh(kappa / p.max_curvature);
    CHECK(objective.value(test::hinge(alpha)) == Approx(0.5 * p.k_v * kArea * capped * capped).epsilon(1e-12));
    // Even in θ for a flat rest state, as the paper's |θ| form.
    CHECK(objective.value(test::hinge(-alpha)) == Approx(objective.value(test::hinge(alpha))).epsilon(1e-12));
  }
  // Below the cap the energy is the uncapped ½kv Āe κ² to relative (κ/κ_max)²·(2/3): at θ = 0.1, 3e-4.
  const double kappa = std::tan(0.05) / kD;
  CHECK(objective.value(test::hinge(0.1)) ==
        Approx(0.5 * p.k_v * kArea * kappa * kappa).epsilon(1.01 * 2.0 / 3.0 * std::pow(kappa / p.max_curvature, 2)));
}

TEST_CASE("VCMT95: the cap bounds the energy as the hinge folds flat", "[energies][bending]") {
  const VolinoBending::Params p = params();
  const double bound = 0.5 * p.k_v * kArea * p.max_curvature * p.max_curvature;
  const Objective objective = element(test::hinge(0.0));
  for (double gap : {1e-2, 1e-4, 1e-7}) {
    const double e = objective.value(test::hinge(kPi - gap));
    CHECK(e <= bound * (1.0 + 1e-14));  // tanh rounds to 1 here: equality up to round-off
    CHECK(e >= 0.99 * bound);  // tan(θ/2)/d ≥ 4.5 κ_max here: tanh ≥ 0.9997
  }
}

TEST_CASE("VCMT95: cylinder calibration converges on the equilateral lattice", "[energies][bending]") {
  // kv = 12c²D reproduces the lattice weight D/√3 (derived in volino.hpp); the cap
  // changes the energy by (2/3)(κ/κ_max)² ≈ 7e-7 at R = 0.5 m. Measured extrapolations within 3e-4 of 1.
  test::require_equilateral_calibration("VCMT95", 2e-3);
}
