// The reference of the cantilever problem: the heavy elastica by shooting (src/study/heavy_elastica.hpp).
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/study/heavy_elastica.hpp>

using namespace bendlab;

TEST_CASE("heavy elastica: small loads give the linear cantilever w = qL^4/(8EI)", "[study]") {
  // Linear theory (a cantilever strip under a uniform load: w_tip = qL⁴/(8D)) is w/L = α/8; the geometric nonlinearity
  // changes w/L by a relative O(α²): at α = 1e-4 that is ~1e-8 times a coefficient of order one, so 1e-6 leaves
  // a factor 100 of room while any error in the equation or the boundary conditions would show at O(1).
  const double alpha = 1e-4;
  const HeavyElastica e = solve_heavy_elastica(alpha);
  CHECK(std::abs(e.tip_deflection / (alpha / 8.0) - 1.0) < 1e-6);
  // θ'(0) = α/2 (root moment qL²/2) and tip slope θ(1) = α/6 (qL³/(6EI)) in linear theory, same order.
  CHECK(std::abs(e.root_curvature / (alpha / 2.0) - 1.0) < 1e-6);
  CHECK(std::abs(e.tip_angle / (alpha / 6.0) - 1.0) < 1e-6);
}

TEST_CASE("heavy elastica: the root moment equals the moment of the weight about the clamp", "[study]") {
  // θ'(0)·L = α ∫₀¹ x/L dt is the undifferentiated moment balance; the solver integrates the differentiated
  // equation, so this checks it independently. Both sides come from the same RK4 run, converged to 1e-12 in
  // w: 1e-9 is round-off and discretisation with a wide margin.
  for (double alpha : {1.0, 5.0, 12.0}) {
    const HeavyElastica e = solve_heavy_elastica(alpha);
    CHECK(std::abs(e.root_curvature - alpha * e.mean_abscissa) < 1e-9 * e.root_curvature);
    // Inextensible: the tip lies inside the unit circle about the clamp, below the linear prediction, and the
    // strip does not pass the vertical.
    CHECK(std::hypot(e.tip_abscissa, e.tip_deflection) < 1.0);
    CHECK(e.tip_deflection < alpha / 8.0);
    CHECK(e.tip_angle < std::numbers::pi / 2);
    CHECK(e.error_estimate <= 1e-12 * e.tip_deflection);
  }
}

TEST_CASE("heavy elastica: the deflection grows with the load", "[study]") {
  double previous = 0.0;
  for (double alpha : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0}) {
    const double w = solve_heavy_elastica(alpha).tip_deflection;
    CHECK(w > previous);
    previous = w;
  }
}

TEST_CASE("heavy elastica: bad arguments are refused with a message", "[study]") {
  CHECK_THROWS_AS(solve_heavy_elastica(0.0), ParameterError);
  CHECK_THROWS_AS(solve_heavy_elastica(25.0), ParameterError);
  CHECK_THROWS_AS(solve_heavy_elastica(NAN), ParameterError);
  CHECK_THROWS_AS(solve_heavy_elastica(1.0, 0.0), ParameterError);
}
