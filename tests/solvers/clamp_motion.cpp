// Prescribed rigid clamp motion: the motion itself, and a strip whose end clamp is turned by 90° in load steps.

#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/solvers/clamp_motion.hpp>
#include <bendlab/solvers/newton.hpp>

#include "test_support.hpp"

using namespace bendlab;
using Catch::Matchers::Contains;

TEST_CASE("Clamp motion: a rigid motion of the clamped vertices, identity at t = 0", "[solvers][clamp]") {
  const double pi = std::numbers::pi;
  // Rest points of a clamp: three vertices of a 5-vertex DOF vector.
  Eigen::VectorXd rest(15);
  for (int i = 0; i < 15; ++i) rest[i] = 0.1 * i - 0.3 * (i % 4);
  const std::vector<int> clamped{1, 3, 4};
  const Eigen::MatrixXd rp = clamp_rest_positions(clamped, rest);
  REQUIRE(rp.rows() == 3);
  CHECK(rp.row(1).transpose() == rest.segment<3>(9));
  const Eigen::Vector3d pivot(0.2, -0.1, 0.05), translation(0.01, 0.02, -0.03);
  const ClampMotion m = linear_clamp_motion(Eigen::Vector3d(0.0, 0.0, 2.0), pi / 2, pivot, translation);

  Eigen::VectorXd x = rest;
  apply_clamp_motion(m, clamped, rp, 0.0, x);
  CHECK(x == rest);
  apply_clamp_motion(m, clamped, rp, 1.0, x);
  // Unclamped vertices untouched.
  CHECK(x.segment<3>(0) == rest.segment<3>(0));
  CHECK(x.segment<3>(6) == rest.segment<3>(6));
  // Closed form of a quarter turn about +z (the axis is normalised): (dx, dy, dz) ↦ (−dy, dx, dz) about the pivot.
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d d = rp.row(k).transpose() - pivot;
    const Eigen::Vector3d expected = pivot + Eigen::Vector3d(-d.y(), d.x(), d.z()) + translation;
    CHECK((x.segment<3>(3 * clamped[k]) - expected).norm() < 1e-15);  // a few ε of |x| ≈ 1
  }
  // Half-way: rigid (distances kept) and the pivot moved by half the translation.
  CHECK((m.position(pivot, 0.5) - (pivot + 0.5 * translation)).norm() < 1e-16);
  apply_clamp_motion(m, clamped, rp, 0.5, x);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      CHECK(std::abs((x.segment<3>(3 * clamped[a]) - x.segment<3>(3 * clamped[b])).norm() -
                     (rp.row(a) - rp.row(b)).norm()) < 1e-15);
  // Errors say what is wrong.
  CHECK_THROWS_WITH(apply_clamp_motion(m, clamped, rp, 1.5, x), Contains("t = 1.5") && Contains("[0, 1]"));
  CHECK_THROWS_WITH(apply_clamp_motion(m, {1, 7, 4}, rp, 0.5, x), Contains("vertex 7"));
  CHECK_THROWS_AS(apply_clamp_motion(m, {1, 3}, rp, 0.5, x), ParameterError);
  const ClampMotion no_axis = linear_clamp_motion(Eigen::Vector3d::Zero(), 1.0, pivot, translation);
  CHECK_NOTHROW(no_axis.position(pivot, 0.0));  // θ(0) = 0: no axis needed
  CHECK_THROWS_WITH(no_axis.position(pivot, 0.5), Contains("axis"));
}

TEST_CASE("Clamp motion: an end clamp turned by 90 degrees in 8 load steps bends the strip into a circular arc",
          "[solvers][clamp]") {
  const double pi = std::numbers::pi;
  // The strip of the end-moment test (continuation.cpp): 1 m long, one row of equilateral triangles of edge
  // a = 1/40 (node rows j = 0, 1; row 1 shifted by a/2), stvk + GH+03, E = 1 MPa, h = 1 mm (inextensible: membrane
  // Eh = 1000 N/m ≫ D/L² ≈ 1e-4 N/m). Both ends clamped by two node columns (hinge models need two rows held).
  const double a = 1.0 / 40.0;
  const int nx = 40;
  test::SheetProblem p(make_equilateral_sheet(1.0, a * std::sqrt(3.0) / 2.0, a), [] {
    Material m;
    m.youngs_modulus = 1e6;
    m.thickness = 1e-3;
    return m;
  }());
  REQUIRE(p.mesh.num_vertices() == 2 * (nx + 1));
  std::vector<int> left, right;
  for (int j = 0; j < 2; ++j) {
    left.insert(left.end(), {j * (nx + 1), j * (nx + 1) + 1});
    right.insert(right.end(), {j * (nx + 1) + nx - 1, j * (nx + 1) + nx});
  }
  std::vector<int> clamped = left;
  for (int v : right) clamped.push_back(v);
  const DofMap dofs(3 * p.mesh.num_vertices(), vertex_dofs(clamped));
  const ObjectiveFunction f(*p.internal);
  const Eigen::VectorXd rest = p.rest();

  // The free length runs from the left clamp's inner column (mean x of its two nodes: 1.25a) to the right clamp's
  // (x = (nx − 0.75)a): ℓ = (nx − 2)a. A beam of length ℓ clamped at both ends whose right end is turned by φ and
  // placed on the circle of curvature φ/ℓ tangent to the left end is in pure bending: the circular arc minimises
  // ∫EIκ²/2 under ∫κ = φ (Cauchy–Schwarz, equality iff κ constant) and meets the end position exactly. Its
  // centre is (1.25a, ·, R), R = ℓ/φ; its end (1.25a + R sin φ, ·, R(1 − cos φ)).
  const double length = (nx - 2) * a, x0 = 1.25 * a;
  const double y_mid = 0.5 * p.mesh.V(nx + 1, 1);
  const Eigen::Vector3d pivot((nx - 0.75) * a, y_mid, 0.0);
  ClampMotion motion;
  motion.axis = -Eigen::Vector3d::UnitY();  // turns +x towards +z
  motion.pivot = pivot;
  const double phi_end = pi / 2;
  motion.angle = [&](double t) { return t * phi_end; };
  motion.translation = [&](double t) -> Eigen::Vector3d {
    const double phi = t * phi_end;
    if (phi == 0.0) return Eigen::Vector3d::Zero();
    const double r = length / phi;
    return Eigen::Vector3d(x0 + r * std::sin(phi), y_mid, r * (1.0 - std::cos(phi))) - pivot;
  };
  const Eigen::MatrixXd right_rest = clamp_rest_positions(right, rest);

  Eigen::VectorXd x = rest, x_previous = rest;
  const int steps = 8;
  std::vector<double> moment_per_angle;
  for (int k = 1; k <= steps; ++k) {
    const double t = static_cast<double>(k) / steps, phi = t * phi_end;
    // Secant predictor for the free DOFs (as load_stepping does), then the right clamp at its pose for t (the
    // left one stays at rest).
    const Eigen::VectorXd predicted = 2.0 * x - x_previous;
    x_previous = x;
    x = predicted;
    apply_clamp_motion(motion, right, right_rest, t, x);
    SolverOptions o;
    o.psd = PsdStrategy::DiagonalShift;  // the exact Hessian: large rotations (see continuation.cpp)
    o.max_iterations = 200;
    const SolverSummary s = newton_solve(f, dofs, x, o);
    INFO("step " << k << ": " << s.report());
    REQUIRE(s.converged());

    // 1. Every free node lies on the arc: | |(x, z) − c| − R | small. Tolerance 0.5 % of R: the clamp lines are
    // defined only to ±a/4 by the zigzag ends (a/4 = 0.66 % of ℓ, a shift along the arc to first order, off it
    // only at second order), and the membrane stretch is ~(D/(Eh))·κ² ≈ 1e-7. Measured ≤ 0.1 % (at 90°).
    const double r = length / phi;
    double worst = 0.0;
    for (int v = 0; v < p.mesh.num_vertices(); ++v) {
      if (dofs.is_fixed(3 * v)) continue;
      const double dx = x[3 * v] - x0, dz = x[3 * v + 2] - r;
      worst = std::max(worst, std::abs(std::hypot(dx, dz) - r));
    }
    UNSCOPED_INFO("phi " << phi << ": worst distance from the arc " << worst / r << " R");
    CHECK(worst < 0.005 * r);

    // 2. The right clamp's reaction moment about the bending axis: the clamp holds each vertex with the force
    // g_i = ∂E/∂x_i (the opposite of the strip's force on it), so M = Σ (x_i − x_end) × g_i. (Its net force is
    // not zero to a useful precision: the polygon of chords a on the circle is shorter than the arc by
    // (a/R)²/24 ≈ 7e-5 relative, and the stiff membrane, Eh·b/ℓ ≈ 23 N/m, turns that into a force F with
    // F·ℓ ~ M — a second-order effect of the discretisation on the shape, not a misplaced end.)
    Eigen::VectorXd g;
    f.gradient(x, g);
    const Eigen::Vector3d end = pivot + motion.translation(t);
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (int v : right) moment += (x.segment<3>(3 * v) - end).cross(g.segment<3>(3 * v));
    UNSCOPED_INFO("  reaction moment " << moment.transpose() << " N m");
    moment_per_angle.push_back(std::abs(moment.y()) / phi);
  }
  // 3. Moment–rotation: M = EI φ/ℓ, linear in φ up to 90° for the inextensible elastica in pure bending (the
  // curvature is φ/ℓ exactly, and the moment is EI times it) — a geometric error (linearised rotations, a stretched
  // arc) would bend this line. 1 %: measured 0.5 % over the 8 steps; the discrete strip's nonlinearity per hinge
  // is O((φ a/ℓ)²) ≈ 2e-3 at 90°.
  const double db = p.material.bending_stiffness() * a * std::sqrt(3.0) / 2.0;
  INFO("EI = M l / phi from the clamp reaction: " << moment_per_angle.back() * length / db << " D b (the dead "
       "end moment of continuation.cpp measures 0.90 D b with the free length defined differently at the ends)");
  for (double mk : moment_per_angle) CHECK(mk == Approx(moment_per_angle.back()).epsilon(0.01));
}
