#include <cmath>
#include <sstream>

#include <catch2/catch.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/solvers/newton.hpp>

#include "test_support.hpp"

using namespace bendlab;

namespace {
// E = ½ xᵀAx − bᵀx.
class Quadratic final : public EnergyFunction {
 public:
  Quadratic(Eigen::SparseMatrix<double> a, Eigen::VectorXd b) : a_(std::move(a)), b_(std::move(b)) {}
  int num_dofs() const override { return static_cast<int>(b_.size()); }
  double value(const Eigen::VectorXd& x) const override { return 0.5 * x.dot(a_ * x) - b_.dot(x); }
  double gradient(const Eigen::VectorXd& x, Eigen::VectorXd& g) const override {
    g = a_ * x - b_;
    return value(x);
  }
  double hessian(const Eigen::VectorXd& x, Eigen::VectorXd& g, Eigen::SparseMatrix<double>& h,
                 const HessianOptions&) const override {
    h = a_;
    return gradient(x, g);
  }
  Eigen::SparseMatrix<double> a_;
  Eigen::VectorXd b_;
};

// Chained Rosenbrock Σ_i 100(x_{i+1} − x_i²)² + (1 − x_i)², written as 2-variable "elements" so that
// project_psd can project each element's 2×2 Hessian, as the energy core does.
class Rosenbrock final : public EnergyFunction {
 public:
  explicit Rosenbrock(int n) : n_(n) {}
  int num_dofs() const override { return n_; }
  double value(const Eigen::VectorXd& x) const override {
    double e = 0.0;
    for (int i = 0; i + 1 < n_; ++i) e += 100.0 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1.0 - x[i], 2);
    return e;
  }
  double gradient(const Eigen::VectorXd& x, Eigen::VectorXd& g) const override {
    g.setZero(n_);
    for (int i = 0; i + 1 < n_; ++i) {
      const double r = x[i + 1] - x[i] * x[i];
      g[i] += -400.0 * x[i] * r - 2.0 * (1.0 - x[i]);
      g[i + 1] += 200.0 * r;
    }
    return value(x);
  }
  double hessian(const Eigen::VectorXd& x, Eigen::VectorXd& g, Eigen::SparseMatrix<double>& h,
                 const HessianOptions& options) const override {
    Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n_, n_);
    for (int i = 0; i + 1 < n_; ++i) {
      Eigen::Matrix2d he;
      he << 1200.0 * x[i] * x[i] - 400.0 * x[i + 1] + 2.0, -400.0 * x[i], -400.0 * x[i], 200.0;
      if (options.project_psd) {
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(he);
        he = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).asDiagonal() * eig.eigenvectors().transpose();
      }
      dense.block<2, 2>(i, i) += he;
    }
    // The tridiagonal pattern with explicit zeros, so that it is the same at every x.
    std::vector<Eigen::Triplet<double>> t;
    for (int j = 0; j < n_; ++j)
      for (int i = std::max(0, j - 1); i <= std::min(n_ - 1, j + 1); ++i) t.emplace_back(i, j, dense(i, j));
    h = Eigen::SparseMatrix<double>(n_, n_);
    h.setFromTriplets(t.begin(), t.end());
    return gradient(x, g);
  }

 private:
  int n_;
};

Eigen::SparseMatrix<double> tridiagonal(int n) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 3.0);
    if (i > 0) t.emplace_back(i, i - 1, -1.0), t.emplace_back(i - 1, i, -1.0);
  }
  Eigen::SparseMatrix<double> a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  return a;
}
}  // namespace

TEST_CASE("Newton: a quadratic converges in one step, with and without fixed DOFs", "[solvers]") {
  const int n = 9;
  const Quadratic q(tridiagonal(n), Eigen::VectorXd::LinSpaced(n, 1.0, 2.0));
  const auto solver = GENERATE(LinearSolverType::CholmodSimplicialLLT, LinearSolverType::CholmodSupernodalLLT,
                               LinearSolverType::SimplicialLDLT, LinearSolverType::ConjugateGradient);
  SolverOptions o;
  o.linear_solver.type = solver;
  o.psd = PsdStrategy::DiagonalShift;  // PD already: the shift must stay 0
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  const SolverSummary s = newton_solve(q, DofMap(n), x, o);
  INFO(s.report());
  REQUIRE(s.status == SolverStatus::Converged);
  CHECK(s.iterations == 1);
  CHECK(s.records.back().step_length == 1.0);
  CHECK(s.records.back().psd_fix == "none");
  const Eigen::VectorXd exact = Eigen::MatrixXd(q.a_).ldlt().solve(q.b_);
  CHECK((x - exact).norm() <= 1e-9 * exact.norm());  // CG's relative tolerance 1e-10 times κ(A) ≈ 5

  // Fix x0 = 1 and x8 = −1: the free block's solution, and the fixed entries untouched.
  Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
  y[0] = 1.0, y[8] = -1.0;
  const SolverSummary s2 = newton_solve(q, DofMap(n, {0, 8}), y, o);
  REQUIRE(s2.status == SolverStatus::Converged);
  CHECK(s2.iterations == 1);
  CHECK(y[0] == 1.0);
  CHECK(y[8] == -1.0);
  Eigen::VectorXd g;
  q.gradient(y, g);
  CHECK(g.segment(1, n - 2).norm() <= 1e-9);
}

TEST_CASE("Newton: chained Rosenbrock from an indefinite start converges with both PSD strategies", "[solvers]") {
  const Rosenbrock f(3);
  const auto psd = GENERATE(PsdStrategy::ProjectElements, PsdStrategy::DiagonalShift);
  INFO(to_string(psd));
  Eigen::VectorXd x(3);
  x << 0.0, 1.0, 0.5;  // element 0 has ∂²/∂x0² = −400·1 + 2 < 0: indefinite Hessian at the start
  std::ostringstream log;
  SolverOptions o;
  o.psd = psd;
  o.log = &log;
  const SolverSummary s = newton_solve(f, DofMap(3), x, o);
  INFO(log.str() << s.report());
  REQUIRE(s.status == SolverStatus::Converged);
  // The minimum (1, 1, 1); the gradient test 1e-8·|g0| with |g0| ≈ 400 and H(1) well conditioned gives ~1e-8.
  CHECK((x - Eigen::Vector3d::Ones()).norm() < 1e-6);
  CHECK(s.records.size() == static_cast<std::size_t>(s.iterations + 1));
  if (psd == PsdStrategy::DiagonalShift) CHECK_THAT(s.records[1].psd_fix, Catch::Contains("shift"));
  if (psd == PsdStrategy::ProjectElements) CHECK_THAT(s.records[1].psd_fix, Catch::Contains("projected"));
  CHECK_THAT(log.str(), Catch::Contains("energy"));
}

TEST_CASE("Newton: failures return their status with the last good state", "[solvers]") {
  SECTION("iteration limit") {
    const Rosenbrock f(3);
    Eigen::VectorXd x(3);
    x << -1.2, 1.0, 1.0;
    SolverOptions o;
    o.max_iterations = 2;
    const SolverSummary s = newton_solve(f, DofMap(3), x, o);
    CHECK(s.status == SolverStatus::IterationLimit);
    CHECK(s.usable);
    CHECK(s.iterations == 2);
    CHECK(f.value(x) == s.final_energy);  // x is the last iterate
    CHECK(s.final_energy < s.initial_energy);
  }
  SECTION("NaN in the start state") {
    test::SheetProblem p(make_rectangle(0.1, 0.1, 3, 3), Material{});
    const ObjectiveFunction f(*p.total);
    Eigen::VectorXd x = p.rest();
    x[7] = std::nan("");
    const Eigen::VectorXd x_in = x;
    const SolverSummary s = newton_solve(f, DofMap(x.size()), x, {});
    CHECK(s.status == SolverStatus::NumericalError);
    CHECK_FALSE(s.usable);
    CHECK_THAT(s.message, Catch::Contains("nan", Catch::CaseSensitive::No) && Catch::Contains("initial state"));
    CHECK(x.hasNaN());  // untouched
    CHECK((x.array() == x_in.array() || x.array().isNaN()).all());
  }
  SECTION("line search: a gradient that lies") {
    // E = ½|x|² reporting gradient −x: the "descent" direction goes uphill, every trial is rejected.
    class Liar final : public EnergyFunction {
     public:
      int num_dofs() const override { return 3; }
      double value(const Eigen::VectorXd& x) const override { return 0.5 * x.squaredNorm(); }
      double gradient(const Eigen::VectorXd& x, Eigen::VectorXd& g) const override {
        g = -x;
        return value(x);
      }
      double hessian(const Eigen::VectorXd& x, Eigen::VectorXd& g, Eigen::SparseMatrix<double>& h,
                     const HessianOptions&) const override {
        h = Eigen::MatrixXd::Identity(3, 3).sparseView();
        return gradient(x, g);
      }
    } liar;
    Eigen::VectorXd x = Eigen::Vector3d(1.0, 2.0, 3.0);
    const SolverSummary s = newton_solve(liar, DofMap(3), x, {});
    CHECK(s.status == SolverStatus::LineSearchFailed);
    CHECK(s.usable);
    CHECK(x == Eigen::Vector3d(1.0, 2.0, 3.0));
  }
  SECTION("invalid options name the field") {
    SolverOptions o;
    o.armijo_c1 = 0.7;
    Eigen::VectorXd x = Eigen::Vector3d::Zero();
    CHECK_THROWS_WITH(newton_solve(Rosenbrock(3), DofMap(3), x, o), Catch::Contains("armijo_c1"));
  }
}

namespace {
// Navier's double series for the centre-type deflection of a simply supported a × b plate under uniform q at
// (x, y) (Timoshenko & Woinowsky-Krieger, Theory of Plates and Shells, §30, eq. 131):
// w = 16q/(π⁶D) Σ_{m,n odd} sin(mπx/a) sin(nπy/b) / (mn (m²/a² + n²/b²)²). For a = b at the centre this is
// 0.00406 q a⁴/D (T&W Table 8: 0.00406).
double navier(double q, double d, double a, double b, double x, double y) {
  const double pi = 3.14159265358979323846;
  double w = 0.0;
  for (int m = 1; m < 200; m += 2)
    for (int n = 1; n < 200; n += 2) {
      const double s = m * m / (a * a) + n * n / (b * b);
      w += std::sin(m * pi * x / a) * std::sin(n * pi * y / b) / (m * n * s * s);
    }
  return 16.0 * q / (std::pow(pi, 6) * d) * w;
}
}  // namespace

TEST_CASE("Newton: simply supported square plate under uniform load (GH+03 on equilateral meshes)", "[solvers]") {
  // Navier series check of the reference itself: α = 0.00406 for the square (T&W Table 8).
  CHECK(navier(1.0, 1.0, 1.0, 1.0, 0.5, 0.5) == Approx(0.0040624).epsilon(1e-4));

  // Linear regime: w ≈ 1e-6 m ≪ h = 0.01 m, so membrane coupling (∝ (w/h)²) is ~1e-8 relative.
  Material m;
  m.youngs_modulus = 1e6;
  m.poisson_ratio = 0.3;
  m.thickness = 0.01;
  const double d = m.bending_stiffness();
  const double q = 2.0e-5;     // Pa
  m.areal_density = q / 9.81;  // ρ_A g = q: gravity is the uniform load
  // The equilateral sheet has straight bottom/top rows and zigzag left/right sides (x = 0 on even rows,
  // a/2 on odd rows, and the mirror on the right). Two realisations of "simply supported":
  //  - all_boundary = true: pin every boundary vertex. On a zigzag side each boundary triangle is then pinned
  //    along a ±60° edge, so neighbouring boundary triangles must tilt differently for any slope across the
  //    side, and the hinges between them resist it with a stiffness ∝ 1/a: the zigzag sides become clamps as
  //    the mesh is refined (→ α of two sides clamped, two simply supported: 0.00192 q a⁴/D, T&W Table 35).
  //  - all_boundary = false: pin the straight rows and only the outermost zigzag vertices (x = 0 and
  //    x = nx·a + a/2); the inner zigzag vertices are free. This is a simple support of the rectangle
  //    [0, nx·a + a/2] × [0, ny·h].
  auto ratio = [&](int n, bool all_boundary) {
    const double edge = 1.0 / n;
    test::SheetProblem p(make_equilateral_sheet(1.0, 1.0, edge), m);
    const int nx = static_cast<int>(std::lround(1.0 / edge));
    const int ny = static_cast<int>(std::lround(1.0 / (edge * std::sqrt(3.0) / 2.0)));
    const double x_max = nx * edge + edge / 2.0, y_max = ny * edge * std::sqrt(3.0) / 2.0;
    std::vector<int> pinned;
    for (int v = 0; v < p.mesh.num_vertices(); ++v) {
      if (!p.topology.is_boundary_vertex[v]) continue;
      const double x = p.mesh.V(v, 0), y = p.mesh.V(v, 1);
      const bool straight_row = y < 1e-9 || y > y_max - 1e-9, outer = x < 1e-9 || x > x_max - 1e-9;
      if (all_boundary || straight_row || outer) pinned.push_back(v);
    }
    const DofMap dofs(3 * p.mesh.num_vertices(), vertex_dofs(pinned));
    const ObjectiveFunction f(*p.total);
    Eigen::VectorXd x = p.rest();
    const SolverSummary s = newton_solve(f, dofs, x, {});
    INFO(s.report());
    REQUIRE(s.converged());
    CHECK(s.iterations <= 3);  // a linear problem: one Newton step, and one at round-off
    // Reference: Navier at the vertex nearest the centre, for the support's rectangle (all_boundary: the
    // rectangle of the sheet's area, [a/4, nx·a + a/4] × [0, ny·h]).
    const double x0 = all_boundary ? edge / 4.0 : 0.0, a_eff = all_boundary ? nx * edge : x_max;
    const int c = test::nearest_vertex(p.mesh, Eigen::Vector3d(x0 + a_eff / 2, y_max / 2, 0.0));
    const double w = -x[3 * c + 2];
    const double w_ref = navier(q, d, a_eff, y_max, p.mesh.V(c, 0) - x0, p.mesh.V(c, 1));
    UNSCOPED_INFO("n = " << n << (all_boundary ? " all boundary pinned" : " outer zigzag pinned") << ": w = " << w
                         << ", Navier " << w_ref << ", ratio " << w / w_ref);
    return w / w_ref;
  };
  // Measured (n = 8, 16, 32; 64 in docs/solvers.md): outer-zigzag support 1.2124, 1.0927, 1.0433 (1.0209):
  // the error halves with the edge length — first order, the boundary strip whose edges carry no hinge.
  const double r8 = ratio(8, false), r16 = ratio(16, false), r32 = ratio(32, false);
  CHECK(r16 - 1.0 < 0.55 * (r8 - 1.0));
  CHECK(r32 - 1.0 < 0.55 * (r16 - 1.0));
  CHECK(std::abs(r32 - 1.0) < 0.05);
  // All boundary vertices pinned: 0.6642, 0.5834 (0.5246, 0.4992 at 32, 64): stiffening towards the
  // clamped-sides value 0.00192/0.00406 = 0.47, not converging to the simply supported plate.
  const double c8 = ratio(8, true), c16 = ratio(16, true);
  CHECK(c16 < c8);
  CHECK(c16 < 0.65);
}
