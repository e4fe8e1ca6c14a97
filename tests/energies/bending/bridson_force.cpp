#include <bendlab/energies/bending/bridson_force.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include <bendlab/energies/bending/discrete_shells.hpp>
#include <bendlab/energies/calibration.hpp>
#include <bendlab/energies/core/derivative_check.hpp>
#include <bendlab/energies/registry.hpp>

#include "bending/fixtures.hpp"
#include "test_support.hpp"

using namespace bendlab;
using test::hinge;

namespace {

constexpr double kPi = std::numbers::pi;
using Force = BridsonBendingForce;

Force::Params params() { return Force::Params::from(Material{}); }

// One BMF03 hinge, vertices 0…3, rest state `rest`.
Objective one_hinge(const Eigen::VectorXd& rest, const Force::Params& p = params()) {
  Objective objective(4);
  objective.add_force_term(
      std::make_unique<ForceTerm<Force>>("BMF03", std::vector<std::array<int, 4>>{{0, 1, 2, 3}}, rest, p));
  return objective;
}

Eigen::VectorXd force(const Objective& objective, const Eigen::VectorXd& x) {
  Eigen::VectorXd f;
  objective.forces(x, f);
  return f;
}

// The force Taylor test must pass (slope ≥ 2 − 0.25 over ≥ 4 decades: derivative_check.hpp) and be a real fit.
void require_jacobian_passes(const Objective& objective, const Eigen::VectorXd& x,
                             const DerivativeCheckOptions& options = {}) {
  const DerivativeCheckReport r = check_derivatives(objective, x, options);
  INFO(r.log());
  REQUIRE(r.has_forces);
  CHECK_FALSE(r.force_jacobian.exact);
  CHECK(r.force_jacobian.passed);
  REQUIRE(r.passed);
}

}  // namespace

TEST_CASE("BMF03: the force Jacobian passes the Taylor test", "[energies][bending][bmf03]") {
  std::mt19937 rng(3);
  SECTION("generic: curved rest, random deformed states") {
    const Eigen::VectorXd rest = test::perturbed(hinge(0.4), 1e-3, rng);
    const Objective objective = one_hinge(rest);
    for (int trial = 0; trial < 5; ++trial) require_jacobian_passes(objective, test::perturbed(rest, 3e-3, rng));
  }
  SECTION("flat hinge, theta = 0 exactly (flat and curved rest)") {
    for (double rest_angle : {0.0, 0.5}) require_jacobian_passes(one_hinge(hinge(rest_angle)), hinge(0.0));
  }
  SECTION("folded to +-(pi - 0.05)") {
    // Steps of at most 0.01 L stay on one side of the atan2 branch at ±π, where sin(θ/2) jumps.
    DerivativeCheckOptions options;
    options.h_max = 0.01;
    for (double angle : {kPi - 0.05, -(kPi - 0.05)})
      require_jacobian_passes(one_hinge(hinge(0.0)), hinge(angle), options);
  }
}

TEST_CASE("BMF03: the Jacobian is not symmetric - the force is not a gradient", "[energies][bending][bmf03]") {
  std::mt19937 rng(4);
  const Objective objective = one_hinge(hinge(0.0));
  Eigen::VectorXd f;
  Eigen::SparseMatrix<double> j;
  objective.force_jacobian(test::perturbed(hinge(0.6), 2e-3, rng), f, j);
  const Eigen::MatrixXd jd(j);
  INFO("|J - J^T| / |J| = " << (jd - jd.transpose()).norm() / jd.norm());
  // Measured: ‖J − Jᵀ‖/‖J‖ = 0.44 on this state; a gradient field would give round-off (1e-16).
  CHECK((jd - jd.transpose()).norm() > 1e-3 * jd.norm());
}

TEST_CASE("BMF03: the force is k w (sin(theta/2) - sin(theta0/2)) times -grad theta", "[energies][bending][bmf03]") {
  // ∇θ here comes from Jets through the shared hinge_angle, independently of the u-vectors the model writes.
  std::mt19937 rng(5);
  using Jet = ceres::Jet<double, 12>;
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd rest = test::perturbed(hinge(0.3), 1e-3, rng);
    const Eigen::VectorXd x = test::perturbed(hinge(0.9), 2e-3, rng);
    Eigen::Matrix<Jet, 12, 1> q;
    for (int i = 0; i < 12; ++i) q[i] = Jet(x[i], i);
    const Jet theta = hinge_angle<Jet>(q.segment<3>(0), q.segment<3>(3), q.segment<3>(6), q.segment<3>(9));
    const Eigen::Vector3d e = x.segment<3>(3) - x.segment<3>(0);
    const double area_sum = e.cross(x.segment<3>(6) - x.segment<3>(0)).norm() +
                            (x.segment<3>(9) - x.segment<3>(0)).cross(e).norm();
    const double theta0 = hinge_angle<double>(rest.segment<3>(0), rest.segment<3>(3), rest.segment<3>(6),
                                              rest.segment<3>(9));
    const Eigen::VectorXd expected = -params().k_bend * e.squaredNorm() / area_sum *
                                     (std::sin(0.5 * theta.a) - std::sin(0.5 * theta0)) * theta.v;
    // ~100 operations each way: agreement to 1e-12 relative is round-off.
    CHECK((force(one_hinge(rest), x) - expected).norm() <= 1e-12 * expected.norm());
  }
}

TEST_CASE("BMF03: rigid motions - F(Rx + t) = R F(x), zero net force and torque", "[energies][bending][bmf03]") {
  std::mt19937 rng(6);
  const Objective objective = one_hinge(test::perturbed(hinge(0.2), 1e-3, rng));
  const Eigen::VectorXd x = test::perturbed(hinge(1.1), 2e-3, rng);
  const Eigen::VectorXd f = force(objective, x);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -0.5).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(0.3, -1.2, 0.05);
  Eigen::VectorXd moved(12), rotated_f(12);
  Eigen::Vector3d net = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
  for (int v = 0; v < 4; ++v) {
    moved.segment<3>(3 * v) = r * x.segment<3>(3 * v) + t;
    rotated_f.segment<3>(3 * v) = r * f.segment<3>(3 * v);
    net += f.segment<3>(3 * v);
    torque += x.segment<3>(3 * v).cross(f.segment<3>(3 * v));
  }
  // Round-off bounds: a few ε times |F| (and |x||F| for the torque), with room for ~100 operations.
  CHECK((force(objective, moved) - rotated_f).norm() <= 1e-10 * f.norm());
  CHECK(net.norm() <= 1e-12 * f.norm());
  CHECK(torque.norm() <= 1e-12 * f.norm() * x.norm());
}

TEST_CASE("BMF03: a folded hinge has the closed-form force, restoring towards theta0 != 0",
          "[energies][bending][bmf03]") {
  // hinge(α) (fixtures.hpp) is an isometric fold θ = α of a hinge with |E| = ℓ, heights 0.9ℓ and 1.1ℓ and
  // |N0| + |N1| = 2(0.45 + 0.55)ℓ² = 2ℓ²: weight w = 1/2. The apex force is k w Δs/h along n̂ (u = n̂/h), and the
  // power of the force along the fold is F·dx/dα = −k w Δs (u = −∇θ, dθ/dα = 1), Δs = sin(α/2) − sin(α0/2).
  const double l = 0.01, k = params().k_bend;
  for (double rest_angle : {0.0, 0.6, -1.0}) {
    const Objective objective = one_hinge(hinge(rest_angle));
    CHECK(force(objective, hinge(rest_angle)).norm() == 0.0);  // the rest state carries no force
    for (double alpha : {rest_angle + 0.3, rest_angle - 0.5, 2.5}) {
      const double ds = std::sin(0.5 * alpha) - std::sin(0.5 * rest_angle);
      const Eigen::VectorXd f = force(objective, hinge(alpha));
      CHECK(f.segment<3>(6).norm() == Approx(k * 0.5 * std::abs(ds) / (0.9 * l)).epsilon(1e-12));
      CHECK(f.segment<3>(9).norm() == Approx(k * 0.5 * std::abs(ds) / (1.1 * l)).epsilon(1e-12));
      // Central difference of the fold path: error O(δ²) ≈ 1e-10 relative.
      const double delta = 1e-5;
      const Eigen::VectorXd dx = (hinge(alpha + delta) - hinge(alpha - delta)) / (2.0 * delta);
      CHECK(f.dot(dx) == Approx(-k * 0.5 * ds).epsilon(1e-8));
    }
  }
}

TEST_CASE("BMF03: anisotropy scales hinges by their rest edge direction", "[energies][bending][bmf03]") {
  Force::Params p = params();
  p.warp_scale = 3.0;
  p.weft_scale = 0.5;
  // hinge() has its edge along x, the warp: a fold line along the warp bends the weft threads.
  CHECK(Force::make_rest(hinge(0.0), p).stiffness_scale == Approx(0.5).epsilon(1e-15));
  p.warp = Eigen::Vector3d::UnitY();  // now the edge crosses the warp
  CHECK(Force::make_rest(hinge(0.0), p).stiffness_scale == Approx(3.0).epsilon(1e-15));
  p.warp = Eigen::Vector3d(1.0, 1.0, 0.0);  // 45°: the mean
  CHECK(Force::make_rest(hinge(0.0), p).stiffness_scale == Approx(1.75).epsilon(1e-14));
  const Eigen::VectorXd f1 = force(one_hinge(hinge(0.0)), hinge(0.4));
  CHECK(force(one_hinge(hinge(0.0), p), hinge(0.4)).norm() == Approx(1.75 * f1.norm()).epsilon(1e-13));
}

TEST_CASE("BMF03: degenerate hinges - a finite force near zero height, a clear error at zero area",
          "[energies][bending][bmf03]") {
  const double l = 0.01;
  const Objective objective = one_hinge(hinge(0.0));
  Eigen::VectorXd x = hinge(0.3);
  for (double height : {1e-4, 1e-8}) {
    x.segment<3>(6) << 0.45 * l, height * l, 0.0;  // apex x2 almost on the edge
    const Eigen::VectorXd f = force(objective, x);
    REQUIRE(f.allFinite());
    // The clamp |N0| ≥ 1e-3|E|² bounds u2 by 1/(1e-3ℓ): |F2| ≤ k w_max /(1e-3 ℓ), w_max = ℓ²/(1e-3ℓ² + 1.1ℓ²)·…
    // with |sin| ≤ 1: a generous bound k/(1e-3 ℓ).
    CHECK(f.segment<3>(6).norm() <= params().k_bend / (1e-3 * l));
  }
  x.segment<3>(6) << 0.45 * l, 0.0, 0.0;  // exactly on the edge: zero area
  CHECK(force(objective, x).allFinite());
  Eigen::VectorXd f;
  Eigen::SparseMatrix<double> j;
  CHECK_THROWS_AS(objective.force_jacobian(x, f, j), NumericalError);
  CHECK_THROWS_WITH(objective.force_jacobian(x, f, j), Catch::Contains("element 0") && Catch::Contains("vertices 0, 1, 2, 3"));
}

TEST_CASE("BMF03: registry - a force model, no energy", "[energies][bending][bmf03]") {
  const ModelInfo& model = find_model("BMF03");
  CHECK(model.is_force_model());
  CHECK(model.kind == ModelKind::Bending);
  const TriangleMesh sheet = derivative_check_sheet();
  const MeshTopology topology = build_topology(sheet.F, sheet.num_vertices());
  CHECK_THROWS_WITH(model.make(ModelContext{sheet, topology, Material{}}),
                    Catch::Contains("BMF03 is a force model") && Catch::Contains("dynamics"));
  const Objective objective = make_objective(ModelContext{sheet, topology, Material{}}, {"stvk", "BMF03"});
  CHECK(objective.terms().size() == 1);
  CHECK(objective.has_forces());
  const DerivativeCheckReport r = check_model_derivatives(model, sheet, Material{}, 1);
  INFO(r.log());
  CHECK(r.has_forces);
  CHECK(r.passed);
}

TEST_CASE("BMF03: the work of rolling onto a cylinder is the GH+03 (k = 4D) energy up to O(theta^2)",
          "[energies][bending][bmf03]") {
  // Along the rolling path W = Σ 2 k w (1 − cos(θ/2)) with w = |E|²/(|N0| + |N1|) on the current mesh, and
  // k w θ²/4 with k = 4D and the rest weight is GH+03's (D/6) energy hinge by hinge (docs/models.md, BMF03).
  // The differences are O(θ²) relative: 1 − cos(θ/2) = θ²/8 (1 − θ²/48 + …), and the chords of the rolled mesh
  // shorten by (ℓ/R)²/24, which changes |E|² and the areas in w by at most ~θ²/12. So |W/E_GH+03 − 1| ≤ θ_max²/12.
  const ModelInfo& bmf = find_model("BMF03");
  const ModelInfo& gh = find_model("GH+03");
  constexpr double kRadius = 0.5;
  for (const char* pattern : {"regular", "alternating", "criss-cross", "equilateral", "jittered"})
    for (int n : {8, 16}) {
      const TriangleMesh sheet = calibration_sheet(pattern, n);
      const double w64 = cylinder_rolling_work(bmf, sheet, Material{}, kRadius, 0.3, 64);
      const double w128 = cylinder_rolling_work(bmf, sheet, Material{}, kRadius, 0.3, 128);
      const double w256 = cylinder_rolling_work(bmf, sheet, Material{}, kRadius, 0.3, 256);
      const double e = cylinder_calibration(gh, sheet, Material{}, kRadius, 0.3).energy;
      // Largest dihedral angle: ≤ (longest edge across a hinge)·(1/R) ≲ 2·(√2/n)/R for these meshes.
      const double theta_max = 2.0 * std::sqrt(2.0) / n / kRadius;
      INFO(pattern << ", n = " << n << ": W(64) = " << w64 << " J, W(128) = " << w128 << " J, W(256) = " << w256
                   << " J, GH+03 " << e << " J");
      // The midpoint rule converges at second order in the step count: the observed order from three step
      // counts must be ≥ 1.8; Richardson then removes the h² term.
      const double order = std::log2(std::abs(w128 - w64) / std::abs(w256 - w128));
      CHECK(order >= 1.8);
      const double w = w256 + (w256 - w128) / 3.0;
      CHECK(std::abs(w / e - 1.0) <= theta_max * theta_max / 12.0);
    }
}

TEST_CASE("BMF03: the work is path dependent - the straight path differs from the rolling path",
          "[energies][bending][bmf03]") {
  const ModelInfo& bmf = find_model("BMF03");
  const TriangleMesh sheet = calibration_sheet("regular", 8);
  const double rolled = cylinder_rolling_work(bmf, sheet, Material{}, 0.5, 0.0, 128);
  const double straight = straight_path_work(bmf, sheet, Material{}, 0.5, 0.0, 128);
  const double straight_fine = straight_path_work(bmf, sheet, Material{}, 0.5, 0.0, 256);
  INFO("rolling " << rolled << " J, straight " << straight << " J (" << straight_fine << " J with 256 steps)");
  const double quadrature = std::abs(straight_fine - straight);
  // The difference must stand far above the quadrature error of either path.
  CHECK(std::abs(straight - rolled) > 100.0 * quadrature);
  CHECK(std::abs(straight - rolled) > 1e-4 * rolled);
}
