#include <bendlab/solvers/continuation.hpp>

#include <algorithm>
#include <cmath>

#include <Eigen/SparseCholesky>

#include <bendlab/common/error.hpp>
#include <bendlab/solvers/static_solver.hpp>

namespace bendlab {

std::vector<EquilibriumPoint> load_stepping(const EnergyFunction& internal, const Eigen::VectorXd& load,
                                            const DofMap& dofs, Eigen::VectorXd& x, double lambda_end, int steps,
                                            const SolverOptions& options,
                                            const std::function<void(const EquilibriumPoint&)>& per_step) {
  if (steps < 1) throw ParameterError(detail::concat("load_stepping: steps = ", steps, " must be >= 1"));
  LoadScaledFunction f(internal, load, 0.0);
  std::vector<EquilibriumPoint> path;
  Eigen::VectorXd x_previous = x;
  for (int k = 1; k <= steps; ++k) {
    f.set_load_factor(lambda_end * k / steps);
    // Secant predictor 2x_k − x_{k−1} (equal increments): on a smooth path it starts Newton near the next
    // equilibrium; where it does not help (a jump), the solve from x_k is the fallback.
    const Eigen::VectorXd x_k = x;
    x = 2.0 * x_k - x_previous;
    SolverSummary s = solve_static(f, dofs, x, options);
    int iterations = s.iterations;
    double seconds = s.seconds, linear_solver_seconds = s.linear_solver_seconds;
    if (!s.converged()) {
      x = x_k;
      s = solve_static(f, dofs, x, options);
      iterations += s.iterations, seconds += s.seconds, linear_solver_seconds += s.linear_solver_seconds;
    }
    x_previous = x_k;
    EquilibriumPoint p{f.load_factor(), x, iterations, s.converged(), s.status, seconds, linear_solver_seconds};
    path.push_back(p);
    if (per_step) per_step(path.back());
    if (!s.usable) break;
  }
  return path;
}

void ArcLengthOptions::validate() const {
  auto fail = [](const char* field, double v, const char* range) {
    throw ParameterError(detail::concat("ArcLengthOptions::", field, " = ", v, " must be ", range));
  };
  if (!(arc_length > 0.0 && std::isfinite(arc_length))) fail("arc_length", arc_length, "finite and > 0");
  if (!std::isfinite(psi)) fail("psi", psi, "finite (< 0 = automatic)");
  if (max_steps < 1) fail("max_steps", max_steps, ">= 1");
  if (max_corrections < 1) fail("max_corrections", max_corrections, ">= 1");
  if (!(tolerance > 0.0 && tolerance < 1.0)) fail("tolerance", tolerance, "in (0, 1)");
  if (desired_corrections < 1) fail("desired_corrections", desired_corrections, ">= 1");
  if (!(max_arc_length >= 0.0)) fail("max_arc_length", max_arc_length, ">= 0");
  if (max_cutbacks < 0) fail("max_cutbacks", max_cutbacks, ">= 0");
  if (!(step_tolerance >= 0.0 && step_tolerance < 1.0)) fail("step_tolerance", step_tolerance, "in [0, 1)");
}

namespace {
// r = g_f(x) − λ f_f and K_ff at x.
struct Residual {
  Residual(const EnergyFunction& energy, const DofMap& map, Eigen::VectorXd load_free)
      : e(energy), dofs(map), ff(std::move(load_free)) {}
  const EnergyFunction& e;
  const DofMap& dofs;
  Eigen::VectorXd ff;  // free part of the load
  Eigen::VectorXd g;
  Eigen::SparseMatrix<double> h, kff;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> ldlt;
  bool analysed = false;

  // Returns false when the state cannot be evaluated or K cannot be factorized.
  bool evaluate(const Eigen::VectorXd& x, double lambda, Eigen::VectorXd& r) {
    try {
      e.hessian(x, g, h, HessianOptions{false});
    } catch (const NumericalError&) {
      return false;
    }
    r = dofs.restrict(g) - lambda * ff;
    dofs.restrict_matrix(h, kff);
    if (!analysed) ldlt.analyzePattern(kff), analysed = true;
    ldlt.factorize(kff);
    return ldlt.info() == Eigen::Success && r.allFinite();
  }
};
}  // namespace

std::vector<EquilibriumPoint> arc_length_continuation(const EnergyFunction& internal, const Eigen::VectorXd& load,
                                                      const DofMap& dofs, const Eigen::VectorXd& x0, double lambda0,
                                                      const ArcLengthOptions& o) {
  o.validate();
  BENDLAB_REQUIRE(load.size() == internal.num_dofs() && x0.size() == internal.num_dofs(), "sizes differ");
  Residual res(internal, dofs, dofs.restrict(load));
  std::vector<EquilibriumPoint> path;
  path.push_back({lambda0, x0, 0, true, SolverStatus::Converged});
  Eigen::VectorXd x = x0, r;
  double lambda = lambda0;
  if (!res.evaluate(x, lambda, r)) return path;
  Eigen::VectorXd t = res.ldlt.solve(res.ff);
  const double psi = o.psi < 0.0 ? t.norm() : o.psi;
  const double psi2 = psi * psi;
  const double force_scale = std::max(res.ff.norm(), 1e-300);
  double dl = o.arc_length;
  const double dl_max = o.max_arc_length > 0.0 ? o.max_arc_length : 10.0 * o.arc_length;
  Eigen::VectorXd du_prev = t;  // direction memory: first step goes towards increasing λ
  double dlambda_prev = 1.0;
  // The load-factor scale of the residual test: the first step's Δλ (so that the test near λ = 0 is relative
  // to the load of one step rather than to round-off).
  double lambda_scale = 0.0;

  for (int step = 0; step < o.max_steps; ++step) {
    bool converged = false;
    int iterations = 0;
    Eigen::VectorXd du, x_new;
    double dlambda = 0.0;
    for (int cut = 0; cut <= o.max_cutbacks && !converged; ++cut, dl *= 0.5) {
      // Predictor along the tangent at the last converged point.
      if (!res.evaluate(x, lambda, r)) return path;
      t = res.ldlt.solve(res.ff);
      dlambda = dl / std::sqrt(t.squaredNorm() + psi2);
      if (lambda_scale == 0.0) lambda_scale = dlambda;
      if (du_prev.dot(t) + psi2 * dlambda_prev < 0.0) dlambda = -dlambda;
      du = dlambda * t;
      for (iterations = 1; iterations <= o.max_corrections; ++iterations) {
        x_new = x + dofs.extend(du);
        if (!res.evaluate(x_new, lambda + dlambda, r)) break;
        if (r.norm() <= o.tolerance * force_scale * std::max(std::abs(lambda + dlambda), lambda_scale)) {
          converged = true;
          break;
        }
        const Eigen::VectorXd dr = res.ldlt.solve(-r);
        // The residual's own round-off floor (≈ ε‖K‖‖x‖, from a stiff membrane) can lie above the relative
        // target for small loads: a correction at round-off of the positions also ends the corrector.
        if (iterations > 1 && dr.cwiseAbs().maxCoeff() <= o.step_tolerance * dofs.restrict(x_new).cwiseAbs().maxCoeff()) {
          converged = true;
          break;
        }
        const Eigen::VectorXd dt = res.ldlt.solve(res.ff);
        // (du + dr + δλ dt)² + ψ²(Δλ + δλ)² = Δl²
        const Eigen::VectorXd base = du + dr;
        const double a = dt.squaredNorm() + psi2;
        const double b = 2.0 * (dt.dot(base) + psi2 * dlambda);
        const double c = base.squaredNorm() + psi2 * dlambda * dlambda - dl * dl;
        const double disc = b * b - 4.0 * a * c;
        if (disc < 0.0) break;  // no intersection with the sphere: cut the arc length
        const double sq = std::sqrt(disc);
        const double roots[2] = {(-b + sq) / (2.0 * a), (-b - sq) / (2.0 * a)};
        // The root whose new increment points most along the old one (no turning back on the path).
        double best = roots[0], best_cos = -1e300;
        for (double dlam : roots) {
          const Eigen::VectorXd cand = base + dlam * dt;
          const double cosine = cand.dot(du) + psi2 * (dlambda + dlam) * dlambda;
          if (cosine > best_cos) best_cos = cosine, best = dlam;
        }
        du = base + best * dt;
        dlambda += best;
      }
    }
    if (!converged) break;
    x = x_new;
    lambda += dlambda;
    du_prev = du;
    dlambda_prev = dlambda;
    path.push_back({lambda, x, iterations, true, SolverStatus::Converged});
    dl *= 2.0;  // undo the last (unneeded) halving of the cut-back loop
    dl = std::min(dl_max, dl * std::clamp(static_cast<double>(o.desired_corrections) / iterations, 0.5, 2.0));
    if (lambda >= o.lambda_max || lambda < o.lambda_min) break;
  }
  return path;
}

}  // namespace bendlab
