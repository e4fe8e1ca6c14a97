// Every model of the registry under a change of length unit: the rest mesh, the deformed state and every length
// among the material parameters (the thickness h) scaled by s = 1e-3 and 1e3, the stiffnesses a model of its kind
// reads held — D (N·m) for bending, E·h (N/m) for membranes (E divided by s), ρ_A (kg/m²) for gravity. Then the
// deformed shape is similar to the unscaled one and dimensional analysis fixes how the energy changes:
//   bending   E ~ D·κ²·A = D·(1/L²)·L²   → s⁰  (scale-invariant)
//   membrane  E ~ (E h)·ε²·A, ε unchanged → s²
//   external  gravity ρ_A·A·g·z          → s³
// and the gradient with respect to the positions by one power of s less (with respect to a scalar unknown, an
// edge director's angle, by the same power). A force model (no energy) has forces ~ D/L → s⁻¹.
// This catches a length or stiffness that enters a model unscaled (an absolute threshold, a missing area or
// edge-length factor, a constant in the wrong unit), which a test at one size cannot. New models are covered
// automatically; one whose energy mixes two of these laws is listed in kMixedLaws with the reason.
#include <cmath>
#include <map>
#include <random>
#include <string>

#include <catch2/catch.hpp>

#include <bendlab/energies/model_check.hpp>
#include <bendlab/energies/registry.hpp>
#include <bendlab/mesh/topology.hpp>

using namespace bendlab;

namespace {

// Models whose energy is a sum of a bending part (s⁰) and a stretching part (s²): E(s) = a + b·s².
// CK02 (Choi & Ko 2002): the flexion spring follows the buckled-arc law in compression, which reads D
// (k_b = D w/2), and a linear spring in tension, which reads E·h (k_s = E h w/L) — registry.cpp's parameters.
const std::map<std::string, std::string> kMixedLaws = {
    {"CK02", "buckled arc in compression (D, s^0) + linear spring in tension (E h, s^2)"}};

int energy_exponent(ModelKind kind) {
  switch (kind) {
    case ModelKind::Bending: return 0;
    case ModelKind::Membrane: return 2;
    case ModelKind::External: return 3;
  }
  return -1;
}

// The model on the derivative-check sheet (4 × 3 cm, jittered, with its quad grid) scaled by s, at the
// derivative-check state (rolled and perturbed by ±20 % of an edge, so every element is bent and stretched)
// scaled by s, edge directors at fixed generic angles. Returns the energy (or, for a force model, 0) and the
// gradient (or the force) over the objective's DOFs.
struct Evaluation {
  double energy = 0.0;
  Eigen::VectorXd gradient;  // or the forces of a force model
  int num_position_dofs = 0;
};

Evaluation evaluate(const ModelInfo& model, double s) {
  TriangleMesh rest = derivative_check_sheet();
  const Eigen::VectorXd deformed = derivative_check_state(rest, 1);
  rest.V *= s;
  const QuadGrid grid = derivative_check_grid();
  Material material;  // E = 2 MPa, ν = 0.3, h = 0.5 mm, ρ_A = 0.2 kg/m²
  material.bending_stiffness_override = material.bending_stiffness();  // D held
  material.thickness *= s;                                             // a length
  material.youngs_modulus /= s;                                        // E·h held
  const MeshTopology topology = build_topology(rest.F, rest.num_vertices());
  const Objective objective = make_objective(ModelContext{rest, topology, material, &grid}, {model.id});
  Eigen::VectorXd x = objective.layout().with_zero_scalars(s * deformed);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-0.2, 0.2);  // rad: dimensionless, not scaled
  for (int i = objective.layout().num_position_dofs(); i < x.size(); ++i) x[i] = angle(rng);
  Evaluation e;
  e.num_position_dofs = objective.layout().num_position_dofs();
  if (objective.has_forces()) {
    objective.forces(x, e.gradient);
  } else {
    e.energy = objective.gradient(x, e.gradient);
  }
  return e;
}

}  // namespace

TEST_CASE("Every model: energies scale with the length unit as dimensional analysis says", "[energies][units]") {
  // Tolerance: s = 1e±3 is not a power of two, so each scaled coordinate carries a relative rounding error of up
  // to ε/2 = 1.1e-16 (and E/s, h·s one each); a model's energy is a smooth function of the coordinates whose
  // relative sensitivity to them is of order (coordinate size)/(deformation) — here 4 cm against strains and
  // angles of ~0.2, so ≲ 1e2 — giving ~1e-14 relative. Measured at most 4e-15 over the registry (the gradient of
  // COS00-membrane; 2026-12-25). 1e-12 leaves a margin of 100 over the estimate for the summation over elements.
  const double tolerance = 1e-12;
  int checked = 0;
  for (const ModelInfo& model : model_registry()) {
    const Evaluation unit = evaluate(model, 1.0);
    const bool force_model = model.is_force_model();
    if (!force_model) REQUIRE(unit.energy != 0.0);  // a zero energy would make the check vacuous
    REQUIRE(unit.gradient.norm() > 0.0);
    const auto mixed = kMixedLaws.find(model.id);
    const int p = energy_exponent(model.kind);  // a force model's forces are the gradient of its kind's energy
    Evaluation scaled[2];
    const double scales[2] = {1e-3, 1e3};
    for (int k = 0; k < 2; ++k) scaled[k] = evaluate(model, scales[k]);
    for (int k = 0; k < 2; ++k) {
      const double s = scales[k];
      INFO("model " << model.id << " (" << to_string(model.kind) << "), lengths x " << s);
      if (mixed != kMixedLaws.end()) continue;  // its two-part law is checked below
      if (!force_model) {
        INFO("energy " << scaled[k].energy << " J, unscaled " << unit.energy << " J, law s^" << p);
        CHECK(std::abs(scaled[k].energy / std::pow(s, p) - unit.energy) <= tolerance * std::abs(unit.energy));
      }
      // dE/dx ~ s^(p−1) (a force ~ s^(−1)); dE/dφ for a dimensionless director angle ~ s^p.
      Eigen::VectorXd back = scaled[k].gradient;
      back.head(unit.num_position_dofs) /= std::pow(s, p - 1);
      back.tail(back.size() - unit.num_position_dofs) /= std::pow(s, p);
      INFO("relative gradient difference " << (back - unit.gradient).norm() / unit.gradient.norm());
      CHECK((back - unit.gradient).norm() <= tolerance * unit.gradient.norm());
    }
    if (mixed != kMixedLaws.end()) {
      // Two samples fix a (the s⁰ part) and b (the s² part); the third, s = 1, must be a + b.
      INFO("model " << model.id << ": " << mixed->second);
      const double e_small = scaled[0].energy, e_large = scaled[1].energy;
      const double b = (e_large - e_small) / (1e6 - 1e-6), a = e_small - 1e-6 * b;
      INFO("a = " << a << " J (s^0), b = " << b << " J (s^2), E(1) = " << unit.energy << " J");
      CHECK(a > 0.0);  // both parts present at this state: the law is tested, not one of its halves
      CHECK(b > 0.0);
      CHECK(std::abs(a + b - unit.energy) <= tolerance * (std::abs(a) + std::abs(b)));
      // The gradient likewise: s·g(s) = g_a + s² g_b (positions only: no scalar unknowns in a mixed model).
      REQUIRE(unit.num_position_dofs == unit.gradient.size());
      const Eigen::VectorXd small = 1e-3 * scaled[0].gradient, large = 1e3 * scaled[1].gradient;
      const Eigen::VectorXd gb = (large - small) / (1e6 - 1e-6), ga = small - 1e-6 * gb;
      CHECK((ga + gb - unit.gradient).norm() <= tolerance * (ga.norm() + gb.norm()));
    }
    ++checked;
  }
  CHECK(checked == static_cast<int>(model_registry().size()));
}
