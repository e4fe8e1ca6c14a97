#include <bendlab/energies/bending/etzmuss.hpp>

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

TEST_CASE("EKS03: derivatives pass the Taylor tests", "[energies][bending]") {
  test::require_ring_model_derivatives("EKS03");
}

TEST_CASE("EKS03: rigid-motion invariance, zero energy at any rest shape", "[energies][bending]") {
  test::require_ring_model_invariance("EKS03");
}

TEST_CASE("EKS03: in-plane deformation of a flat sheet costs nothing", "[energies][bending]") {
  // L̄x of an in-plane configuration lies in the plane and n̂ = ±z, so S = 0 for any in-plane stretch or shear:
  // the linear operator charges only out-of-plane motion (the point of the normal projection). Exact up to the
  // round-off of n̂·L̄x, ~1e-16 relative to |L̄x|/Ā ~ 1/ℓ, i.e. E ≲ k·Ā·(1e-14/ℓ)² — far below 1e-20 J.
  std::mt19937 rng(7);
  const TriangleMesh sheet = make_rectangle(0.04, 0.03, 4, 3, TriangulationPattern::Jittered);
  const Objective objective = test::model_objective("EKS03", sheet);
  Positions sheared = sheet.V;
  for (int i = 0; i < sheared.rows(); ++i) {
    sheared(i, 0) = 1.3 * sheet.V(i, 0) + 0.4 * sheet.V(i, 1);
    sheared(i, 1) = 0.8 * sheet.V(i, 1);
  }
  CHECK(objective.value(as_dof_vector(sheared)) < 1e-20);
}

TEST_CASE("EKS03: a regular hexagon on a sphere has the closed-form curvature", "[energies][bending]") {
  // Six neighbours at distance ℓ from the axis on the sphere of radius R through the centre (outward normal +z),
  // flat rest fan. With rest weights the centre's (L̄x)·ẑ = Σ_j w̄_j(−z_j) = −6·(1/√3)·z (each spoke of the flat
  // equilateral hexagon has w̄ = ½(cot 60° + cot 60°) = 1/√3), z = −(R − √(R² − ℓ²)), and Ā = 6·(√3/4)ℓ²/3, so
  // S = 2√3(R − √(R² − ℓ²))/((√3/2)ℓ²) = (4/ℓ²)(R − √(R² − ℓ²)) = 2/R + O(ℓ²/R³). Round-off: ~1e-12 relative.
  constexpr double kR = 0.1;
  std::mt19937 rng(0);
  for (double l : {kR / 4, kR / 16}) {
    TriangleMesh fan = test::ring_fan(6, l, 0.0, rng);
    const MeshTopology topology = build_topology(fan.F, fan.num_vertices());
    std::vector<Eigen::Vector3d> storage;
    const Etzmuss::Rest rest =
        Etzmuss::make_rest(relative_ring(topology, as_dof_vector(fan.V), 0, storage), Etzmuss::Params{});
    Positions on_sphere = fan.V;
    for (int k = 1; k <= 6; ++k) on_sphere(k, 2) = -(kR - std::sqrt(kR * kR - l * l));
    const OneRing<double> ring = relative_ring(topology, as_dof_vector(on_sphere), 0, storage);
    const double expected = 4.0 / (l * l) * (kR - std::sqrt(kR * kR - l * l));
    CHECK(Etzmuss::curvature(ring, rest) == Approx(expected).epsilon(1e-10));
  }
}

TEST_CASE("EKS03: cylinder calibration converges to the Kirchhoff energy", "[energies][bending]") {
  // k = D; the rest FEM Laplacian is exact for quadratic height fields on translation-invariant lattices (and the
  // rolled sheet is isometric, so rest and current cotangents agree to O(slope²)); the barycentric area is the
  // area per vertex. Interior exact, boundary strip O(1) off: first-order convergence to 1 (measured
  // extrapolations 0.9996–1.0003; 3e-3 for the O(ℓ²) terms).
  for (const char* pattern : {"equilateral", "regular"})
    for (double direction : {0.0, 0.25 * kPi, 0.5 * kPi})
      test::require_first_order_limit("EKS03", pattern, direction, 1.0, 3e-3);
}

TEST_CASE("EKS03: on jittered meshes the bias stays bounded", "[energies][bending]") {
  // Measured at n = 32 and 64: 0.980–1.036. Asserted: within 5 % of 1, as for MDSB03.
  test::require_bounded_jittered_bias("EKS03", 0.05);
}

TEST_CASE("EKS03: lumped areas make the two-vertex-type lattices 9/8 too stiff", "[energies][bending]") {
  // Criss-cross (and alternating) lattices have vertices of valence 4 and 8. Closed form for z = ½κx² on the
  // criss-cross grid of cell a: at a cell centre (4 right-angled faces of area a²/4) the four spokes have weight
  // ½(cot 45° + cot 45°) = 1, so L̄z = −4·½κ(a/2)² = −κa²/2 over Ā = a²/3: S = 1.5κ; at a corner (8 faces) the
  // spokes to the centres have weight 1 and the axis spokes 0 (their opposite angles are 90°): L̄z = −κa²/2 over
  // Ā = 2a²/3: S = 0.75κ. Per cell (a²/3)(1.5κ)² + (2a²/3)(0.75κ)² = (9/8)a²κ², so the limit is 9/8 in every
  // direction (the Laplacian is isotropic); the alternating lattice gives the same numbers with its own
  // valence-4 (S = 1.5κ, Ā = 2a²/3) and valence-8 (S = 0.75κ, Ā = 4a²/3) vertices. MDSB03's mixed areas give
  // both vertex types the right area, and 1 (mean_curvature.cpp). Measured extrapolations 1.1246–1.1253.
  for (const char* pattern : {"alternating", "criss-cross"})
    for (double direction : {0.0, 0.25 * kPi, 0.5 * kPi})
      test::require_first_order_limit("EKS03", pattern, direction, 9.0 / 8.0, 3e-3);
}

TEST_CASE("EKS03: the sphere sees (D/2)S^2, not the Gaussian term", "[energies][bending]") {
  // As for MDSB03 (tests/energies/bending/mean_curvature.cpp): an icosphere of radius 0.5 m (subdivision 4)
  // against a flat rest with the sphere's own areas; reference (D/2)(2/R)²·4πR² = 8πD, Kirchhoff
  // 4π(1 + ν)D. Measured 0.99888 of 8πD (the error falls 4× per subdivision, as for MDSB03), so 2e-3; the ratio
  // to the Kirchhoff energy is then 2/(1 + ν) to the same tolerance: ν_eff = 1.
  const Material material;
  const double d = material.bending_stiffness();
  const double e = test::flat_reference_energy<Etzmuss>(make_icosphere(0.5, 4), Etzmuss::Params::from(material),
                                                        [](Etzmuss::Rest& r) { r.rest_curvature = 0.0; });
  INFO("E/(8 pi D) = " << e / (8.0 * kPi * d));
  CHECK(e / (8.0 * kPi * d) == Approx(1.0).margin(2e-3));
  CHECK(e / (4.0 * kPi * (1.0 + material.poisson_ratio) * d) == Approx(2.0 / 1.3).epsilon(2e-3));
}
