#include <bendlab/energies/bending/mean_curvature.hpp>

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

TEST_CASE("MDSB03: derivatives pass the Taylor tests", "[energies][bending]") {
  test::require_ring_model_derivatives("MDSB03");
}

TEST_CASE("MDSB03: rigid-motion invariance, zero energy at any rest shape", "[energies][bending]") {
  test::require_ring_model_invariance("MDSB03");
}

TEST_CASE("MDSB03: a regular hexagon on a sphere has S = 2/R and the closed-form energy", "[energies][bending]") {
  // Six neighbours at distance ρ = ℓ from the axis, all on the sphere of radius R through the centre with
  // outward normal +z: z = −(R − √(R² − ρ²)). Closed form: S = κ1 + κ2 = 2/R. The cotangent operator reproduces it
  // exactly on this symmetric ring at every ℓ (measured: to 2e-14, the round-off of cotangent sums whose terms
  // are ~(R/ℓ)² larger than S·ℓ), so the tolerance is 1e-12. The energy of the centre ring for its flat rest
  // state is (k/2)Ā(n̂·Lx/Ā)² with the rest area Ā = 6·(√3/4)ℓ²/3 (equilateral faces) and n̂·Lx = S·A_M, A_M the
  // current mixed area: six isosceles faces with legs s = √(ℓ² + z²) and base ℓ, Voronoi share
  // (s²/4)·cot β each, cot β = (ℓ/2)/√(s² − ℓ²/4) the base angle's cotangent (MDSB03 §3.3).
  constexpr double kR = 0.1;
  std::mt19937 rng(0);
  const MeanCurvature::Params p = MeanCurvature::Params::from(Material{});
  for (double l : {kR / 4, kR / 8, kR / 16, kR / 32}) {
    TriangleMesh fan = test::ring_fan(6, l, 0.0, rng);
    Positions on_sphere = fan.V;
    for (int k = 1; k <= 6; ++k) on_sphere(k, 2) = -(kR - std::sqrt(kR * kR - l * l));
    const MeshTopology topology = build_topology(fan.F, fan.num_vertices());
    std::vector<Eigen::Vector3d> storage;
    const OneRing<double> ring = relative_ring(topology, as_dof_vector(on_sphere), 0, storage);
    INFO("l = " << l);
    CHECK(MeanCurvature::curvature(ring, mixed_area_ring(ring)) * kR / 2.0 == Approx(1.0).margin(1e-12));
    // The centre ring's energy relative to the flat fan (element 0; the boundary fans carry the rest).
    const Objective objective = test::model_objective("MDSB03", fan);
    const double z = on_sphere(1, 2), s2 = l * l + z * z;
    const double current_area = 6.0 * (s2 / 4.0) * (l / 2.0) / std::sqrt(s2 - l * l / 4.0);
    const double rest_area = 6.0 * std::sqrt(3.0) / 4.0 * l * l / 3.0;
    const double expected = 0.5 * p.k * square(2.0 / kR * current_area) / rest_area;
    CHECK(objective.terms().front()->element_values(as_dof_vector(on_sphere))[0] == Approx(expected).epsilon(1e-10));
  }
}

TEST_CASE("MDSB03: cylinder calibration converges to the Kirchhoff energy", "[energies][bending]") {
  // k = D and the cotangent operator is exact for quadrics on these lattices (translation invariant, or with
  // centrally symmetric rings), so the interior density is D/(2R²) in every direction and only the boundary strip
  // is off: first-order convergence to 1 (measured extrapolations 0.9990–1.0004). 2e-3 covers the O(ℓ²)
  // geometric error of the rolled cylinder and the residual second-order boundary term.
  for (const char* pattern : {"equilateral", "regular", "alternating", "criss-cross"})
    for (double direction : {0.0, 0.25 * kPi, 0.5 * kPi})
      test::require_first_order_limit("MDSB03", pattern, direction, 1.0, 2e-3);
}

TEST_CASE("MDSB03: on jittered meshes the bias stays bounded", "[energies][bending]") {
  // Measured at n = 32 and 64: 0.978–1.027. Asserted: within 5 % of 1 — a model that lost its calibration (a wrong
  // area, a missing factor 2) would be off by 2× or more.
  test::require_bounded_jittered_bias("MDSB03", 0.05);
}

TEST_CASE("MDSB03: the sphere sees (D/2)S^2, not the Gaussian term", "[energies][bending]") {
  // Icospheres of radius 0.5 m against a flat rest state with the sphere's own vertex areas
  // (test::flat_reference_energy). Reference: (D/2)(2/R)²·4πR² = 8πD; the Kirchhoff energy with the Gaussian term
  // is (D/2)(4 − 2(1 − ν))/R²·4πR² = 4π(1 + ν)D. Measured ratios to 8πD: 0.9813, 0.9953, 0.9988 (subdivisions
  // 2, 3, 4): the error falls 4× per subdivision (second order in ℓ), so the ratio to the Kirchhoff energy tends
  // to 2/(1 + ν) = 1.538 — the model has ν_eff = 1.
  const Material material;
  const double d = material.bending_stiffness();
  double previous_error = 0.0;
  for (int subdivisions : {2, 3, 4}) {
    const double e = test::flat_reference_energy<MeanCurvature>(
        make_icosphere(0.5, subdivisions), MeanCurvature::Params::from(material),
        [](MeanCurvature::Rest& r) { r.rest_curvature = 0.0; });
    const double error = std::abs(e / (8.0 * kPi * d) - 1.0);
    INFO("subdivisions " << subdivisions << ": E/(8 pi D) = " << e / (8.0 * kPi * d));
    if (previous_error > 0.0) {
      CHECK(std::log2(previous_error / error) >= 1.8);  // second order: measured 1.98, 2.00
      CHECK(std::log2(previous_error / error) <= 2.2);
    }
    previous_error = error;
    if (subdivisions == 4) {
      CHECK(error < 2e-3);  // measured 1.2e-3
      CHECK(e / (4.0 * kPi * (1.0 + material.poisson_ratio) * d) == Approx(2.0 / 1.3).epsilon(2e-3));
    }
  }
}
