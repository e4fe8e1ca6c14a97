#include <bendlab/energies/bending/breen.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include <catch2/catch.hpp>

#include <bendlab/energies/model_check.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/topology.hpp>

#include "bending/fixtures.hpp"
#include "test_support.hpp"

using namespace bendlab;

namespace {
constexpr double kPi = std::numbers::pi;
BreenBending::Params params() { return BreenBending::Params::from(Material{}); }
Objective element(const Eigen::VectorXd& rest) { return test::single_element_objective<BreenBending>(rest, params()); }
}  // namespace

TEST_CASE("BHW94: derivatives pass the Taylor tests", "[energies][bending]") {
  std::mt19937 rng(1);
  const Objective straight = element(test::thread(0.0));
  SECTION("straight thread (phi = 0 exactly), and generic states") {
    test::require_derivatives_pass(straight, test::thread(0.0));
    for (int trial = 0; trial < 5; ++trial)
      test::require_derivatives_pass(straight, test::perturbed(test::thread(0.3, 0.01, 0.013), 2e-3, rng));
  }
  SECTION("strongly bent: phi = 2.5 (kappa large, not yet folded back)") {
    test::require_derivatives_pass(straight, test::thread(2.5));
  }
  SECTION("rest-curved thread, away from straight") {
    const Objective curved = element(test::thread(0.5, 0.01, 0.012));
    for (int trial = 0; trial < 3; ++trial)
      test::require_derivatives_pass(curved, test::perturbed(test::thread(0.8, 0.01, 0.012), 1e-3, rng));
  }
  SECTION("the grid term on the derivative-check sheet (what `bendlab check-derivatives` runs)") {
    test::require_grid_term_derivatives("BHW94");
  }
}

TEST_CASE("BHW94: rigid-motion invariance, zero at rest", "[energies][bending]") {
  std::mt19937 rng(2);
  const Objective objective = element(test::thread(0.0));
  test::require_rigid_motion_invariance(objective, test::perturbed(test::thread(0.4), 2e-3, rng), rng);
  CHECK(objective.value(test::thread(0.0)) == 0.0);
}

TEST_CASE("BHW94: three nodes on a circle have kappa = 1/R exactly", "[energies][bending]") {
  // Menger curvature: the circle through the three nodes, for any spacing. Nodes at angles −α0, 0, α1 on a circle
  // of radius R: U = ½ D ℓ̄ w / R² with ℓ̄ = w = ½(|ā| + |b̄|) (a bare triple assumes square cells).
  const double r = 0.05, d = params().bending_stiffness;
  for (auto [a0, a1] : {std::pair{0.2, 0.2}, std::pair{0.1, 0.35}}) {
    Eigen::VectorXd x(9);
    x << r * std::sin(-a0), 0, r * (1 - std::cos(a0)), 0, 0, 0, r * std::sin(a1), 0, r * (1 - std::cos(a1));
    Eigen::VectorXd rest(9);
    rest << -2 * r * std::sin(a0 / 2), 0, 0, 0, 0, 0, 2 * r * std::sin(a1 / 2), 0, 0;  // same chords, straight
    const double l = r * (std::sin(a0 / 2) + std::sin(a1 / 2));
    CHECK(element(rest).value(x) == Approx(0.5 * d * l * l / (r * r)).epsilon(1e-12));
  }
}

TEST_CASE("BHW94: calibration on the quad grid", "[energies][bending]") {
  // Bent about a grid axis, every interior node of the n threads across the bend has κ = 1/R exactly (the rolled
  // nodes lie on the circle) and the strips tile the sheet's width, while the two end nodes of each thread carry
  // no triple: E = (D/(2R²))·(n − 1)/n exactly — also on a 2 m × 1 m sheet of non-square cells, which the strip
  // widths handle. At 45° both thread families are helices of curvature cos²45°/R: the ratio tends to
  // cos⁴ + sin⁴ = ½ (docs/design.md, "Lattice identities"), at first order in 1/n as the boundary term.
  for (int n : {4, 8, 16}) {
    CHECK(test::grid_calibration("BHW94", n, 0.0) == Approx((n - 1.0) / n).epsilon(1e-12));
    CHECK(test::grid_calibration("BHW94", n, 0.5 * kPi) == Approx((n - 1.0) / n).epsilon(1e-12));
    CHECK(test::grid_calibration("BHW94", n, 0.0, 2.0) == Approx((n - 1.0) / n).epsilon(1e-12));
  }
  const double r32 = test::grid_calibration("BHW94", 32, 0.25 * kPi), r64 = test::grid_calibration("BHW94", 64, 0.25 * kPi);
  CHECK(2.0 * r64 - r32 == Approx(0.5).margin(2e-3));
}

TEST_CASE("BHW94: a mesh without a quad grid is refused", "[energies][bending]") {
  const TriangleMesh sheet = make_equilateral_sheet(0.03, 0.03, 0.01);
  const MeshTopology topology = build_topology(sheet.F, sheet.num_vertices());
  CHECK_THROWS_WITH(find_model("BHW94").make(ModelContext{sheet, topology, Material{}}),
                    "model BHW94 needs a structured quad grid (a rectangle from make_rectangle); this mesh has none");
}

namespace {
// Biphasic law on a test thread of spacing a = 1 cm, turning angle φ: κ = 2 sin(φ/2)/a (Menger, equal spacing).
constexpr double kA = 0.01, kKappa0 = 20.0;  // 1/m; κ = κ0 at φ = 2 asin(κ0 a/2) ≈ 0.2
BreenBending::Params biphasic(double b1_over_b0) {
  BreenBending::Params p = params();
  p.transition_curvature = kKappa0;
  p.post_transition_stiffness = b1_over_b0 * p.bending_stiffness;
  return p;
}
double phi_at(double kappa) { return 2.0 * std::asin(0.5 * kappa * kA); }
Objective biphasic_element(double b1_over_b0) {
  return test::single_element_objective<BreenBending>(test::thread(0.0), biphasic(b1_over_b0));
}
}  // namespace

TEST_CASE("BHW94 biphasic: Taylor tests on both branches and across kappa0", "[energies][bending]") {
  std::mt19937 rng(4);
  const Objective e = biphasic_element(0.1);
  // Each branch is smooth: the full Taylor tests (gradient h², Hessian h³), with perturbations (2e-4 of the
  // spacing-scale coordinates move κ by < 1 %) that keep the state on one side of κ0.
  for (double kappa : {0.3 * kKappa0, 3.0 * kKappa0}) {
    INFO("kappa / kappa0 = " << kappa / kKappa0);
    DerivativeCheckOptions options;
    options.h_max = 1e-3;  // steps ≤ 1e-3 of the length scale: κ moves by ≲ 1 %, no step crosses κ0
    for (int trial = 0; trial < 3; ++trial)
      test::require_derivatives_pass(e, test::perturbed(test::thread(phi_at(kappa)), 2e-5, rng), options);
  }
  // Across κ0 the energy is C¹ with a Lipschitz gradient (M continuous, dM/dκ jumps B0 → B1), so the first-order
  // remainder still falls as h² — asserted — while the Hessian remainders cannot reach h³ across the jump (not
  // asserted: the law's kink, documented in breen.hpp).
  const DerivativeCheckReport r = check_derivatives(e, test::thread(phi_at(kKappa0)));
  INFO(r.log());
  CHECK(r.gradient.passed);
  CHECK(r.central_difference_passed);
}

TEST_CASE("BHW94 biphasic: the moment-curvature law recovered from the energy", "[energies][bending]") {
  // Three nodes on a circle of radius R have κ = 1/R exactly (Menger), and U = ℓ̄ w ∫₀^κ M: so
  // M(κ) = (dU/dκ)/(ℓ̄ w), taken here by central differences in κ along circles (step 1e-4 κ). M is piecewise
  // linear, so the difference has no truncation error away from κ0 (U is piecewise quadratic); its round-off is
  // ~ε U/(1e-4 κ ℓ̄ w) ≈ 1e-12 relative: tolerance 1e-8. The law itself (breen.hpp): M = B0 κ up to κ0,
  // then B0 κ0 + B1 (κ − κ0). No smoothing enters (δ² on the first branch), so there is no smoothing error.
  const BreenBending::Params p = biphasic(0.25);
  const Objective e = biphasic_element(0.25);
  const double lw = kA * kA;  // ℓ̄ = w = a for a bare triple
  auto energy_at = [&](double kappa) {
    const double half = std::asin(0.5 * kappa * kA);  // half the turning angle of the chords of length a
    return e.value(test::thread(2.0 * half));
  };
  for (double kappa : {0.2 * kKappa0, 0.7 * kKappa0, 1.5 * kKappa0, 4.0 * kKappa0}) {
    const double h = 1e-4 * kappa;
    const double m = (energy_at(kappa + h) - energy_at(kappa - h)) / (2.0 * h) / lw;
    const double expected = kappa <= kKappa0 ? p.bending_stiffness * kappa
                                             : p.bending_stiffness * kKappa0 + p.post_transition_stiffness * (kappa - kKappa0);
    INFO("kappa = " << kappa);
    CHECK(m == Approx(expected).epsilon(1e-8));
  }
}

TEST_CASE("BHW94 biphasic: B1 = B0 is the linear law, and bad parameters are refused", "[energies][bending]") {
  // Same energy and gradient on both branches to round-off (the two forms of ½B0δ² differ by a few ulps).
  std::mt19937 rng(5);
  const Objective linear = element(test::thread(0.0)), same = biphasic_element(1.0);
  for (double kappa : {0.5 * kKappa0, 2.0 * kKappa0, 10.0 * kKappa0}) {
    const Eigen::VectorXd x = test::perturbed(test::thread(phi_at(kappa)), 1e-4, rng);
    Eigen::VectorXd g0, g1;
    CHECK(same.gradient(x, g1) == Approx(linear.gradient(x, g0)).epsilon(1e-13));
    CHECK((g1 - g0).norm() <= 1e-12 * g0.norm());
  }
  for (auto [k0, b1, field] : {std::tuple{0.0, 1.0, "transition_curvature"}, std::tuple{-1.0, 1.0, "transition_curvature"},
                               std::tuple{20.0, -1.0, "post_transition_stiffness"}}) {
    BreenBending::Params p = params();
    p.transition_curvature = k0;
    p.post_transition_stiffness = b1;
    CHECK_THROWS_WITH(test::single_element_objective<BreenBending>(test::thread(0.0), p),
                      Catch::Contains(field) && Catch::Contains("must be"));
  }
}
