#include <bendlab/study/timed_energy.hpp>

#include <chrono>

namespace bendlab {

namespace {
using Clock = std::chrono::steady_clock;
// Runs f and adds its wall time to `total`, also when it throws (an infeasible trial's NumericalError).
template <class F>
double timed(double& total, F&& f) {
  const Clock::time_point start = Clock::now();
  struct Add {
    double& total;
    Clock::time_point start;
    ~Add() { total += std::chrono::duration<double>(Clock::now() - start).count(); }
  } add{total, start};
  return f();
}
}  // namespace

double TimedEnergyFunction::value(const Eigen::VectorXd& x) const {
  return timed(value_seconds_, [&] { return base_.value(x); });
}

double TimedEnergyFunction::gradient(const Eigen::VectorXd& x, Eigen::VectorXd& g) const {
  return timed(gradient_seconds_, [&] { return base_.gradient(x, g); });
}

double TimedEnergyFunction::hessian(const Eigen::VectorXd& x, Eigen::VectorXd& g, Eigen::SparseMatrix<double>& h,
                                    const HessianOptions& options) const {
  return timed(hessian_seconds_, [&] { return base_.hessian(x, g, h, options); });
}

void IterationTally::add(const IterationRecord& record) {
  if (record.iteration > 0) ++iterations;
  linear_solve_seconds += record.linear_solve_seconds;
}

}  // namespace bendlab
