#include <bendlab/energies/bending/kl_director.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include <bendlab/energies/calibration.hpp>
#include <bendlab/energies/registry.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/topology.hpp>
#include <bendlab/mesh/unstructured.hpp>
#include <bendlab/solvers/dof_map.hpp>
#include <bendlab/solvers/edge_unknowns.hpp>
#include <bendlab/solvers/energy_function.hpp>
#include <bendlab/solvers/newton.hpp>
#include <bendlab/solvers/time_integrator.hpp>

#include "test_support.hpp"
#include "bending/director_plate_solve.hpp"
#include "bending/midedge_fixtures.hpp"

using namespace bendlab;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kL = test::kMidedgePatch;  // patch size, m

KLMidedge::Params params(double nu = 0.3) { return test::midedge_params(nu); }

Eigen::VectorXd patch(const Eigen::Vector3d& fold) { return test::midedge_patch(fold); }

// One director face over 6 vertices and 3 scalars (layout {6, 3}); `boundary` edges have no neighbour.
template <class Model>
Objective single_face(const Eigen::VectorXd& rest_positions, const KLMidedge::Params& p,
                      std::array<bool, 3> boundary = {false, false, false},
                      std::array<double, 3> sign = {1.0, -1.0, 1.0}) {
  const DofLayout layout{6, 3};
  Objective objective(layout);
  std::array<typename Model::Edge, 3> kind;
  for (int k = 0; k < 3; ++k) kind[k] = boundary[k] ? Model::Edge::Free : Model::Edge::Interior;
  std::vector<typename Model::Rest> rests{Model::make_rest(rest_positions, p, kind, sign)};
  objective.add_term(std::make_unique<Term<Model>>(
      "element", std::vector{std::array<int, 9>{0, 1, 2, 3, 4, 5, 0, 1, 2}}, std::move(rests), layout, p));
  return objective;
}

// Positions `x` (18) with directors `phi` appended.
Eigen::VectorXd with_directors(const Eigen::VectorXd& x, const Eigen::Vector3d& phi) {
  Eigen::VectorXd y(21);
  y << x, phi;
  return y;
}

// A rigid motion of the positions block of a director state; the directors (angles relative to the faces) stay.
Eigen::VectorXd rigid_motion(const Eigen::VectorXd& x, int num_vertices, const Eigen::Matrix3d& r,
                             const Eigen::Vector3d& t) {
  Eigen::VectorXd y = x;
  for (int v = 0; v < num_vertices; ++v) y.segment<3>(3 * v) = r * x.segment<3>(3 * v) + t;
  return y;
}

}  // namespace

TEMPLATE_TEST_CASE("KL-director: derivatives pass the Taylor tests", "[energies][bending][director]", KLDirectorTan,
                   KLDirectorSin) {
  std::mt19937 rng(1);
  SECTION("generic: curved rest, random deformed states and directors") {
    const Eigen::VectorXd rest = test::perturbed(patch({0.2, -0.1, 0.3}), 1e-3, rng);
    const Objective objective = single_face<TestType>(rest, params());
    for (int trial = 0; trial < 4; ++trial)
      test::require_derivatives_pass(
          objective, with_directors(test::perturbed(rest, 2e-3, rng), 0.2 * Eigen::Vector3d::Random()));
  }
  SECTION("flat: theta = 0 on every edge, directors 0") {
    const Objective objective = single_face<TestType>(patch(Eigen::Vector3d::Zero()), params());
    test::require_derivatives_pass(objective, with_directors(patch(Eigen::Vector3d::Zero()), Eigen::Vector3d::Zero()));
  }
  SECTION("folded: |theta/2 + phi| up to 1.2 rad") {
    // tan has its pole at π/2: steps stay well inside it (h_max = 0.01 of the patch size and of the angles).
    DerivativeCheckOptions options;
    options.h_max = 0.01;
    const Objective objective = single_face<TestType>(patch(Eigen::Vector3d::Zero()), params());
    test::require_derivatives_pass(objective, with_directors(patch({2.0, -2.0, 1.0}), {0.2, 0.2, -0.3}), options);
  }
  SECTION("boundary face: directors of boundary edges act alone") {
    const Eigen::VectorXd rest = test::perturbed(patch({0.1, 0.2, -0.2}), 1e-3, rng);
    const Objective objective = single_face<TestType>(rest, params(), {false, true, true});
    test::require_derivatives_pass(objective, with_directors(test::perturbed(rest, 2e-3, rng), {0.1, -0.2, 0.3}));
  }
}

TEMPLATE_TEST_CASE("KL-director: the closed-form coefficient derivatives equal AD of their definition",
                   "[energies][bending][director]", KLDirectorTan, KLDirectorSin) {
  // The model differentiates ψ(c) and takes c's derivatives through the closed-form hinge angle
  // (MidedgeDirectorCoefficients); InBaseVariables differentiates ψ(c(z)) by the second-order scalar over all 18
  // variables — the definition. Equal to round-off: 1e-9 relative to the largest entry (the two paths sum ~100
  // terms of different magnitudes; a wrong term is O(1)). Interior, free and clamped edges; exact and PSD forms.
  using Exact = ElementEvaluator<TestType>;
  using Definition = ElementEvaluator<InBaseVariables<TestType>>;
  std::mt19937 rng(11);
  const Eigen::VectorXd rest = test::perturbed(patch({0.2, -0.1, 0.3}), 1e-3, rng);
  using Edge = typename TestType::Edge;
  for (const std::array<Edge, 3> kind : {std::array{Edge::Interior, Edge::Interior, Edge::Interior},
                                         std::array{Edge::Free, Edge::Interior, Edge::Clamped}})
    for (int trial = 0; trial < 3; ++trial) {
      const typename TestType::Rest r = TestType::make_rest(rest, params(), kind, {1.0, -1.0, 1.0});
      const Eigen::Matrix<double, 21, 1> q = with_directors(test::perturbed(rest, 2e-3, rng),
                                                            0.3 * Eigen::Vector3d::Random());
      typename ElementTraits<TestType>::DofVector g1, g2;
      typename ElementTraits<TestType>::DofMatrix h1, h2;
      const double e1 = Exact::hessian(q, r, params(), g1, h1);
      const double e2 = Definition::hessian(q, r, params(), g2, h2);
      CHECK(e1 == Approx(e2).epsilon(1e-12));
      CHECK((g1 - g2).cwiseAbs().maxCoeff() <= 1e-9 * g2.cwiseAbs().maxCoeff());
      CHECK((h1 - h2).cwiseAbs().maxCoeff() <= 1e-9 * h2.cwiseAbs().maxCoeff());
      CHECK(h1 == h1.transpose());  // assembled Hessians must be exactly symmetric
      // PSD form: positive semidefinite to round-off.
      Exact::hessian(q, r, params(), g1, h1, true);
      const double smallest = Eigen::SelfAdjointEigenSolver<decltype(h1)>(h1).eigenvalues().minCoeff();
      CHECK(smallest >= -1e-12 * h1.cwiseAbs().maxCoeff());
    }
}

TEST_CASE("KL-director: the registered models pass the derivative check on a sheet", "[energies][bending][director]") {
  for (const char* id : {"KL-director-tan", "KL-director-sin"}) {
    const TriangleMesh sheet = calibration_sheet("jittered", 4);
    const MeshTopology topology = build_topology(sheet.F, sheet.num_vertices());
    const Objective objective = make_objective(ModelContext{sheet, topology, Material{}}, {id});
    REQUIRE(objective.layout() == DofLayout{sheet.num_vertices(), static_cast<int>(topology.edges.size())});
    std::mt19937 rng(4);
    Eigen::VectorXd x = objective.layout().with_zero_scalars(
        as_dof_vector(roll_onto_cylinder(sheet.V, 2.0, 0.3)));
    x = test::perturbed(x, 0.02, rng);  // positions by 2 cm on a 1 m sheet of 25 cm cells, directors by 0.02 rad
    INFO(id);
    test::require_derivatives_pass(objective, x);
  }
}

TEMPLATE_TEST_CASE("KL-director: rigid-motion invariance and zero energy at rest", "[energies][bending][director]",
                   KLDirectorTan, KLDirectorSin) {
  std::mt19937 rng(2);
  const Eigen::VectorXd rest = patch({0.3, -0.2, 0.5});
  for (const std::array<bool, 3> boundary : {std::array{false, false, false}, std::array{true, false, true}}) {
    const Objective objective = single_face<TestType>(rest, params(), boundary);
    CHECK(objective.value(with_directors(rest, Eigen::Vector3d::Zero())) == 0.0);
    const Eigen::VectorXd x = with_directors(test::perturbed(rest, 2e-3, rng), {0.1, -0.05, 0.2});
    const double e0 = objective.value(x);
    REQUIRE(e0 > 0.0);
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::VectorXd y = rigid_motion(x, 6, test::random_rotation(rng), Eigen::Vector3d::Random());
      CHECK(std::abs(objective.value(y) - e0) <= 1e-12 * e0);  // a few ulps per operation, as test_support.hpp
    }
    // No net force and no net torque from the positions' gradient (the directors are rotation invariant).
    Eigen::VectorXd g;
    objective.gradient(x, g);
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
    double scale = 0.0;
    for (int v = 0; v < 6; ++v) {
      force += g.segment<3>(3 * v);
      torque += x.segment<3>(3 * v).cross(g.segment<3>(3 * v));
      scale += x.segment<3>(3 * v).norm() * g.segment<3>(3 * v).norm();
    }
    CHECK(force.norm() <= 1e-12 * g.head<18>().cwiseAbs().sum());
    CHECK(torque.norm() <= 1e-12 * scale);
  }
}

TEST_CASE("KL-director-sin with zero directors is KL-midedge on an interior face", "[energies][bending][director]") {
  // The same c_i = 2 h_i sin(θ_i/2) and the same K: the two models differ only by the director unknowns, so at
  // φ = 0 their energies agree to round-off (a different code path: KL-midedge's own term).
  std::mt19937 rng(5);
  const Eigen::VectorXd rest = test::perturbed(patch({0.2, -0.1, 0.3}), 1e-3, rng);
  const Objective director = single_face<KLDirectorSin>(rest, params());
  const Objective midedge = test::single_element_objective<KLMidedge>(rest, params());
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd x = test::perturbed(rest, 2e-3, rng);
    const double expected = midedge.value(x);
    CHECK(director.value(with_directors(x, Eigen::Vector3d::Zero())) == Approx(expected).epsilon(1e-12));
  }
}

TEST_CASE("KL-director: a director turns the mid-edge normal about its edge", "[energies][bending][director]") {
  // Flat rest, flat state: c_i = 2 h_i f(σ_i φ_i), so one director alone gives δ = (0, 2 h_1 f(σ_1 φ), 0) and
  // W = ½ K_11 δ_1² — K_11 from the isotropic formula written out here (Ā D [ν (tr Ī⁻¹B_1)² + (1−ν) tr (Ī⁻¹B_1)²],
  // B_1 = e_1 e_1ᵀ in the basis a1, a2), h_1 the height of q1 above edge 1 (q2 − q0).
  const Eigen::VectorXd flat = patch(Eigen::Vector3d::Zero());
  const KLMidedge::Params p = params(0.3);
  Eigen::Matrix2d metric;
  metric << kL * kL, 0.3 * kL * kL, 0.3 * kL * kL, (0.09 + 0.81) * kL * kL;
  Eigen::Matrix2d b1 = Eigen::Matrix2d::Zero();
  b1(0, 0) = 1.0;
  const Eigen::Matrix2d m = metric.inverse() * b1;
  const double area = 0.5 * 0.9 * kL * kL;
  const double k11 = area * p.bending_stiffness * (0.3 * m.trace() * m.trace() + 0.7 * (m * m).trace());
  const double h1 = 0.9 * kL * kL / std::hypot(0.3 * kL, 0.9 * kL);  // 2·area / |q2 − q0|
  const double phi = 0.1;
  const Eigen::VectorXd x = with_directors(flat, {0.0, phi, 0.0});
  // sign[1] = −1 (single_face's default): f(−φ) = −f(φ), δ² the same.
  CHECK(single_face<KLDirectorTan>(flat, p).value(x) ==
        Approx(0.5 * k11 * std::pow(2.0 * h1 * std::tan(phi), 2)).epsilon(1e-12));
  CHECK(single_face<KLDirectorSin>(flat, p).value(x) ==
        Approx(0.5 * k11 * std::pow(2.0 * h1 * std::sin(phi), 2)).epsilon(1e-12));
}

namespace {

struct CylinderResult {
  double interior_ratio;  // energy of the faces of the central square over D/(2R²)·their area
  double total_ratio;     // whole sheet over D/(2R²)·1 m²
  double max_director;    // max |φ| (rad)
};

// A 1 m sheet (`pattern` with n cells per side, or any unit-square mesh) rolled onto the cylinder of radius
// R = 0.5 m along x, positions exact, directors minimised with the positions held (boundary directors held at 0
// when `hold_boundary`).
CylinderResult rolled_sheet(const char* id, const TriangleMesh& sheet, bool hold_boundary) {
  constexpr double kRadius = 0.5;
  const MeshTopology topology = build_topology(sheet.F, sheet.num_vertices());
  const Material material;
  const Objective objective = make_objective(ModelContext{sheet, topology, material}, {id});
  Eigen::VectorXd x =
      objective.layout().with_zero_scalars(as_dof_vector(roll_onto_cylinder(sheet.V, kRadius, 0.0)));
  const std::vector<int> held = hold_boundary ? topology.boundary_edges : std::vector<int>{};
  const SolverSummary summary = minimise_scalar_unknowns(objective, x, held);
  INFO(summary.report());
  REQUIRE(summary.converged());
  const Eigen::VectorXd energies = objective.terms().front()->element_values(x);
  const double density = 0.5 * material.bending_stiffness() / (kRadius * kRadius);
  double interior = 0.0, interior_area = 0.0, total = 0.0;
  for (int f = 0; f < sheet.num_faces(); ++f) {
    Eigen::RowVector3d c = Eigen::RowVector3d::Zero();
    for (int k = 0; k < 3; ++k) c += sheet.V.row(sheet.F(f, k)) / 3.0;
    total += energies[f];
    if ((c.head<2>().array() - 0.5).abs().maxCoeff() > 0.25) continue;
    const Eigen::Vector3d u = (sheet.V.row(sheet.F(f, 1)) - sheet.V.row(sheet.F(f, 0))).transpose();
    const Eigen::Vector3d w = (sheet.V.row(sheet.F(f, 2)) - sheet.V.row(sheet.F(f, 0))).transpose();
    interior_area += 0.5 * u.cross(w).norm();
    interior += energies[f];
  }
  return {interior / (density * interior_area), total / density,
          objective.layout().scalars(x).cwiseAbs().maxCoeff()};
}

CylinderResult rolled_cylinder(const char* id, const char* pattern, int n, bool hold_boundary) {
  return rolled_sheet(id, calibration_sheet(pattern, n), hold_boundary);
}

}  // namespace

TEST_CASE("KL-director: the rolled cylinder converges to Kirchhoff at second order on every pattern",
          "[energies][bending][director][convergence]") {
  // Kirchhoff: a cylinder of radius R has the density D/(2R²) (κ1 = 1/R, κ2 = 0), in any orientation, with no
  // calibration constant. KL-midedge reaches it only on translation-invariant lattices (1.65× on criss-cross);
  // with the directors minimised the interior density converges at O(h²) on every pattern. Asserted: the interior
  // error falls by at least 2^1.5 from n = 16 to 32 (an observed order ≥ 1.5; second order gives 4), and is below
  // 1e-3 at n = 32 (libshell's same formula: 8e-5 criss-cross, 4e-4 jittered at N = 32). The optimal directors
  // are a real O(h) correction on the irregular patterns (max |φ|·n of order 1), not round-off.
  for (const char* id : {"KL-director-tan", "KL-director-sin"})
    for (const char* pattern : {"regular", "alternating", "criss-cross", "jittered", "equilateral"}) {
      const CylinderResult r16 = rolled_cylinder(id, pattern, 16, true);
      const CylinderResult r32 = rolled_cylinder(id, pattern, 32, true);
      const double e16 = std::abs(r16.interior_ratio - 1.0), e32 = std::abs(r32.interior_ratio - 1.0);
      INFO(id << " on " << pattern << ": interior ratio " << r16.interior_ratio << " (n = 16), " << r32.interior_ratio
              << " (n = 32); max |phi| " << r16.max_director << ", " << r32.max_director);
      CHECK(e32 < 1e-3);
      CHECK((e32 <= e16 / std::pow(2.0, 1.5) || e32 < 1e-9));  // exact on lattices where the error is round-off
    }
}

TEST_CASE("KL-director: the rolled cylinder converges at second order on unstructured meshes",
          "[energies][bending][director][convergence]") {
  // A user's own triangulation: Delaunay meshes of Poisson-disk points (mesh/unstructured.hpp), not nested under
  // refinement, every valence from 4 to 9. Same set-up and assertions as on the patterns above (observed order
  // >= 1.5 from h = 1/16 to 1/32, error < 1e-3 at 1/32), for two seeds.
  for (unsigned seed : {3u, 8u}) {
    const CylinderResult r16 =
        rolled_sheet("KL-director-tan", make_unstructured_rectangle(1.0, 1.0, 1.0 / 16, seed), true);
    const CylinderResult r32 =
        rolled_sheet("KL-director-tan", make_unstructured_rectangle(1.0, 1.0, 1.0 / 32, seed), true);
    const double e16 = std::abs(r16.interior_ratio - 1.0), e32 = std::abs(r32.interior_ratio - 1.0);
    INFO("seed " << seed << ": interior ratio " << r16.interior_ratio << ", " << r32.interior_ratio);
    CHECK(e32 < 1e-3);
    CHECK(e32 <= e16 / std::pow(2.0, 1.5));
  }
}

TEST_CASE("KL-director: the whole rolled sheet converges at first order with held boundary directors",
          "[energies][bending][director][convergence]") {
  // With the boundary directors held at 0 (the mid-edge normal of a boundary edge = its face's normal) the edges
  // at the rolled ends carry c = 0 where the cylinder has κ_nn = 1/R: the boundary strip, one cell wide, has an
  // O(1) relative error, so the whole-sheet ratio tends to 1 at first order in h (measured: criss-cross 0.9943,
  // 0.9974; jittered 0.926, 0.961 at n = 16, 32). Asserted: the error at n = 32 is at most 0.6 of that at n = 16
  // (first order gives 0.5), and below 1 % on criss-cross, 5 % on jittered.
  for (const auto& [pattern, bound] : {std::pair{"criss-cross", 0.01}, std::pair{"jittered", 0.05}}) {
    const CylinderResult r16 = rolled_cylinder("KL-director-tan", pattern, 16, true);
    const CylinderResult r32 = rolled_cylinder("KL-director-tan", pattern, 32, true);
    INFO(pattern << ": total ratio " << r16.total_ratio << ", " << r32.total_ratio);
    CHECK(std::abs(r32.total_ratio - 1.0) < bound);
    CHECK(std::abs(r32.total_ratio - 1.0) <= 0.6 * std::abs(r16.total_ratio - 1.0));
  }
}

TEST_CASE("KL-director: free boundary directors are moment free", "[energies][bending][director]") {
  // Free boundary directors minimise the energy further: the rolled sheet with free directors has less energy than
  // with held ones (a free edge cannot carry the clamp's moment), and its interior still converges.
  const CylinderResult held = rolled_cylinder("KL-director-tan", "criss-cross", 16, true);
  const CylinderResult free = rolled_cylinder("KL-director-tan", "criss-cross", 16, false);
  INFO("held " << held.total_ratio << ", free " << free.total_ratio);
  CHECK(free.total_ratio < held.total_ratio);
  CHECK(std::abs(free.interior_ratio - 1.0) < 1e-2);
}

namespace {

// The equilibrium of `stvk` + `KL-director-tan` on the flat `mesh` under a uniform transverse load q (N/m², −z),
// held and clamped as given (director_plate_solve.hpp).
Eigen::VectorXd solve_clamped_under_load(const TriangleMesh& mesh, const MeshTopology& topology,
                                         const Material& material, const std::vector<int>& held_vertices,
                                         const std::vector<int>& clamped_edges, double q) {
  return test::solve_director_plate(mesh, topology, material, "KL-director-tan", held_vertices, clamped_edges,
                                    test::uniform_transverse_load(mesh, q));
}

// Relative tip-deflection error of a cantilever plate strip (L = 1 m along x, width 0.25 m, n cells along x and
// n/4 across) clamped along x = 0 by ONE row of vertices with its boundary directors clamped, under a small
// uniform load q, against the beam solution w(L) = qL⁴/(8D) per unit width (ν = 0: the strip bends like a beam
// of EI = D·width, no anticlastic coupling). q is chosen so that w/L = 1e-4: the geometric nonlinearity is
// O((w/L)²) = 1e-8, far below the discretisation error.
double cantilever_tip_error(const char* pattern, int n) {
  const double length = 1.0, width = 0.25;
  const TriangleMesh sheet = make_rectangle(length, width, n, n / 4, pattern_from_string(pattern), 0.25, 7);
  const MeshTopology topology = build_topology(sheet.F, sheet.num_vertices());
  Material material;
  material.poisson_ratio = 0.0;
  const double d = material.bending_stiffness();
  const double q = 1e-4 * 8.0 * d / std::pow(length, 3);  // N/m²: w(L) = 1e-4 m
  std::vector<int> held_vertices, clamped_edges;
  for (int v = 0; v < sheet.num_vertices(); ++v)
    if (sheet.V(v, 0) == 0.0) held_vertices.push_back(v);
  for (int e : topology.boundary_edges)
    if (sheet.V(topology.edges[e][0], 0) == 0.0 && sheet.V(topology.edges[e][1], 0) == 0.0) clamped_edges.push_back(e);
  REQUIRE(clamped_edges.size() == static_cast<std::size_t>(n / 4));
  const Eigen::VectorXd x = solve_clamped_under_load(sheet, topology, material, held_vertices, clamped_edges, q);
  double tip = 0.0;
  int count = 0;
  for (int v = 0; v < sheet.num_vertices(); ++v)
    if (sheet.V(v, 0) == length) {
      tip += x[3 * v + 2];
      ++count;
    }
  const double expected = -q * std::pow(length, 4) / (8.0 * d);
  return (tip / count - expected) / std::abs(expected);
}

}  // namespace

TEST_CASE("KL-director: a plate strip clamped by one row converges to the beam at second order",
          "[energies][bending][director][convergence]") {
  // The two-row hold of the position-only models converges at first order (the clamp line is ill-defined by half
  // a cell); the director clamp holds the tangent plane on the boundary itself. Asserted: the error falls by at
  // least 2^1.5 from n = 16 to 32 on the regular, criss-cross and jittered patterns (observed order ≥ 1.5), and is
  // below 0.5 % at n = 32.
  for (const char* pattern : {"regular", "criss-cross", "jittered"}) {
    const double e16 = cantilever_tip_error(pattern, 16), e32 = cantilever_tip_error(pattern, 32);
    INFO(pattern << ": tip error " << e16 << " (n = 16), " << e32 << " (n = 32)");
    CHECK(std::abs(e32) < 5e-3);
    CHECK(std::abs(e32) <= std::abs(e16) / std::pow(2.0, 1.5));
  }
}

namespace {

// The flat unit sheet lifted onto the sphere of radius R = 10 m (z = R − √(R² − ρ²), ρ from the centre), the
// directors minimised with the positions held (boundary ones held at 0); the energy of the faces whose rest
// centroid lies within 0.25 m of the centre over Kirchhoff's D(1+ν)/R² times their area (κ1 = κ2 = 1/R: the
// Gaussian term −2(1−ν)K enters through ν).
double director_sphere_ratio(const TriangleMesh& flat, double nu) {
  constexpr double kSphere = 10.0;
  Material m;
  m.poisson_ratio = nu;
  const MeshTopology topology = build_topology(flat.F, flat.num_vertices());
  const Objective objective = make_objective(ModelContext{flat, topology, m}, {"KL-director-tan"});
  const Eigen::RowVector3d centre(0.5, 0.5, 0.0);
  Positions lifted = flat.V;
  for (int v = 0; v < flat.num_vertices(); ++v) {
    const double rho2 = (flat.V.row(v) - centre).head<2>().squaredNorm();
    lifted(v, 2) = kSphere - std::sqrt(kSphere * kSphere - rho2);
  }
  Eigen::VectorXd x = objective.layout().with_zero_scalars(as_dof_vector(lifted));
  REQUIRE(minimise_scalar_unknowns(objective, x, topology.boundary_edges).converged());
  const Eigen::VectorXd energies = objective.terms().front()->element_values(x);
  double energy = 0.0, area = 0.0;
  for (int f = 0; f < flat.num_faces(); ++f) {
    Eigen::RowVector3d c = Eigen::RowVector3d::Zero();
    for (int k = 0; k < 3; ++k) c += flat.V.row(flat.F(f, k)) / 3.0;
    if ((c - centre).norm() > 0.25) continue;
    const Eigen::Vector3d u = (flat.V.row(flat.F(f, 1)) - flat.V.row(flat.F(f, 0))).transpose();
    const Eigen::Vector3d w = (flat.V.row(flat.F(f, 2)) - flat.V.row(flat.F(f, 0))).transpose();
    area += 0.5 * u.cross(w).norm();
    energy += energies[f];
  }
  return energy / (m.bending_stiffness() * (1.0 + nu) / (kSphere * kSphere) * area);
}

}  // namespace

TEST_CASE("KL-director: the sphere measures the Gaussian term on irregular meshes", "[energies][bending][director]") {
  // KL-midedge is within 1e-3 here only on translation-invariant lattices (1.15–1.20x on jittered spheres,
  // docs/models.md); the director shell on criss-cross, jittered and unstructured sheets, ν = 0 and 0.4. The lift
  // is not isometric (metric stretched by O(ρ²/R²) = 6e-4), hence the tolerance 2e-3 at n = 32.
  for (double nu : {0.0, 0.4}) {
    const double r_cc = director_sphere_ratio(calibration_sheet("criss-cross", 32), nu);
    const double r_j = director_sphere_ratio(calibration_sheet("jittered", 32), nu);
    const double r_u = director_sphere_ratio(make_unstructured_rectangle(1.0, 1.0, 1.0 / 32, 5), nu);
    INFO("nu = " << nu << ": criss-cross " << r_cc << ", jittered " << r_j << ", unstructured " << r_u);
    CHECK(r_cc == Approx(1.0).margin(2e-3));
    CHECK(r_j == Approx(1.0).margin(2e-3));
    CHECK(r_u == Approx(1.0).margin(2e-3));
  }
}

namespace {

// max over the vertices of |w − w_K(r)| / w_K(0) for a circular plate of radius a = 0.1 m, clamped along its rim by
// one row of vertices with the boundary directors clamped, under a small uniform load q, on an unstructured disk of
// edge length a/n. Kirchhoff's clamped plate: w_K(r) = q (a² − r²)² / (64 D) (Timoshenko & Woinowsky-Krieger,
// Theory of Plates and Shells, §62). q gives w_K(0)/a = 1e-4: the membrane (von Kármán) coupling is O((w/h)²)
// relative with h the 0.5 mm thickness — (0.01/0.5)² = 4e-4, below the errors asserted.
double clamped_plate_error(int n, unsigned seed) {
  const double a = 0.1;
  const TriangleMesh disk = make_unstructured_disk(a, a / n, seed);
  const MeshTopology topology = build_topology(disk.F, disk.num_vertices());
  const Material material;
  const double d = material.bending_stiffness();
  const double q = 1e-4 * a * 64.0 * d / std::pow(a, 4);
  REQUIRE(topology.boundary_loops.size() == 1);
  const std::vector<int>& rim = topology.boundary_loops.front();
  const Eigen::VectorXd x = solve_clamped_under_load(disk, topology, material, rim, topology.boundary_edges, q);
  const double w0 = q * std::pow(a, 4) / (64.0 * d);
  double worst = 0.0;
  for (int v = 0; v < disk.num_vertices(); ++v) {
    const double r2 = disk.V.row(v).head<2>().squaredNorm();
    const double exact = -q * std::pow(a * a - r2, 2) / (64.0 * d);
    worst = std::max(worst, std::abs(x[3 * v + 2] - exact) / w0);
  }
  return worst;
}

}  // namespace

TEST_CASE("KL-director: a clamped circular plate converges on unstructured disks",
          "[energies][bending][director][convergence]") {
  // True clamp (one row, boundary directors held) on a Delaunay disk: the whole deflection field converges to
  // Kirchhoff's. Asserted: the max error falls by at least 2^1.5 from a/8 to a/16 edges (observed order >= 1.5;
  // the rim is the inscribed polygon, an O(h²) change of the domain) and is below 1.5 % at a/16, for two seeds
  // (measured 4.67 % → 1.15 % and 4.80 % → 1.15 %: ÷4.0 and ÷4.2, second order).
  for (unsigned seed : {1u, 2u}) {
    const double e8 = clamped_plate_error(8, seed), e16 = clamped_plate_error(16, seed);
    INFO("seed " << seed << ": max |w - w_K| / w_K(0) = " << e8 << " (a/8), " << e16 << " (a/16)");
    CHECK(e16 < 0.015);
    CHECK(e16 <= e8 / std::pow(2.0, 1.5));
  }
}

TEST_CASE("KL-director: bad input is a clear error", "[energies][bending][director]") {
  Eigen::VectorXd degenerate = patch(Eigen::Vector3d::Zero());
  degenerate.segment<3>(6) = 0.5 * degenerate.segment<3>(3);  // q2 on the edge q0-q1
  CHECK_THROWS_WITH(single_face<KLDirectorTan>(degenerate, params()), Catch::Contains("degenerate"));
  // A director term cannot join an objective of positions only: the layouts differ.
  const TriangleMesh sheet = calibration_sheet("regular", 2);
  const MeshTopology topology = build_topology(sheet.F, sheet.num_vertices());
  Objective positions_only(sheet.num_vertices());
  const ModelContext context{sheet, topology, Material{}};
  CHECK_THROWS_WITH(positions_only.add_term(find_model("KL-director-tan").make(context)),
                    Catch::Contains("scalar unknowns") && Catch::Contains("objective_layout"));
}
