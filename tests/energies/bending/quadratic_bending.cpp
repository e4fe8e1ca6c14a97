#include <bendlab/energies/bending/quadratic_bending.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include <catch2/catch.hpp>

#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/topology.hpp>

#include "bending/fixtures.hpp"
#include "test_support.hpp"

using namespace bendlab;

namespace {
constexpr double kPi = std::numbers::pi;
QuadraticBending::Params params() { return QuadraticBending::Params::from(Material{}); }
Objective element(const Eigen::VectorXd& rest) {
  return test::single_element_objective<QuadraticBending>(rest, params());
}

// The same energy on a mesh twice: the generic Term (Jets per element at every evaluation) and the QuadraticTerm
// (Q assembled once).
struct Pair {
  TriangleMesh sheet = make_rectangle(0.04, 0.03, 4, 3, TriangulationPattern::Jittered, 0.25, 3);
  MeshTopology topology = build_topology(sheet.F, sheet.num_vertices());
  Objective generic{sheet.num_vertices()}, quadratic{sheet.num_vertices()};
  Pair() {
    const Eigen::VectorXd rest = as_dof_vector(sheet.V);
    generic.add_term(std::make_unique<Term<QuadraticBending>>("generic", hinge_stencils(topology), rest, params()));
    quadratic.add_term(make_quadratic_bending_term(ModelContext{sheet, topology, Material{}}));
  }
};
}  // namespace

TEST_CASE("BWH+06: derivatives pass the Taylor tests", "[energies][bending]") {
  // E is quadratic, so both Taylor remainders of the Hessian are round-off at every step ("exact"), and the
  // gradient remainder is ½h²dᵀQd: slope 2.
  std::mt19937 rng(1);
  const Objective flat_rest = element(test::hinge(0.0));
  SECTION("generic states") {
    for (int trial = 0; trial < 5; ++trial)
      test::require_derivatives_pass(flat_rest, test::perturbed(test::hinge(0.4), 3e-3, rng));
  }
  SECTION("flat, and folded near pi") {
    for (double angle : {0.0, kPi - 0.05, -(kPi - 0.05)}) test::require_derivatives_pass(flat_rest, test::hinge(angle));
  }
  SECTION("the QuadraticTerm on a mesh") {
    const Pair p;
    test::require_derivatives_pass(p.quadratic, test::perturbed(as_dof_vector(p.sheet.V), 3e-3, rng));
  }
}

TEST_CASE("BWH+06: QuadraticTerm equals the generic Term to round-off", "[energies][bending]") {
  // Same energy, evaluated as ½xᵀQx from Q assembled once versus by Jets per call. Both sum the same terms in a
  // different order, so they agree to a few ε relative to the magnitudes summed: 1e-12.
  Pair p;
  std::mt19937 rng(4);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd x = test::perturbed(as_dof_vector(p.sheet.V), 5e-3, rng);
    Eigen::VectorXd g0, g1;
    Eigen::SparseMatrix<double> h0, h1;
    const double e0 = p.generic.hessian(x, g0, h0), e1 = p.quadratic.hessian(x, g1, h1);
    CHECK(e1 == Approx(e0).epsilon(1e-12));
    CHECK(p.quadratic.value(x) == Approx(e0).epsilon(1e-12));
    CHECK((g1 - g0).norm() <= 1e-12 * g0.norm());
    CHECK(Eigen::MatrixXd(h1 - h0).norm() <= 1e-12 * Eigen::MatrixXd(h0).norm());
    Eigen::VectorXd g2;
    CHECK(p.quadratic.gradient(x, g2) == Approx(e0).epsilon(1e-12));
    CHECK((g2 - g0).norm() <= 1e-12 * g0.norm());
    // PSD projection changes nothing: every element Hessian k w K̄K̄ᵀ ⊗ I3 is PSD.
    Eigen::SparseMatrix<double> h2;
    p.quadratic.hessian(x, g2, h2, HessianOptions{true});
    CHECK(Eigen::MatrixXd(h2 - h0).norm() <= 1e-12 * Eigen::MatrixXd(h0).norm());
  }
}

TEST_CASE("BWH+06: affine images of the flat rest hinge cost nothing", "[energies][bending]") {
  // K̄ annihilates x ↦ A x + t for any 3×3 A (the four weights sum to zero, and so do their moments): this checks the
  // signs of the four cotangent weights (the angles at x1 measured from −e). What is left is round-off: v = Σ K̄i yi
  // cancels to ~ε·|t|/(|A|ℓ) ≈ 1e-13 relative (|t| ≤ √3 m, ℓ = 1 cm), so E/(k·w·|A|²ℓ²) ≲ 1e-26; we require 1e-22. A
  // wrong sign leaves E/scale = O(1).
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::VectorXd rest = test::perturbed(test::hinge(0.0), 2e-3, rng);
  Eigen::VectorXd flat = rest;
  for (int i = 0; i < 4; ++i) flat[3 * i + 2] = 0.0;
  const Objective objective = element(flat);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::Matrix3d a;
    for (int i = 0; i < 9; ++i) a(i / 3, i % 3) = u(rng);
    const Eigen::VectorXd x = test::rigid_motion(flat, a, Eigen::Vector3d::Random());
    const double scale = params().k * 3.0 / (1e-4) * a.squaredNorm() * 1e-4;  // k·w·|A|²·ℓ², ℓ = 1 cm
    CHECK(std::abs(objective.value(x)) <= 1e-22 * scale);
  }
}

TEST_CASE("BWH+06: an isometric fold has E = (k/2) w (2 l sin(theta/2))^2", "[energies][bending]") {
  // |Σ K̄i xi| = 2|ē| sin(|θ|/2) for an isometric fold (confirmed here), w = 3/(Ā0 + Ā1).
  const double l = 0.01, k = params().k, w = 3.0 / (0.45 * l * l + 0.55 * l * l);
  CHECK(k == Approx(Material{}.bending_stiffness() / 3.0).epsilon(1e-15));
  const Objective objective = element(test::hinge(0.0));
  for (double alpha : {0.1, -0.7, 2.5, kPi - 1e-3})
    CHECK(objective.value(test::hinge(alpha)) ==
          Approx(0.5 * k * w * std::pow(2.0 * l * std::sin(alpha / 2.0), 2)).epsilon(1e-12));
}

TEST_CASE("BWH+06: rest states, rigid motions and the constant Hessian", "[energies][bending]") {
  std::mt19937 rng(5);
  SECTION("flat rest: zero at rest, rigid-motion invariant") {
    // Zero up to round-off in the rest cotangents: v ~ ε·ℓ, so E/(k·w·ℓ²) ~ ε² ≈ 1e-32; require 1e-26.
    const Objective objective = element(test::hinge(0.0));
    CHECK(std::abs(objective.value(test::hinge(0.0))) <= 1e-26 * params().k * 3.0);
    test::require_rigid_motion_invariance(objective, test::perturbed(test::hinge(0.3), 3e-3, rng), rng);
  }
  SECTION("curved rest: refused, naming the element") {
    // A curved rest hinge would give the rest state energy and a force (K̄ from its rest angles does not
    // annihilate it), so the model refuses rest hinges bent by more than 1e-6 rad.
    using Catch::Matchers::Contains;
    CHECK_THROWS_WITH(element(test::hinge(0.6)), Contains("element 0") && Contains("flat rest state"));
    CHECK_NOTHROW(element(test::hinge(1e-9)));  // round-off-flat is flat
  }
  SECTION("the Hessian does not depend on the state") {
    const Objective objective = element(test::hinge(0.0));
    Eigen::VectorXd g;
    Eigen::SparseMatrix<double> h0, h1;
    objective.hessian(test::hinge(0.0), g, h0);
    objective.hessian(test::perturbed(test::hinge(2.0), 3e-3, rng), g, h1);
    CHECK(Eigen::MatrixXd(h1 - h0).norm() <= 1e-12 * Eigen::MatrixXd(h0).norm());
  }
}

TEST_CASE("BWH+06: cylinder calibration converges on the equilateral lattice", "[energies][bending]") {
  // k = D/3: the rolled sheet is isometric up to O(ℓ²/R²), where |v| = 2|ē| sin(θ/2) → |ē|θ, so the energy is
  // ½ × GH+03 with k_B = k, calibrated by k_B = D/6. Measured extrapolations within 3e-4 of 1.
  test::require_equilateral_calibration("BWH+06", 2e-3);
}
