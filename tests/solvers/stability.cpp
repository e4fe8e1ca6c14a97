#include <catch2/catch.hpp>

#include <bendlab/solvers/newton.hpp>
#include <bendlab/solvers/stability.hpp>

#include "test_support.hpp"

using namespace bendlab;

TEST_CASE("check_stability: a hanging drape is a minimum - the same sheet balanced upside down is a saddle",
          "[solvers]") {
  Material m;
  m.youngs_modulus = 2e4;
  test::SheetProblem p(make_rectangle(0.2, 0.2, 4, 4), m);
  const ObjectiveFunction f(*p.total);
  // Pin the y = 0 edge (vertices 0..4): the sheet hangs down (minimum) or stands up (balanced: a saddle).
  const DofMap dofs(3 * p.mesh.num_vertices(), vertex_dofs({0, 1, 2, 3, 4}));
  Eigen::VectorXd x = p.rest();
  REQUIRE(newton_solve(f, dofs, x, {}).converged());
  const auto dense_limit = GENERATE(2000, 0);  // dense, and Spectra's shift-invert Lanczos
  StabilityOptions so;
  so.dense_limit = dense_limit;
  so.num_eigenvalues = 3;
  const StabilityReport hanging = check_stability(f, dofs, x, so);
  INFO(hanging.method << ": " << hanging.message);
  REQUIRE(hanging.success);
  CHECK_FALSE(hanging.saddle);
  CHECK(hanging.eigenvalues.front() > 0.0);

  // Standing straight up (the sheet rotated into the +z half-plane, (x, y, 0) ↦ (x, 0, y)) and solved there: by
  // the mirror symmetry y ↦ −y the plane holds an equilibrium, the compressed planar equilibrium, an
  // inverted pendulum: self-weight 1.96 Pa far above the plate column's buckling load 7.84 D/L³ ≈ 2e-4 Pa.
  Eigen::VectorXd up = p.rest();
  for (int v = 0; v < p.mesh.num_vertices(); ++v) up[3 * v + 2] = p.mesh.V(v, 1), up[3 * v + 1] = 0.0;
  // Solve in the plane (y DOFs fixed too), then check stability with y free.
  std::vector<int> planar = vertex_dofs({0, 1, 2, 3, 4});
  for (int v = 0; v < p.mesh.num_vertices(); ++v) planar.push_back(3 * v + 1);
  REQUIRE(newton_solve(f, DofMap(3 * p.mesh.num_vertices(), planar), up, {}).converged());
  const StabilityReport standing = check_stability(f, dofs, up, so);
  INFO(standing.message);
  REQUIRE(standing.success);
  CHECK(standing.saddle);
  CHECK(standing.eigenvalues.front() < 0.0);
  CHECK(std::is_sorted(standing.eigenvalues.begin(), standing.eigenvalues.end()));
  if (dense_limit == 0) CHECK(standing.method == "spectra-shift-invert");
}
