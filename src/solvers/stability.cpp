#include <bendlab/solvers/stability.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <Spectra/MatOp/SparseSymShiftSolve.h>
#include <Spectra/SymEigsShiftSolver.h>

#include <bendlab/common/error.hpp>
#include <bendlab/solvers/linear_solver.hpp>

namespace bendlab {

namespace {

// Spectra's shift-invert operator y = (A − σI)⁻¹x by a CHOLMOD Cholesky factor. About σ below λ_min — the case
// of every stable equilibrium — A − σI is positive definite, and the supernodal Cholesky factor and its solves
// cost a fraction of the SparseLU that Spectra's own SparseSymShiftSolve uses. `factorized()` is false when
// A − σI is not positive definite (an eigenvalue below σ).
class CholeskyShiftSolve {
 public:
  using Scalar = double;
  explicit CholeskyShiftSolve(const Eigen::SparseMatrix<double>& a) : a_(a) {}
  Eigen::Index rows() const { return a_.rows(); }
  Eigen::Index cols() const { return a_.cols(); }
  void set_shift(double sigma) {
    Eigen::SparseMatrix<double> identity(a_.rows(), a_.cols());
    identity.setIdentity();
    factorized_ = solver_.factorize(Eigen::SparseMatrix<double>(a_ - sigma * identity));
  }
  bool factorized() const { return factorized_; }
  void perform_op(const double* x_in, double* y_out) const {
    const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(x_in, a_.rows());
    Eigen::VectorXd y;
    if (!solver_.solve(x, y)) y.setConstant(a_.rows(), std::numeric_limits<double>::quiet_NaN());
    Eigen::Map<Eigen::VectorXd>(y_out, a_.rows()) = y;
  }

 private:
  const Eigen::SparseMatrix<double>& a_;
  mutable LinearSolver solver_;  // a solve uses workspace; it does not change the factor
  bool factorized_ = false;
};

// The k eigenpairs of `op`'s matrix nearest σ into `report`, ascending; false when Lanczos did not converge in
// `restarts` restarts.
template <class Op>
bool eigenpairs_nearest(Op& op, int k, int n, double sigma, int restarts, bool vectors, StabilityReport& report) {
  Spectra::SymEigsShiftSolver<Op> eigs(op, k, std::min(n, std::max(2 * k + 1, 20)), sigma);
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestMagn, restarts, 1e-10);
  if (eigs.info() != Spectra::CompInfo::Successful) return false;
  const Eigen::VectorXd values = eigs.eigenvalues();
  std::vector<int> order(values.size());
  for (int i = 0; i < static_cast<int>(order.size()); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&values](int a, int b) { return values[a] < values[b]; });
  for (int i : order) report.eigenvalues.push_back(values[i]);
  if (vectors) {
    const Eigen::MatrixXd v = eigs.eigenvectors();
    report.modes.resize(n, static_cast<Eigen::Index>(order.size()));
    for (std::size_t i = 0; i < order.size(); ++i) report.modes.col(i) = v.col(order[i]);
  }
  return true;
}

}  // namespace

void StabilityOptions::validate() const {
  auto fail = [](const char* field, double v, const char* range) {
    throw ParameterError(detail::concat("StabilityOptions::", field, " = ", v, " must be ", range));
  };
  if (num_eigenvalues < 1) fail("num_eigenvalues", num_eigenvalues, ">= 1");
  if (dense_limit < 0) fail("dense_limit", dense_limit, ">= 0");
  if (!(shift >= 0.0 && std::isfinite(shift))) fail("shift", shift, "finite and >= 0");
  if (!(saddle_tolerance >= 0.0 && std::isfinite(saddle_tolerance)))
    fail("saddle_tolerance", saddle_tolerance, "finite and >= 0");
}

StabilityReport check_stability(const EnergyFunction& energy, const DofMap& dofs, const Eigen::VectorXd& x,
                                const StabilityOptions& o) {
  o.validate();
  StabilityReport report;
  Eigen::VectorXd g;
  Eigen::SparseMatrix<double> h, hf;
  energy.hessian(x, g, h, HessianOptions{false});
  dofs.restrict_matrix(h, hf);
  const int n = static_cast<int>(hf.rows());
  if (n == 0) {
    report.success = true;
    report.message = "no free DOFs";
    return report;
  }
  report.diagonal_scale = hf.diagonal().cwiseAbs().mean();
  const double s = report.diagonal_scale > 0.0 ? report.diagonal_scale : 1.0;
  const int k = std::min(o.num_eigenvalues, n);
  if (n <= o.dense_limit || k >= n - 1) {
    report.method = "dense";
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(
        Eigen::MatrixXd(hf), o.eigenvectors ? Eigen::ComputeEigenvectors : Eigen::EigenvaluesOnly);
    if (eig.info() != Eigen::Success) {
      report.message = "dense eigen-decomposition failed";
      return report;
    }
    for (int i = 0; i < k; ++i) report.eigenvalues.push_back(eig.eigenvalues()[i]);
    if (o.eigenvectors) report.modes = eig.eigenvectors().leftCols(k);
    report.success = true;
    report.saddle = report.eigenvalues.front() < -o.saddle_tolerance * s;
  } else {
    // The decision by Cholesky factorizations: H + τ s I is positive definite exactly when λ_min > −τ s
    // (τ = saddle_tolerance), i.e. when the state is no saddle. The factor of H − σI (σ = −shift·s) that
    // shift-invert Lanczos uses decides it too when it exists and σ ≥ −τ s (λ_min > σ): at a minimum, the common
    // case, one factorization serves both. The eigenvalues come from that factor at a minimum, from the LU
    // operator at a saddle.
    report.method = "spectra-shift-invert";
    report.success = true;
    const double sigma = -o.shift * s;
    CholeskyShiftSolve cholesky(hf);
    cholesky.set_shift(sigma);
    if (cholesky.factorized() && o.shift <= o.saddle_tolerance) {
      report.saddle = false;
    } else {
      CholeskyShiftSolve inertia(hf);
      inertia.set_shift(-o.saddle_tolerance * s);
      report.saddle = !inertia.factorized();
    }
    bool resolved = false;
    const bool tried = !report.saddle && cholesky.factorized();
    if (tried) {
      // At a minimum the eigenvalues are only reported, so Lanczos gets a budget: 100 restarts, about 1600
      // solves (the 16-cell director drape of docs/scenes.md, 30 k DOFs: λ_min = 2.4e-6 J/m² in 14 s; about
      // σ = −1e-6·s the same check ran 21 min and failed). Modes crowded within round-off of zero (a mesh with a
      // near-exact symmetry) are not separated by any shift; then the decision stands without the values.
      resolved = eigenpairs_nearest(cholesky, k, n, sigma, 100, o.eigenvectors, report);
    } else {  // a saddle (its unstable modes are wanted), or an eigenvalue between −τ s and σ: the LU operator
      Spectra::SparseSymShiftSolve<double> lu(hf);
      resolved = eigenpairs_nearest(lu, k, n, sigma, report.saddle ? 1000 : 100, o.eigenvectors, report);
    }
    if (!resolved) {
      report.eigenvalues.clear();
      report.message = report.saddle
                           ? detail::concat("saddle: H + ", o.saddle_tolerance, " x mean|diag H| is not positive definite "
                                            "(Cholesky), but Spectra shift-invert Lanczos did not converge to its "
                                            "eigenvalues")
                           : detail::concat("minimum: H + ", o.saddle_tolerance, " x mean|diag H| is positive definite "
                                            "(Cholesky); the smallest eigenvalues lie too close together near zero "
                                            "for Lanczos (a near-neutral mode, e.g. a rotational symmetry of the "
                                            "mesh) and are not reported");
      if (report.saddle) report.success = false;
      return report;
    }
  }
  report.message = detail::concat(report.saddle ? "saddle: " : "minimum: ", "lambda_min = ", report.eigenvalues.front(),
                                  " J/m^2 (mean |diag H| = ", s, ")");
  return report;
}

}  // namespace bendlab
