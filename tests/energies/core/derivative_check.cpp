// The derivative checker must pass correct derivatives and catch wrong ones: a term with known, deliberately
// perturbed derivatives is the only way to test that it can fail.
#include <bendlab/energies/core/derivative_check.hpp>

#include <catch2/catch.hpp>

#include <bendlab/energies/core/objective.hpp>

namespace {

using namespace bendlab;

// E = Σ_i c_i x_i⁴ / 4 with one element per vertex; the gradient and the Hessian can be scaled by a wrong factor.
class QuarticTerm final : public TermBase {
 public:
  QuarticTerm(int num_vertices, double gradient_factor, double hessian_factor)
      : vertices_(num_vertices), gradient_factor_(gradient_factor), hessian_factor_(hessian_factor) {
    for (int v = 0; v < num_vertices; ++v) vertices_[v] = v;
  }
  const std::string& name() const override { return name_; }
  ElementList elements() const override { return {vertices_.data(), static_cast<int>(vertices_.size()), 1}; }
  Eigen::VectorXd element_values(const Eigen::VectorXd& x) const override {
    Eigen::VectorXd e(vertices_.size());
    for (int v = 0; v < e.size(); ++v) e[v] = x.segment<3>(3 * v).array().pow(4).sum() / 4.0 * coefficient(v);
    return e;
  }
  double value(const Eigen::VectorXd& x) const override { return element_values(x).sum(); }
  double add_gradient(const Eigen::VectorXd& x, Eigen::VectorXd& g) const override {
    for (int i = 0; i < x.size(); ++i) g[i] += gradient_factor_ * coefficient(i / 3) * std::pow(x[i], 3);
    return value(x);
  }
  double add_hessian(const Eigen::VectorXd& x, Eigen::VectorXd& g, Eigen::SparseMatrix<double>& h,
                     const HessianOptions&) const override {
    add_gradient(x, g);
    for (int v = 0; v < static_cast<int>(vertices_.size()); ++v)
      for (int c = 0; c < 3; ++c)
        h.valuePtr()[offsets_[v] + c * strides_[v] + c] +=
            hessian_factor_ * 3.0 * coefficient(v) * x[3 * v + c] * x[3 * v + c];
    return value(x);
  }
  void bind(const HessianPattern& p) override {
    offsets_.resize(vertices_.size());
    strides_.resize(vertices_.size());
    for (int v = 0; v < static_cast<int>(vertices_.size()); ++v) {
      offsets_[v] = p.block_offset(v, v);
      strides_[v] = p.column_stride(v);
    }
  }

 private:
  static double coefficient(int v) { return 1.0 + 0.5 * v; }
  std::string name_ = "quartic";
  std::vector<int> vertices_, offsets_, strides_;
  double gradient_factor_, hessian_factor_;
};

Eigen::VectorXd point() {
  Eigen::VectorXd x(6);
  x << 0.3, -0.7, 1.1, 0.5, 0.2, -0.9;
  return x;
}

Objective quartic(double gradient_factor, double hessian_factor) {
  Objective objective(2);
  objective.add_term(std::make_unique<QuarticTerm>(2, gradient_factor, hessian_factor));
  return objective;
}

}  // namespace

TEST_CASE("derivative check passes exact derivatives", "[energies][core]") {
  const DerivativeCheckReport report = check_derivatives(quartic(1.0, 1.0), point());
  INFO(report.log());
  REQUIRE(report.passed);
  // Theory: the first-order remainder is Σc(3x²d²h²/2 + x d³h³ + d⁴h⁴/4)·… and the second-order one
  // Σc(x d³h³ + d⁴h⁴/4): slopes in [2, 4] and [3, 4], close to the lower end for small h.
  CHECK(report.gradient.slope >= 1.95);
  CHECK(report.gradient.slope <= 2.2);
  CHECK(report.hessian.slope >= 2.95);
  CHECK(report.hessian.slope <= 3.3);
  CHECK(report.gradient.decades >= 4.0);
}

TEST_CASE("derivative check catches a wrong gradient", "[energies][core]") {
  // 0.1 % error in the gradient leaves an O(h) remainder: slope → 1 once it dominates.
  const DerivativeCheckReport report = check_derivatives(quartic(1.001, 1.0), point());
  INFO(report.log());
  CHECK_FALSE(report.gradient.passed);
  CHECK_FALSE(report.central_difference_passed);
  CHECK_FALSE(report.passed);
}

TEST_CASE("derivative check catches a wrong Hessian", "[energies][core]") {
  const DerivativeCheckReport report = check_derivatives(quartic(1.0, 1.001), point());
  INFO(report.log());
  CHECK(report.gradient.passed);
  CHECK(report.central_difference_passed);
  CHECK_FALSE(report.hessian.passed);
  CHECK_FALSE(report.hessian_gradient.passed);
  CHECK_FALSE(report.passed);
}

TEST_CASE("derivative check rejects invalid options", "[energies][core]") {
  DerivativeCheckOptions options;
  options.h_max = -1.0;
  REQUIRE_THROWS_AS(check_derivatives(quartic(1.0, 1.0), point(), options), ParameterError);
}
