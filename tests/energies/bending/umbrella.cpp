#include <bendlab/energies/bending/umbrella.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include <catch2/catch.hpp>

#include <bendlab/energies/model_check.hpp>
#include <bendlab/mesh/generators.hpp>

#include "bending/ring_fixtures.hpp"
#include "test_support.hpp"

using namespace bendlab;

namespace {

constexpr double kPi = std::numbers::pi;

}  // namespace

TEST_CASE("Tau95: derivatives pass the Taylor tests", "[energies][bending]") {
  test::require_ring_model_derivatives("Tau95");
}

TEST_CASE("Tau95: rigid-motion invariance, zero energy at any rest shape", "[energies][bending]") {
  test::require_ring_model_invariance("Tau95");
}

TEST_CASE("Tau95: a regular hexagon on a sphere has the closed-form umbrella and energy", "[energies][bending]") {
  // Six neighbours at distance ℓ from the axis on the sphere of radius R through the centre (outward normal +z):
  // they sit at z = −(R − √(R² − ℓ²)), so U = (0, 0, z) exactly and n̂ = +z by symmetry: u = z, and the centre's
  // energy for a flat rest fan is (k/2)z² with k = 8√3D/ℓ̄², ℓ̄ the mean rest edge length (all twelve edges of the
  // regular hexagon fan have length ℓ). Round-off: a few ulps of z.
  constexpr double kR = 0.1;
  std::mt19937 rng(0);
  for (double l : {kR / 4, kR / 16}) {
    TriangleMesh fan = test::ring_fan(6, l, 0.0, rng);
    Positions on_sphere = fan.V;
    const double z = -(kR - std::sqrt(kR * kR - l * l));
    for (int k = 1; k <= 6; ++k) on_sphere(k, 2) = z;
    const MeshTopology topology = build_topology(fan.F, fan.num_vertices());
    std::vector<Eigen::Vector3d> storage;
    const OneRing<double> ring = relative_ring(topology, as_dof_vector(on_sphere), 0, storage);
    CHECK(Umbrella::normal_umbrella(ring) == Approx(z).epsilon(1e-12));
    const double k = 8.0 * std::sqrt(3.0) * Material{}.bending_stiffness() / (l * l);
    const Objective objective = test::model_objective("Tau95", fan);
    CHECK(objective.terms().front()->element_values(as_dof_vector(on_sphere))[0] ==
          Approx(0.5 * k * z * z).epsilon(1e-10));
  }
}

TEST_CASE("Tau95: cylinder calibration, exact on the equilateral lattice only", "[energies][bending]") {
  // Equilateral lattice: U = (ℓ²/4)S n̂ (umbrella.hpp), so k = 8√3D/ℓ² makes the interior exact; the boundary
  // fans are off by O(1) (their U has an in-plane part ~ℓ/2 that the tilted fan normal picks up), so the ratio
  // converges at first order to 1 (measured extrapolations 0.9996–1.0009; 3e-3 for the O(ℓ²) terms).
  for (double direction : {0.0, 0.25 * kPi, 0.5 * kPi})
    test::require_first_order_limit("Tau95", "equilateral", direction, 1.0, 3e-3);
  // Regular right-triangle grid of cell a: U = (a²/3)(S + H_xy)n̂ (umbrella.hpp), so bent along an axis the density
  // is (k/2)(a²/3)²S²/a² against the needed (D/2)S², with the equilateral k = 8√3D/ℓ̄² and ℓ̄ → a(2 + √2)/3 (two
  // axis edges and one diagonal per cell): limit 8√3/(2 + √2)² = 1.1887. Along the cells' diagonals H_xy = S/2
  // multiplies it by (3/2)²: 2.6746. Along the axes the O(1/n) drift of ℓ̄ (boundary edges) nearly cancels the
  // boundary strip's O(1/n), leaving no clean order (measured r(32) = 1.1926, r(64) = 1.1912, extrapolation
  // 1.1898): asserted within 3e-3 of the limit. Along the diagonals the order is clean (measured 1.01).
  const double axis = 8.0 * std::sqrt(3.0) / square(2.0 + std::sqrt(2.0));
  for (double direction : {0.0, 0.5 * kPi}) {
    const double r32 = test::ring_calibration("Tau95", "regular", 32, direction);
    const double r64 = test::ring_calibration("Tau95", "regular", 64, direction);
    INFO("direction " << direction << ": r(32) = " << r32 << ", r(64) = " << r64);
    CHECK(r32 == Approx(axis).margin(5e-3));
    CHECK(r64 == Approx(axis).margin(3e-3));
    CHECK(2.0 * r64 - r32 == Approx(axis).margin(3e-3));
  }
  test::require_first_order_limit("Tau95", "regular", 0.25 * kPi, 2.25 * axis, 5e-3);
}
