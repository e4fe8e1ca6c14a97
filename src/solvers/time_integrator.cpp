#include <bendlab/mesh/curvature.hpp>
#include <bendlab/solvers/time_integrator.hpp>

#include <chrono>
#include <cmath>

#include <bendlab/common/error.hpp>
#include <bendlab/solvers/newton.hpp>
#include <bendlab/solvers/residual_newton.hpp>

namespace bendlab {

std::string to_string(IntegratorScheme scheme) {
  switch (scheme) {
    case IntegratorScheme::BackwardEuler: return "backward-euler";
    case IntegratorScheme::BDF2: return "bdf2";
    case IntegratorScheme::SymplecticEuler: return "symplectic-euler";
  }
  return "?";
}

IntegratorScheme integrator_scheme_from_string(const std::string& name) {
  for (IntegratorScheme s : {IntegratorScheme::BackwardEuler, IntegratorScheme::BDF2, IntegratorScheme::SymplecticEuler})
    if (to_string(s) == name) return s;
  throw ParameterError(
      detail::concat("integrator '", name, "' unknown; valid: backward-euler, bdf2, symplectic-euler"));
}

void TimeIntegratorOptions::validate() const {
  if (!(time_step > 0.0 && std::isfinite(time_step)))
    throw ParameterError(detail::concat("TimeIntegratorOptions::time_step = ", time_step, " must be finite and > 0 (s)"));
  if (!(rayleigh_mass >= 0.0 && std::isfinite(rayleigh_mass)))
    throw ParameterError(detail::concat("TimeIntegratorOptions::rayleigh_mass = ", rayleigh_mass, " must be >= 0 (1/s)"));
  if (!(rayleigh_stiffness >= 0.0 && std::isfinite(rayleigh_stiffness)))
    throw ParameterError(
        detail::concat("TimeIntegratorOptions::rayleigh_stiffness = ", rayleigh_stiffness, " must be >= 0 (s)"));
  newton.validate();
}

Eigen::VectorXd lumped_masses(const TriangleMesh& rest, double areal_density) {
  if (!(areal_density > 0.0 && std::isfinite(areal_density)))
    throw ParameterError(detail::concat("lumped_masses: areal_density = ", areal_density, " must be > 0 (kg/m^2)"));
  const Eigen::VectorXd vertex_mass = areal_density * barycentric_areas(rest);
  Eigen::VectorXd m(3 * rest.num_vertices());
  for (int v = 0; v < rest.num_vertices(); ++v) m.segment<3>(3 * v).setConstant(vertex_mass[v]);
  return m;
}

namespace {
// E(x) + (c_m/2)(x − x̃)ᵀM(x − x̃) + (c_d/2)(x − x̂)ᵀC(x − x̂), C = αM + βK (K fixed, same pattern as ∇²E).
class IncrementalPotential final : public EnergyFunction {
 public:
  IncrementalPotential(const EnergyFunction& e, const Eigen::VectorXd& mass, const Eigen::VectorXd& x_tilde,
                       double c_m, const Eigen::VectorXd& x_hat, double c_d, double alpha, double beta,
                       const Eigen::SparseMatrix<double>* k)
      : e_(e), mass_(mass), x_tilde_(x_tilde), x_hat_(x_hat), c_m_(c_m), c_d_(c_d), alpha_(alpha), beta_(beta),
        k_(k) {}
  int num_dofs() const override { return e_.num_dofs(); }
  // Inertia and damping are quadratic (no feasibility limit): the obstacles' step bound is E's.
  double max_step(const Eigen::VectorXd& x, const Eigen::VectorXd& p) const override { return e_.max_step(x, p); }
  // Force models' forces pass through unchanged: inertia and damping are conservative here.
  bool has_forces() const override { return e_.has_forces(); }
  void force_jacobian(const Eigen::VectorXd& x, Eigen::VectorXd& f, Eigen::SparseMatrix<double>& j) const override {
    e_.force_jacobian(x, f, j);
  }
  double value(const Eigen::VectorXd& x) const override {
    const double e = e_.value(x);
    return e + extra(x);
  }
  double gradient(const Eigen::VectorXd& x, Eigen::VectorXd& g) const override {
    const double e = e_.gradient(x, g);
    add_gradient(x, g);
    return e + extra(x);
  }
  double hessian(const Eigen::VectorXd& x, Eigen::VectorXd& g, Eigen::SparseMatrix<double>& h,
                 const HessianOptions& options) const override {
    const double e = e_.hessian(x, g, h, options);
    add_gradient(x, g);
    if (diagonal_.size() != static_cast<std::size_t>(h.cols())) diagonal_ = diagonal_slots(h);
    for (int i = 0; i < h.cols(); ++i) h.valuePtr()[diagonal_[i]] += (c_m_ + c_d_ * alpha_) * mass_[i];
    if (beta_ > 0.0) {
      BENDLAB_REQUIRE(k_->nonZeros() == h.nonZeros(), "damping matrix pattern differs from the Hessian's");
      const double w = c_d_ * beta_;
      for (Eigen::Index k = 0; k < h.nonZeros(); ++k) h.valuePtr()[k] += w * k_->valuePtr()[k];
    }
    return e + extra(x);
  }

 private:
  double extra(const Eigen::VectorXd& x) const {
    const Eigen::VectorXd d = x - x_tilde_;
    const Eigen::VectorXd dd = x - x_hat_;
    double r = 0.5 * c_m_ * d.dot(mass_.cwiseProduct(d)) + 0.5 * c_d_ * alpha_ * dd.dot(mass_.cwiseProduct(dd));
    if (beta_ > 0.0) r += 0.5 * c_d_ * beta_ * dd.dot(*k_ * dd);
    return r;
  }
  void add_gradient(const Eigen::VectorXd& x, Eigen::VectorXd& g) const {
    const Eigen::VectorXd dd = x - x_hat_;
    g += c_m_ * mass_.cwiseProduct(x - x_tilde_) + c_d_ * alpha_ * mass_.cwiseProduct(dd);
    if (beta_ > 0.0) g += c_d_ * beta_ * (*k_ * dd);
  }

  const EnergyFunction& e_;
  const Eigen::VectorXd& mass_;
  Eigen::VectorXd x_tilde_, x_hat_;
  double c_m_, c_d_, alpha_, beta_;
  const Eigen::SparseMatrix<double>* k_;
  mutable std::vector<int> diagonal_;
};
}  // namespace

TimeIntegrator::TimeIntegrator(const EnergyFunction& energy, const DofMap& dofs, Eigen::VectorXd mass,
                               Eigen::VectorXd x0, Eigen::VectorXd v0, const TimeIntegratorOptions& options)
    : energy_(energy), dofs_(dofs), mass_(std::move(mass)), x_(std::move(x0)), v_(std::move(v0)), options_(options) {
  options_.validate();
  const int n = energy.num_dofs();
  BENDLAB_REQUIRE(dofs.num_dofs() == n && mass_.size() == n && x_.size() == n && v_.size() == n,
                  "sizes: energy ", n, ", DofMap ", dofs.num_dofs(), ", mass ", mass_.size(), ", x0 ", x_.size(),
                  ", v0 ", v_.size());
  // A free DOF of mass 0 (an edge director, dof_layout.hpp) is a quasi-static unknown of each step's incremental
  // potential: the implicit schemes minimise over it with no inertia term; the explicit scheme cannot (it divides
  // by the mass).
  const bool implicit = options_.scheme != IntegratorScheme::SymplecticEuler;
  for (int d : dofs.free_dofs())
    if (!(mass_[d] > 0.0) && !(implicit && mass_[d] == 0.0))
      throw ParameterError(detail::concat("TimeIntegrator: mass of free DOF ", d, " is ", mass_[d], ", must be > 0",
                                          implicit ? " (or 0 for a massless unknown such as an edge director)"
                                                   : "; massless unknowns (edge directors) need an implicit scheme "
                                                     "(backward-euler, bdf2)"));
  for (int d : dofs.fixed_dofs()) v_[d] = 0.0;
}

double TimeIntegrator::kinetic_energy() const { return 0.5 * v_.dot(mass_.cwiseProduct(v_)); }

SolverSummary TimeIntegrator::step() {
  switch (options_.scheme) {
    case IntegratorScheme::BackwardEuler: return implicit_step(false);
    case IntegratorScheme::BDF2: return implicit_step(steps_ > 0);
    case IntegratorScheme::SymplecticEuler: return explicit_step();
  }
  return implicit_step(false);
}

SolverSummary TimeIntegrator::implicit_step(bool bdf2) {
  const double h = options_.time_step;
  Eigen::VectorXd x_hat, x_tilde;
  double c_m, c_d;
  if (bdf2) {
    x_hat = (4.0 * x_ - x_prev_) / 3.0;
    x_tilde = x_hat + (2.0 * h / 9.0) * (4.0 * v_ - v_prev_);
    c_m = 9.0 / (4.0 * h * h);
    c_d = 3.0 / (2.0 * h);
  } else {
    x_hat = x_;
    x_tilde = x_ + h * v_;
    c_m = 1.0 / (h * h);
    c_d = 1.0 / h;
  }
  for (int d : dofs_.fixed_dofs()) x_tilde[d] = x_hat[d] = x_[d];
  Eigen::SparseMatrix<double> k;
  if (options_.rayleigh_stiffness > 0.0) {
    Eigen::VectorXd g;
    energy_.hessian(x_, g, k, HessianOptions{true});
  }
  const IncrementalPotential potential(energy_, mass_, x_tilde, c_m, x_hat, c_d, options_.rayleigh_mass,
                                       options_.rayleigh_stiffness, &k);
  // Start from the inertial prediction x̃ (exact for a free fall), the fixed DOFs at their prescribed values —
  // but no further along x_n → x̃ than the obstacles allow: x̃ itself may lie behind one (a fast fall onto a
  // table), and Newton, which never steps through an obstacle, would then start on the wrong side of it.
  Eigen::VectorXd x = x_;
  dofs_.scatter(dofs_.restrict(x_tilde), x);
  const double alpha = potential.max_step(x_, x - x_);
  if (alpha < 1.0) x = x_ + alpha * (x - x_);
  // With force models the step's condition ∇Φ(x) = f(x) is not the stationarity of any potential: Newton on
  // the residual with a non-symmetric solver (residual_newton.hpp) instead of energy minimisation.
  const auto solve = [&](Eigen::VectorXd& start) {
    return potential.has_forces() ? residual_newton_solve(potential, dofs_, start, options_.newton)
                                  : newton_solve(potential, dofs_, start, options_.newton);
  };
  SolverSummary summary = solve(x);
  if (!summary.usable) {
    // x̃ itself could not be evaluated: retry from the current state, which could.
    x = x_;
    summary = solve(x);
    if (!summary.usable) return summary;
  }
  Eigen::VectorXd v_new = bdf2 ? Eigen::VectorXd((3.0 * x - 4.0 * x_ + x_prev_) / (2.0 * h))
                               : Eigen::VectorXd((x - x_) / h);
  for (int d : dofs_.fixed_dofs()) v_new[d] = 0.0;
  advance(x, v_new, h);
  return summary;
}

void TimeIntegrator::advance(const Eigen::VectorXd& x_new, const Eigen::VectorXd& v_new, double h) {
  x_prev_ = x_;
  v_prev_ = v_;
  x_ = x_new;
  v_ = v_new;
  time_ += h;
  ++steps_;
}

SolverSummary TimeIntegrator::explicit_step() {
  const auto t0 = std::chrono::steady_clock::now();
  const double h = options_.time_step;
  SolverSummary s;
  s.backend = "symplectic-euler";
  Eigen::VectorXd g;
  double e;
  // The explicit scheme's usual way to fail is a time step above its stability limit: the state grows until an
  // element's energy is NaN, which the energy core reports as bad positions. Say the likelier cause too.
  const std::string limit_hint = detail::concat(
      " (step ", steps_ + 1, ", t = ", time_, " s; symplectic Euler is stable only for dt below about 2/omega_max: "
      "dt = ", h, " s may be above the stability limit: use a smaller dt or an implicit scheme)");
  try {
    e = energy_.gradient(x_, g);
  } catch (const NumericalError& error) {
    s.status = SolverStatus::NumericalError;
    s.message = error.what() + limit_hint;
    return s;
  }
  if (!std::isfinite(e) || !std::isfinite(dofs_.restrict(g).norm())) {
    s.status = SolverStatus::NumericalError;
    s.message = detail::concat("the energy is ", e, " and |g| = ", dofs_.restrict(g).norm(), limit_hint, "; ",
                               non_finite_causes());
    return s;
  }
  Eigen::VectorXd force = -g - options_.rayleigh_mass * mass_.cwiseProduct(v_);
  if (energy_.has_forces()) {
    Eigen::VectorXd f;
    Eigen::SparseMatrix<double> j;
    energy_.force_jacobian(x_, f, j);
    force += f;
  }
  if (options_.rayleigh_stiffness > 0.0) {
    Eigen::SparseMatrix<double> k;
    energy_.hessian(x_, g, k, HessianOptions{true});
    force -= options_.rayleigh_stiffness * (k * v_);
  }
  Eigen::VectorXd v_new = v_, x_new = x_;
  for (int d : dofs_.free_dofs()) {
    v_new[d] += h * force[d] / mass_[d];
    x_new[d] += h * v_new[d];
  }
  s.function_evaluations = s.gradient_evaluations = 1;
  s.initial_energy = s.final_energy = e;
  s.final_gradient_norm = s.initial_gradient_norm = dofs_.restrict(g).norm();
  if (!x_new.allFinite() || !v_new.allFinite()) {
    s.status = SolverStatus::NumericalError;
    s.message = "explicit step produced a non-finite state" + limit_hint;
    return s;
  }
  s.status = SolverStatus::Converged;
  s.usable = true;
  s.message = "explicit step";
  advance(x_new, v_new, h);
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

}  // namespace bendlab
