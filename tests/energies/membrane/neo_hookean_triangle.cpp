#include <bendlab/energies/membrane/neo_hookean_triangle.hpp>
#include <bendlab/energies/membrane/stvk_triangle.hpp>

#include <cmath>
#include <limits>
#include <random>

#include <catch2/catch.hpp>

#include "membrane/fixtures.hpp"
#include "test_support.hpp"

using namespace bendlab;

namespace {
Material cloth() { return test::membrane_cloth(); }
Eigen::VectorXd rest_triangle() { return test::generic_rest_triangle(); }
Objective neo_hookean(const Eigen::VectorXd& rest) {
  return test::single_element_objective<NeoHookeanTriangle>(rest, NeoHookeanTriangle::Params::from(cloth()));
}
}  // namespace

TEST_CASE("neohookean: derivatives pass the Taylor tests", "[energies][membrane]") {
  const Eigen::VectorXd rest = rest_triangle();
  const Objective objective = neo_hookean(rest);
  std::mt19937 rng(1);
  SECTION("generic stretched and sheared states") {
    for (int trial = 0; trial < 5; ++trial) test::require_derivatives_pass(objective, test::perturbed(rest, 3e-3, rng));
  }
  SECTION("at rest (zero energy, zero gradient)") { test::require_derivatives_pass(objective, rest); }
  SECTION("reflected (inverted) triangle") {
    Eigen::VectorXd inverted = rest;
    inverted.segment<3>(6) = rest.segment<3>(0) - 0.5 * (rest.segment<3>(6) - rest.segment<3>(0));
    test::require_derivatives_pass(objective, inverted);
  }
  SECTION("strongly compressed to 1 % of the rest area") {
    Eigen::VectorXd squashed = rest;
    squashed.segment<3>(6) = rest.segment<3>(0) + 0.01 * (rest.segment<3>(6) - rest.segment<3>(0));
    test::require_derivatives_pass(objective, squashed);
  }
}

TEST_CASE("neohookean: rigid-motion invariance", "[energies][membrane]") {
  const Objective objective = neo_hookean(rest_triangle());
  std::mt19937 rng(2);
  test::require_rigid_motion_invariance(objective, test::perturbed(rest_triangle(), 3e-3, rng), rng);
}

TEST_CASE("neohookean: uniaxial and equibiaxial stretch match the continuum energy", "[energies][membrane]") {
  // Analytic: F = diag(s, 1) gives C = diag(s², 1), ln det C = 2 ln s, so W = hĀ[μ/2 (s² − 1 − 2 ln s) + λ/2 ln² s];
  // F = s·I gives W = hĀ[μ (s² − 1 − 2 ln s) + 2λ ln² s].
  const Material m = cloth();
  Eigen::VectorXd rest(9);
  rest << 0, 0, 0, 0.02, 0, 0, 0.005, 0.015, 0;
  const double area = 0.5 * 0.02 * 0.015;
  // Plane-stress λ = Eν/(1 − ν²), μ = E/(2(1 + ν)), written out from E and ν (the model's documented constants,
  // docs/design.md "Calibration and conventions"), not taken from Material::lame_lambda/lame_mu.
  const double E = m.youngs_modulus, nu = m.poisson_ratio;
  const double lambda = E * nu / (1.0 - nu * nu), mu = E / (2.0 * (1.0 + nu));
  const Objective objective = neo_hookean(rest);
  for (double s : {0.5, 0.9, 1.01, 1.2, 3.0}) {
    Eigen::VectorXd uniaxial = rest, biaxial = rest;
    for (int v = 0; v < 3; ++v) {
      uniaxial[3 * v] *= s;
      biaxial[3 * v] *= s;
      biaxial[3 * v + 1] *= s;
    }
    const double l = std::log(s);
    // Relative 1e-10: closed forms in double; s² − 1 − 2 ln s cancels to O((s−1)³)·… at s = 1.01, losing
    // ~4 of 16 digits.
    CHECK(objective.value(uniaxial) ==
          Approx(m.thickness * area * (0.5 * mu * (s * s - 1.0 - 2.0 * l) + 0.5 * lambda * l * l)).epsilon(1e-10));
    CHECK(objective.value(biaxial) ==
          Approx(m.thickness * area * (mu * (s * s - 1.0 - 2.0 * l) + 2.0 * lambda * l * l)).epsilon(1e-10));
  }
}

TEST_CASE("neohookean: the same small-strain membrane as stvk", "[energies][membrane]") {
  // Both laws linearise to hĀ[λ/2 (tr ε)² + μ tr ε²]; their energies differ at O(|ε|³) against O(|ε|²), so
  // the ratio tends to 1 linearly in the strain amplitude a: |W_nh/W_stvk − 1| ≤ c·a, and it must shrink ~10×
  // when a does.
  const Eigen::VectorXd rest = rest_triangle();
  const Objective nh = neo_hookean(rest);
  const Objective stvk =
      test::single_element_objective<StVKTriangle>(rest, StVKTriangle::Params::from(cloth()));
  std::mt19937 rng(3);
  const Eigen::VectorXd direction = test::perturbed(Eigen::VectorXd::Zero(9), 1.0, rng);
  double previous_deviation = 0.0;
  for (double a : {1e-5, 1e-6}) {
    const Eigen::VectorXd x = rest + a * direction;
    const double deviation = std::abs(nh.value(x) / stvk.value(x) - 1.0);
    if (previous_deviation > 0.0) CHECK(deviation < 0.2 * previous_deviation);
    previous_deviation = deviation;
  }
  CHECK(previous_deviation < 1e-3);
}

TEST_CASE("neohookean: a collapsed triangle costs +inf - a barrier, never NaN", "[energies][membrane]") {
  const Eigen::VectorXd rest = rest_triangle();
  const Objective objective = neo_hookean(rest);
  // All three vertices on the x axis: F's columns are then exact multiples of (1, 0, 0), so det C = |f1 × f2|²
  // is exactly 0 (a collapse computed from generic coordinates leaves a round-off area instead).
  Eigen::VectorXd collapsed(9);
  collapsed << 0, 0, 0, 0.01, 0, 0, 0.004, 0, 0;
  const double w = objective.value(collapsed);
  CHECK(std::isinf(w));
  CHECK(w > 0.0);
  // Its gradient does not exist: asking for it is an error naming the element, not a NaN handed on.
  Eigen::VectorXd g = Eigen::VectorXd::Zero(9);
  CHECK_THROWS_WITH(objective.gradient(collapsed, g), Catch::Matchers::Contains("element 0"));
  // The energy grows without bound as the area ratio J → 0 (−μ ln J): monotone along the approach.
  double previous = 0.0;
  for (double t : {0.1, 1e-3, 1e-6}) {
    Eigen::VectorXd x = collapsed;
    x[7] = t * 0.009;  // the apex lifted off the axis: area ratio ∝ t
    const double value = objective.value(x);
    CHECK(std::isfinite(value));
    CHECK(value > previous);
    previous = value;
  }
}
