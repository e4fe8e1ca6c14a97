#include <bendlab/energies/bending/kl_midedge.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include <bendlab/energies/calibration.hpp>
#include <bendlab/energies/model_check.hpp>
#include <bendlab/energies/registry.hpp>
#include <bendlab/mesh/topology.hpp>
#include <bendlab/mesh/generators.hpp>

#include "test_support.hpp"
#include "bending/midedge_fixtures.hpp"

using namespace bendlab;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kL = test::kMidedgePatch;  // patch size, m

KLMidedge::Params params(double nu = 0.3) { return test::midedge_params(nu); }

Eigen::VectorXd patch(const Eigen::Vector3d& fold) { return test::midedge_patch(fold); }

// Positions of a patch lifted onto the height field z = ½ Xᵀ H X (X the in-plane position); neighbours are exact
// point reflections (a translation-invariant stencil).
Eigen::VectorXd lifted_patch(const Eigen::Matrix2d& h) {
  const Eigen::Vector2d q[3] = {{0, 0}, {kL, 0}, {0.3 * kL, 0.9 * kL}};
  Eigen::VectorXd x(18);
  for (int k = 0; k < 6; ++k) {
    const Eigen::Vector2d p = k < 3 ? q[k] : Eigen::Vector2d(q[(k + 1) % 3] + q[(k + 2) % 3] - q[k % 3]);
    x.segment<3>(3 * k) << p[0], p[1], 0.5 * p.dot(h * p);
  }
  return x;
}

// Ā (D/2)[ν (tr M)² + (1−ν) tr M²], M = Ī⁻¹ II for the face of `lifted_patch` — written from the continuum
// formula, independently of the model's K.
double density_energy(const Eigen::Matrix2d& ii, const KLMidedge::Params& p) {
  Eigen::Matrix2d basis;  // columns a1, a2 (in-plane, rest)
  basis << kL, 0.3 * kL, 0, 0.9 * kL;
  const Eigen::Matrix2d metric = basis.transpose() * basis;
  const Eigen::Matrix2d m = metric.inverse() * ii;
  const double area = 0.5 * std::sqrt(metric.determinant());
  return area * 0.5 * p.bending_stiffness *
         (p.poisson_ratio * m.trace() * m.trace() + (1.0 - p.poisson_ratio) * (m * m).trace());
}

Objective single_face(const Eigen::VectorXd& rest, const KLMidedge::Params& p, std::array<bool, 3> free_edge) {
  Objective objective(6);
  std::vector<KLMidedge::Rest> rests{KLMidedge::make_rest(rest, p, free_edge)};
  objective.add_term(std::make_unique<Term<KLMidedge>>("element", std::vector{std::array<int, 6>{0, 1, 2, 3, 4, 5}},
                                                       std::move(rests), 6, p));
  return objective;
}

}  // namespace

TEST_CASE("KL-midedge: derivatives pass the Taylor tests", "[energies][bending]") {
  std::mt19937 rng(1);
  SECTION("generic: curved rest, random deformed states") {
    const Eigen::VectorXd rest = test::perturbed(patch({0.2, -0.1, 0.3}), 1e-3, rng);
    const Objective objective = test::single_element_objective<KLMidedge>(rest, params());
    for (int trial = 0; trial < 4; ++trial) test::require_derivatives_pass(objective, test::perturbed(rest, 2e-3, rng));
  }
  SECTION("flat: theta = 0 exactly on all three edges (flat rest, and curved rest)") {
    for (double rest_fold : {0.0, 0.4}) {
      const Objective objective =
          test::single_element_objective<KLMidedge>(patch(Eigen::Vector3d::Constant(rest_fold)), params());
      test::require_derivatives_pass(objective, patch(Eigen::Vector3d::Zero()));
    }
  }
  SECTION("folded: |theta| up to pi - 0.3") {
    // c = 2h sin(θ/2) is smooth up to the full fold; steps stay below the distance to it (h_max = 0.01 of the
    // patch size, the fold is 0.3 rad away).
    DerivativeCheckOptions options;
    options.h_max = 0.01;
    const Objective objective = test::single_element_objective<KLMidedge>(patch(Eigen::Vector3d::Zero()), params());
    test::require_derivatives_pass(objective, patch({kPi - 0.3, -(kPi - 0.3), 2.0}), options);
  }
  SECTION("boundary face: free edges minimised out") {
    const Eigen::VectorXd rest = test::perturbed(patch({0.1, 0.2, -0.2}), 1e-3, rng);
    const Objective objective = single_face(rest, params(), {false, true, false});
    test::require_derivatives_pass(objective, test::perturbed(rest, 2e-3, rng));
  }
  SECTION("the registered term on the derivative-check sheet (boundary faces included)") {
    const DerivativeCheckReport r =
        check_model_derivatives(find_model("KL-midedge"), derivative_check_sheet(), Material{}, 1);
    INFO(r.log());
    CHECK(r.passed);
  }
}

TEST_CASE("KL-midedge: rigid-motion invariance and zero energy at rest", "[energies][bending]") {
  std::mt19937 rng(2);
  const Eigen::VectorXd rest = patch({0.3, -0.2, 0.5});
  const Objective objective = test::single_element_objective<KLMidedge>(rest, params());
  test::require_rigid_motion_invariance(objective, test::perturbed(rest, 2e-3, rng), rng);
  CHECK(objective.value(rest) == 0.0);
  const Objective boundary = single_face(rest, params(), {true, false, false});
  test::require_rigid_motion_invariance(boundary, test::perturbed(rest, 2e-3, rng), rng);
}

TEST_CASE("KL-midedge: a quadratic height field gives the continuum density, Gaussian term included",
          "[energies][bending]") {
  // On a translation-invariant stencil c_i equals the apex height difference Δ_i exactly for a quadratic height
  // field to first order in the slope (docs/design.md, "Lattice identities"), so II_αβ = a_αᵀ H a_β. Curvatures ~1/m on
  // a 1 cm patch give slopes ~1e-2: the neglected terms are O(slope²) = 1e-4 relative — the tolerance 1e-3.
  for (double nu : {0.0, 0.3, 0.45}) {
    Eigen::Matrix2d h;
    h << 1.3, 0.4, 0.4, -0.7;  // saddle-like: K = κ1κ2 < 0, so the Gaussian term matters
    const Eigen::VectorXd x = lifted_patch(h);
    const Objective objective =
        test::single_element_objective<KLMidedge>(lifted_patch(Eigen::Matrix2d::Zero()), params(nu));
    Eigen::Matrix2d basis;
    basis << kL, 0.3 * kL, 0, 0.9 * kL;
    const double expected = density_energy(basis.transpose() * h * basis, params(nu));
    INFO("nu = " << nu);
    CHECK(objective.value(x) == Approx(expected).epsilon(1e-3));
  }
}

TEST_CASE("KL-midedge: a free edge minimises its director out, an isolated face has no bending energy",
          "[energies][bending]") {
  Eigen::Matrix2d h;
  h << 1.3, 0.4, 0.4, -0.7;
  const Eigen::VectorXd flat = lifted_patch(Eigen::Matrix2d::Zero());
  const Eigen::VectorXd x = lifted_patch(h);
  Eigen::Matrix2d basis;
  basis << kL, 0.3 * kL, 0, 0.9 * kL;
  const Eigen::Matrix2d ii = basis.transpose() * h * basis;
  // Edge 2 (opposite q2) free: c2 enters only II22, so the energy is the continuum form minimised over II22. The
  // form is quadratic in t = II22: its minimum from three samples (exact for a parabola).
  auto form = [&](double t) {
    Eigen::Matrix2d m = ii;
    m(1, 1) = t;
    return density_energy(m, params());
  };
  const double s = std::abs(ii(1, 1)) + 1e-6;
  const double f0 = form(0.0), fp = form(s), fm = form(-s);
  const double curvature = (fp - 2.0 * f0 + fm) / (s * s), slope = (fp - fm) / (2.0 * s);
  const double minimum = f0 - 0.5 * slope * slope / curvature;
  CHECK(single_face(flat, params(), {false, false, true}).value(x) == Approx(minimum).epsilon(1e-3));  // as above
  CHECK(minimum < density_energy(ii, params()));
  CHECK(single_face(flat, params(), {true, true, true}).value(x) == 0.0);
}

TEST_CASE("KL-midedge: bad input is a clear error", "[energies][bending]") {
  Eigen::VectorXd degenerate = patch(Eigen::Vector3d::Zero());
  degenerate.segment<3>(6) = 0.5 * degenerate.segment<3>(3);  // q2 on the edge q0-q1
  CHECK_THROWS_WITH(test::single_element_objective<KLMidedge>(degenerate, params()),
                    Catch::Contains("element 0") && Catch::Contains("degenerate"));
}

namespace {

// Energy of the faces whose rest centroid lies within `radius` of the sheet's centre, over their Kirchhoff energy
// (D/2)[(κ1+κ2)² − 2(1−ν)κ1κ2]·area = D(1+ν)/R²·area, after the flat sheet is lifted onto the sphere of radius R
// (z = R − √(R² − ρ²)). Only interior faces are counted, so the boundary strip does not enter.
double sphere_ratio(const TriangleMesh& flat, double sphere_radius, double radius, double nu) {
  Material m;
  m.poisson_ratio = nu;
  const MeshTopology topology = build_topology(flat.F, flat.num_vertices());
  const std::unique_ptr<TermBase> term = find_model("KL-midedge").make(ModelContext{flat, topology, m});
  const Eigen::RowVector3d centre = flat.V.colwise().mean();
  Positions lifted = flat.V;
  for (int v = 0; v < flat.num_vertices(); ++v) {
    const double rho2 = (flat.V.row(v) - centre).head<2>().squaredNorm();
    lifted(v, 2) = sphere_radius - std::sqrt(sphere_radius * sphere_radius - rho2);
  }
  const Eigen::VectorXd energies = term->element_values(as_dof_vector(lifted));
  double energy = 0.0, area = 0.0;
  for (int f = 0; f < flat.num_faces(); ++f) {
    Eigen::RowVector3d c = Eigen::RowVector3d::Zero();
    for (int k = 0; k < 3; ++k) c += flat.V.row(flat.F(f, k)) / 3.0;
    if ((c - centre).norm() > radius) continue;
    const Eigen::Vector3d u = (flat.V.row(flat.F(f, 1)) - flat.V.row(flat.F(f, 0))).transpose();
    const Eigen::Vector3d w = (flat.V.row(flat.F(f, 2)) - flat.V.row(flat.F(f, 0))).transpose();
    area += 0.5 * u.cross(w).norm();
    energy += energies[f];
  }
  return energy / (m.bending_stiffness() * (1.0 + nu) / (sphere_radius * sphere_radius) * area);
}

}  // namespace

TEST_CASE("KL-midedge: cylinder calibration converges to the Kirchhoff energy on translation-invariant lattices",
          "[energies][bending]") {
  // No calibration constant (docs/models.md, KL-midedge): on a translation-invariant lattice c_i is the apex height
  // difference of the quadratic approximation, so the interior density is D/(2R²) up to O(ℓ²/R²); the boundary
  // strip (free directors) costs a share ∝ 1/n, removed by the order-1 extrapolation 2r(64) − r(32). Measured
  // within 4e-4 of 1 in every direction on the regular and equilateral lattices; tolerance 2e-3 as for GH+03.
  // (Alternating, criss-cross and jittered meshes are not translation invariant: biased, docs/models.md.)
  for (const char* pattern : {"regular", "equilateral"})
    for (double direction : {0.0, 0.25 * kPi, 0.5 * kPi}) {
      const double r32 = cylinder_calibration(find_model("KL-midedge"), calibration_sheet(pattern, 32), Material{},
                                              0.5, direction).ratio;
      const double r64 = cylinder_calibration(find_model("KL-midedge"), calibration_sheet(pattern, 64), Material{},
                                              0.5, direction).ratio;
      INFO(pattern << ", direction " << direction << ": " << r32 << ", " << r64);
      CHECK(r64 < 1.0);  // the boundary strip is softer
      CHECK(2.0 * r64 - r32 == Approx(1.0).margin(2e-3));
    }
}

TEST_CASE("KL-midedge: the sphere measures the Gaussian term, for every Poisson ratio", "[energies][bending]") {
  // A flat sheet lifted onto a sphere (κ1 = κ2 = 1/R, K = 1/R²): the Kirchhoff density D(1+ν)/R² depends on ν only
  // through the Gaussian term −2(1−ν)K. Interior faces within 0.25 m of the centre, R = 10 m: the lift is not a
  // quadratic and stretches the metric by O(ρ²/R²) = 6e-4, hence the tolerance 1e-3 (measured 3e-4 for both ν,
  // on the regular, criss-cross and equilateral lattices, n = 16 and 32).
  for (const char* pattern : {"regular", "criss-cross", "equilateral"})
    for (double nu : {0.0, 0.4})
      for (int n : {16, 32}) {
        INFO(pattern << ", nu = " << nu << ", n = " << n);
        CHECK(sphere_ratio(calibration_sheet(pattern, n), 10.0, 0.25, nu) == Approx(1.0).margin(1e-3));
      }
}

TEST_CASE("KL-midedge: orthotropic option", "[energies][bending]") {
  std::mt19937 rng(3);
  SECTION("the isotropic law through the orthotropic path is the isotropic model") {
    // Same density written two ways (Ī⁻¹ traces vs the curvature tensor in an orthonormal frame): equal to
    // round-off, any warp direction in the face.
    const Eigen::VectorXd rest = test::perturbed(patch({0.2, -0.3, 0.1}), 1e-3, rng);
    KLMidedge::Params ortho = params(0.3);
    ortho.orthotropic = OrthotropicBending::isotropic(ortho.bending_stiffness, 0.3);
    ortho.orthotropic->warp = Eigen::Vector3d(0.6, 0.8, 0.1);
    const KLMidedge::Rest a = KLMidedge::make_rest(rest, params(0.3));
    const KLMidedge::Rest b = KLMidedge::make_rest(rest, ortho);
    CHECK((a.stiffness - b.stiffness).norm() <= 1e-12 * a.stiffness.norm());
  }
  SECTION("rolled along the warp it costs D11, along the weft D22") {
    // Regular 32×32 and 64×64 sheets (translation invariant, so each density is exact in the interior), rolled onto
    // R = 0.5 m along x (warp) and y (weft); with D12 = 0 the interior density is D11/(2R²), resp. D22/(2R²); the
    // boundary strip is removed by the order-1 extrapolation. Within 2e-3 as for the isotropic calibration.
    const double d = Material{}.bending_stiffness();
    KLMidedge::Params p = params();
    p.orthotropic = OrthotropicBending{d, 0.1 * d, 0.0, 0.05 * d};
    for (int axis = 0; axis < 2; ++axis) {
      double ratio[2];
      for (int k = 0; k < 2; ++k) {
        const TriangleMesh sheet = calibration_sheet("regular", 32 << k);
        const MeshTopology topology = build_topology(sheet.F, sheet.num_vertices());
        const std::unique_ptr<TermBase> term = make_kl_midedge_term_with(ModelContext{sheet, topology, Material{}}, p);
        const double energy = term->value(as_dof_vector(roll_onto_cylinder(sheet.V, 0.5, axis * 0.5 * kPi)));
        ratio[k] = energy / (0.5 * (axis == 0 ? p.orthotropic->d11 : p.orthotropic->d22) / 0.25);
      }
      INFO("axis " << axis << ": " << ratio[0] << ", " << ratio[1]);
      CHECK(2.0 * ratio[1] - ratio[0] == Approx(1.0).margin(2e-3));
    }
  }
  SECTION("Taylor test with an orthotropic law") {
    KLMidedge::Params p = params();
    p.orthotropic = OrthotropicBending{1e-4, 2e-5, 1e-5, 3e-5};
    const Eigen::VectorXd rest = test::perturbed(patch({0.2, -0.1, 0.3}), 1e-3, rng);
    test::require_derivatives_pass(test::single_element_objective<KLMidedge>(rest, p), test::perturbed(rest, 2e-3, rng));
  }
  SECTION("a warp normal to the sheet is a clear error") {
    KLMidedge::Params p = params();
    p.orthotropic = OrthotropicBending::isotropic(1e-4, 0.3);
    p.orthotropic->warp = Eigen::Vector3d::UnitZ();
    const TriangleMesh sheet = calibration_sheet("regular", 2);
    const MeshTopology topology = build_topology(sheet.F, sheet.num_vertices());
    CHECK_THROWS_WITH(make_kl_midedge_term_with(ModelContext{sheet, topology, Material{}}, p),
                      Catch::Contains("element 0") && Catch::Contains("warp"));
  }
}
