// The sum-of-squares form of the residual energies (stvk, BW98, GH+03) and the ceres-lm back end.

#include <cmath>
#include <random>
#include <sstream>

#include <catch2/catch.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/common/geometry.hpp>
#include <bendlab/solvers/clamp_motion.hpp>
#include <bendlab/solvers/stability.hpp>
#include <bendlab/solvers/static_solver.hpp>

#include "../energies/test_support.hpp"
#include "test_support.hpp"

using namespace bendlab;
using Catch::Matchers::Contains;

namespace {
// The residuals of element e of `term` at x, with (optionally) their Jacobian.
Eigen::VectorXd element_residuals(const TermBase& term, const Eigen::VectorXd& x, int e, Eigen::MatrixXd* j = nullptr) {
  const ElementList list = term.elements();
  const int n = list.stencil_size, r = term.num_residuals();
  Eigen::VectorXd q(3 * n);
  for (int k = 0; k < n; ++k) q.segment<3>(3 * k) = x.segment<3>(3 * list.element(e)[k]);
  Eigen::VectorXd res(r);
  if (j == nullptr) {
    term.element_residuals(e, q.data(), res.data(), nullptr);
  } else {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jr(r, 3 * n);
    term.element_residuals(e, q.data(), res.data(), jr.data());
    *j = jr;
  }
  return res;
}

// A sheet 0.1 × 0.08 m (5 × 4 cells), its rest state and a generic deformed state (every coordinate moved by up to
// a third of the 0.02 m cell: strains and hinge angles of order 0.3).
struct Deformed {
  test::SheetProblem p;
  Eigen::VectorXd x;
  explicit Deformed(const Material& m, const std::vector<std::string>& models)
      : p(make_rectangle(0.1, 0.08, 5, 4), m, models) {
    std::mt19937 rng(7);
    x = test::perturbed(p.rest(), 0.02 / 3.0, rng);
  }
};

// The current and rest angle and the rest geometry of one hinge (v0, v1 the edge; v2, v3 the apexes).
struct HingeState {
  double theta, rest_theta, edge_length, area0, area1;
};
HingeState hinge_state(const std::array<int, 4>& h, const Eigen::VectorXd& x, const Eigen::VectorXd& rest) {
  auto p = [](const Eigen::VectorXd& v, int i) -> Eigen::Vector3d { return v.segment<3>(3 * i); };
  const Eigen::Vector3d e = p(rest, h[1]) - p(rest, h[0]);
  return {hinge_angle<double>(p(x, h[0]), p(x, h[1]), p(x, h[2]), p(x, h[3])),
          hinge_angle<double>(p(rest, h[0]), p(rest, h[1]), p(rest, h[2]), p(rest, h[3])), e.norm(),
          0.5 * e.cross(p(rest, h[2]) - p(rest, h[0])).norm(), 0.5 * e.cross(p(rest, h[3]) - p(rest, h[0])).norm()};
}

// The energies as the papers write them, from positions (no code of the models):
//   stvk: hĀ[λ/2 (tr G)² + μ tr G²], G = ½(C − I) in the rest metric: C = Ḡ⁻¹g with Ḡ, g the rest and current
//         Gram matrices of the edge vectors from vertex 0 (frame free, so no Dm⁻¹ of the model is needed);
//   BW98: ½k(θ − θ̄)², k = 2D/√3;  GH+03: k_B·3|ē|²/(Ā0 + Ā1)·(θ − θ̄)², k_B = D/6 (docs/models.md).
// The material constants too are written out from E, ν, h, not taken from Material (the code under test reads them
// from there): plane-stress λ = Eν/(1 − ν²), μ = E/(2(1 + ν)) (docs/design.md, "Calibration and conventions"), and
// D = E h³/(12(1 − ν²)).
double plane_stress_lambda(const Material& m) {
  return m.youngs_modulus * m.poisson_ratio / (1.0 - m.poisson_ratio * m.poisson_ratio);
}
double shear_modulus(const Material& m) { return m.youngs_modulus / (2.0 * (1.0 + m.poisson_ratio)); }
double plate_stiffness(const Material& m) {
  return m.youngs_modulus * std::pow(m.thickness, 3) / (12.0 * (1.0 - m.poisson_ratio * m.poisson_ratio));
}

double stvk_reference(const TriangleMesh& mesh, const Material& m, const Eigen::VectorXd& x) {
  const Eigen::VectorXd rest = as_dof_vector(mesh.V);
  const double lambda = plane_stress_lambda(m), mu = shear_modulus(m);
  double sum = 0.0;
  for (int f = 0; f < mesh.F.rows(); ++f) {
    auto edges = [&](const Eigen::VectorXd& v) {
      Eigen::Matrix<double, 3, 2> d;
      d.col(0) = v.segment<3>(3 * mesh.F(f, 1)) - v.segment<3>(3 * mesh.F(f, 0));
      d.col(1) = v.segment<3>(3 * mesh.F(f, 2)) - v.segment<3>(3 * mesh.F(f, 0));
      return d;
    };
    const Eigen::Matrix<double, 3, 2> dr = edges(rest), dx = edges(x);
    const Eigen::Matrix2d c = (dr.transpose() * dr).inverse() * (dx.transpose() * dx);
    const Eigen::Matrix2d g = 0.5 * (c - Eigen::Matrix2d::Identity());  // similar to G: same invariants
    const double area = 0.5 * dr.col(0).cross(dr.col(1)).norm();
    sum += m.thickness * area * (0.5 * lambda * g.trace() * g.trace() + mu * (g * g).trace());
  }
  return sum;
}
}  // namespace

TEST_CASE("Residual energies: the sum of squares equals the energy as the papers write it", "[solvers][ceres-lm]") {
  Material m;  // E = 2 MPa, ν = 0.3, h = 0.5 mm: λ > 0
  const auto id = GENERATE(as<std::string>{}, "stvk", "BW98", "GH+03");
  Deformed d(m, {id});
  const TermBase& term = *d.p.internal->terms().front();
  REQUIRE(term.num_residuals() == (id == "stvk" ? 4 : 1));
  double squares = 0.0, magnitude = 0.0;
  for (int e = 0; e < term.elements().num_elements; ++e) {
    squares += 0.5 * element_residuals(term, d.x, e).squaredNorm();
    magnitude += std::abs(term.element_values(d.x)[e]);
  }
  double reference = 0.0;
  if (id == "stvk") {
    reference = stvk_reference(d.p.mesh, m, d.x);
  } else {
    for (const auto& h : hinge_stencils(d.p.topology)) {
      const HingeState s = hinge_state(h, d.x, d.p.rest());
      const double dtheta = s.theta - s.rest_theta;  // |θ| < π here: no wrap
      reference += id == "BW98" ? 0.5 * (2.0 * plate_stiffness(m) / std::sqrt(3.0)) * dtheta * dtheta
                                : plate_stiffness(m) / 6.0 * 3.0 * s.edge_length * s.edge_length /
                                      (s.area0 + s.area1) * dtheta * dtheta;
    }
  }
  INFO(id << ": squares " << squares << ", term " << term.value(d.x) << ", reference " << reference);
  REQUIRE(reference > 0.0);
  // Round-off: each element's value carries a few ε (≈ 100 operations), and the reference takes another route
  // (Gram matrices, or the angle recomputed): 1e-12·Σ|E_e| is ≈ 5000 ε, far below any formula error (O(1)).
  CHECK(std::abs(squares - reference) <= 1e-12 * magnitude);
  CHECK(std::abs(term.value(d.x) - squares) <= 1e-12 * magnitude);
}

TEST_CASE("Residual energies: stvk with ν < 0 keeps its energy but is not a sum of squares", "[solvers][ceres-lm]") {
  Material m;
  m.poisson_ratio = -0.3;  // λ = Eν/(1 − ν²) < 0: the (tr G)² term enters with a negative sign
  Deformed d(m, {"stvk"});
  const TermBase& term = *d.p.internal->terms().front();
  CHECK(term.num_residuals() == 0);
  CHECK_THROWS_AS(element_residuals(term, d.x, 0), PreconditionError);
  CHECK(term.value(d.x) == Approx(stvk_reference(d.p.mesh, m, d.x)).epsilon(1e-12));  // round-off, as above
}

TEST_CASE("Residual energies: the residual Jacobian passes a Taylor test", "[solvers][ceres-lm]") {
  Material m;
  const auto id = GENERATE(as<std::string>{}, "stvk", "BW98", "GH+03");
  Deformed d(m, {id});
  const TermBase& term = *d.p.internal->terms().front();
  std::mt19937 rng(3);
  const int n = term.elements().stencil_size;
  for (int e : {0, 7, term.elements().num_elements - 1}) {
    Eigen::MatrixXd j;
    const Eigen::VectorXd r0 = element_residuals(term, d.x, e, &j);
    // A random direction of the stencil's DOFs, entries in [−L, L], L = 0.02 m (one cell).
    Eigen::VectorXd dir = test::perturbed(Eigen::VectorXd::Zero(3 * n), 0.02, rng);
    auto remainder = [&](double h) {
      Eigen::VectorXd x = d.x;
      for (int v = 0; v < n; ++v)
        x.segment<3>(3 * term.elements().element(e)[v]) += h * dir.segment<3>(3 * v);
      return (element_residuals(term, x, e) - r0 - h * (j * dir)).norm();
    };
    // The slope of log remainder over log h across three decades, h = 1e-1 … 1e-4 of the direction (≈ 2 mm … 2 µm).
    const double big = remainder(1e-1), small = remainder(1e-4);
    // Above the round-off floor at the smallest step: 1e3·ε·‖r‖ (a residual of ~50 operations, differenced).
    REQUIRE(small > 1e3 * 2.2e-16 * r0.norm());
    const double slope = std::log10(big / small) / 3.0;
    INFO(id << " element " << e << ": remainder " << big << " -> " << small << ", slope " << slope);
    // A correct Jacobian leaves an O(h²) remainder; a wrong one O(h): slope 2 against 1. 0.25 of slack for the
    // next Taylor terms at the largest steps (the derivative checker's slope_tolerance, same reasoning).
    CHECK(slope > 1.75);
  }
}

namespace {
// A strip 0.2 × 0.05 m (16 × 4 cells, regular), stvk + GH+03, E = 1 MPa, h = 1 mm (membrane 1000 N/m, bending
// D = 9.2e-5 N·m). Clamps: the first two node columns held at rest; the last two turned by `bend` about −y (+x
// towards +z) and placed on the circle of curvature bend/ℓ tangent to the left clamp (ℓ the free length), where
// an inextensible strip is in pure bending — a bending-dominated equilibrium, the case a sum-of-squares solver
// suits (docs/solvers.md). One free vertex in the middle has only its y fixed (a roller across the strip), which
// exercises the partly-fixed (SubsetManifold) path.
struct BentStrip {
  static constexpr int nx = 16, ny = 4;
  test::SheetProblem p;
  DofMap dofs;
  Eigen::VectorXd start;
  explicit BentStrip(double bend)
      : p(make_rectangle(0.2, 0.05, nx, ny), [] {
          Material m;
          m.youngs_modulus = 1e6;
          m.thickness = 1e-3;
          return m;
        }()) {
    const double a = 0.2 / nx, length = 0.2 - 2.0 * a, r = length / bend;
    std::vector<int> fixed_vertices, right;
    for (int j = 0; j <= ny; ++j) {
      fixed_vertices.insert(fixed_vertices.end(), {j * (nx + 1), j * (nx + 1) + 1});
      right.insert(right.end(), {j * (nx + 1) + nx - 1, j * (nx + 1) + nx});
    }
    const Eigen::VectorXd rest = p.rest();
    start = rest;
    const Eigen::Vector3d pivot(0.2 - a, 0.0, 0.0);
    const Eigen::Vector3d end(a + r * std::sin(bend), 0.0, r * (1.0 - std::cos(bend)));
    apply_clamp_motion(linear_clamp_motion(-Eigen::Vector3d::UnitY(), bend, pivot, end - pivot), right,
                       clamp_rest_positions(right, rest), 1.0, start);
    for (int v : right) fixed_vertices.push_back(v);
    std::vector<int> fixed = vertex_dofs(fixed_vertices);
    fixed.push_back(3 * ((ny / 2) * (nx + 1) + nx / 2) + 1);
    dofs = DofMap(3 * p.mesh.num_vertices(), fixed);
  }
};
}  // namespace

TEST_CASE("ceres-lm and Newton reach the same equilibrium of a strip bent by its clamps",
          "[solvers][ceres-lm]") {
  BentStrip strip(0.8);
  const ObjectiveFunction f(*strip.p.internal);
  SolverOptions o;
  // Both to the gradient test (|g0| ≈ 2e3 J/m from the clamp's jump, so 1e-12 relative is 2e-9 J/m), not to an
  // energy-change test measured against the large initial energy.
  o.gradient_tolerance = 1e-12;
  o.function_tolerance = 0.0;
  Eigen::VectorXd x_newton = strip.start;
  const SolverSummary reference = solve_static(f, strip.dofs, x_newton, o);
  INFO(reference.report());
  REQUIRE(reference.converged());

  o.backend = SolverBackend::CeresLevenbergMarquardt;
  o.max_iterations = 200;
  std::ostringstream log;
  o.log = &log;
  Eigen::VectorXd x = strip.start;
  const SolverSummary s = solve_static(f, strip.dofs, x, o);
  INFO(s.report());
  CHECK(s.backend == "ceres-lm");
  REQUIRE(s.converged());
  CHECK(s.final_gradient_norm <= 1e-10 * s.initial_gradient_norm);
  CHECK(s.records.size() == static_cast<std::size_t>(s.iterations) + 1);
  CHECK_FALSE(log.str().empty());
  // The fixed DOFs stay where they were prescribed (constant blocks and the roller's manifold, not penalties).
  for (int dof : strip.dofs.fixed_dofs()) CHECK(x[dof] == strip.start[dof]);
  // Same equilibrium: near a minimum |x − x*| ≤ |g(x)|/λ_min(H_ff); 2(|g| + |g*|)/λ_min allows for H varying
  // between the two states. λ_min from the stability check (which also confirms a minimum).
  const StabilityReport st = check_stability(f, strip.dofs, x_newton);
  REQUIRE(st.success);
  REQUIRE_FALSE(st.saddle);
  const double bound = 2.0 * (s.final_gradient_norm + reference.final_gradient_norm) / st.eigenvalues.front();
  INFO("lambda_min " << st.eigenvalues.front() << " J/m^2, bound " << bound << " m, |x - x*| "
                     << (x - x_newton).norm());
  CHECK((x - x_newton).norm() < bound);
  CHECK(bound < 1e-6);  // a tight bound: 1 µm on a 0.2 m strip
  // Energies: near the minimum E − E_min ≤ |g|²/(2λ_min) for each state, so |E − E*| ≤ (|g|² + |g*|²)/λ_min
  // (a factor 2 for the varying Hessian), plus the round-off of E (1e-14·E).
  const double energy_bound =
      (std::pow(s.final_gradient_norm, 2) + std::pow(reference.final_gradient_norm, 2)) / st.eigenvalues.front();
  CHECK(std::abs(s.final_energy - reference.final_energy) <= energy_bound + 1e-14 * reference.final_energy);
}

TEST_CASE("ceres-lm refuses problems that are not sums of squares, naming the terms", "[solvers][ceres-lm]") {
  BentStrip strip(0.3);
  SolverOptions o;
  o.backend = SolverBackend::CeresLevenbergMarquardt;
  Eigen::VectorXd x = strip.start;
  // Gravity: linear in x.
  const ObjectiveFunction with_gravity(*strip.p.total);
  CHECK_THROWS_AS(solve_static(with_gravity, strip.dofs, x, o), ParameterError);
  CHECK_THROWS_WITH(solve_static(with_gravity, strip.dofs, x, o),
                    Contains("`gravity`") && !Contains("`stvk`") && Contains("newton") && Contains("ceres-lbfgs"));
  CHECK(x == strip.start);
  // A dead load (load stepping, continuation): not an Objective at all.
  const ObjectiveFunction internal(*strip.p.internal);
  const LoadScaledFunction loaded(internal, Eigen::VectorXd::Ones(x.size()), 0.5);
  CHECK_THROWS_WITH(solve_static(loaded, strip.dofs, x, o), Contains("not a plain Objective") && Contains("newton"));
  // The name round-trips.
  CHECK(solver_backend_from_string("ceres-lm") == SolverBackend::CeresLevenbergMarquardt);
  CHECK(least_squares_linear_solver_from_string(to_string(LeastSquaresLinearSolver::Cgnr)) ==
        LeastSquaresLinearSolver::Cgnr);
  CHECK_THROWS_WITH(least_squares_linear_solver_from_string("qr"), Contains("sparse-normal-cholesky"));
  o.lm_initial_trust_region_radius = 0.0;
  CHECK_THROWS_WITH(solve_static(internal, strip.dofs, x, o), Contains("lm_initial_trust_region_radius"));
}

TEST_CASE("ceres-lm: a NaN start is a NumericalError - the iteration limit returns the best state",
          "[solvers][ceres-lm]") {
  BentStrip strip(0.8);
  const ObjectiveFunction f(*strip.p.internal);
  SolverOptions o;
  o.backend = SolverBackend::CeresLevenbergMarquardt;
  Eigen::VectorXd x = strip.start;
  x[3 * 20 + 1] = std::nan("");
  const Eigen::VectorXd bad = x;
  const SolverSummary s = solve_static(f, strip.dofs, x, o);
  CHECK(s.status == SolverStatus::NumericalError);
  CHECK_FALSE(s.usable);
  CHECK(std::isnan(x[3 * 20 + 1]));  // untouched

  o.max_iterations = 3;
  x = strip.start;
  const SolverSummary limited = solve_static(f, strip.dofs, x, o);
  INFO(limited.report());
  CHECK(limited.status == SolverStatus::IterationLimit);
  CHECK(limited.usable);
  CHECK(limited.final_energy < limited.initial_energy);
  CHECK(limited.final_energy == Approx(f.value(x)).epsilon(1e-14));  // the summary describes the returned x
}
