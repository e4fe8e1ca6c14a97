#include <cmath>
#include <memory>

#include <catch2/catch.hpp>

#include <bendlab/energies/external/end_moment.hpp>
#include <bendlab/solvers/continuation.hpp>
#include <bendlab/solvers/newton.hpp>
#include <bendlab/solvers/stability.hpp>

#include "../energies/test_support.hpp"
#include "test_support.hpp"

using namespace bendlab;

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

TEST_CASE("EndMoment: E = -w M theta through 2 pi with a reference angle - derivatives pass the Taylor tests",
          "[solvers][energies]") {
  auto state = std::make_shared<EndMomentState>();
  state->moment = 0.3;  // N·m
  // The plane spanned by a = (1, 1, 0)/√2 and b = z: θ measured from a towards z.
  const EndMoment::Params params{state, 0.25, Eigen::Vector3d(1.0, 1.0, 0.0).normalized(), Eigen::Vector3d::UnitZ()};
  const Objective one = test::single_element_objective<EndMoment>(Eigen::VectorXd::Zero(6), params);
  for (const double theta : {0.4, 2.5, 4.0, 6.0, 7.5}) {  // through the atan2 cut at π and past 2π
    state->reference_angle = theta - 0.3;                 // within π of θ, as a load stepping leaves it
    Eigen::VectorXd x(6);
    x.head<3>() = Eigen::Vector3d(0.2, -0.1, 0.05);
    x.tail<3>() = x.head<3>() + 0.7 * (std::cos(theta) * params.along + std::sin(theta) * params.across);
    // Closed form: the work −w·M·θ of the constant moment; round-off of atan2 and the projections, a few ε.
    CHECK(one.value(x) == Approx(-0.25 * 0.3 * theta).epsilon(1e-14));
    CHECK(end_moment_angle(x, 0, 1, params) == Approx(theta).epsilon(1e-14));
    // An out-of-plane component does no work: only the in-plane turn counts.
    Eigen::VectorXd lifted = x;
    lifted.tail<3>() += 0.3 * params.along.cross(params.across);
    CHECK(one.value(lifted) == Approx(one.value(x)).epsilon(1e-14));
    test::require_derivatives_pass(one, x);
  }
  // Errors: a null state, non-orthonormal directions.
  CHECK_THROWS_AS(test::single_element_objective<EndMoment>(Eigen::VectorXd::Zero(6), EndMoment::Params{}),
                  MeshError);  // the Term names the element; the cause is the parameter
  EndMoment::Params skew = params;
  skew.across = Eigen::Vector3d(1.0, 0.0, 1.0).normalized();
  CHECK_THROWS_WITH(test::single_element_objective<EndMoment>(Eigen::VectorXd::Zero(6), skew),
                    Catch::Matchers::Contains("orthonormal"));
}

TEST_CASE("Load stepping: a cantilever strip under an end moment rolls up into a full circle (GH+03)",
          "[solvers]") {
  // Strip of length 1 m, one row of equilateral triangles of edge a = 1/40 (2 rows of nodes). One row: the
  // cross-section stays straight, so no anticlastic curvature — with it, EI would drift from the beam to the
  // plate value as the curvature grows (Searle's b²/(Rh) effect), which the constant-EI closed form excludes.
  const double a = 1.0 / 40.0;
  const TriangleMesh mesh = make_equilateral_sheet(1.0, a * std::sqrt(3.0) / 2.0, a);
  const int nx = 40, rows = 2;
  REQUIRE(mesh.num_vertices() == (nx + 1) * rows);
  const MeshTopology topology = build_topology(mesh.F, mesh.num_vertices());
  Material m;
  m.youngs_modulus = 1e6;
  m.thickness = 1e-3;  // membrane Eh = 1000 N/m ≫ bending D/L² ≈ 1e-4 N/m: an inextensible strip
  const ModelContext context{mesh, topology, m};
  Objective objective(mesh.num_vertices());
  objective.add_term(find_model("stvk").make(context));
  objective.add_term(find_model("GH+03").make(context));
  auto state = std::make_shared<EndMomentState>();
  std::vector<std::array<int, 2>> inner, edge;
  for (int j = 0; j < rows; ++j)
    (j == 0 || j == rows - 1 ? edge : inner).push_back({j * (nx + 1) + nx - 1, j * (nx + 1) + nx});
  const Eigen::VectorXd rest = as_dof_vector(mesh.V);
  // Trapezoidal shares across the width (the end is a line, its two edge rows carry half): Σ = 1.
  if (!inner.empty())
    objective.add_term(make_end_moment_term("moment", inner, rest, EndMoment::Params{state, 1.0 / (rows - 1)}));
  const EndMoment::Params edge_params{state, 0.5 / (rows - 1)};  // a = +x, b = +z: M > 0 curls the strip up
  objective.add_term(make_end_moment_term("moment-edge", edge, rest, edge_params));
  // Clamp: the first two columns of nodes (the hinge models need two rows held to fix the slope).
  std::vector<int> clamped;
  for (int j = 0; j < rows; ++j) clamped.push_back(j * (nx + 1)), clamped.push_back(j * (nx + 1) + 1);
  const DofMap dofs(3 * mesh.num_vertices(), vertex_dofs(clamped));
  const ObjectiveFunction f(objective);

  // The free length: from the clamp's inner column (mean x = 1.25a over even/odd rows) to the tip column (mean
  // x = nx·a + a/4): L = (nx − 1)a. Middle-row tip vertex and its neighbour define the end rotation.
  const double length = (nx - 1) * a;
  const int j_mid = 0, tip = j_mid * (nx + 1) + nx, before_tip = tip - 1;
  const Eigen::Vector3d clamp_point(mesh.V(j_mid * (nx + 1) + 1, 0), mesh.V(tip, 1), 0.0);

  // 1. Linear regime: EI_eff = M L / φ at a small moment (φ ≈ 0.01 rad).
  const double ei_nominal = m.bending_stiffness() * a * std::sqrt(3.0) / 2.0;  // D·b
  Eigen::VectorXd x = rest;
  state->moment = 0.01 * ei_nominal / length;
  SolverOptions exact;
  exact.psd = PsdStrategy::DiagonalShift;
  REQUIRE(newton_solve(f, dofs, x, exact).converged());
  const double ei = state->moment * length / end_moment_angle(x, before_tip, tip, edge_params);
  UNSCOPED_INFO("EI_eff = " << ei << " N m^2, D b = " << ei_nominal << ", ratio " << ei / ei_nominal);
  // Equilateral GH+03 is calibrated to D on cylinders (docs/models.md); a single row of triangles has no hinges
  // along its two boundary edges and measures EI_eff = 0.90 D·b; the shape checks below use the measured EI_eff.
  CHECK(ei / ei_nominal == Approx(0.90).margin(0.02));  // measured 0.9004

  // 2. Load stepping to M = 2πEI/L in 16 steps (Δφ = π/8), each a Newton solve started from the secant
  // extrapolation 2x_k − x_{k−1} of the path (from x_k alone, the stiff membrane makes Newton's linearised
  // rotations stretch, and each step needed ~100 iterations instead of ~28), the moment's reference angle
  // following the end.
  x = rest;
  Eigen::VectorXd x_previous = rest;
  state->reference_angle = 0.0;
  const int steps = 16;
  for (int k = 1; k <= steps; ++k) {
    const Eigen::VectorXd predicted = 2.0 * x - x_previous;
    x_previous = x;
    x = predicted;
    const double phi = 2.0 * kPi * k / steps;
    state->moment = phi * ei / length;
    SolverOptions o;
    o.max_iterations = 200;
    // The exact Hessian (shifted where indefinite): element projection drops the geometric stiffness of the
    // rotating hinges and of the moment itself, and then Newton crawls (measured: 100 iterations, |g| /4).
    o.psd = PsdStrategy::DiagonalShift;
    const SolverSummary s = newton_solve(f, dofs, x, o);
    INFO("step " << k << ": " << s.report());
    REQUIRE(s.converged());
    const double theta = end_moment_angle(x, before_tip, tip, edge_params);  // relative to θ_ref
    state->reference_angle = theta;
    // Closed form (Sze, Liu & Lo 2004): −u = L(1 − sin φ/φ), w = L(1 − cos φ)/φ.
    const double u = x[3 * tip] - (clamp_point[0] + length), w = x[3 * tip + 2];
    const double u_ref = -length * (1.0 - std::sin(phi) / phi), w_ref = length * (1.0 - std::cos(phi)) / phi;
    UNSCOPED_INFO("phi = " << phi << ": end rotation " << theta << ", u " << u << " (" << u_ref << "), w " << w
                           << " (" << w_ref << ")");
    // Tolerances: the tip rotation to 0.2 % (EI_eff was measured at small φ; what remains is geometric
    // nonlinearity, which the closed form has exactly; measured ≤ 0.05 %); positions to 2 % of L (the clamp and
    // tip lines are defined only to ±a/2 = 1.25 % of L by the zigzag ends; measured ≤ 1.6 %).
    CHECK(theta == Approx(phi).epsilon(0.002));
    CHECK(std::abs(u - u_ref) < 0.02 * length);
    CHECK(std::abs(w - w_ref) < 0.02 * length);
  }
  // Full circle: the tip is back at the clamp.
  CHECK((x.segment<3>(3 * tip) - clamp_point).norm() < 0.03 * length);
}

TEST_CASE("Arc-length continuation follows a shallow arch through its limit point - load stepping jumps",
          "[solvers]") {
  // A pinned shallow arch: strip 0.2 m × 0.02 m (40 × 2 cells), rest shape z = H sin(πx/L), rise H = 10 h/√12
  // (10 radii of gyration of the thickness h), both ends pinned, a uniform downward load λ·q.
  const double span = 0.2, h = 1e-3, rise = 10.0 * h / std::sqrt(12.0);
  TriangleMesh mesh = make_rectangle(span, 0.02, 40, 2);
  for (int v = 0; v < mesh.num_vertices(); ++v) mesh.V(v, 2) = rise * std::sin(kPi * mesh.V(v, 0) / span);
  Material m;
  m.youngs_modulus = 1e6;
  m.thickness = h;
  m.areal_density = 1.0;  // the load per unit λ: q = 9.81 Pa downwards
  test::SheetProblem p(mesh, m);
  std::vector<int> pinned;
  for (int v = 0; v < p.mesh.num_vertices(); ++v)
    if (p.mesh.V(v, 0) < 1e-9 || p.mesh.V(v, 0) > span - 1e-9) pinned.push_back(v);
  const DofMap dofs(3 * p.mesh.num_vertices(), vertex_dofs(pinned));
  const ObjectiveFunction internal(*p.internal);
  const Eigen::VectorXd load = constant_load(*p.external, p.rest());
  const int centre = test::nearest_vertex(p.mesh, Eigen::Vector3d(span / 2, 0.01, rise));
  auto deflection = [&](const Eigen::VectorXd& x) { return rise - x[3 * centre + 2]; };

  ArcLengthOptions o;
  o.arc_length = rise / 5.0;
  o.max_steps = 30;
  o.lambda_max = 1e300;
  const std::vector<EquilibriumPoint> path = arc_length_continuation(internal, load, dofs, p.rest(), 0.0, o);
  REQUIRE(path.size() == 31);
  std::size_t peak = 0;
  for (std::size_t i = 0; i < path.size(); ++i)
    if (path[i].load_factor > path[peak].load_factor) peak = i;
  const double lambda_max = path[peak].load_factor;
  INFO("limit point at path point " << peak << ": lambda_max " << lambda_max << ", deflection "
                                    << deflection(path[peak].x) / rise << " H");
  // Measured: λ_max = 5.30e-3 (q = 0.052 Pa) at point 9, deflection 0.08 H; at point 30 λ = −1e-4, 0.94 H.
  // A limit point: λ rises to a maximum inside the path and falls after it, while the deflection keeps growing
  // — the unstable branch that load control cannot follow.
  REQUIRE(peak > 2);
  REQUIRE(peak + 10 < path.size());
  for (std::size_t i = 1; i < path.size(); ++i) {
    CHECK(deflection(path[i].x) > deflection(path[i - 1].x));
    CHECK(path[i].converged);
    if (i > peak) CHECK(path[i].load_factor < path[i - 1].load_factor);
  }
  CHECK(path.back().load_factor < 0.1 * lambda_max);
  CHECK(deflection(path.back().x) > 0.5 * rise);

  // The traced (symmetric) path is not a minimum at its limit point: H/r = 10 > 5.5 is the range where a pinned
  // shallow arch buckles asymmetrically before the symmetric limit point (Simitses, Elastic Stability of
  // Structures, ch. 7); the stability check finds the negative eigenvalue.
  const StabilityReport st = check_stability(LoadScaledFunction(internal, load, lambda_max), dofs, path[peak].x);
  INFO(st.message);
  CHECK(st.saddle);
  // Load stepping to 1.5 λ_max in 6 steps cannot follow the path: it jumps (measured: between 0.5 and 0.75
  // λ_max, at the asymmetric bifurcation) to the inverted arch, beyond the whole segment traced above.
  Eigen::VectorXd x = p.rest();
  const std::vector<EquilibriumPoint> steps = load_stepping(internal, load, dofs, x, 1.5 * lambda_max, 6);
  REQUIRE(steps.size() == 6);
  double largest_jump = 0.0, previous = 0.0;
  for (const EquilibriumPoint& s : steps) {
    CHECK(s.converged);
    UNSCOPED_INFO("lambda " << s.load_factor << ": deflection " << deflection(s.x) / rise << " H");
    largest_jump = std::max(largest_jump, deflection(s.x) - previous);
    previous = deflection(s.x);
  }
  CHECK(deflection(steps[0].x) < 0.1 * rise);  // λ = λ_max/4: on the near branch
  CHECK(largest_jump > rise);
  CHECK(previous > deflection(path.back().x));
}
