#pragma once
/// \file
/// Options of the static solvers, in one struct in the manner of ceres::Solver::Options: the back end is one
/// field; fields that only one back end reads say so. Every field states its default and the formula it controls.
/// Notation: x the full DOF vector, f the free DOFs (dof_map.hpp), g_f = ∇E restricted to them, x0 the start.

#include <functional>
#include <iosfwd>
#include <string>

#include <bendlab/solvers/linear_solver.hpp>
#include <bendlab/solvers/solver_summary.hpp>

namespace bendlab {

enum class SolverBackend {
  Newton,                ///< "newton": ours (sparse Hessian, line search, PSD handling) — newton.hpp
  NloptLbfgs,            ///< "nlopt-lbfgs": NLopt LD_LBFGS (Luksan's limited-memory BFGS)
  NloptTruncatedNewton,  ///< "nlopt-tnewton": NLopt LD_TNEWTON_PRECOND_RESTART (Hessian-free, by gradients)
  NloptMma,              ///< "nlopt-mma": NLopt LD_MMA (Svanberg's method of moving asymptotes)
  CeresLbfgs,            ///< "ceres-lbfgs": ceres::GradientProblemSolver, LBFGS directions, Wolfe line search
  CeresBfgs,             ///< "ceres-bfgs": same with dense BFGS (O(n²) memory: small problems only)
  CeresNonlinearCg,      ///< "ceres-ncg": same with nonlinear conjugate gradients (Fletcher–Reeves)
  /// "ceres-lm": ceres::Solver, trust-region Levenberg–Marquardt on the residuals of a sum-of-squares problem
  /// (every term ½|r|²; refused otherwise) — ceres_lm_backend.hpp
  CeresLevenbergMarquardt,
};

/// The names listed above.
std::string to_string(SolverBackend backend);
/// The inverse of to_string; throws ParameterError listing every valid name.
SolverBackend solver_backend_from_string(const std::string& name);

/// How Newton makes its step a descent direction when ∇²E is indefinite (non-convex energies: buckling,
/// compression, bending from flat).
enum class PsdStrategy {
  /// "project": assemble the Hessian with every element's Hessian projected to PSD (HessianOptions::project_psd,
  /// in the element's reduced variables). The sum is PSD but can be singular (a rigid rotation about a line of
  /// pins, an unloaded flat sheet), so a failed factorization still falls back to the diagonal shift below.
  ProjectElements,
  /// "shift": the exact Hessian plus τI, Levenberg style: τ = μ·s with s = mean |diag H_ff|; μ starts at 0 (or at
  /// the last successful μ times shift_decrease), and grows by shift_increase until the factorization succeeds
  /// (positive definite) and the step is a descent direction.
  DiagonalShift,
  /// "hybrid": the exact Hessian whenever its factorization succeeds unshifted (positive definite) and gives a
  /// descent direction — Newton's quadratic convergence near a minimum, where element projection alone converges
  /// only linearly (it discards the negative curvature of stretched-and-bent elements that the sum does not
  /// have) — and "project" otherwise, for that iteration. After a failed exact attempt the next one is tried
  /// after 1, 2, 4, … projected iterations (doubling per failure, reset by a success), so that far from a
  /// minimum at most O(log n) assemblies are wasted.
  Hybrid,
};

std::string to_string(PsdStrategy strategy);  ///< "project", "shift"
PsdStrategy psd_strategy_from_string(const std::string& name);

/// The linear solver of each Levenberg–Marquardt step (J_ffᵀJ_ff + D)δ = −J_ffᵀr (Ceres' LinearSolverType).
enum class LeastSquaresLinearSolver {
  SparseNormalCholesky,  ///< "sparse-normal-cholesky": SuiteSparse (CHOLMOD) Cholesky of the normal equations
  Cgnr,                  ///< "cgnr": conjugate gradients on the normal equations, Jacobi preconditioner
  DenseQr,               ///< "dense-qr": dense QR of J (small problems only: O(n²) memory)
};

std::string to_string(LeastSquaresLinearSolver solver);  ///< the names above
LeastSquaresLinearSolver least_squares_linear_solver_from_string(const std::string& name);

struct SolverOptions {
  // ---- all back ends -------------------------------------------------------------------------------------
  /// Which solver. Default Newton.
  SolverBackend backend = SolverBackend::Newton;
  /// Iteration limit (Newton steps; for NLopt the limit is on evaluations: 20·max_iterations). Default 500.
  int max_iterations = 500;
  /// Converged when ‖g_f(x)‖₂ ≤ max(gradient_tolerance·‖g_f(x0)‖₂, absolute_gradient_tolerance). Default 1e-8
  /// (relative: the criterion then does not depend on the load's units or size).
  double gradient_tolerance = 1e-8;
  /// Absolute floor of the gradient test, J/m. Default 0 (purely relative). Set it when x0 may already be an
  /// equilibrium (warm starts, continuation), where a relative test would demand round-off.
  double absolute_gradient_tolerance = 0.0;
  /// Converged when the energy decrease is below round-off: Newton stops when its predicted decrease
  /// −½ g_fᵀp ≤ function_tolerance·max(|E(x0)|, ‖g_f(x0)‖·max|x0_i|) — scales of the start, so that an energy
  /// unbounded below (a sheet nothing holds, falling) cannot pass by growing; the gradient back ends pass it as their relative
  /// function tolerance (|ΔE| ≤ function_tolerance·|E|). Default 1e-14 (≈ 50 ε: below this, energy differences
  /// are noise).
  double function_tolerance = 1e-14;
  /// Newton only: converged when the (unshifted) Newton step satisfies max|p_i| ≤ step_tolerance·max|x0_i| over
  /// the free DOFs (x0 the start) — the positions are then fixed to round-off, even when the gradient's own round-off floor
  /// (≈ ε·‖H‖·‖x‖, from stiff membranes) lies above gradient_tolerance·‖g_f(x0)‖. Default 1e-13.
  double step_tolerance = 1e-13;
  /// Each iteration's record is written as one line (IterationRecord::line) to *log when not null.
  std::ostream* log = nullptr;
  /// Called with each iteration's record when set.
  std::function<void(const IterationRecord&)> callback;

  // ---- Newton only ---------------------------------------------------------------------------------------
  /// Default Hybrid: element projection where the energy is non-convex (robust from flat and buckled states),
  /// the exact Hessian once it is positive definite — measured on the Cusick drape as it was until 2026-12-18
  /// (docs/solvers.md): 132 iterations instead of 259 at 1261 vertices, the same equilibrium to the last digit
  /// of the drape coefficient, and a quadratic instead of a linear tail.
  PsdStrategy psd = PsdStrategy::Hybrid;
  /// First nonzero μ of the shift τ = μ·mean|diag H_ff| when the factorization fails. Default 1e-8.
  double shift_initial = 1e-8;
  /// μ ← shift_increase·μ after each failed factorization (or non-descent step). Default 10.
  double shift_increase = 10.0;
  /// After a successful iteration the next starts from μ·shift_decrease (and from 0 once that is below
  /// shift_initial). Default 0.1.
  double shift_decrease = 0.1;
  /// Largest μ tried before giving up with LinearSolverFailed. Default 1e8 (the step is then a gradient step
  /// scaled by 1/(1e8·s)).
  double shift_max = 1e8;
  /// Linear solver for H_ff p = −g_f (linear_solver.hpp). Default CHOLMOD supernodal LLᵀ (measured).
  LinearSolverOptions linear_solver;
  /// Armijo sufficient decrease: accept α when E(x + αp) ≤ E(x) + armijo_c1·α·g_fᵀp. Default 1e-4.
  double armijo_c1 = 1e-4;
  /// Backtracking: α ← backtrack_factor·α after each rejected trial (a rejected trial is one with
  /// insufficient decrease, +inf or NaN energy). Default 0.5.
  double backtrack_factor = 0.5;
  /// Trials per line search before LineSearchFailed. Default 40 (α down to 0.5⁴⁰ ≈ 1e-12).
  int max_line_search_steps = 40;
  /// When > 0, a step p with max|p_i| > max_step is scaled to max|p_i| = max_step (m) before the line search: a
  /// trust bound for nearly singular Hessians (a sheet hanging from two pins). Default 0 (off).
  double max_step = 0.0;

  // ---- gradient back ends (NLopt, Ceres) -------------------------------------------------------------------
  /// Corrections kept by L-BFGS (NLopt vector storage, Ceres max_lbfgs_rank). Default 10.
  int lbfgs_memory = 10;

  // ---- ceres-lm only (Ceres' trust-region Levenberg–Marquardt; its other options keep Ceres' defaults) ----
  /// Linear solver of the LM step. Default SparseNormalCholesky (SuiteSparse, as Debian's Ceres 2.1 is built).
  LeastSquaresLinearSolver lm_linear_solver = LeastSquaresLinearSolver::SparseNormalCholesky;
  /// Initial trust-region radius Δ0 (Ceres: the LM damping starts at μ = 1/Δ0 on the Jacobi-scaled problem).
  /// Default 1e4 (Ceres' default).
  double lm_initial_trust_region_radius = 1e4;
  /// Threads Ceres evaluates residual blocks and the normal equations with. Default 1: Ceres' multi-threaded
  /// cost summation is not guaranteed to be reduced in a fixed order, and bendlab's results must not depend on
  /// the thread count (the element kernels themselves are thread-safe: raise it for speed).
  int lm_num_threads = 1;

  /// Throws ParameterError naming the first field outside its valid range, and the range.
  void validate() const;
};

}  // namespace bendlab
