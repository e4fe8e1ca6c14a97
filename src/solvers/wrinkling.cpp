#include <bendlab/solvers/wrinkling.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/registry.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/topology.hpp>
#include <bendlab/solvers/dof_map.hpp>
#include <bendlab/solvers/static_solver.hpp>

namespace bendlab {

double cerda_mahadevan_wavelength(double length, double thickness, double poisson_ratio, double strain) {
  if (!(length > 0.0 && std::isfinite(length)) || !(thickness > 0.0 && std::isfinite(thickness)))
    throw ParameterError(detail::concat("cerda_mahadevan_wavelength: length ", length, " m and thickness ",
                                        thickness, " m must be finite and > 0"));
  if (!(poisson_ratio > -1.0 && poisson_ratio <= 0.5))
    throw ParameterError(
        detail::concat("cerda_mahadevan_wavelength: Poisson ratio ", poisson_ratio, " must be in (-1, 0.5]"));
  if (!(strain > 0.0 && std::isfinite(strain)))
    throw ParameterError(detail::concat("cerda_mahadevan_wavelength: strain ", strain, " must be finite and > 0"));
  return std::sqrt(2.0 * M_PI * length * thickness) /
         std::pow(3.0 * (1.0 - poisson_ratio * poisson_ratio) * strain, 0.25);
}

WavelengthMeasurement measure_wavelength(const Eigen::VectorXd& y, const Eigen::VectorXd& w, double significance) {
  const Eigen::Index n = y.size();
  if (w.size() != n || n < 3)
    throw ParameterError(detail::concat("measure_wavelength: y (", n, ") and w (", w.size(),
                                        ") must have the same size, at least 3"));
  for (Eigen::Index j = 1; j < n; ++j)
    if (!(y[j] > y[j - 1]))
      throw ParameterError(detail::concat("measure_wavelength: y must increase; y[", j, "] = ", y[j],
                                          " follows y[", j - 1, "] = ", y[j - 1]));
  if (!(significance > 0.0 && significance < 1.0))
    throw ParameterError(detail::concat("measure_wavelength: significance ", significance, " must be in (0, 1)"));
  WavelengthMeasurement m;
  m.amplitude = w.cwiseAbs().maxCoeff();
  if (!(m.amplitude > 0.0)) return m;
  // The outermost significant extrema bound the wrinkled zone.
  Eigen::Index first = -1, last = -1;
  for (Eigen::Index j = 1; j + 1 < n; ++j) {
    const bool extremum = (w[j] >= w[j - 1] && w[j] >= w[j + 1]) || (w[j] <= w[j - 1] && w[j] <= w[j + 1]);
    if (extremum && std::abs(w[j]) >= significance * m.amplitude) {
      if (first < 0) first = j;
      last = j;
    }
  }
  if (first < 0) return m;
  std::vector<double> zeros;
  for (Eigen::Index j = first; j < last; ++j)
    if ((w[j] < 0.0) != (w[j + 1] < 0.0))  // a sign change between vertices j and j + 1: interpolate linearly
      zeros.push_back(y[j] + (y[j + 1] - y[j]) * w[j] / (w[j] - w[j + 1]));
  m.crossings = static_cast<int>(zeros.size());
  if (m.crossings < 2) return m;
  m.wavelength = 2.0 * (zeros.back() - zeros.front()) / (m.crossings - 1);
  m.min_half_wave = 1e300;
  for (std::size_t k = 1; k < zeros.size(); ++k) {
    m.min_half_wave = std::min(m.min_half_wave, zeros[k] - zeros[k - 1]);
    m.max_half_wave = std::max(m.max_half_wave, zeros[k] - zeros[k - 1]);
  }
  return m;
}

void WrinklingOptions::validate() const {
  const auto positive = [](const char* name, double v, const char* unit) {
    if (!(v > 0.0 && std::isfinite(v)))
      throw ParameterError(detail::concat("WrinklingOptions::", name, " = ", v, " ", unit, " must be finite and > 0"));
  };
  positive("length", length, "m");
  positive("width", width, "m");
  positive("thickness", thickness, "m");
  positive("youngs_modulus", youngs_modulus, "Pa");
  positive("strain", strain, "");
  positive("perturbation", perturbation, "(fraction of the thickness)");
  if (!(poisson_ratio > -1.0 && poisson_ratio < 0.5))
    throw ParameterError(detail::concat("WrinklingOptions::poisson_ratio = ", poisson_ratio,
                                        " must be in (-1, 0.5) (plane-stress membrane)"));
  if (steps < 1) throw ParameterError(detail::concat("WrinklingOptions::steps = ", steps, " must be >= 1"));
  if (max_kicks < 1) throw ParameterError(detail::concat("WrinklingOptions::max_kicks = ", max_kicks, " must be >= 1"));
  if (nx < 6 || nx % 2 != 0)
    throw ParameterError(detail::concat("WrinklingOptions::nx = ", nx,
                                        " must be even (the mid cross-section is a vertex column) and >= 6"));
  if (ny < 4) throw ParameterError(detail::concat("WrinklingOptions::ny = ", ny, " must be >= 4"));
  if (!(significance > 0.0 && significance < 1.0))
    throw ParameterError(detail::concat("WrinklingOptions::significance = ", significance, " must be in (0, 1)"));
  solver.validate();
}

WrinklingRun run_wrinkling_case(const WrinklingOptions& options) {
  options.validate();
  const ModelInfo& bending = find_model(options.bending);
  if (bending.kind != ModelKind::Bending)
    throw ParameterError(detail::concat("run_wrinkling_case: model `", bending.id, "` is a ", to_string(bending.kind),
                                        " model; a bending model is needed"));
  const int nx = options.nx, ny = options.ny;
  const TriangleMesh mesh = make_rectangle(options.length, options.width, nx, ny);
  const MeshTopology topology = build_topology(mesh.F, mesh.num_vertices());
  const QuadGrid grid = quad_grid_view(nx, ny);
  Material material;
  material.youngs_modulus = options.youngs_modulus;
  material.poisson_ratio = options.poisson_ratio;
  material.thickness = options.thickness;
  const ModelContext context{mesh, topology, material, &grid};
  const Objective objective = make_objective(context, {options.membrane, bending.id});
  const ObjectiveFunction energy(objective);

  const auto vertex = [nx](int i, int j) { return j * (nx + 1) + i; };
  std::vector<int> clamped, moving;
  for (int j = 0; j <= ny; ++j)
    for (int i : {0, 1, nx - 1, nx}) {
      clamped.push_back(vertex(i, j));
      if (i >= nx - 1) moving.push_back(vertex(i, j));
    }
  const DofMap dofs(objective.num_dofs(), vertex_dofs(clamped));
  const double dx = options.length / nx;
  const double clamp_length = options.length - 2.0 * dx;  // L_c, between the inner clamp columns

  WrinklingRun run;
  run.model = bending.id;
  run.strain = options.strain;
  run.converged = true;
  run.cm_wavelength = cerda_mahadevan_wavelength(clamp_length, options.thickness, options.poisson_ratio,
                                                 options.strain);
  run.perturbation = options.perturbation * options.thickness;
  Eigen::VectorXd x = objective.layout().with_zero_scalars(as_dof_vector(mesh.V));  // directors (if any) at rest
  const int position_dofs = objective.layout().num_position_dofs();
  // The perturbed solves tighten Newton's energy test (function_tolerance, relative to the stretching energy) to
  // 1e-18: at the default 1e-14 the energy a 1 µm kick releases near threshold is below it, and BW98 at γ = 0.1
  // "converged" at the flat saddle after 4 kicks (measured); with 0 the solves end in a line-search failure at
  // round-off (measured: predicted decrease 4e-29 J at |g| = 2e-9 J/m, a stable minimum). 1e-18·E ≈ 1e-21 J
  // lies between the two.
  SolverOptions perturbed_solver = options.solver;
  perturbed_solver.function_tolerance = std::min(options.solver.function_tolerance, 1e-18);
  const auto solve = [&](bool perturbed, int step) {
    const char* what = perturbed ? "perturbed" : "in-plane";
    const SolverSummary s = solve_static(energy, dofs, x, perturbed ? perturbed_solver : options.solver);
    run.iterations += s.iterations;
    run.seconds += s.seconds;
    if (!s.converged() && run.converged) {
      run.converged = false;
      run.message = detail::concat(what, " solve of step ", step, ": ", to_string(s.status), ": ", s.message);
    }
  };
  const double increment = options.strain * clamp_length / options.steps;
  for (int step = 1; step <= options.steps; ++step) {
    // Clamp increment, and the affine share of it for the free vertices: x += Δ·(X − dx)/L_c, capped at [0, 1].
    for (int v = 0; v < mesh.num_vertices(); ++v) {
      const double share = std::clamp((mesh.V(v, 0) - dx) / clamp_length, 0.0, 1.0);
      x[3 * v] += increment * share;
    }
    solve(false, step);
    if (options.perturbation_shape == WrinklePerturbation::Noise) {
      std::mt19937 random(options.seed + static_cast<unsigned>(step));
      for (int d : dofs.free_dofs())
        if (d < position_dofs && d % 3 == 2)  // uniform in [−a, a), mapped by hand as in make_rectangle
          x[d] += run.perturbation * (2.0 * (static_cast<double>(random()) / 4294967296.0) - 1.0);
      solve(true, step);
      continue;
    }
    // Lowest mode: while the state is a saddle, step along the unstable eigenvector (max |entry| = a, sign such
    // that the largest entry is positive, so the run is deterministic) and solve again.
    StabilityOptions modes;
    modes.num_eigenvalues = 1;
    modes.eigenvectors = true;
    for (int kick = 0; kick < options.max_kicks; ++kick) {
      const StabilityReport report = check_stability(energy, dofs, x, modes);
      if (!report.success || !report.saddle) break;
      Eigen::VectorXd mode = dofs.extend(report.modes.col(0));
      Eigen::Index largest = 0;
      mode.head(position_dofs).cwiseAbs().maxCoeff(&largest);  // scaled by its largest displacement (m)
      x += (run.perturbation / mode[largest]) * mode;
      ++run.kicks;
      solve(true, step);
    }
  }
  run.stability = check_stability(energy, dofs, x);

  Eigen::VectorXd y(ny + 1), w(ny + 1);
  for (int j = 0; j <= ny; ++j) {
    const int v = vertex(nx / 2, j);
    y[j] = x[3 * v + 1];
    w[j] = x[3 * v + 2];
  }
  run.measured = measure_wavelength(y, w, options.significance);
  run.x = std::move(x);
  return run;
}

std::string wrinkling_table(const std::vector<std::string>& bending_ids, const std::vector<double>& strains,
                            const WrinklingOptions& base, bool* ok) {
  if (ok) *ok = true;
  std::ostringstream out;
  out << "| model | γ | λ measured (mm) | λ_CM (mm) | ratio | half-waves (mm) | amplitude (mm) | stable | "
         "iterations | time (s) |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& id : bending_ids)
    for (double strain : strains) {
      char row[320];
      WrinklingOptions options = base;
      options.bending = id;
      options.strain = strain;
      try {
        const WrinklingRun r = run_wrinkling_case(options);
        const bool stable = r.stability.success && !r.stability.saddle;
        if (ok && (!r.converged || !stable)) *ok = false;
        if (!r.converged) {
          std::snprintf(row, sizeof row, "| %s | %.2f | **not converged**: %.150s | | | | | | %d | %.1f |\n",
                        id.c_str(), strain, r.message.c_str(), r.iterations, r.seconds);
        } else if (r.measured.crossings < 2) {
          std::snprintf(row, sizeof row, "| %s | %.2f | no wrinkles (%d crossings) | %.2f | | | %.4f | %s | %d | %.1f |\n",
                        id.c_str(), strain, r.measured.crossings, 1e3 * r.cm_wavelength, 1e3 * r.measured.amplitude,
                        stable ? "yes" : "**no**", r.iterations, r.seconds);
        } else {
          std::snprintf(row, sizeof row,
                        "| %s | %.2f | %.2f (%d crossings) | %.2f | %.3f | %.2f–%.2f | %.3f | %s | %d | %.1f |\n",
                        id.c_str(), strain, 1e3 * r.measured.wavelength, r.measured.crossings, 1e3 * r.cm_wavelength,
                        r.measured.wavelength / r.cm_wavelength, 1e3 * r.measured.min_half_wave,
                        1e3 * r.measured.max_half_wave, 1e3 * r.measured.amplitude, stable ? "yes" : "**no**",
                        r.iterations, r.seconds);
        }
      } catch (const Error& e) {
        if (ok) *ok = false;
        std::snprintf(row, sizeof row, "| %s | %.2f | **error**: %.200s | | | | | | | |\n", id.c_str(), strain,
                      e.what());
      }
      out << row << std::flush;
    }
  return out.str();
}

}  // namespace bendlab
