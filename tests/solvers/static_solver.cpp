#include <sstream>

#include <catch2/catch.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/solvers/stability.hpp>
#include <bendlab/solvers/static_solver.hpp>

#include "test_support.hpp"

using namespace bendlab;

namespace {
// A 0.2 m square sheet (6 × 6 cells, regular), stvk + GH+03 + gravity, pinned at the two corners of its y = 0
// edge. E = 2e5 Pa, h = 2 mm: membrane 400 N/m, bending D = 1.5e-4 N·m — stiff enough in bending that the drape
// has no nearly free fold mode (with the default 0.5 mm cloth the softest mode is so soft that states 3 cm apart
// differ in energy by 1e-12 J, and no back end can resolve where the minimum is).
struct Drape {
  test::SheetProblem p;
  DofMap dofs;
  Drape()
      : p(make_rectangle(0.2, 0.2, 6, 6), [] {
          Material m;
          m.youngs_modulus = 2e5;
          m.thickness = 2e-3;
          return m;
        }()),
        dofs(3 * p.mesh.num_vertices(), vertex_dofs({0, 6})) {}
};
}  // namespace

TEST_CASE("solve_static: Newton, NLopt and Ceres back ends reach the same drape", "[solvers][slow]") {
  Drape drape;
  const ObjectiveFunction f(*drape.p.total);
  SolverOptions o;
  o.gradient_tolerance = 1e-10;
  o.max_iterations = 20000;
  Eigen::VectorXd x_newton = drape.p.rest();
  const SolverSummary reference = solve_static(f, drape.dofs, x_newton, o);
  INFO(reference.report());
  REQUIRE(reference.converged());
  // The sheet hangs: the free corners fall by a good fraction of the sheet size.
  CHECK(x_newton[3 * 48 + 2] < -0.02);

  const auto backend = GENERATE(SolverBackend::NloptLbfgs, SolverBackend::NloptTruncatedNewton,
                                SolverBackend::CeresLbfgs);
  o.backend = backend;
  o.gradient_tolerance = 1e-4;  // measured: NLopt L-BFGS stalls at 2.3e-5·|g0|, Ceres L-BFGS at 1e-4·|g0|
  o.function_tolerance = 0.0;   // run the gradient back ends to the shared gradient test, not to an energy stall
  std::ostringstream log;
  o.log = &log;
  Eigen::VectorXd x = drape.p.rest();
  const SolverSummary s = solve_static(f, drape.dofs, x, o);
  INFO(s.report());
  CHECK(s.backend == to_string(backend));
  REQUIRE(s.converged());
  CHECK(s.final_gradient_norm <= 1e-4 * s.initial_gradient_norm);
  // Same equilibrium: near a minimum |x − x*| ≤ |g(x)|/λ_min(H), so the tolerance is 2(|g| + |g_newton|)/λ_min
  // (a factor 2 for the Hessian varying between the two states), λ_min from the stability check.
  const StabilityReport st = check_stability(f, drape.dofs, x_newton);
  REQUIRE(st.success);
  REQUIRE_FALSE(st.saddle);
  const double bound = 2.0 * (s.final_gradient_norm + reference.final_gradient_norm) / st.eigenvalues.front();
  INFO("lambda_min " << st.eigenvalues.front() << ", bound " << bound);
  CHECK((x - x_newton).norm() < bound);
  CHECK(bound < 1e-3);  // and that bound is tight: 1 mm on a 0.2 m sheet
  CHECK(s.final_energy == Approx(reference.final_energy).epsilon(1e-9));
  CHECK_FALSE(log.str().empty());
}

TEST_CASE("solve_static: NaN start is a NumericalError for every back end - bad names list the valid ones",
          "[solvers]") {
  Drape drape;
  const ObjectiveFunction f(*drape.p.total);
  const auto backend = GENERATE(SolverBackend::Newton, SolverBackend::NloptLbfgs, SolverBackend::NloptMma,
                                SolverBackend::CeresLbfgs, SolverBackend::CeresBfgs);
  SolverOptions o;
  o.backend = backend;
  Eigen::VectorXd x = drape.p.rest();
  x[3 * 20] = std::nan("");
  const SolverSummary s = solve_static(f, drape.dofs, x, o);
  CHECK(s.status == SolverStatus::NumericalError);
  CHECK_FALSE(s.usable);
  CHECK_THAT(s.message, Catch::Contains("nan", Catch::CaseSensitive::No));
  CHECK_THROWS_WITH(solver_backend_from_string("lbfgs"),
                    Catch::Contains("newton") && Catch::Contains("nlopt-lbfgs") && Catch::Contains("ceres-lbfgs"));
  CHECK(solver_backend_from_string(to_string(backend)) == backend);
}

TEST_CASE("solve_static: NLopt MMA and Ceres BFGS make progress on the drape within an iteration limit",
          "[solvers]") {
  Drape drape;
  const ObjectiveFunction f(*drape.p.total);
  const auto backend = GENERATE(SolverBackend::NloptMma, SolverBackend::CeresBfgs);
  SolverOptions o;
  o.backend = backend;
  o.max_iterations = 50;
  Eigen::VectorXd x = drape.p.rest();
  const SolverSummary s = solve_static(f, drape.dofs, x, o);
  INFO(s.report());
  CHECK(s.usable);
  CHECK(s.final_energy < s.initial_energy);
  CHECK(f.value(x) == Approx(s.final_energy));  // x is the state the summary describes
}
