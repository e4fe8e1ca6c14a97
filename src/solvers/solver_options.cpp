#include <bendlab/solvers/solver_options.hpp>

#include <cmath>

#include <bendlab/common/error.hpp>

namespace bendlab {

namespace {
constexpr SolverBackend kBackends[] = {SolverBackend::Newton,    SolverBackend::NloptLbfgs,
                                       SolverBackend::NloptTruncatedNewton, SolverBackend::NloptMma,
                                       SolverBackend::CeresLbfgs, SolverBackend::CeresBfgs,
                                       SolverBackend::CeresNonlinearCg, SolverBackend::CeresLevenbergMarquardt};
constexpr LeastSquaresLinearSolver kLeastSquaresSolvers[] = {LeastSquaresLinearSolver::SparseNormalCholesky,
                                                             LeastSquaresLinearSolver::Cgnr,
                                                             LeastSquaresLinearSolver::DenseQr};

void require(bool ok, const char* field, double value, const char* range) {
  if (!ok) throw ParameterError(detail::concat("SolverOptions::", field, " = ", value, " must be ", range));
}
}  // namespace

std::string to_string(SolverBackend backend) {
  switch (backend) {
    case SolverBackend::Newton: return "newton";
    case SolverBackend::NloptLbfgs: return "nlopt-lbfgs";
    case SolverBackend::NloptTruncatedNewton: return "nlopt-tnewton";
    case SolverBackend::NloptMma: return "nlopt-mma";
    case SolverBackend::CeresLbfgs: return "ceres-lbfgs";
    case SolverBackend::CeresBfgs: return "ceres-bfgs";
    case SolverBackend::CeresNonlinearCg: return "ceres-ncg";
    case SolverBackend::CeresLevenbergMarquardt: return "ceres-lm";
  }
  return "?";
}

namespace {
// The value of `values` whose to_string is `name`; ParameterError listing every valid name otherwise.
template <class Enum, std::size_t N>
Enum from_name(const Enum (&values)[N], const std::string& name, const char* what) {
  std::string valid;
  for (Enum v : values) {
    if (to_string(v) == name) return v;
    valid += (valid.empty() ? "" : ", ") + to_string(v);
  }
  throw ParameterError(detail::concat(what, " '", name, "' unknown; valid: ", valid));
}
}  // namespace

SolverBackend solver_backend_from_string(const std::string& name) {
  return from_name(kBackends, name, "solver back end");
}

std::string to_string(LeastSquaresLinearSolver solver) {
  switch (solver) {
    case LeastSquaresLinearSolver::SparseNormalCholesky: return "sparse-normal-cholesky";
    case LeastSquaresLinearSolver::Cgnr: return "cgnr";
    case LeastSquaresLinearSolver::DenseQr: return "dense-qr";
  }
  return "?";
}

LeastSquaresLinearSolver least_squares_linear_solver_from_string(const std::string& name) {
  return from_name(kLeastSquaresSolvers, name, "least-squares linear solver");
}

std::string to_string(PsdStrategy strategy) {
  switch (strategy) {
    case PsdStrategy::ProjectElements: return "project";
    case PsdStrategy::DiagonalShift: return "shift";
    case PsdStrategy::Hybrid: return "hybrid";
  }
  return "?";
}

PsdStrategy psd_strategy_from_string(const std::string& name) {
  if (name == "project") return PsdStrategy::ProjectElements;
  if (name == "shift") return PsdStrategy::DiagonalShift;
  if (name == "hybrid") return PsdStrategy::Hybrid;
  throw ParameterError(detail::concat("PSD strategy '", name, "' unknown; valid: project, shift, hybrid"));
}

void SolverOptions::validate() const {
  require(max_iterations >= 0, "max_iterations", max_iterations, ">= 0");
  require(gradient_tolerance >= 0.0 && gradient_tolerance < 1.0, "gradient_tolerance", gradient_tolerance,
          "in [0, 1)");
  require(absolute_gradient_tolerance >= 0.0 && std::isfinite(absolute_gradient_tolerance),
          "absolute_gradient_tolerance", absolute_gradient_tolerance, "finite and >= 0");
  require(function_tolerance >= 0.0 && function_tolerance < 1.0, "function_tolerance", function_tolerance,
          "in [0, 1)");
  require(step_tolerance >= 0.0 && step_tolerance < 1.0, "step_tolerance", step_tolerance, "in [0, 1)");
  require(shift_initial > 0.0 && std::isfinite(shift_initial), "shift_initial", shift_initial, "finite and > 0");
  require(shift_increase > 1.0 && std::isfinite(shift_increase), "shift_increase", shift_increase, "> 1");
  require(shift_decrease > 0.0 && shift_decrease <= 1.0, "shift_decrease", shift_decrease, "in (0, 1]");
  require(shift_max >= shift_initial && std::isfinite(shift_max), "shift_max", shift_max,
          ">= shift_initial and finite");
  require(armijo_c1 > 0.0 && armijo_c1 < 0.5, "armijo_c1", armijo_c1, "in (0, 0.5)");
  require(backtrack_factor > 0.0 && backtrack_factor < 1.0, "backtrack_factor", backtrack_factor, "in (0, 1)");
  require(max_line_search_steps >= 1, "max_line_search_steps", max_line_search_steps, ">= 1");
  require(max_step >= 0.0 && std::isfinite(max_step), "max_step", max_step, "finite and >= 0 (0 = off)");
  require(lbfgs_memory >= 1, "lbfgs_memory", lbfgs_memory, ">= 1");
  require(lm_initial_trust_region_radius > 0.0 && std::isfinite(lm_initial_trust_region_radius),
          "lm_initial_trust_region_radius", lm_initial_trust_region_radius, "finite and > 0");
  require(lm_num_threads >= 1, "lm_num_threads", lm_num_threads, ">= 1");
  try {
    linear_solver.validate();
  } catch (const ParameterError& e) {
    throw ParameterError(detail::concat("SolverOptions::linear_solver: ", e.what()));
  }
}

}  // namespace bendlab
