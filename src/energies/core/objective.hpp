#pragma once
/// \file
/// An Objective is a sum of terms over one DOF vector x laid out by a DofLayout (dof_layout.hpp): the 3·#V vertex
/// coordinates (x0, y0, z0, x1, …) in metres, then the scalar unknowns (edge directors) if any terms use them:
/// E(x) = Σ_terms Σ_elements E_e(x). It evaluates the total energy (J), its gradient (J/m) and its sparse Hessian
/// (J/m²), whose pattern is built once and whose values are written in place.
/// It may also hold force terms (force_term.hpp: models defined by forces, with no energy). They take no part in
/// value/gradient/hessian; forces() and force_jacobian() evaluate them, static solvers refuse an objective that
/// has them and time integrators add them to the Newton residual (docs/solvers.md).

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <bendlab/energies/core/dof_layout.hpp>
#include <bendlab/energies/core/force_term.hpp>
#include <bendlab/energies/core/hessian_pattern.hpp>
#include <bendlab/energies/core/term.hpp>

namespace bendlab {

class Objective {
 public:
  /// Over `num_vertices` vertices and no scalar unknowns.
  explicit Objective(int num_vertices);
  /// Over the unknowns of `layout`.
  explicit Objective(const DofLayout& layout);

  /// Adds a term (taking ownership) and returns it. Invalidates the Hessian pattern (rebuilt on next use). Throws
  /// PreconditionError when a node of the term is outside the layout, or the term uses scalars and was built for
  /// another layout.
  TermBase& add_term(std::unique_ptr<TermBase> term);

  int num_vertices() const { return layout_.num_vertices; }
  int num_dofs() const { return layout_.num_dofs(); }
  const DofLayout& layout() const { return layout_; }
  const std::vector<std::unique_ptr<TermBase>>& terms() const { return terms_; }

  /// E(x) in J. x must have num_dofs() finite entries: every evaluation throws PreconditionError for a wrong size
  /// and NumericalError, naming the vertex (or scalar unknown), for a NaN/Inf entry.
  double value(const Eigen::VectorXd& x) const;
  /// Energy of each term at x, in the order the terms were added.
  std::vector<double> term_values(const Eigen::VectorXd& x) const;
  /// Σ_terms Σ_elements |E_e(x)| in J: the scale of the round-off in E(x), which sums these.
  double energy_magnitude(const Eigen::VectorXd& x) const;
  /// E(x); writes ∇E(x) (J/m) to g (resized).
  double gradient(const Eigen::VectorXd& x, Eigen::VectorXd& g) const;
  /// E(x); writes ∇E(x) to g and ∇²E(x) (J/m², symmetric, both triangles stored) to h. When h does not already
  /// have the objective's pattern it is given it; afterwards only its values are overwritten, so keep h between
  /// calls to avoid reallocation.
  double hessian(const Eigen::VectorXd& x, Eigen::VectorXd& g, Eigen::SparseMatrix<double>& h,
                 const HessianOptions& options = {}) const;

  /// Adds a force term (taking ownership) and returns it; throws PreconditionError for a vertex out of range.
  ForceTermBase& add_force_term(std::unique_ptr<ForceTermBase> term);
  const std::vector<std::unique_ptr<ForceTermBase>>& force_terms() const { return force_terms_; }
  /// True when the objective has force terms: then it is not conservative and has no energy to minimise.
  bool has_forces() const { return !force_terms_.empty(); }
  /// Writes the force-term forces f(x) (N per DOF, num_dofs(); zero without force terms) to f (resized).
  void forces(const Eigen::VectorXd& x, Eigen::VectorXd& f) const;
  /// Writes f(x) to f and its Jacobian ∂f/∂x (N/m, num_dofs() square, non-symmetric) to jacobian.
  void force_jacobian(const Eigen::VectorXd& x, Eigen::VectorXd& f, Eigen::SparseMatrix<double>& jacobian) const;

  /// The Hessian's sparsity pattern, built on first use after the last add_term (not thread-safe).
  const HessianPattern& pattern() const;

 private:
  void check_size(const Eigen::VectorXd& x) const;

  DofLayout layout_;
  std::vector<std::unique_ptr<TermBase>> terms_;
  std::vector<std::unique_ptr<ForceTermBase>> force_terms_;
  mutable std::unique_ptr<HessianPattern> pattern_;
};

}  // namespace bendlab
