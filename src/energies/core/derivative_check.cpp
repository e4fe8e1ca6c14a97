#include <bendlab/energies/core/derivative_check.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <random>

#include <bendlab/common/error.hpp>

namespace bendlab {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// From the positions block of x only (3·num_vertices entries; dof_layout.hpp).
double automatic_length_scale(const Eigen::VectorXd& x, int num_vertices) {
  const int n = num_vertices;
  if (n == 0) return 1.0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) centroid += x.segment<3>(3 * i);
  centroid /= n;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += (x.segment<3>(3 * i) - centroid).squaredNorm();
  const double spread = std::sqrt(sum / n);
  return spread > 0.0 ? 2.45 * spread / std::sqrt(static_cast<double>(n)) : 1.0;
}

// Least-squares slope of log r against log h over the used points, and the span of the used steps.
void fit(TaylorSeries& s, const DerivativeCheckOptions& o, double min_decades) {
  std::vector<double> lx, ly;
  double hmax = 0.0, hmin = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < s.h.size(); ++k)
    if (s.used[k]) {
      lx.push_back(std::log10(s.h[k]));
      ly.push_back(std::log10(s.remainder[k]));
      hmax = std::max(hmax, s.h[k]);
      hmin = std::min(hmin, s.h[k]);
    }
  s.exact = lx.empty();
  if (lx.size() >= 2) {
    const double mx = std::accumulate(lx.begin(), lx.end(), 0.0) / lx.size();
    const double my = std::accumulate(ly.begin(), ly.end(), 0.0) / ly.size();
    double sxy = 0.0, sxx = 0.0;
    for (std::size_t i = 0; i < lx.size(); ++i) {
      sxy += (lx[i] - mx) * (ly[i] - my);
      sxx += (lx[i] - mx) * (lx[i] - mx);
    }
    s.slope = sxy / sxx;
    s.decades = std::log10(hmax / hmin);
  } else {
    s.slope = std::numeric_limits<double>::quiet_NaN();
    s.decades = 0.0;
  }
  s.passed = s.exact || (s.slope >= s.expected_order - o.slope_tolerance && s.decades >= min_decades);
}

// The force Taylor test and central differences (fields has_forces … force_central_difference_error).
void check_forces(const Objective& objective, const Eigen::VectorXd& x, const Eigen::VectorXd& d,
                  const std::vector<int>& coords, double step, const DerivativeCheckOptions& options,
                  DerivativeCheckReport& report) {
  Eigen::VectorXd f, fh;
  Eigen::SparseMatrix<double> jacobian;
  objective.force_jacobian(x, f, jacobian);
  const Eigen::VectorXd jd = jacobian * d;
  report.has_forces = true;
  report.force_norm = f.norm();
  TaylorSeries& s = report.force_jacobian;
  s.name = "force-jacobian";
  s.expected_order = 2.0;
  for (int k = 0; k < options.num_steps; ++k) {
    const double h = options.h_max * std::pow(10.0, -0.25 * k);
    objective.forces(x + h * d, fh);
    const double r = (fh - f - h * jd).norm();
    const double floor = options.floor_factor * kEps * std::max({f.norm(), fh.norm(), 1e-300});
    const bool still_above = s.used.empty() || s.used.back();
    s.h.push_back(h);
    s.remainder.push_back(r);
    s.used.push_back(still_above && std::isfinite(r) && r > floor);
  }
  fit(s, options, options.min_decades);
  const double scale = std::max({f.cwiseAbs().maxCoeff(), jd.cwiseAbs().maxCoeff(), 1e-300});
  double worst = 0.0;
  Eigen::VectorXd xp = x, fp, fm;
  for (int i : coords) {
    xp[i] = x[i] + step;
    objective.forces(xp, fp);
    xp[i] = x[i] - step;
    objective.forces(xp, fm);
    xp[i] = x[i];
    worst = std::max(worst, ((fp - fm) / (2.0 * step) - Eigen::VectorXd(jacobian.col(i))).cwiseAbs().maxCoeff() /
                                scale);
  }
  report.force_central_difference_error = worst;
}

}  // namespace

DerivativeCheckReport check_derivatives(const Objective& objective, const Eigen::VectorXd& x,
                                        const DerivativeCheckOptions& options) {
  if (!(options.h_max > 0.0) || options.num_steps < 2 || !(options.floor_factor > 0.0) ||
      !(options.central_difference_step > 0.0))
    throw ParameterError("DerivativeCheckOptions: h_max, floor_factor and central_difference_step must be > 0 "
                         "and num_steps >= 2");
  const int n = objective.num_dofs();
  DerivativeCheckReport report;
  const int position_dofs = objective.layout().num_position_dofs();
  report.length_scale =
      options.length_scale > 0.0 ? options.length_scale : automatic_length_scale(x, objective.num_vertices());
  const double L = report.length_scale;
  // The scale of each DOF's perturbation: L for a position, scalar_scale for a scalar unknown (its own unit).
  const auto scale_of = [&](int i) { return i < position_dofs ? L : options.scalar_scale; };

  std::mt19937 rng(options.seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::VectorXd d(n);
  for (int i = 0; i < n; ++i) d[i] = scale_of(i) * uniform(rng);

  Eigen::VectorXd g, g_step;
  Eigen::SparseMatrix<double> hess;
  const double e0 = objective.hessian(x, g, hess);
  report.energy = e0;
  report.gradient_norm = g.norm();
  const double gd = g.dot(d);
  const Eigen::VectorXd hd = hess * d;
  const double dhd = d.dot(hd);
  const double magnitude0 = objective.energy_magnitude(x);

  report.gradient.name = "gradient";
  report.gradient.expected_order = 2.0;
  report.hessian.name = "hessian";
  report.hessian.expected_order = 3.0;
  report.hessian_gradient.name = "hessian-via-gradient";
  report.hessian_gradient.expected_order = 2.0;
  for (int k = 0; k < options.num_steps; ++k) {
    const double h = options.h_max * std::pow(10.0, -0.25 * k);
    const Eigen::VectorXd xh = x + h * d;
    const double eh = objective.gradient(xh, g_step);
    const double floor =
        options.floor_factor * kEps * std::max({magnitude0, objective.energy_magnitude(xh), 1e-300});
    const double r1 = std::abs(eh - e0 - h * gd);
    const double r2 = std::abs(eh - e0 - h * gd - 0.5 * h * h * dhd);
    // The gradient's round-off floor: ε times the size of the gradient entries summed into it.
    const double gfloor = options.floor_factor * kEps * std::max({g.norm(), g_step.norm(), 1e-300});
    const double rg = (g_step - g - h * hd).norm();
    for (auto [series, r, fl] : {std::tuple{&report.gradient, r1, floor}, std::tuple{&report.hessian, r2, floor},
                                 std::tuple{&report.hessian_gradient, rg, gfloor}}) {
      // Only the run of steps from h_max down to the first one at the floor is fitted: below it the remainder
      // is round-off noise, which may poke above the floor again.
      const bool still_above = series->used.empty() || series->used.back();
      series->h.push_back(h);
      series->remainder.push_back(r);
      series->used.push_back(still_above && std::isfinite(r) && r > fl);
    }
  }
  fit(report.gradient, options, options.min_decades);
  fit(report.hessian, options, options.min_decades_third_order);
  fit(report.hessian_gradient, options, options.min_decades);

  // Central differences on individual coordinates.
  std::vector<int> coords(n);
  std::iota(coords.begin(), coords.end(), 0);
  if (n > options.max_central_difference_coordinates) {
    std::shuffle(coords.begin(), coords.end(), rng);
    coords.resize(options.max_central_difference_coordinates);
  }
  const double step = options.central_difference_step * L;
  const double gscale = std::max({g.cwiseAbs().maxCoeff(), hd.cwiseAbs().maxCoeff(), 1e-300});
  double worst = 0.0;
  Eigen::VectorXd xp = x;
  for (int i : coords) {
    const double h = options.central_difference_step * scale_of(i);
    xp[i] = x[i] + h;
    const double ep = objective.value(xp);
    xp[i] = x[i] - h;
    const double em = objective.value(xp);
    xp[i] = x[i];
    worst = std::max(worst, std::abs((ep - em) / (2.0 * h) - g[i]) / gscale);
  }
  report.central_difference_error = worst;
  report.central_difference_coordinates = static_cast<int>(coords.size());
  report.central_difference_passed = std::isfinite(worst) && worst <= options.central_difference_tolerance;

  report.passed = report.gradient.passed && report.hessian.passed && report.hessian_gradient.passed &&
                  report.central_difference_passed && std::isfinite(e0);
  if (objective.has_forces()) {
    check_forces(objective, x, d, coords, step, options, report);
    report.passed = report.passed && report.force_jacobian.passed &&
                    std::isfinite(report.force_central_difference_error) &&
                    report.force_central_difference_error <= options.central_difference_tolerance;
  }
  return report;
}

std::string DerivativeCheckReport::log() const {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "energy %.6e J, |grad| %.6e J/m, length scale %.3e m\n", energy,
                gradient_norm, length_scale);
  out += line;
  out += "        h   r1 gradient   r2 hessian   rg hess(grad)\n";
  for (std::size_t k = 0; k < gradient.h.size(); ++k) {
    std::snprintf(line, sizeof line, "%9.2e  %11.4e%c  %11.4e%c  %11.4e%c\n", gradient.h[k],
                  gradient.remainder[k], gradient.used[k] ? ' ' : '*', hessian.remainder[k],
                  hessian.used[k] ? ' ' : '*', hessian_gradient.remainder[k], hessian_gradient.used[k] ? ' ' : '*');
    out += line;
  }
  out += "  (* = not fitted: at or below the first step whose remainder reached the round-off floor)\n";
  for (const TaylorSeries* s : {&gradient, &hessian, &hessian_gradient}) {
    if (s->exact)
      std::snprintf(line, sizeof line, "%-22s exact to round-off (expected order %.0f)  %s\n", s->name.c_str(),
                    s->expected_order, s->passed ? "PASS" : "FAIL");
    else
      std::snprintf(line, sizeof line, "%-22s slope %.3f over %.2f decades (expected %.0f)  %s\n",
                    s->name.c_str(), s->slope, s->decades, s->expected_order, s->passed ? "PASS" : "FAIL");
    out += line;
  }
  std::snprintf(line, sizeof line, "central differences    max rel. error %.3e over %d coordinates  %s\n",
                central_difference_error, central_difference_coordinates,
                central_difference_passed ? "PASS" : "FAIL");
  out += line;
  if (has_forces) {
    std::snprintf(line, sizeof line, "forces: |f| %.6e N\n        h   rf force-jacobian\n", force_norm);
    out += line;
    for (std::size_t k = 0; k < force_jacobian.h.size(); ++k) {
      std::snprintf(line, sizeof line, "%9.2e  %11.4e%c\n", force_jacobian.h[k], force_jacobian.remainder[k],
                    force_jacobian.used[k] ? ' ' : '*');
      out += line;
    }
    if (force_jacobian.exact)
      std::snprintf(line, sizeof line, "force-jacobian         exact to round-off  %s\n",
                    force_jacobian.passed ? "PASS" : "FAIL");
    else
      std::snprintf(line, sizeof line, "force-jacobian         slope %.3f over %.2f decades (expected 2)  %s\n",
                    force_jacobian.slope, force_jacobian.decades, force_jacobian.passed ? "PASS" : "FAIL");
    out += line;
    std::snprintf(line, sizeof line, "force central diff.    max rel. error %.3e\n", force_central_difference_error);
    out += line;
  }
  out += passed ? "derivative check PASSED\n" : "derivative check FAILED\n";
  return out;
}

}  // namespace bendlab
