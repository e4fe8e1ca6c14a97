#include <bendlab/study/cantilever_problem.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/calibration.hpp>
#include <bendlab/energies/core/objective.hpp>
#include <bendlab/mesh/topology.hpp>
#include <bendlab/solvers/continuation.hpp>
#include <bendlab/study/heavy_elastica.hpp>
#include <bendlab/study/timed_energy.hpp>

namespace bendlab {

namespace {
constexpr double kLength = 0.2;          // m, free length
constexpr double kWidth = kLength / 8;   // m
constexpr double kGravity = 9.81;        // m/s², as the gravity model
constexpr int kLoadSteps = 10;

Material strip_material() {
  Material m;
  m.youngs_modulus = 3.0e8;
  m.poisson_ratio = 0.0;
  m.thickness = 5.0e-4;
  m.areal_density = 0.2;
  return m;
}

// α = q L³/(EI) with q = ρ_A g b and EI = D b.
double strip_alpha() {
  const Material m = strip_material();
  return m.areal_density * kGravity * kLength * kLength * kLength / m.bending_stiffness();
}

const HeavyElastica& reference() {
  static const HeavyElastica e = solve_heavy_elastica(strip_alpha(), 1e-12);
  return e;
}
}  // namespace

std::string CantileverProblem::quantity() const {
  return "tip deflection w(L) in m of a strip L = 0.2 m, b = L/8 clamped at one end under its own weight "
         "(alpha = rho_A g L^3/D = 5.02, nu = 0); error = |w - w_ref|/w_ref";
}

std::string CantileverProblem::reference_source() const {
  const HeavyElastica& e = reference();
  return detail::concat("heavy elastica theta'' = -alpha (1-t) cos theta (inextensible Euler-Bernoulli; Frisch-Fay, "
                        "Flexible Bars, 1962; shooting as Bisshopp & Drucker 1945) solved here by RK4 shooting: "
                        "w/L = ", e.tip_deflection, " (change under step doubling ", e.error_estimate,
                        "; linear theory alpha/8 = ", e.alpha / 8.0, ")");
}

std::vector<int> CantileverProblem::resolutions(bool quick) const {
  if (quick) return {8, 16};
  return {8, 16, 32};
}

std::vector<std::string> CantileverProblem::patterns(const ModelInfo& model) const {
  std::vector<std::string> out;
  for (const std::string& p : sheet_patterns(model))
    if (p != "equilateral") out.push_back(p);
  return out;
}

StudyRun CantileverProblem::run(const ModelInfo& model, const std::string& pattern, int resolution) const {
  using Clock = std::chrono::steady_clock;
  StudyRun r;
  r.model = model.id;
  r.pattern = pattern;
  r.resolution = resolution;
  r.reference = reference().tip_deflection * kLength;

  const int nx = resolution + 1, ny = std::max(2, resolution / 8);
  const double dx = kLength / resolution;
  TriangleMesh rest = make_rectangle(kLength + dx, kWidth, nx, ny, pattern_from_string(pattern), 0.25, /*seed=*/7);
  rest.V.col(0).array() -= dx;
  const QuadGrid grid = quad_grid_view(nx, ny);
  const MeshTopology topology = build_topology(rest.F, rest.num_vertices());
  const Material material = strip_material();
  const Clock::time_point start = Clock::now();

  const ModelContext context{rest, topology, material, &grid};
  const Objective internal = make_objective(context, {"stvk", model.id});
  const Objective weight = make_objective(context, {"gravity"});
  // A director model's unknowns follow the positions (dof_layout.hpp): at rest 0, carrying no weight.
  Eigen::VectorXd x = internal.layout().with_zero_scalars(as_dof_vector(rest.V));
  const Eigen::VectorXd load = internal.layout().with_zero_scalars(constant_load(weight, as_dof_vector(rest.V)));

  std::vector<int> clamped, tip;
  for (int v = 0; v < rest.num_vertices(); ++v) {
    if (rest.V(v, 0) <= 0.5 * dx) clamped.push_back(v);
    if (rest.V(v, 0) >= kLength * (1.0 - 1e-12)) tip.push_back(v);
  }
  const DofMap dofs(internal.num_dofs(), vertex_dofs(clamped));
  r.dofs = dofs.num_free();

  const ObjectiveFunction base(internal);
  const TimedEnergyFunction timed(base);
  IterationTally tally;
  SolverOptions options;
  options.max_iterations = 200;
  options.callback = [&tally](const IterationRecord& record) { tally.add(record); };
  try {
    const std::vector<EquilibriumPoint> points = load_stepping(timed, load, dofs, x, 1.0, kLoadSteps, options);
    r.converged = !points.empty() && points.back().converged && points.size() == static_cast<std::size_t>(kLoadSteps);
    if (!r.converged)
      r.note = "load stepping stopped: " + (points.empty() ? std::string("no step") : to_string(points.back().status)) +
               " at load factor " + std::to_string(points.empty() ? 0.0 : points.back().load_factor);
  } catch (const Error& e) {
    r.converged = false;
    r.note = std::string("solve failed: ") + e.what();
  }
  r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  r.evaluation_seconds = timed.evaluation_seconds();
  r.linear_solve_seconds = tally.linear_solve_seconds;
  r.iterations = tally.iterations;
  if (r.converged) {
    double w = 0.0;
    for (int v : tip) w -= x[3 * v + 2] - rest.V(v, 2);
    r.quantity = w / tip.size();
    r.error = std::abs(r.quantity - r.reference) / r.reference;
  }
  return r;
}

std::optional<std::string> CantileverProblem::error_must_fall(const ModelInfo& model,
                                                              const std::string& pattern) const {
  // A thread model on the quad grid is, along each warp thread, a discrete elastica with the exact stiffness for
  // bending about a grid axis (docs/design.md, lattice identities), and it has no coupling between warp and weft
  // curvature (ν_eff = 0, as the material here): it converges to the elastica. Not asserted for the triangle models:
  // their effective Poisson ratio is not 0 (docs/design.md: −1/3 for the hinges on (E), 1 for the mean-curvature
  // models), so a strip free to curve across its width is softer by up to 1/(1 − ν_eff²) — measured here as a
  // bias that does not vanish with the mesh (docs/results/speed_vs_error.md).
  const bool thread = std::ranges::find(model.exact_lattices, ExactLattice::SquareGridAxis) !=
                          model.exact_lattices.end() &&
                      !model.known_failures.contains(name());
  if (pattern == "regular" && thread)
    return "thread model: a discrete elastica with the exact axis stiffness and no warp-weft coupling "
           "(docs/design.md, lattice identities)";
  return std::nullopt;
}

}  // namespace bendlab
