// The constants every model derives from the Material (src/energies/core/material.hpp), against numbers worked
// out by hand from the defaults E = 2 MPa, ν = 0.3, h = 0.5 mm — not against the formulas in the header.
#include <bendlab/energies/core/material.hpp>

#include <catch2/catch.hpp>

#include <bendlab/common/error.hpp>

using namespace bendlab;
using Catch::Matchers::Contains;

TEST_CASE("Material: D and the plane-stress Lame constants of the defaults", "[energies][material]") {
  const Material m;
  REQUIRE(m.youngs_modulus == 2.0e6);
  REQUIRE(m.poisson_ratio == 0.3);
  REQUIRE(m.thickness == 5.0e-4);
  // By hand: E h³ = 2e6 · 1.25e-10 = 2.5e-4 N·m, 12(1 − ν²) = 10.92, D = 2.5e-4/10.92 = 2.2893772893772894e-5 N·m.
  // λ = Eν/(1 − ν²) = 6e5/0.91 = 659 340.659 340 659 Pa (plane stress; the 3-D λ would be 1 153 846 Pa);
  // μ = E/(2(1 + ν)) = 2e6/2.6 = 769 230.769 230 769 Pa. Relative 4e-16 (2 ulp): each is a few correctly rounded
  // operations away from the exact quotient.
  CHECK(m.bending_stiffness() == Approx(2.2893772893772894e-5).epsilon(4e-16));
  CHECK(m.lame_lambda() == Approx(659340.65934065934).epsilon(4e-16));
  CHECK(m.lame_mu() == Approx(769230.76923076923).epsilon(4e-16));
  Material given = m;
  given.bending_stiffness_override = 5.8e-6;  // a measured fabric B replaces D, and only D
  CHECK(given.bending_stiffness() == 5.8e-6);
  CHECK(given.lame_mu() == m.lame_mu());
}

TEST_CASE("Material: validate names the field outside its range", "[energies][material]") {
  Material m;
  m.poisson_ratio = 0.5;  // incompressible: λ = Eν/(1 − ν²) stays finite, but the range is open at 0.5
  REQUIRE_THROWS_AS(m.validate(), ParameterError);
  REQUIRE_THROWS_WITH(m.validate(), Contains("material.poisson_ratio") && Contains("(-1, 0.5)"));
  m = Material{};
  m.thickness = 0.0;
  REQUIRE_THROWS_WITH(m.validate(), Contains("material.thickness") && Contains("> 0"));
  m = Material{};
  m.bending_stiffness_override = -1.0;
  REQUIRE_THROWS_WITH(m.validate(), Contains("material.bending_stiffness"));
  REQUIRE_NOTHROW(Material{}.validate());
}
