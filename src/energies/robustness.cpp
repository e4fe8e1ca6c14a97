#include <bendlab/energies/robustness.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/core/derivative_check.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/topology.hpp>

namespace bendlab {

namespace {

using Kind = HardCaseOutcome::Kind;
constexpr double kPi = std::numbers::pi;

// The specimen of every hard case: a 4 × 2 cell regular rectangle, 4 cm × 2 cm, whose quad grid serves the grid
// models. Its middle grid line x = 2 cm is the fold line; node (2, 1) is the interior vertex every stencil
// type (hinge, triangle, thread, one-ring) touches.
constexpr int kNx = 4, kNy = 2;
constexpr double kCell = 0.01;
constexpr int kCentre = 1 * (kNx + 1) + 2;

struct Specimen {
  TriangleMesh rest = make_rectangle(kNx * kCell, kNy * kCell, kNx, kNy, TriangulationPattern::Regular);
  QuadGrid grid = quad_grid_view(kNx, kNy);
  Material material;
};

std::unique_ptr<Objective> build(const ModelInfo& model, const Specimen& s) {
  const MeshTopology topology = build_topology(s.rest.F, s.rest.num_vertices());
  return std::make_unique<Objective>(make_objective(ModelContext{s.rest, topology, s.material, &s.grid}, {model.id}));
}

// Rotates the part x > 2 cm about the fold line (x = 2 cm, z = 0, along y) by α: a mountain fold by α for
// normals +z (hinge_angle θ = α on the fold line).
Eigen::VectorXd folded(const TriangleMesh& rest, double alpha) {
  Positions p = rest.V;
  const double x0 = 2.0 * kCell;
  for (int i = 0; i < p.rows(); ++i)
    if (p(i, 0) > x0 + 1e-12) {
      const double d = p(i, 0) - x0;
      p(i, 0) = x0 + d * std::cos(alpha);
      p(i, 2) = -d * std::sin(alpha);
    }
  return as_dof_vector(p);
}

bool names_element(const std::string& message) {
  return message.find("element") != std::string::npos || message.find("vertex") != std::string::npos;
}

// Runs `body`; classifies a bendlab::Error as a clear error when it names an element, anything else as failure.
template <class Body>
HardCaseOutcome guarded(Body body) {
  try {
    return body();
  } catch (const Error& e) {
    return {names_element(e.what()) ? Kind::ClearError : Kind::Failure, e.what()};
  } catch (const std::exception& e) {
    return {Kind::Failure, std::string("unexpected exception: ") + e.what()};
  }
}

// The hard cases are states of the positions; a model with scalar unknowns (edge directors) is evaluated with
// them at their rest value 0 (the bisector of the face normals).
Eigen::VectorXd with_scalars(const Objective& objective, const Eigen::VectorXd& positions) {
  return objective.layout().with_zero_scalars(positions);
}

// Energy, gradient and Hessian at the positions must be finite; with `check`, the derivative check must pass too.
HardCaseOutcome evaluate(const Objective& objective, const Eigen::VectorXd& positions, bool check,
                         const DerivativeCheckOptions& options = {}) {
  const Eigen::VectorXd x = with_scalars(objective, positions);
  Eigen::VectorXd g;
  Eigen::SparseMatrix<double> h;
  const double e = objective.hessian(x, g, h);
  const bool finite = std::isfinite(e) && g.allFinite() &&
                      Eigen::Map<const Eigen::VectorXd>(h.valuePtr(), h.nonZeros()).allFinite();
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "E = %.3e J, |g| = %.3e J/m", e, g.norm());
  if (objective.has_forces()) {  // a force model: its forces and force Jacobian must be finite as well
    Eigen::VectorXd f;
    Eigen::SparseMatrix<double> j;
    objective.force_jacobian(x, f, j);
    const bool forces_finite = f.allFinite() && Eigen::Map<const Eigen::VectorXd>(j.valuePtr(), j.nonZeros()).allFinite();
    std::snprintf(buffer, sizeof buffer, "no energy; |f| = %.3e N", f.norm());
    if (!forces_finite) return {Kind::Failure, std::string("non-finite force without an error: ") + buffer};
  }
  if (!finite) return {Kind::Failure, std::string("non-finite result without an error: ") + buffer};
  if (!check) return {Kind::Works, buffer};
  const DerivativeCheckReport r = check_derivatives(objective, x, options);
  if (!r.passed)
    return {Kind::Failure, std::string(buffer) + "; derivative check FAILED:\n" + r.log()};
  return {Kind::Works, std::string(buffer) + "; derivatives verified"};
}

DerivativeCheckOptions near_fold_options() {
  // Steps of at most 3e-3·L move vertices by ≲ 2e-3 of an edge, far below the 0.01 rad distance to the fold.
  // Starting two decades lower than the default leaves fewer decades above the round-off floor where the energy
  // is large and nearly stationary (VCMT95's capped curvature near the fold: 3.5 decades measured), so the h²
  // tests require 3 decades here instead of 4; a wrong gradient (slope 1) still fails by a factor 1000.
  DerivativeCheckOptions o;
  o.h_max = 3e-3;
  o.min_decades = 3.0;
  return o;
}

HardCaseOutcome flat_state(const ModelInfo& model) {
  return guarded([&] {
    const Specimen s;
    return evaluate(*build(model, s), as_dof_vector(s.rest.V), true);
  });
}

HardCaseOutcome fold(const ModelInfo& model, double alpha) {
  return guarded([&] {
    const Specimen s;
    return evaluate(*build(model, s), folded(s.rest, alpha), true, near_fold_options());
  });
}
HardCaseOutcome fold_near_plus_pi(const ModelInfo& m) { return fold(m, kPi - 0.01); }
HardCaseOutcome fold_near_minus_pi(const ModelInfo& m) { return fold(m, -(kPi - 0.01)); }

HardCaseOutcome fold_through_pi(const ModelInfo& model) {
  return guarded([&]() -> HardCaseOutcome {
    const Specimen s;
    const auto objective = build(model, s);
    if (objective->has_forces()) {
      // No energy: the force flips sign with sin(θ/2) (restoring on both sides, as the energy models' gradients
      // do with their wrapped angle); its magnitude must be continuous.
      Eigen::VectorXd f_before, f_after;
      objective->forces(folded(s.rest, kPi - 1e-4), f_before);
      objective->forces(folded(s.rest, -(kPi - 1e-4)), f_after);
      char buffer[160];
      std::snprintf(buffer, sizeof buffer, "|f(pi - 1e-4)| = %.6e N, |f(-pi + 1e-4)| = %.6e N", f_before.norm(),
                    f_after.norm());
      if (!f_before.allFinite() || !f_after.allFinite() ||
          std::abs(f_before.norm() - f_after.norm()) > 1e-3 * std::max(f_before.norm(), f_after.norm()))
        return {Kind::Failure, std::string("force magnitude jumps across the fold: ") + buffer};
      return {Kind::Works, buffer};
    }
    const double before = objective->value(with_scalars(*objective, folded(s.rest, kPi - 1e-4)));
    const double after = objective->value(with_scalars(*objective, folded(s.rest, -(kPi - 1e-4))));
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, "E(pi - 1e-4) = %.6e J, E(-pi + 1e-4) = %.6e J", before, after);
    // The two states differ by 2e-4 rad of fold; a continuous energy changes by a relative O(1e-4) at most.
    if (!std::isfinite(before) || !std::isfinite(after) ||
        std::abs(before - after) > 1e-3 * std::max(std::abs(before), std::abs(after)))
      return {Kind::Failure, std::string("energy jumps across the fold: ") + buffer};
    return {Kind::Works, buffer};
  });
}

HardCaseOutcome sliver_rest_triangle(const ModelInfo& model) {
  return guarded([&] {
    Specimen s;
    // Node (2, 1) moved to height 1e-11·cell above the bottom row: triangle (1,0)-(2,0)-(2,1) has
    // area/longest² ≈ 5e-12, below the models' 1e-10 rest threshold but above validate_mesh's 1e-14.
    s.rest.V(kCentre, 1) = 1e-11 * kCell;
    const auto objective = build(model, s);
    return evaluate(*objective, as_dof_vector(s.rest.V), false);
  });
}

HardCaseOutcome collapsed_deformed_triangle(const ModelInfo& model) {
  return guarded([&] {
    const Specimen s;
    Eigen::VectorXd x = as_dof_vector(s.rest.V);
    x[3 * kCentre + 1] = 0.0;  // node (2, 1) onto the bottom row: triangle (1,0)-(2,0)-(2,1) has zero area
    return evaluate(*build(model, s), x, false);
  });
}

HardCaseOutcome coincident_vertices(const ModelInfo& model) {
  return guarded([&] {
    const Specimen s;
    Eigen::VectorXd x = as_dof_vector(s.rest.V);
    x.segment<3>(3 * kCentre) = x.segment<3>(3 * (kCentre + 1));  // node (2, 1) onto node (3, 1)
    return evaluate(*build(model, s), x, false);
  });
}

HardCaseOutcome inverted_triangle(const ModelInfo& model) {
  return guarded([&] {
    const Specimen s;
    Eigen::VectorXd x = as_dof_vector(s.rest.V);
    x[3 * kCentre + 1] = -0.5 * kCell;  // node (2, 1) pushed below the bottom row: its lower triangles invert
    return evaluate(*build(model, s), x, false);
  });
}

HardCaseOutcome non_finite_position(const ModelInfo& model, double value) {
  return guarded([&]() -> HardCaseOutcome {
    const Specimen s;
    Eigen::VectorXd x = as_dof_vector(s.rest.V);
    x[3 * kCentre + 2] = value;
    const HardCaseOutcome o = evaluate(*build(model, s), x, false);
    // Finite output from a NaN/Inf input would mean the value was silently dropped.
    if (o.kind == Kind::Works) return {Kind::Failure, "finite result from a non-finite position: " + o.detail};
    return o;
  });
}
HardCaseOutcome nan_position(const ModelInfo& m) { return non_finite_position(m, std::numeric_limits<double>::quiet_NaN()); }
HardCaseOutcome inf_position(const ModelInfo& m) { return non_finite_position(m, std::numeric_limits<double>::infinity()); }

}  // namespace

std::string to_string(HardCaseOutcome::Kind kind) {
  switch (kind) {
    case Kind::Works: return "works";
    case Kind::ClearError: return "clear error";
    case Kind::Failure: return "FAILURE";
  }
  return "?";
}

const std::vector<HardCase>& hard_cases() {
  static const std::vector<HardCase> cases = {
      {"flat (theta = 0 exactly)", "works", flat_state},
      {"fold to +(pi - 0.01)", "works", fold_near_plus_pi},
      {"fold to -(pi - 0.01)", "works", fold_near_minus_pi},
      {"fold through pi", "works", fold_through_pi, true},
      {"sliver rest triangle", "works or clear error", sliver_rest_triangle},
      {"collapsed deformed triangle", "works or clear error", collapsed_deformed_triangle},
      {"coincident deformed vertices", "works or clear error", coincident_vertices},
      {"inverted triangle", "works or clear error", inverted_triangle},
      {"NaN position", "clear error", nan_position},
      {"Inf position", "clear error", inf_position},
  };
  return cases;
}

std::string robustness_table() {
  std::string out = "| hard case | expected |";
  for (const ModelInfo& m : model_registry()) out += " " + m.id + " |";
  out += "\n|---|---|";
  for (std::size_t i = 0; i < model_registry().size(); ++i) out += "---|";
  out += "\n";
  for (const HardCase& c : hard_cases()) {
    out += "| " + c.name + " | " + c.expectation + " |";
    for (const ModelInfo& m : model_registry()) out += " " + (c.applies_to(m) ? to_string(c.run(m).kind) : "n/a") + " |";
    out += "\n";
  }
  return out;
}

}  // namespace bendlab
