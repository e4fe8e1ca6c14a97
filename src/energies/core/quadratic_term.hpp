#pragma once
/// \file
/// `QuadraticTerm<E>`: a term for an energy that is quadratic in the positions, evaluated from its Hessian
/// assembled once. For such an energy the second-order Taylor expansion about the rest state x̄ is exact,
///
/// \f[ E(x) = c + b^\top (x - \bar x) + \tfrac12 (x - \bar x)^\top Q\, (x - \bar x), \f]
///
/// with c (J), b (J/m) and Q (J/m²) the energy, gradient and Hessian at x̄. They are computed once, at
/// construction, by the same Jet machinery as `Term<E>` from E's single templated energy; afterwards a value or a
/// gradient costs one sparse matrix-vector product and a Hessian adds Q's stored values in place, with no Jet
/// evaluation at all. `element_values` still evaluates E per element (it is what round-off estimates use).
///
/// Precondition, not checked per call: `E::energy` is a polynomial of degree ≤ 2 in the DOFs (e.g. BWH+06,
/// bending/quadratic_bending.hpp). For any other energy this is only its quadratic model about x̄.
/// PSD projection (`HessianOptions::project_psd`): the element Hessians are constant, so their projections are
/// too; Q⁺, assembled from the projected element blocks, is computed once with Q and added in place like Q.

#include <string>
#include <vector>

#include <Eigen/SparseCore>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/core/term.hpp>

namespace bendlab {

template <ElementEnergy E>
class QuadraticTerm final : public TermBase {
 public:
  using Inner = Term<E>;
  using Stencil = typename Inner::Stencil;
  using Params = typename E::Params;
  static constexpr int kN = Inner::kN;

  /// As Term<E>'s constructor; additionally evaluates every element's energy, gradient and Hessian at the rest
  /// state and assembles c, b and Q.
  QuadraticTerm(std::string name, std::vector<Stencil> stencils, const Eigen::VectorXd& rest_positions,
                Params params)
      : term_(std::move(name), std::move(stencils), rest_positions, std::move(params)), rest_(rest_positions) {
    assemble();
  }

  /// As Term<E>'s constructor from precomputed rests (e.g. boundary elements whose Rest make_rest cannot know).
  QuadraticTerm(std::string name, std::vector<Stencil> stencils, std::vector<typename E::Rest> rests,
                const Eigen::VectorXd& rest_positions, Params params)
      : term_(std::move(name), std::move(stencils), std::move(rests), static_cast<int>(rest_positions.size() / 3),
              std::move(params)),
        rest_(rest_positions) {
    assemble();
  }

  const std::string& name() const override { return term_.name(); }
  ElementList elements() const override { return term_.elements(); }
  /// The generic term over the same elements (its stencils, rests and parameters).
  const Inner& term() const { return term_; }
  /// Q, the Hessian (J/m²) assembled at construction, 3·#V by 3·#V.
  const Eigen::SparseMatrix<double>& hessian_matrix() const { return q_; }

  Eigen::VectorXd element_values(const Eigen::VectorXd& x) const override { return term_.element_values(x); }

  double value(const Eigen::VectorXd& x) const override {
    const Eigen::VectorXd d = x - rest_;
    return checked(x, rest_energy_ + rest_gradient_.dot(d) + 0.5 * d.dot(q_ * d));
  }

  double add_gradient(const Eigen::VectorXd& x, Eigen::VectorXd& g) const override {
    const Eigen::VectorXd d = x - rest_;
    const Eigen::VectorXd qd = q_ * d;
    g += rest_gradient_ + qd;
    return checked(x, rest_energy_ + rest_gradient_.dot(d) + 0.5 * d.dot(qd));
  }

  double add_hessian(const Eigen::VectorXd& x, Eigen::VectorXd& g, Eigen::SparseMatrix<double>& h,
                     const HessianOptions& options) const override {
    BENDLAB_REQUIRE(!slots_.empty() || q_.nonZeros() == 0, "term `", name(),
                    "` was not bound to a Hessian pattern (Objective::hessian does this)");
    const double energy = add_gradient(x, g);
    double* hv = h.valuePtr();
    const double* qv = (options.project_psd ? q_projected_ : q_).valuePtr();
    for (std::size_t k = 0; k < slots_.size(); ++k) hv[slots_[k]] += qv[k];
    return energy;
  }

  void bind(const HessianPattern& pattern) override {
    slots_ = slots_in(pattern, q_);
    term_.bind(pattern);
  }

 private:
  // c, b, Q and Q⁺ from every element's energy, gradient, Hessian and projected Hessian at the rest state.
  void assemble() {
    using Tr = ElementTraits<E>;
    const int n = term_.num_elements();
    std::vector<Eigen::Triplet<double>> triplets, projected_triplets;
    triplets.reserve(static_cast<std::size_t>(n) * Tr::kNumDofs * Tr::kNumDofs);
    projected_triplets.reserve(triplets.capacity());
    rest_gradient_.setZero(rest_.size());
    // Element Hessians in parallel (the AD evaluations are the cost), summed in element order.
    std::vector<double> values(static_cast<std::size_t>(n));
    std::vector<typename Tr::DofVector> gradients(static_cast<std::size_t>(n));
    std::vector<typename Tr::DofMatrix> hessians(static_cast<std::size_t>(n)), projected(static_cast<std::size_t>(n));
#pragma omp parallel for schedule(static)
    for (int e = 0; e < n; ++e) {
      const typename Tr::DofVector q = term_.gather(rest_, e);
      typename Tr::DofVector unused;
      values[e] = ElementEvaluator<E>::hessian(q, term_.rests()[e], term_.params(), gradients[e], hessians[e], false);
      ElementEvaluator<E>::hessian(q, term_.rests()[e], term_.params(), unused, projected[e], true);
    }
    for (int e = 0; e < n; ++e) {
      const typename Tr::DofVector& g = gradients[e];
      const typename Tr::DofMatrix& h = hessians[e];
      const typename Tr::DofMatrix& hp = projected[e];
      rest_energy_ += values[e];
      const Stencil& s = term_.stencils()[e];
      for (int a = 0; a < kN; ++a) {
        rest_gradient_.template segment<3>(3 * s[a]) += g.template segment<3>(3 * a);
        for (int b = 0; b < kN; ++b)
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) {
              triplets.emplace_back(3 * s[a] + r, 3 * s[b] + c, h(3 * a + r, 3 * b + c));
              projected_triplets.emplace_back(3 * s[a] + r, 3 * s[b] + c, hp(3 * a + r, 3 * b + c));
            }
      }
    }
    q_.resize(rest_.size(), rest_.size());
    q_.setFromTriplets(triplets.begin(), triplets.end());
    // The same triplet positions give the same compressed pattern (setFromTriplets keeps explicit zeros), so Q⁺
    // shares Q's slots in the bound Hessian pattern.
    q_projected_.resize(rest_.size(), rest_.size());
    q_projected_.setFromTriplets(projected_triplets.begin(), projected_triplets.end());
    BENDLAB_REQUIRE(q_projected_.nonZeros() == q_.nonZeros(), "QuadraticTerm: Q and Q+ patterns differ");
  }

  // Where each stored entry of m lives in the value array of `pattern` (hessian_pattern.hpp).
  static std::vector<int> slots_in(const HessianPattern& pattern, const Eigen::SparseMatrix<double>& m) {
    std::vector<int> slots;
    slots.reserve(static_cast<std::size_t>(m.nonZeros()));
    for (int col = 0; col < m.outerSize(); ++col)
      for (Eigen::SparseMatrix<double>::InnerIterator it(m, col); it; ++it) {
        const int a = static_cast<int>(it.row()) / 3, b = col / 3;
        slots.push_back(pattern.block_offset(a, b) + (col % 3) * pattern.column_stride(b) +
                        static_cast<int>(it.row()) % 3);
      }
    return slots;
  }

  // A NaN total means a NaN coordinate: the generic term's evaluation names the element.
  double checked(const Eigen::VectorXd& x, double energy) const {
    if (std::isnan(energy)) term_.value(x);
    if (std::isnan(energy))
      throw NumericalError(detail::concat(name(), ": energy is NaN; check the positions for NaN/Inf"));
    return energy;
  }

  Inner term_;
  Eigen::VectorXd rest_;           // x̄, 3·#V
  double rest_energy_ = 0.0;       // c, J
  Eigen::VectorXd rest_gradient_;  // b, J/m
  Eigen::SparseMatrix<double> q_;            // Q, J/m²
  Eigen::SparseMatrix<double> q_projected_;  // Q⁺, J/m²
  std::vector<int> slots_;          // where each stored entry of Q lives in the bound pattern's values
};

}  // namespace bendlab
