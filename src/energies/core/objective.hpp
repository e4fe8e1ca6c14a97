#pragma once
/// \file
/// An Objective is a sum of terms over one DOF vector x = (x0, y0, z0, x1, …) of 3·#V coordinates in metres:
/// E(x) = Σ_terms Σ_elements E_e(x). It evaluates the total energy (J), its gradient (J/m) and its sparse Hessian
/// (J/m²), whose pattern is built once and whose values are written in place.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <bendlab/energies/core/hessian_pattern.hpp>
#include <bendlab/energies/core/term.hpp>

namespace bendlab {

class Objective {
 public:
  explicit Objective(int num_vertices);

  /// Adds a term (taking ownership) and returns it. Invalidates the Hessian pattern (rebuilt on next use).
  TermBase& add_term(std::unique_ptr<TermBase> term);

  int num_vertices() const { return num_vertices_; }
  int num_dofs() const { return 3 * num_vertices_; }
  const std::vector<std::unique_ptr<TermBase>>& terms() const { return terms_; }

  /// E(x) in J. x must have num_dofs() finite entries: every evaluation throws PreconditionError for a wrong size
  /// and NumericalError, naming the vertex, for a NaN/Inf coordinate.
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

  /// The Hessian's sparsity pattern, built on first use after the last add_term (not thread-safe).
  const HessianPattern& pattern() const;

 private:
  void check_size(const Eigen::VectorXd& x) const;

  int num_vertices_;
  std::vector<std::unique_ptr<TermBase>> terms_;
  mutable std::unique_ptr<HessianPattern> pattern_;
};

}  // namespace bendlab
