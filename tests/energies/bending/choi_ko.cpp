#include <bendlab/energies/bending/choi_ko.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include <catch2/catch.hpp>

#include <bendlab/energies/calibration.hpp>
#include <bendlab/energies/model_check.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/topology.hpp>

#include "bending/fixtures.hpp"
#include "test_support.hpp"

using namespace bendlab;

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kL = 0.02;  // rest length of the test spring (two 1 cm cells), so w = 1 cm
ChoiKoBending::Params params() { return ChoiKoBending::Params::from(Material{}); }
Objective spring() { return test::single_element_objective<ChoiKoBending>(test::spring(kL), params()); }
double kb() { return params().bending_per_width * 0.5 * kL; }  // k_b = (D/2)·w
double ks() { return params().stretch_rigidity * 0.5 * kL / kL; }  // k_s = E h w / L
// dE/dd along the spring, from the AD gradient at node 1.
double slope(double d) {
  Eigen::VectorXd g;
  spring().gradient(test::spring(d), g);
  return g[3];
}
}  // namespace

TEST_CASE("CK02: the arc parameter solves sin s / s = d/L to round-off", "[energies][bending]") {
  // t = s² from u = 1 − d/L. Residual of sin s/s = d/L at the level of ε (the t-Newton solve converges to 2 ulps;
  // sin and the division add ≤ 1 ulp each): require 4e-16.
  for (double r : {1e-6, 0.01, 0.2, 0.2000001, 0.5, 0.9, 0.999, 1.0 - 1e-6, 1.0 - 1e-9}) {
    const double s = std::sqrt(ChoiKoBending::arc_parameter_squared(1.0 - r));
    INFO("r = " << r << ", s = " << s);
    CHECK(s > 0.0);
    CHECK(s < kPi);
    CHECK(std::abs(std::sin(s) / s - r) <= 4e-16);
  }
  // d → 0: the closed arc, s = π, t = π² (sin π/π = 0); the series at t = π² is accurate to a few ulps.
  CHECK(ChoiKoBending::arc_parameter_squared(1.0) == Approx(kPi * kPi).epsilon(1e-14));
  // Near u = 0, inverting 1 − sinc √t = t/6 − t²/120 + O(t³) gives t = 6u + (9/5)u² + O(u³): at u ≤ 1e-6 the
  // O(u³) rest is ≤ 1e-12 relative to t — and here u is exact (no 1 − r cancellation), so the solve is held to
  // that, not to the 1e-7 conditioning of the old r-based form.
  for (double u : {1e-6, 1e-9, 1e-12, 0x1p-53, 1e-300}) {
    INFO("u = " << u);
    CHECK(ChoiKoBending::arc_parameter_squared(u) == Approx(6.0 * u + 1.8 * u * u).epsilon(2e-12));
  }
}

TEST_CASE("CK02: finite, smooth derivatives just below the rest length (issue 8)", "[energies][bending]") {
  // The study's NaN (docs/results/speed_vs_error.md): the 1 m jittered grid, n = 64, rolled onto R = 0.5 m about
  // the grid's y axis (0°). The skip-one pair of element 6602 (vertices 3289, 3419) runs along the cylinder axis
  // up to the jitter, so its chord is d/L = 1 − 2⁻⁵³: the old Newton iteration on sin s − (d/L)s divided by
  // cos s − d/L, both at round-off there, and the gradient was NaN. Now the Hessian of the whole term is finite.
  const TriangleMesh sheet = calibration_sheet("jittered", 64);
  const std::optional<QuadGrid> grid = calibration_grid("jittered", 64);
  const MeshTopology topology = build_topology(sheet.F, sheet.num_vertices());
  const Material material;
  const Objective objective = make_objective(ModelContext{sheet, topology, material, &*grid}, {"CK02"});
  Eigen::VectorXd g;
  Eigen::SparseMatrix<double> h;
  REQUIRE_NOTHROW(objective.hessian(as_dof_vector(roll_onto_cylinder(sheet.V, 0.5, 0.0)), g, h));
  CHECK(g.allFinite());
  // Minimal form: springs along x with d/L = 1 − k·2⁻⁵³, k = 1…64 (not rotated: a rotation moves d by a few
  // ulps, which can put it on the tension side of the kink). The slope there is the buckled
  // branch's limit −12 k_b/L² (E = (2k_b/L)(6u + (9/5)u² + …), u = 1 − d/L; the next term is O(u) ≤ 1e-14
  // relative, the AD round-off a few ε, so 1e-9 is loose); the energy core throws on any NaN derivative, so the
  // Hessian call not throwing asserts it is finite.
  for (int k = 1; k <= 64; ++k) {
    const double d = kL * (1.0 - k * 0x1p-53);
    INFO("d/L = 1 - " << k << " * 2^-53");
    Eigen::VectorXd gk;
    Eigen::SparseMatrix<double> hk;
    REQUIRE(d < kL);
    REQUIRE_NOTHROW(spring().hessian(test::spring(d), gk, hk));
    CHECK(gk[3] == Approx(-12.0 * kb() / (kL * kL)).epsilon(1e-9));
  }
}

TEST_CASE("CK02: derivatives pass the Taylor tests away from the kink", "[energies][bending]") {
  // Steps stay below the distance to the kink at d = L: the largest displacement of the far node is
  // h_max·L_s·√3 with L_s ≈ 0.87 L (the automatic length scale of two nodes), so h_max = 0.3·|1 − d/L| keeps
  // every step on one branch.
  std::mt19937 rng(1);
  for (double ratio : {0.05, 0.3, 0.9, 0.97, 1.1, 1.5}) {
    DerivativeCheckOptions options;
    options.h_max = std::min(0.1, 0.3 * std::abs(1.0 - ratio));
    // The buckled energy is nearly quadratic in d at moderate compression, so its cubic Taylor term is small
    // and the h³ remainder meets the round-off floor after ~2.75 decades (measured at d/L = 0.3); the Hessian
    // stays covered over 5 decades by the gradient-based remainder rg, which keeps its 4-decade bound.
    options.min_decades_third_order = 2.5;
    INFO("d/L = " << ratio);
    test::require_derivatives_pass(spring(), test::rigid_motion(test::spring(ratio * kL), test::random_rotation(rng),
                                                                Eigen::Vector3d::Zero()),
                                   options);
  }
  SECTION("the grid term on the derivative-check sheet") {
    // Passes at the generic state (and at seeds 1–6 of `bendlab check-derivatives`), but partly because the
    // tension branch k_s is ~1e4× stiffer than the buckled branch, which hides the force jump of a spring that
    // crosses the kink inside the largest steps.
    const QuadGrid grid = derivative_check_grid();
    const DerivativeCheckReport r =
        check_model_derivatives(find_model("CK02"), derivative_check_sheet(), Material{}, 1, &grid);
    INFO(r.log());
    CHECK(r.passed);
  }
}

TEST_CASE("CK02: the kink at d = L", "[energies][bending]") {
  // E is continuous at d = L (both branches → 0) but its slope jumps from −12 k_b/L² (buckled: E ≈ 12k_b(L−d)/L²,
  // confirmed) to 0 (tension): C⁰, not C¹, and the derivative check fails there.
  const double jump = 12.0 * kb() / (kL * kL);
  CHECK(slope(kL * (1.0 - 1e-7)) == Approx(-jump).epsilon(1e-5));  // next term O(1 − d/L)
  CHECK(slope(kL * (1.0 + 1e-7)) == Approx(ks() * 1e-7 * kL).epsilon(1e-6));  // tension: k_s (d − L) → 0
  CHECK(spring().value(test::spring(kL * (1.0 - 1e-9))) == Approx(jump * kL * 1e-9).epsilon(1e-6));
  CHECK(spring().value(test::spring(kL)) == 0.0);
  const DerivativeCheckReport at_kink = check_derivatives(spring(), test::spring(kL));
  CHECK_FALSE(at_kink.passed);
}

TEST_CASE("CK02: energy and force of the buckled arc in closed form", "[energies][bending]") {
  // E = 2 k_b s²/L with sin s/s = d/L; force f = −dE/dd = k_b κ²/(sinc s − cos s), κ = 2s/L — the force recalled
  // from CK02 follows from the energy written with the factor L (confirmed here).
  for (double ratio : {0.1, 0.5, 0.95}) {
    const double s = std::sqrt(ChoiKoBending::arc_parameter_squared(1.0 - ratio)), kappa = 2.0 * s / kL;
    CHECK(spring().value(test::spring(ratio * kL)) == Approx(2.0 * kb() * s * s / kL).epsilon(1e-13));
    CHECK(-slope(ratio * kL) == Approx(kb() * kappa * kappa / (std::sin(s) / s - std::cos(s))).epsilon(1e-10));
  }
  // d → 0: s → π, E → 2π² k_b/L (a fully closed arc, the circle of circumference L).
  CHECK(spring().value(test::spring(1e-9 * kL)) == Approx(2.0 * kPi * kPi * kb() / kL).epsilon(1e-8));
  // Tension: a linear spring, k_s = E h w/L.
  CHECK(spring().value(test::spring(1.1 * kL)) == Approx(0.5 * ks() * std::pow(0.1 * kL, 2)).epsilon(1e-12));
}

TEST_CASE("CK02: rigid-motion invariance, zero at rest", "[energies][bending]") {
  std::mt19937 rng(2);
  test::require_rigid_motion_invariance(spring(), test::spring(0.7 * kL), rng);
  test::require_rigid_motion_invariance(spring(), test::spring(1.2 * kL), rng);
  CHECK(spring().value(test::spring(kL)) == 0.0);
}

TEST_CASE("CK02: calibration on the quad grid", "[energies][bending]") {
  // Bent about a grid axis, a spring spans an arc of length 2a whose chord 2R sin(a/R) gives s = a/R, κ = 1/R
  // exactly; with k_b = D w/2 each of the n − 1 springs of a thread stores (D/(2R²))·a·w: the ratio is (n − 1)/n
  // exactly (to the Newton solve, 1e-12), on square and on non-square (2 m × 1 m) cells. At 45°: → ½.
  for (int n : {4, 8, 16})
    for (double width : {1.0, 2.0}) {
      CHECK(test::grid_calibration("CK02", n, 0.0, width) == Approx((n - 1.0) / n).epsilon(1e-12));
      CHECK(test::grid_calibration("CK02", n, 0.5 * kPi, width) == Approx((n - 1.0) / n).epsilon(1e-12));
    }
  const double r32 = test::grid_calibration("CK02", 32, 0.25 * kPi), r64 = test::grid_calibration("CK02", 64, 0.25 * kPi);
  CHECK(2.0 * r64 - r32 == Approx(0.5).margin(2e-3));
}

TEST_CASE("CK02: a mesh without a quad grid is refused", "[energies][bending]") {
  const TriangleMesh sheet = make_equilateral_sheet(0.03, 0.03, 0.01);
  const MeshTopology topology = build_topology(sheet.F, sheet.num_vertices());
  CHECK_THROWS_WITH(find_model("CK02").make(ModelContext{sheet, topology, Material{}}),
                    "model CK02 needs a structured quad grid (a rectangle from make_rectangle); this mesh has none");
}

