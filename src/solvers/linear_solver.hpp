#pragma once
/// \file
/// Sparse symmetric linear solvers for Newton steps H_ff p = −g_f. One interface over SuiteSparse CHOLMOD
/// (simplicial and supernodal LLᵀ, through Eigen's CholmodSupport), Eigen's SimplicialLDLT and Eigen's conjugate
/// gradients with a diagonal (Jacobi) preconditioner. The symbolic analysis (fill-reducing ordering, elimination
/// tree) is done once per sparsity pattern and reused: Newton's Hessians keep their pattern, so each iteration
/// only refactorizes numerically.

#include <memory>
#include <string>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace bendlab {

enum class LinearSolverType {
  CholmodSimplicialLLT,  ///< "cholmod-simplicial": CHOLMOD up-looking simplicial LLᵀ
  CholmodSupernodalLLT,  ///< "cholmod-supernodal": CHOLMOD supernodal LLᵀ (dense BLAS kernels on supernodes)
  SimplicialLDLT,        ///< "eigen-ldlt": Eigen's simplicial LDLᵀ (no pivoting), AMD ordering
  ConjugateGradient,     ///< "cg": Eigen CG, diagonal preconditioner; cannot detect an indefinite matrix itself
};

/// "cholmod-simplicial", "cholmod-supernodal", "eigen-ldlt", "cg".
std::string to_string(LinearSolverType type);
/// The inverse of to_string; throws ParameterError listing the valid names.
LinearSolverType linear_solver_from_string(const std::string& name);

struct LinearSolverOptions {
  /// Which solver. Default CholmodSupernodalLLT: the fastest factorization measured on cloth Hessians here
  /// (stvk + GH+03 sheets, 3×3 blocks: 0.46 s vs 0.78 s simplicial at 30 k DOFs, 8.3 s vs 47.7 s at 272 k;
  /// docs/solvers.md, "Linear solver choice").
  LinearSolverType type = LinearSolverType::CholmodSupernodalLLT;
  /// CG only: stop when ‖A p − b‖ ≤ cg_tolerance·‖b‖. Default 1e-10 (an inexact Newton step with a 1e-10
  /// residual keeps quadratic convergence down to gradients 1e-10 times the current one).
  double cg_tolerance = 1e-10;
  /// CG only: iteration limit; 0 means the matrix size n.
  int cg_max_iterations = 0;
  /// Throws ParameterError naming the field outside its range.
  void validate() const;
};

class LinearSolver {
 public:
  explicit LinearSolver(const LinearSolverOptions& options = {});
  ~LinearSolver();
  LinearSolver(LinearSolver&&) noexcept;
  LinearSolver& operator=(LinearSolver&&) noexcept;

  /// Numeric factorization of the symmetric matrix a (both triangles stored; the lower one is read). The
  /// symbolic analysis is redone only when a's pattern differs from the last one. Returns false when a is not
  /// positive definite: the Cholesky factorization failed, or an LDLᵀ pivot is ≤ 0. (CG: always true; it only
  /// builds the preconditioner — check the step for descent.)
  bool factorize(const Eigen::SparseMatrix<double>& a);
  /// Solves a x = b with the last factorization. Returns false when the solve failed (CG: not converged to
  /// cg_tolerance within the iteration limit, or a non-finite result).
  bool solve(const Eigen::VectorXd& b, Eigen::VectorXd& x);
  /// CG iterations of the last solve (0 for direct solvers).
  int last_iterations() const;
  /// Number of symbolic analyses done so far (a check that the analysis is reused).
  int num_analyses() const;
  LinearSolverType type() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bendlab
