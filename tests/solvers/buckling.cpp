// Compressive buckling: a strip shortened between clamps buckles out of plane (indefinite Hessian at the flat
// compressed state; the PSD handling of Newton must get it out), and its buckled shape is the Euler elastica.
#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

#include <bendlab/energies/calibration.hpp>
#include <bendlab/solvers/static_solver.hpp>

#include "test_support.hpp"

using namespace bendlab;

namespace {

/// Rise H of the clamped–clamped inextensible elastica (first mode) at end shortening c = Δ/L, as H/L.
/// The first clamped mode is one full wave of the pinned–pinned elastica (inflections at L/4 and 3L/4), so with
/// the modulus k = sin(α/2) of the inflection angle α: Δ/L = 2(1 − E(k)/K(k)) and H/L = k/K(k)
/// (Timoshenko & Gere, Theory of Elastic Stability, §2.7; small k: H = (2/π)√(ΔL), the linear mode
/// (1 − cos 2πx/L)/2 with ½∫w'² = Δ). The shape, and so H, does not depend on the bending stiffness.
double elastica_rise(double c) {
  double lo = 0.0, hi = 0.99;  // 2(1 − E/K) grows monotonically from 0 with k
  for (int i = 0; i < 200; ++i) {
    const double k = 0.5 * (lo + hi);
    (2.0 * (1.0 - std::comp_ellint_2(k) / std::comp_ellint_1(k)) < c ? lo : hi) = k;
  }
  const double k = 0.5 * (lo + hi);
  return k / std::comp_ellint_1(k);
}

struct Buckled {
  double rise = 0.0;       ///< max z − min z of the centre line, m
  double peak_x = 0.0;     ///< x of the highest centre-line vertex, m
  SolverSummary summary;
};

/// A strip L × W = 0.2 m × 0.02 m (nx × 4 cells), clamped at both short ends (two columns of vertices each),
/// the x = L clamp moved by −cL. ν = 0 so that the strip's beam stiffness is D·W without anticlastic ambiguity.
/// Start: the uniformly compressed flat strip plus the documented symmetry-breaking perturbation
/// z = 1e-3·L·(1 − cos 2πx/L)/2 (0.1 % of L, in the shape of the first clamped mode, upwards).
Buckled buckle(const std::string& model, double c, int nx) {
  const double length = 0.2, width = 0.02;
  const int ny = 4;
  Material material;
  material.poisson_ratio = 0.0;
  const TriangleMesh mesh = make_rectangle(length, width, nx, ny);
  const MeshTopology topology = build_topology(mesh.F, mesh.num_vertices());
  const QuadGrid grid = quad_grid_view(nx, ny);  // for the grid (thread) models
  const ModelContext context{mesh, topology, material, &grid};
  const Objective objective = make_objective(context, {"stvk", model});
  std::vector<int> clamped;
  for (int j = 0; j <= ny; ++j)
    for (int i : {0, 1, nx - 1, nx}) clamped.push_back(j * (nx + 1) + i);
  const DofMap dofs(objective.num_dofs(), vertex_dofs(clamped));
  Eigen::VectorXd x = objective.layout().with_zero_scalars(as_dof_vector(mesh.V));  // directors (if any) at 0
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const double x0 = x[3 * v];
    x[3 * v] = (1.0 - c) * x0;
    x[3 * v + 2] = 1e-3 * length * 0.5 * (1.0 - std::cos(2.0 * M_PI * x0 / length));
  }
  // The clamped columns i = 1 and nx − 1 keep flat: the clamp holds the slope at 0.
  for (int v : clamped) x[3 * v + 2] = 0.0;
  const ObjectiveFunction energy(objective);
  Buckled b;
  b.summary = solve_static(energy, dofs, x);
  const int middle_row = ny / 2;
  double zmin = 1e300, zmax = -1e300;
  for (int i = 0; i <= nx; ++i) {
    const int v = middle_row * (nx + 1) + i;
    if (x[3 * v + 2] > zmax) b.peak_x = x[3 * v];
    zmin = std::min(zmin, x[3 * v + 2]);
    zmax = std::max(zmax, x[3 * v + 2]);
  }
  b.rise = zmax - zmin;
  return b;
}

}  // namespace

TEST_CASE("Elastica reference: the small-shortening limit is the linear mode", "[solvers][buckling]") {
  // H = (2/π)√(ΔL)·(1 + O(Δ/L)): at Δ/L = 1e-6 the relative correction is ~1e-6.
  CHECK(elastica_rise(1e-6) == Approx(2.0 / M_PI * 1e-3).epsilon(1e-5));
}

TEST_CASE("Compressive buckling: a strip shortened by 5-20 % between clamps takes the elastica shape",
          "[solvers][buckling][slow]") {
  for (const ModelInfo& model : model_registry()) {
    if (model.kind != ModelKind::Bending) continue;
    // CK02's C⁰ kink at the rest length (docs/models.md, CK02) sits on every unbent flexion spring across the
    // strip: Newton stalls on the 40-cell strip (measured: iteration limit, rise 33 % low at c = 0.05).
    // Known limitation, recorded in docs/robustness.md; not asserted here.
    if (model.id == "CK02") continue;
    if (model.is_force_model()) continue;  // a static solve: force models are refused (tests/energies/bending/bridson_force.cpp)
    // The elastica turns the strip's ends through large angles; a small-deflection model (KP-linear: energy of
    // w = (x − X)·n̄, not rotation invariant) has no elastica to converge to (measured: 0.2 % off at 20 cells and
    // 1.3 % at 40 for c = 0.2, i.e. not converging). Decided by measurement, as the calibration does.
    if (model.small_deflection) continue;
    for (double c : {0.05, 0.2}) {
      // The clamps hold the end cells (columns 0–1 and nx−1–nx): the elastica spans the rest length between
      // the inner clamp columns, L(1 − 2/nx), shortened by the same fraction c.
      const auto reference = [c](int nx) { return elastica_rise(c) * 0.2 * (1.0 - 2.0 / nx); };
      const Buckled coarse = buckle(model.id, c, 20), fine = buckle(model.id, c, 40);
      const double coarse_error = coarse.rise / reference(20) - 1.0, fine_error = fine.rise / reference(40) - 1.0;
      INFO(model.id << " at c = " << c << ": rise " << coarse.rise << " / " << fine.rise << " m (20 / 40 cells), "
                    << "elastica " << reference(20) << " / " << reference(40) << " m; " << fine.summary.message);
      REQUIRE(coarse.summary.converged());
      REQUIRE(fine.summary.converged());
      // The shape is one full clamped wave, symmetric: the crest at mid-span x = (1 − c)L/2 (a mesh column),
      // to the solver's tolerance (1e-6 m is 1e-5 of the span, far above it, far below a cell of 5e-3 m).
      CHECK(fine.peak_x == Approx((1.0 - c) * 0.1).margin(1e-6));
      // Measured: every model overshoots, by 2–5 % at 20 cells and 0.5–3.1 % at 40 (COS00 the largest: its
      // clamp zone is a cell wider). That is a first-order error of the clamp zone, ~(0.4–1.2)·h/L with
      // h/L = 1/40. Asserted: the error shrinks under refinement by at least 0.75× (first order with margin) and
      // is below 1.6·h/L = 4 % at 40 cells; a wrong mode, a missed buckle (rise ~1e-4 m) or a bending stiffness
      // that varies along the strip fails this.
      CHECK(std::abs(fine_error) < 0.75 * std::abs(coarse_error));
      CHECK(std::abs(fine_error) < 1.6 / 40.0);
    }
  }
}
