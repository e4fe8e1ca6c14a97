#include <bendlab/energies/membrane/stvk_triangle.hpp>

#include <random>

#include <catch2/catch.hpp>

#include "membrane/fixtures.hpp"
#include "test_support.hpp"

using namespace bendlab;

namespace {
Material cloth() { return test::membrane_cloth(); }
Eigen::VectorXd rest_triangle() { return test::generic_rest_triangle(); }
}  // namespace

TEST_CASE("stvk: derivatives pass the Taylor tests", "[energies][membrane]") {
  const auto params = StVKTriangle::Params::from(cloth());
  const Eigen::VectorXd rest = rest_triangle();
  const Objective objective = test::single_element_objective<StVKTriangle>(rest, params);
  std::mt19937 rng(1);
  SECTION("generic stretched and sheared states") {
    for (int trial = 0; trial < 5; ++trial) test::require_derivatives_pass(objective, test::perturbed(rest, 3e-3, rng));
  }
  SECTION("at rest (zero energy, zero gradient)") { test::require_derivatives_pass(objective, rest); }
  SECTION("inverted triangle") {
    Eigen::VectorXd inverted = rest;
    inverted.segment<3>(6) = rest.segment<3>(0) - 0.5 * (rest.segment<3>(6) - rest.segment<3>(0));
    test::require_derivatives_pass(objective, inverted);
  }
}

TEST_CASE("stvk: rigid-motion invariance", "[energies][membrane]") {
  const Objective objective =
      test::single_element_objective<StVKTriangle>(rest_triangle(), StVKTriangle::Params::from(cloth()));
  std::mt19937 rng(2);
  test::require_rigid_motion_invariance(objective, test::perturbed(rest_triangle(), 3e-3, rng), rng);
  // At rest G is zero up to the round-off of F = Ds·Dm⁻¹ (≈ 1e-15 relative), so W ≤ hĀμ·(1e-14)².
  const auto p = StVKTriangle::Params::from(cloth());
  CHECK(objective.value(rest_triangle()) <= p.thickness * 1e-4 * p.mu * 1e-28);
}

TEST_CASE("stvk: uniaxial and equibiaxial stretch match the continuum energy", "[energies][membrane]") {
  // Analytic: stretching the rest triangle by s along one in-plane direction gives G = diag((s²−1)/2, 0), so
  // W = h·Ā·(λ/2 + μ)·((s²−1)/2)²; equibiaxial stretch gives G = ((s²−1)/2) I and W = h·Ā·(2λ + 2μ)·((s²−1)/2)².
  // λ and μ are written out here from E and ν — the plane-stress constants the model is documented to use
  // (docs/design.md, "Calibration and conventions"; Material::lame_lambda/lame_mu, material.hpp) — not taken from
  // the code under test, so a model with the 3-D λ = Eν/((1 + ν)(1 − 2ν)) (1.75× larger at ν = 0.3) would fail.
  const Material m = cloth();
  const double E = m.youngs_modulus, nu = m.poisson_ratio;
  const double lambda = E * nu / (1.0 - nu * nu), mu = E / (2.0 * (1.0 + nu));
  REQUIRE(lambda == Approx(659340.65934065934).epsilon(1e-15));  // E = 2 MPa, ν = 0.3: 6e5/0.91
  REQUIRE(mu == Approx(769230.76923076923).epsilon(1e-15));      // 2e6/2.6
  const auto params = StVKTriangle::Params::from(m);
  Eigen::VectorXd rest(9);
  rest << 0, 0, 0, 0.02, 0, 0, 0.005, 0.015, 0;
  const double area = 0.5 * 0.02 * 0.015;
  const Objective objective = test::single_element_objective<StVKTriangle>(rest, params);
  for (double s : {0.9, 1.01, 1.2}) {
    const double g = 0.5 * (s * s - 1.0);
    Eigen::VectorXd uniaxial = rest, biaxial = rest;
    for (int v = 0; v < 3; ++v) {
      uniaxial[3 * v] *= s;
      biaxial[3 * v] *= s;
      biaxial[3 * v + 1] *= s;
    }
    // Relative 1e-12: both sides are short closed-form expressions in double.
    CHECK(objective.value(uniaxial) ==
          Approx(m.thickness * area * (0.5 * lambda + mu) * g * g).epsilon(1e-12));
    CHECK(objective.value(biaxial) ==
          Approx(m.thickness * area * (2.0 * lambda + 2.0 * mu) * g * g).epsilon(1e-12));
  }
}

TEST_CASE("stvk: a degenerate rest triangle is rejected with its index", "[energies][membrane]") {
  Eigen::VectorXd rest(9);
  rest << 0, 0, 0, 1, 0, 0, 2, 0, 0;  // collinear
  using Catch::Matchers::Contains;
  REQUIRE_THROWS_WITH(test::single_element_objective<StVKTriangle>(rest, StVKTriangle::Params::from(cloth())),
                      Contains("element 0") && Contains("degenerate"));
}
