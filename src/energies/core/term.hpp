#pragma once
/// \file
/// A Term is one energy type applied to a list of elements: `Term<E>` holds the stencils, the per-element `Rest`
/// data and the parameters, and evaluates value, gradient and Hessian over all of them — in parallel over the
/// elements of one colour, colours in a fixed order (coloring.hpp), so results do not depend on the thread count.

#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/core/coloring.hpp>
#include <bendlab/energies/core/dof_layout.hpp>
#include <bendlab/energies/core/element_energy.hpp>
#include <bendlab/energies/core/element_list.hpp>
#include <bendlab/energies/core/hessian_pattern.hpp>
#include <bendlab/energies/core/residual_evaluator.hpp>

namespace bendlab {

/// What a Hessian evaluation should do beyond the plain second derivative.
struct HessianOptions {
  /// Project each element's Hessian (in its reduced variables) to the nearest PSD matrix, so that the assembled
  /// Hessian is PSD and Newton steps are descent directions on non-convex energies. Default off: the exact
  /// Hessian, as stability checks and derivative tests need.
  bool project_psd = false;
};

/// The type-erased interface of a term, through which an Objective sums terms of different energy types.
class TermBase {
 public:
  virtual ~TermBase() = default;

  /// The term's name as shown in logs (by default the model id).
  virtual const std::string& name() const = 0;
  /// The element stencils, as node indices (dof_layout.hpp).
  virtual ElementList elements() const = 0;
  /// The layout a term with scalar unknowns was built for (its node indices depend on it); nullopt for a term of
  /// positions only, which fits any layout with its vertices. Objective::add_term checks it.
  virtual std::optional<DofLayout> scalar_layout() const { return std::nullopt; }
  /// Energy (J) of every element at the DOF vector x (dof_layout.hpp: positions in metres, then scalars).
  virtual Eigen::VectorXd element_values(const Eigen::VectorXd& x) const = 0;
  /// Total energy (J) at x. May be +inf (an infeasible state, e.g. a barrier); throws NumericalError on NaN.
  virtual double value(const Eigen::VectorXd& x) const = 0;
  /// Adds the gradient (J/m) at x to g; returns the energy. Throws NumericalError on NaN, naming the element.
  virtual double add_gradient(const Eigen::VectorXd& x, Eigen::VectorXd& g) const = 0;
  /// Adds gradient and Hessian (J/m²) at x to g and to the values of h, whose structure must be the pattern the
  /// term was bound to (`bind`). Returns the energy.
  virtual double add_hessian(const Eigen::VectorXd& x, Eigen::VectorXd& g, Eigen::SparseMatrix<double>& h,
                             const HessianOptions& options) const = 0;
  /// Records where each element's Hessian blocks live in `pattern` (called by Objective when it builds one).
  virtual void bind(const HessianPattern& pattern) = 0;
  /// Sum-of-squares form (residual_evaluator.hpp): R > 0 when every element energy of the term is ½|r_e|² with
  /// R residuals r_e, 0 when the term is not a sum of squares (then element_residuals must not be called).
  virtual int num_residuals() const { return 0; }
  /// The residuals r_e (num_residuals() entries, √J) of element e at its stencil DOFs q (3N, m, stencil order)
  /// and, when `jacobian` is not null, ∂r_e/∂q (num_residuals() × 3N, row-major, √J/m).
  virtual void element_residuals(int e, const double* q, double* r, double* jacobian) const {
    BENDLAB_REQUIRE(false, "term `", name(), "` is not a sum of squares (num_residuals() == 0)");
  }
};

/// Energy E applied to a list of elements. A stencil lists the element's N vertex indices, then (for an energy
/// whose Variables have kNumScalars = M > 0) its M scalar indices k ∈ [0, S), the scalar unknowns of the DofLayout
/// (dof_layout.hpp: DOF 3V + k).
template <ElementEnergy E>
class Term final : public TermBase {
 public:
  using Traits = ElementTraits<E>;
  static constexpr int kN = Traits::kNumVertices;
  static constexpr int kM = Traits::kNumScalars;
  static constexpr int kSlots = kN + kM;  ///< nodes per element
  using Stencil = std::array<int, kSlots>;
  using Rest = typename E::Rest;
  using Params = typename E::Params;

  /// Builds the term over `stencils` (vertex indices into `rest_positions`, a 3·#V DOF vector of the rest state,
  /// metres) with parameters `params`; computes every element's Rest. Throws MeshError naming the element when an
  /// index is out of range or `E::make_rest` rejects the rest element.
  Term(std::string name, std::vector<Stencil> stencils, const Eigen::VectorXd& rest_positions, Params params)
    requires(kM == 0)
      : Term(std::move(name), std::move(stencils), DofLayout{static_cast<int>(rest_positions.size() / 3), 0},
             rest_positions, std::move(params)) {}

  /// The same for the unknowns of `layout`: `rest` holds layout.num_dofs() entries (positions, then scalars).
  Term(std::string name, std::vector<Stencil> stencils, const DofLayout& layout, const Eigen::VectorXd& rest,
       Params params)
      : name_(std::move(name)), layout_(layout), stencils_(std::move(stencils)), params_(std::move(params)) {
    BENDLAB_REQUIRE(rest.size() == layout_.num_dofs(), name_, ": the rest state has ", rest.size(),
                    " entries, the layout ", layout_.num_dofs());
    check_indices();
    rests_.reserve(stencils_.size());
    for (std::size_t e = 0; e < stencils_.size(); ++e) {
      try {
        rests_.push_back(E::make_rest(gather(rest, static_cast<int>(e)), params_));
      } catch (const Error& error) {
        throw MeshError(detail::concat(name_, ": element ", e, " (vertices ", describe(static_cast<int>(e)),
                                       "): ", error.what()));
      }
    }
    finish_construction();
  }

  /// Builds the term from per-element rests computed by the caller, one per stencil, over `num_vertices`
  /// vertices: for models whose rest data need more than the stencil's own rest positions (a grid thread's strip
  /// width comes from the neighbouring threads; bending/thread_rest.hpp). Throws MeshError when an index is out
  /// of range or the counts differ.
  Term(std::string name, std::vector<Stencil> stencils, std::vector<Rest> rests, int num_vertices, Params params)
    requires(kM == 0)
      : Term(std::move(name), std::move(stencils), std::move(rests), DofLayout{num_vertices, 0}, std::move(params)) {}

  /// The same over the unknowns of `layout`.
  Term(std::string name, std::vector<Stencil> stencils, std::vector<Rest> rests, const DofLayout& layout,
       Params params)
      : name_(std::move(name)),
        layout_(layout),
        stencils_(std::move(stencils)),
        rests_(std::move(rests)),
        params_(std::move(params)) {
    if (rests_.size() != stencils_.size())
      throw MeshError(detail::concat(name_, ": ", rests_.size(), " rests for ", stencils_.size(), " elements"));
    check_indices();
    finish_construction();
  }

  const std::string& name() const override { return name_; }
  const Params& params() const { return params_; }
  const std::vector<Stencil>& stencils() const { return stencils_; }
  const std::vector<Rest>& rests() const { return rests_; }
  int num_elements() const { return static_cast<int>(stencils_.size()); }

  ElementList elements() const override {
    const std::vector<Stencil>& nodes = kM == 0 ? stencils_ : nodes_;
    return ElementList{nodes.empty() ? nullptr : nodes.front().data(), num_elements(), kSlots};
  }

  std::optional<DofLayout> scalar_layout() const override {
    if constexpr (kM > 0) return layout_;
    return std::nullopt;
  }

  Eigen::VectorXd element_values(const Eigen::VectorXd& x) const override {
    check_size(x);
    Eigen::VectorXd values(num_elements());
#pragma omp parallel for schedule(static)
    for (int e = 0; e < num_elements(); ++e)
      values[e] = ElementEvaluator<E>::value(gather(x, e), rests_[e], params_);
    return values;
  }

  double value(const Eigen::VectorXd& x) const override { return checked_sum(element_values(x)); }

  double add_gradient(const Eigen::VectorXd& x, Eigen::VectorXd& g) const override {
    check_size(x);
    Eigen::VectorXd values(num_elements());
    for (const std::vector<int>& color : colors_) {
      const int n = static_cast<int>(color.size());
#pragma omp parallel for schedule(static)
      for (int i = 0; i < n; ++i) {
        const int e = color[i];
        typename Traits::DofVector ge;
        values[e] = ElementEvaluator<E>::gradient(gather(x, e), rests_[e], params_, ge);
        // A non-finite derivative is an error even where the energy is +inf: a barrier model's infeasible state
        // has no gradient to follow. Reported by checked_sum, naming the element.
        if (!ge.allFinite()) values[e] = kNaN;
        scatter(ge, e, g);
      }
    }
    return checked_sum(values);
  }

  double add_hessian(const Eigen::VectorXd& x, Eigen::VectorXd& g, Eigen::SparseMatrix<double>& h,
                     const HessianOptions& options) const override {
    check_size(x);
    BENDLAB_REQUIRE(slots_.size() == stencils_.size() * kSlots * kSlots,
                    "term `", name_, "` was not bound to a Hessian pattern (Objective::hessian does this)");
    double* hv = h.valuePtr();
    Eigen::VectorXd values(num_elements());
    for (const std::vector<int>& color : colors_) {
      const int n = static_cast<int>(color.size());
#pragma omp parallel for schedule(static)
      for (int i = 0; i < n; ++i) {
        const int e = color[i];
        typename Traits::DofVector ge;
        typename Traits::DofMatrix he;
        values[e] = ElementEvaluator<E>::hessian(gather(x, e), rests_[e], params_, ge, he, options.project_psd);
        if (!(ge.allFinite() && he.allFinite())) values[e] = kNaN;  // as in add_gradient
        scatter(ge, e, g);
        scatter_hessian(he, e, hv);
      }
    }
    return checked_sum(values);
  }

  int num_residuals() const override {
    // The least-squares back end (ceres_lm_backend.hpp) has position blocks only.
    if constexpr (ResidualEnergy<E> && kM == 0) return ResidualEvaluator<E>::qualifies(params_) ? E::kNumResiduals : 0;
    return 0;
  }

  void element_residuals(int e, const double* q, double* r, double* jacobian) const override {
    if constexpr (ResidualEnergy<E> && kM == 0) {
      BENDLAB_REQUIRE(num_residuals() > 0 && e >= 0 && e < num_elements(), "term `", name_,
                      "`: element_residuals(", e, ") needs a sum-of-squares term and 0 <= e < ", num_elements());
      ResidualEvaluator<E>::evaluate(Eigen::Map<const typename Traits::DofVector>(q), rests_[e], params_, r,
                                     jacobian);
    } else {
      TermBase::element_residuals(e, q, r, jacobian);
    }
  }

  void bind(const HessianPattern& pattern) override {
    const ElementList list = elements();
    slots_.resize(stencils_.size() * kSlots * kSlots);
    strides_.resize(stencils_.size() * kSlots);
    for (std::size_t e = 0; e < stencils_.size(); ++e) {
      const int* node = list.element(static_cast<int>(e));
      for (int b = 0; b < kSlots; ++b) {
        strides_[e * kSlots + b] = pattern.column_stride(node[b]);
        for (int a = 0; a < kSlots; ++a) slots_[(e * kSlots + b) * kSlots + a] = pattern.block_offset(node[a], node[b]);
      }
    }
  }

  /// The stencil DOFs of element e gathered from the global DOF vector x (positions, then the scalars). For a
  /// term with scalars x must have the layout's size (checked once per evaluation, in check_size).
  typename Traits::DofVector gather(const Eigen::VectorXd& x, int e) const {
    typename Traits::DofVector q;
    for (int k = 0; k < kN; ++k) q.template segment<3>(3 * k) = x.template segment<3>(3 * stencils_[e][k]);
    for (int k = 0; k < kM; ++k) q[3 * kN + k] = x[layout_.num_position_dofs() + stencils_[e][kN + k]];
    return q;
  }

 private:
  void scatter(const typename Traits::DofVector& ge, int e, Eigen::VectorXd& g) const {
    for (int k = 0; k < kN; ++k) g.template segment<3>(3 * stencils_[e][k]) += ge.template segment<3>(3 * k);
    for (int k = 0; k < kM; ++k) g[layout_.num_position_dofs() + stencils_[e][kN + k]] += ge[3 * kN + k];
  }

  // Adds the element Hessian into the bound pattern's values: node block (a, b) at slot (b, a), column stride of
  // b (hessian_pattern.hpp). Slots a < kN are vertices (3 rows or columns), the others scalars (1).
  void scatter_hessian(const typename Traits::DofMatrix& he, int e, double* hv) const {
    const int* slot = &slots_[static_cast<std::size_t>(e) * kSlots * kSlots];
    const int* stride = &strides_[static_cast<std::size_t>(e) * kSlots];
    for (int b = 0; b < kN; ++b) {
      for (int a = 0; a < kN; ++a) {
        double* block = hv + slot[b * kSlots + a];
        for (int c = 0; c < 3; ++c)
          for (int r = 0; r < 3; ++r) block[c * stride[b] + r] += he(3 * a + r, 3 * b + c);
      }
      for (int a = 0; a < kM; ++a) {
        double* block = hv + slot[b * kSlots + kN + a];
        for (int c = 0; c < 3; ++c) block[c * stride[b]] += he(3 * kN + a, 3 * b + c);
      }
    }
    for (int b = 0; b < kM; ++b) {
      for (int a = 0; a < kN; ++a) {
        double* block = hv + slot[(kN + b) * kSlots + a];
        for (int r = 0; r < 3; ++r) block[r] += he(3 * a + r, 3 * kN + b);
      }
      for (int a = 0; a < kM; ++a) hv[slot[(kN + b) * kSlots + kN + a]] += he(3 * kN + a, 3 * kN + b);
    }
  }

  // A term with scalars reads them behind the positions: x must have the layout's size (a term of positions only
  // reads vertices, which the Objective checks against its own size).
  void check_size(const Eigen::VectorXd& x) const {
    if constexpr (kM > 0)
      BENDLAB_REQUIRE(x.size() == layout_.num_dofs(), name_, ": the state has ", x.size(), " entries, this term's "
                      "layout ", layout_.num_dofs(), " (3 per vertex for ", layout_.num_vertices, " vertices, then ",
                      layout_.num_scalars, " edge scalars)");
  }

  // The node lists (scalar k is node V + k) and the colouring; after the indices are checked.
  void finish_construction() {
    if constexpr (kM > 0) {
      nodes_ = stencils_;
      for (Stencil& s : nodes_)
        for (int k = 0; k < kM; ++k) s[kN + k] = layout_.scalar_node(s[kN + k]);
    }
    colors_ = color_elements(elements(), layout_.num_nodes());
  }

  // Throws MeshError naming the first element with a vertex index outside [0, V) or a scalar index outside [0, S).
  void check_indices() const {
    for (std::size_t e = 0; e < stencils_.size(); ++e) {
      for (int k = 0; k < kN; ++k)
        if (stencils_[e][k] < 0 || stencils_[e][k] >= layout_.num_vertices)
          throw MeshError(detail::concat(name_, ": element ", e, " refers to vertex ", stencils_[e][k],
                                         ", valid indices are 0..", layout_.num_vertices - 1));
      for (int k = kN; k < kSlots; ++k)
        if (stencils_[e][k] < 0 || stencils_[e][k] >= layout_.num_scalars)
          throw MeshError(detail::concat(name_, ": element ", e, " refers to scalar unknown ", stencils_[e][k],
                                         ", the layout has ", layout_.num_scalars));
    }
  }

  std::string describe(int e) const {
    std::string s;
    for (int k = 0; k < kN; ++k) s += (k ? ", " : "") + std::to_string(stencils_[e][k]);
    if (kM > 0) s += "; scalars";
    for (int k = kN; k < kSlots; ++k) s += " " + std::to_string(stencils_[e][k]);
    return s;
  }

  // Sums element energies in element order (deterministic); NaN names its first element.
  double checked_sum(const Eigen::VectorXd& values) const {
    double sum = 0.0;
    for (int e = 0; e < values.size(); ++e) {
      if (std::isnan(values[e]))
        throw NumericalError(detail::concat(name_, ": energy or derivative of element ", e, " (vertices ", describe(e),
                                            ") is NaN; check the positions of these vertices for NaN/Inf, a "
                                            "degenerate (zero-area) triangle, or a triangle collapsed under a "
                                            "barrier model (+inf energy: no derivative exists there)"));
      sum += values[e];
    }
    return sum;
  }

  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  std::string name_;
  DofLayout layout_;
  std::vector<Stencil> stencils_;
  std::vector<Stencil> nodes_;  // stencils_ with scalar k as node V + k (only when kM > 0)
  std::vector<Rest> rests_;
  Params params_;
  std::vector<std::vector<int>> colors_;
  std::vector<int> slots_;    // per element, per (b, a): block_offset(node_a, node_b)
  std::vector<int> strides_;  // per element, per b: column_stride(node_b)
};

}  // namespace bendlab
