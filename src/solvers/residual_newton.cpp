#include <bendlab/solvers/residual_newton.hpp>

#include <chrono>
#include <cmath>

#include <Eigen/SparseLU>

#include <bendlab/common/error.hpp>

namespace bendlab {

namespace {
using Clock = std::chrono::steady_clock;

// r = ∇E − f at x (full vector); with `jacobian`, also ∂r/∂x = ∇²E − ∂f/∂x. Returns E(x).
double residual(const EnergyFunction& energy, const Eigen::VectorXd& x, Eigen::VectorXd& r,
                Eigen::SparseMatrix<double>* jacobian) {
  Eigen::VectorXd f;
  Eigen::SparseMatrix<double> jf;
  double e;
  if (jacobian) {
    Eigen::SparseMatrix<double> h;  // fresh: ∇²E's pattern differs from that of the difference below
    e = energy.hessian(x, r, h, HessianOptions{});
    energy.force_jacobian(x, f, jf);
    *jacobian = h - jf;
  } else {
    e = energy.gradient(x, r);
    energy.force_jacobian(x, f, jf);  // forces only would do; the Jacobian of one hinge set is cheap
  }
  r -= f;
  return e;
}
}  // namespace

SolverSummary residual_newton_solve(const EnergyFunction& energy, const DofMap& dofs, Eigen::VectorXd& x,
                                    const SolverOptions& o) {
  o.validate();
  BENDLAB_REQUIRE(energy.has_forces(), "residual_newton_solve needs a function with forces (has_forces())");
  BENDLAB_REQUIRE(x.size() == energy.num_dofs() && dofs.num_dofs() == energy.num_dofs(), "x has ", x.size(),
                  " entries, the function ", energy.num_dofs(), ", the DofMap ", dofs.num_dofs());
  const auto t0 = Clock::now();
  SolverSummary s;
  s.backend = "residual-newton (SparseLU)";
  Eigen::VectorXd r;
  Eigen::SparseMatrix<double> a, a_free;
  try {
    s.initial_energy = residual(energy, x, r, &a);
  } catch (const NumericalError& error) {
    s.status = SolverStatus::NumericalError;
    s.message = error.what();
    return s;
  }
  Eigen::VectorXd r_free = dofs.restrict(r);
  s.initial_gradient_norm = r_free.norm();
  // As in Newton: an infinite residual would make the target infinite and "converge" at once.
  if (!std::isfinite(s.initial_energy) || !std::isfinite(s.initial_gradient_norm)) {
    s.status = SolverStatus::NumericalError;
    s.message = detail::concat("at the initial state the energy is ", s.initial_energy, " and |r| = ",
                               s.initial_gradient_norm, " N (a point inside an obstacle, or ", non_finite_causes(),
                               ")");
    return s;
  }
  s.usable = true;
  const double target = std::max(o.gradient_tolerance * s.initial_gradient_norm, o.absolute_gradient_tolerance);
  double merit = 0.5 * r_free.squaredNorm();
  s.final_energy = s.initial_energy;
  s.status = SolverStatus::IterationLimit;
  s.message = "iteration limit";
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
  for (int it = 0; it < o.max_iterations; ++it) {
    if (r_free.norm() <= target) {
      s.status = SolverStatus::Converged;
      s.message = "residual norm below tolerance";
      break;
    }
    // a (= ∇²E − ∂f/∂x) has its own pattern each time (a sparse difference), so it is restricted afresh.
    Eigen::SparseMatrix<double> fresh;
    dofs.restrict_matrix(a, fresh);
    a_free = fresh;
    const auto ts = Clock::now();
    lu.compute(a_free);
    Eigen::VectorXd p;
    if (lu.info() == Eigen::Success) p = lu.solve(-r_free);
    s.linear_solver_seconds += std::chrono::duration<double>(Clock::now() - ts).count();
    if (lu.info() != Eigen::Success || !p.allFinite()) {
      s.status = SolverStatus::LinearSolverFailed;
      s.message = "SparseLU could not factorize the non-symmetric Newton matrix (singular?)";
      break;
    }
    ++s.iterations;
    const double x_scale = std::max(dofs.restrict(x).cwiseAbs().maxCoeff(), 1e-300);
    if (p.cwiseAbs().maxCoeff() <= o.step_tolerance * x_scale) {
      s.status = SolverStatus::Converged;
      s.message = "Newton step below step tolerance";
      break;
    }
    bool accepted = false;
    Eigen::VectorXd trial = x, r_trial;
    // The same step bound as Newton's line search (EnergyFunction::max_step: no trial through an obstacle) and
    // the same refusal of non-finite trial energies: the merit function ½‖r‖² alone is blind to both — a sheet
    // with a force model fell straight through a plane, the barrier's +inf energy behind it being accepted.
    const Eigen::VectorXd full_step = dofs.extend(p);
    const double alpha_max = energy.max_step(x, full_step);
    for (double alpha = std::min(1.0, alpha_max); alpha > 0.0 && alpha >= std::ldexp(1.0, -30); alpha *= 0.5) {
      trial = x + alpha * full_step;
      double e;
      try {
        e = residual(energy, trial, r_trial, nullptr);
        ++s.function_evaluations;
      } catch (const NumericalError&) {
        continue;  // a trial point outside the model's domain: step back
      }
      if (!std::isfinite(e)) continue;  // infeasible (behind an obstacle): step back
      const Eigen::VectorXd rt = dofs.restrict(r_trial);
      const double m = 0.5 * rt.squaredNorm();
      if (std::isfinite(m) && m <= (1.0 - 2e-4 * alpha) * merit) {
        x = trial;
        merit = m;
        s.final_energy = e;
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      s.status = SolverStatus::LineSearchFailed;
      s.message = "no step along the Newton direction decreased the residual norm";
      break;
    }
    try {
      residual(energy, x, r, &a);
      ++s.hessian_evaluations;
    } catch (const NumericalError& error) {
      s.status = SolverStatus::NumericalError;
      s.message = error.what();
      break;
    }
    r_free = dofs.restrict(r);
  }
  if (s.status == SolverStatus::IterationLimit && r_free.norm() <= target) {
    s.status = SolverStatus::Converged;
    s.message = "residual norm below tolerance";
  }
  s.final_gradient_norm = r_free.norm();
  s.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return s;
}

}  // namespace bendlab
