#pragma once
/// \file
/// Time integration of M ẍ = −∇E(x) − C ẋ on the free DOFs (fixed DOFs keep their prescribed positions and zero
/// velocity), with lumped masses M and Rayleigh damping C = α M + β K_n.
///
/// Implicit schemes as incremental-potential minimisation, solved by the same Newton as statics:
///   x_{n+1} = argmin_x  E(x) + (c_m/2)(x − x̃)ᵀM(x − x̃) + (c_d/2)(x − x̂)ᵀC(x − x̂)
/// whose stationarity condition is the scheme's update:
///  - backward Euler: x̃ = x_n + h v_n, x̂ = x_n, c_m = 1/h², c_d = 1/h, v_{n+1} = (x_{n+1} − x_n)/h;
///  - BDF2: x̂ = (4x_n − x_{n−1})/3, x̃ = x̂ + (2h/9)(4v_n − v_{n−1}), c_m = 9/(4h²), c_d = 3/(2h),
///    v_{n+1} = (3x_{n+1} − 4x_n + x_{n−1})/(2h); the first step is backward Euler.
/// Rayleigh damping: K_n is the element-projected (PSD) Hessian at the step's start x_n, held fixed during the
/// step, so the damping term is a convex quadratic and dissipative (the force −C v is exactly −∇ of the added
/// potential).
/// The explicit baseline is symplectic Euler: v_{n+1} = v_n + h M⁻¹(−∇E(x_n) − C v_n), x_{n+1} = x_n + h v_{n+1};
/// stable only for h below ≈ 2/ω_max (ω_max the highest frequency: the membrane's, ∝ edge length / wave speed).

#include <string>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <bendlab/mesh/triangle_mesh.hpp>
#include <bendlab/solvers/dof_map.hpp>
#include <bendlab/solvers/energy_function.hpp>
#include <bendlab/solvers/solver_options.hpp>

namespace bendlab {

enum class IntegratorScheme {
  BackwardEuler,    ///< "backward-euler": first order, unconditionally stable, numerically dissipative
  BDF2,             ///< "bdf2": second order, A-stable, far less numerical damping
  SymplecticEuler,  ///< "symplectic-euler": explicit, conditionally stable (the stability baseline)
};
std::string to_string(IntegratorScheme scheme);
IntegratorScheme integrator_scheme_from_string(const std::string& name);

struct TimeIntegratorOptions {
  /// Default BackwardEuler.
  IntegratorScheme scheme = IntegratorScheme::BackwardEuler;
  /// h in s, > 0. Default 0.01.
  double time_step = 0.01;
  /// Rayleigh α in 1/s (mass-proportional damping, C ∋ α M), ≥ 0. Default 0.
  double rayleigh_mass = 0.0;
  /// Rayleigh β in s (stiffness-proportional damping, C ∋ β K_n), ≥ 0. Default 0.
  double rayleigh_stiffness = 0.0;
  /// Options of the Newton solve of each implicit step (backend is ignored: always Newton). Default: the
  /// SolverOptions defaults.
  SolverOptions newton;
  void validate() const;
};

/// Lumped masses per DOF (3·#V, kg): vertex mass m_i = ρ_A Σ_{f ∋ i} Ā_f / 3, repeated for x, y, z.
/// ρ_A in kg/m² (> 0), rest areas from `rest`.
Eigen::VectorXd lumped_masses(const TriangleMesh& rest, double areal_density);

class TimeIntegrator {
 public:
  /// `energy` E(x) (internal + external potentials), `dofs` which DOFs move, `mass` per DOF (kg, > 0 on free
  /// DOFs; 0 allowed on the implicit schemes for massless unknowns — edge directors, which are then quasi-static
  /// unknowns of every step's incremental potential), x0 (m) and v0 (m/s) the initial state (energy.num_dofs()
  /// entries each). The energy and the DofMap must outlive this.
  TimeIntegrator(const EnergyFunction& energy, const DofMap& dofs, Eigen::VectorXd mass, Eigen::VectorXd x0,
                 Eigen::VectorXd v0, const TimeIntegratorOptions& options = {});

  /// Advances one time step. Implicit schemes return the Newton summary of the step (on a failed solve the state
  /// still advances to its last good iterate, and the summary says so); the explicit scheme returns a summary
  /// with status Converged, or NumericalError when the state has become non-finite (it then does not advance).
  SolverSummary step();

  const Eigen::VectorXd& positions() const { return x_; }
  const Eigen::VectorXd& velocities() const { return v_; }
  double time() const { return time_; }
  int num_steps() const { return steps_; }
  /// ½ vᵀ M v, J.
  double kinetic_energy() const;
  /// E(x), J.
  double potential_energy() const { return energy_.value(x_); }

 private:
  SolverSummary implicit_step(bool bdf2);
  SolverSummary explicit_step();
  // Accepts (x_new, v_new) as the state one step of length h later, keeping the previous one for BDF2.
  void advance(const Eigen::VectorXd& x_new, const Eigen::VectorXd& v_new, double h);

  const EnergyFunction& energy_;
  const DofMap& dofs_;
  Eigen::VectorXd mass_, x_, v_, x_prev_, v_prev_;
  TimeIntegratorOptions options_;
  double time_ = 0.0;
  int steps_ = 0;
};

}  // namespace bendlab
