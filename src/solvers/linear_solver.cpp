#include <bendlab/solvers/linear_solver.hpp>

#include <algorithm>
#include <vector>

#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>

#include <bendlab/common/error.hpp>

namespace bendlab {

std::string to_string(LinearSolverType type) {
  switch (type) {
    case LinearSolverType::CholmodSimplicialLLT: return "cholmod-simplicial";
    case LinearSolverType::CholmodSupernodalLLT: return "cholmod-supernodal";
    case LinearSolverType::SimplicialLDLT: return "eigen-ldlt";
    case LinearSolverType::ConjugateGradient: return "cg";
  }
  return "?";
}

LinearSolverType linear_solver_from_string(const std::string& name) {
  for (LinearSolverType t : {LinearSolverType::CholmodSimplicialLLT, LinearSolverType::CholmodSupernodalLLT,
                             LinearSolverType::SimplicialLDLT, LinearSolverType::ConjugateGradient})
    if (to_string(t) == name) return t;
  throw ParameterError(detail::concat("linear solver '", name,
                                      "' unknown; valid: cholmod-simplicial, cholmod-supernodal, eigen-ldlt, cg"));
}

void LinearSolverOptions::validate() const {
  if (!(cg_tolerance > 0.0 && cg_tolerance < 1.0))
    throw ParameterError(detail::concat("LinearSolverOptions::cg_tolerance = ", cg_tolerance, " must be in (0, 1)"));
  if (cg_max_iterations < 0)
    throw ParameterError(
        detail::concat("LinearSolverOptions::cg_max_iterations = ", cg_max_iterations, " must be >= 0"));
}

using SpMat = Eigen::SparseMatrix<double>;

struct LinearSolver::Impl {
  LinearSolverOptions options;
  Eigen::CholmodSimplicialLLT<SpMat, Eigen::Lower> cholmod_simplicial;
  Eigen::CholmodSupernodalLLT<SpMat, Eigen::Lower> cholmod_supernodal;
  Eigen::SimplicialLDLT<SpMat, Eigen::Lower> ldlt;
  Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper, Eigen::DiagonalPreconditioner<double>> cg;
  std::vector<int> outer, inner;  // pattern of the last analysis
  int analyses = 0;
  int iterations = 0;
  bool factorized = false;

  bool pattern_changed(const SpMat& a) const {
    return static_cast<Eigen::Index>(inner.size()) != a.nonZeros() ||
           static_cast<Eigen::Index>(outer.size()) != a.cols() + 1 ||
           !std::equal(outer.begin(), outer.end(), a.outerIndexPtr()) ||
           !std::equal(inner.begin(), inner.end(), a.innerIndexPtr());
  }
};

LinearSolver::LinearSolver(const LinearSolverOptions& options) : impl_(std::make_unique<Impl>()) {
  options.validate();
  impl_->options = options;
  // CHOLMOD prints "not positive definite" warnings through its common struct; a failed factorization is an
  // expected event for Newton (it then shifts the matrix), so keep it quiet.
  impl_->cholmod_simplicial.cholmod().print = 0;
  impl_->cholmod_supernodal.cholmod().print = 0;
}
LinearSolver::~LinearSolver() = default;
LinearSolver::LinearSolver(LinearSolver&&) noexcept = default;
LinearSolver& LinearSolver::operator=(LinearSolver&&) noexcept = default;

LinearSolverType LinearSolver::type() const { return impl_->options.type; }
int LinearSolver::last_iterations() const { return impl_->iterations; }
int LinearSolver::num_analyses() const { return impl_->analyses; }

bool LinearSolver::factorize(const SpMat& a) {
  BENDLAB_REQUIRE(a.rows() == a.cols() && a.isCompressed(), "matrix must be square and compressed");
  Impl& s = *impl_;
  s.factorized = false;
  if (!Eigen::Map<const Eigen::VectorXd>(a.valuePtr(), a.nonZeros()).allFinite()) return false;
  const bool analyse = s.pattern_changed(a);
  if (analyse) {
    s.outer.assign(a.outerIndexPtr(), a.outerIndexPtr() + a.cols() + 1);
    s.inner.assign(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros());
    ++s.analyses;
  }
  switch (s.options.type) {
    case LinearSolverType::CholmodSimplicialLLT:
      if (analyse) s.cholmod_simplicial.analyzePattern(a);
      s.cholmod_simplicial.factorize(a);
      s.factorized = s.cholmod_simplicial.info() == Eigen::Success;
      break;
    case LinearSolverType::CholmodSupernodalLLT:
      if (analyse) s.cholmod_supernodal.analyzePattern(a);
      s.cholmod_supernodal.factorize(a);
      s.factorized = s.cholmod_supernodal.info() == Eigen::Success;
      break;
    case LinearSolverType::SimplicialLDLT:
      if (analyse) s.ldlt.analyzePattern(a);
      s.ldlt.factorize(a);
      s.factorized = s.ldlt.info() == Eigen::Success && s.ldlt.vectorD().size() == a.rows() &&
                     (a.rows() == 0 || s.ldlt.vectorD().minCoeff() > 0.0);
      break;
    case LinearSolverType::ConjugateGradient:
      // The diagonal preconditioner has no symbolic phase; compute() only inverts the diagonal.
      s.cg.setTolerance(s.options.cg_tolerance);
      s.cg.setMaxIterations(s.options.cg_max_iterations > 0 ? s.options.cg_max_iterations
                                                            : static_cast<int>(a.rows()));
      s.cg.compute(a);
      s.factorized = s.cg.info() == Eigen::Success;
      break;
  }
  return s.factorized;
}

bool LinearSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  Impl& s = *impl_;
  BENDLAB_REQUIRE(s.factorized, "solve() needs a successful factorize()");
  s.iterations = 0;
  bool ok = true;
  switch (s.options.type) {
    case LinearSolverType::CholmodSimplicialLLT:
      x = s.cholmod_simplicial.solve(b);
      ok = s.cholmod_simplicial.info() == Eigen::Success;
      break;
    case LinearSolverType::CholmodSupernodalLLT:
      x = s.cholmod_supernodal.solve(b);
      ok = s.cholmod_supernodal.info() == Eigen::Success;
      break;
    case LinearSolverType::SimplicialLDLT:
      x = s.ldlt.solve(b);
      ok = s.ldlt.info() == Eigen::Success;
      break;
    case LinearSolverType::ConjugateGradient:
      x = s.cg.solve(b);
      s.iterations = static_cast<int>(s.cg.iterations());
      ok = s.cg.info() == Eigen::Success;
      break;
  }
  return ok && x.allFinite();
}

}  // namespace bendlab
