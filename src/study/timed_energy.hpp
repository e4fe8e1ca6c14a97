#pragma once
/// \file
/// Where a solve's wall time goes: an EnergyFunction that forwards to another and adds up the wall time of its
/// evaluations (energy, gradient, Hessian assembly), and a solver callback that adds up the linear-solve time
/// and the iterations from the solver's per-iteration records.

#include <bendlab/solvers/energy_function.hpp>
#include <bendlab/solvers/solver_summary.hpp>

namespace bendlab {

/// A view of `base` that times every evaluation. Not thread-safe (solvers evaluate from one thread).
class TimedEnergyFunction final : public EnergyFunction {
 public:
  explicit TimedEnergyFunction(const EnergyFunction& base) : base_(base) {}
  int num_dofs() const override { return base_.num_dofs(); }
  double value(const Eigen::VectorXd& x) const override;
  double gradient(const Eigen::VectorXd& x, Eigen::VectorXd& g) const override;
  double hessian(const Eigen::VectorXd& x, Eigen::VectorXd& g, Eigen::SparseMatrix<double>& h,
                 const HessianOptions& options) const override;
  double max_step(const Eigen::VectorXd& x, const Eigen::VectorXd& p) const override { return base_.max_step(x, p); }

  /// Wall time of all value, gradient and Hessian calls so far, s.
  double evaluation_seconds() const { return value_seconds_ + gradient_seconds_ + hessian_seconds_; }
  /// Of which Hessian assembly (with its gradient), s.
  double hessian_seconds() const { return hessian_seconds_; }

 private:
  const EnergyFunction& base_;
  mutable double value_seconds_ = 0.0, gradient_seconds_ = 0.0, hessian_seconds_ = 0.0;
};

/// Sums over the records a solver reports (SolverOptions::callback): iterations (records with iteration > 0)
/// and linear-solve seconds.
struct IterationTally {
  int iterations = 0;
  double linear_solve_seconds = 0.0;
  void add(const IterationRecord& record);
};

}  // namespace bendlab
