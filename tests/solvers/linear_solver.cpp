#include <catch2/catch.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/solvers/linear_solver.hpp>

using namespace bendlab;

namespace {
// The 1-D Laplacian (Dirichlet) plus `shift`·I: SPD for shift > −λ_min = −(2 − 2cos(π/(n+1))).
Eigen::SparseMatrix<double> laplacian(int n, double shift) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 2.0 + shift);
    if (i > 0) t.emplace_back(i, i - 1, -1.0), t.emplace_back(i - 1, i, -1.0);
  }
  Eigen::SparseMatrix<double> a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  return a;
}
}  // namespace

TEST_CASE("LinearSolver: every type solves an SPD system, reuses its analysis, and flags indefinite ones",
          "[solvers]") {
  const auto type = GENERATE(LinearSolverType::CholmodSimplicialLLT, LinearSolverType::CholmodSupernodalLLT,
                             LinearSolverType::SimplicialLDLT, LinearSolverType::ConjugateGradient);
  INFO(to_string(type));
  LinearSolver solver(LinearSolverOptions{type});
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(50, -1.0, 1.0);
  Eigen::VectorXd x;
  for (double shift : {0.1, 0.5}) {
    const Eigen::SparseMatrix<double> a = laplacian(50, shift);
    REQUIRE(solver.factorize(a));
    REQUIRE(solver.solve(b, x));
    // Direct solvers: residual at round-off (κ ≈ 40); CG: its relative tolerance 1e-10 (default cg_tolerance).
    CHECK((a * x - b).norm() <= 1e-9 * b.norm());
  }
  CHECK(solver.num_analyses() == 1);  // same pattern: analysed once
  if (type != LinearSolverType::ConjugateGradient) CHECK_FALSE(solver.factorize(laplacian(50, -1.0)));
  CHECK(linear_solver_from_string(to_string(type)) == type);
  CHECK_THROWS_WITH(linear_solver_from_string("mumps"), Catch::Contains("cholmod-simplicial"));
}
