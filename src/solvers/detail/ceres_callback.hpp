#pragma once
// Ceres iteration callback shared by the Ceres back ends: records each iteration into the FreeDofEvaluator's log
// and stops the solve once the gradient test of SolverOptions is met (Ceres' own tests are relative to other
// quantities, so ours decides, as for the other back ends).
#include <ceres/iteration_callback.h>

#include <bendlab/solvers/detail/free_dof_evaluator.hpp>

namespace bendlab::detail {

class CeresCallback final : public ceres::IterationCallback {
 public:
  /// `trust_region`: a trust-region solve reports no step length; its record says 1 for an accepted step and 0
  /// (with step norm 0) for a rejected one. Line-search solves report Ceres' step size and norm.
  CeresCallback(FreeDofEvaluator& evaluator, double gradient_target, bool trust_region)
      : evaluator_(evaluator), target_(gradient_target), trust_region_(trust_region) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& it) override {
    if (it.iteration > 0) {
      if (trust_region_)
        evaluator_.record(it.iteration, it.cost, it.gradient_norm, it.step_is_successful ? 1.0 : 0.0,
                          it.step_is_successful ? it.step_norm : 0.0);
      else
        evaluator_.record(it.iteration, it.cost, it.gradient_norm, it.step_size, it.step_norm);
    }
    if (evaluator_.stop_requested()) return ceres::SOLVER_ABORT;  // the solver's caller rethrows it
    if (it.gradient_norm <= target_) {
      converged = true;
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    return ceres::SOLVER_CONTINUE;
  }
  bool converged = false;

 private:
  FreeDofEvaluator& evaluator_;
  double target_;
  bool trust_region_;
};

}  // namespace bendlab::detail
