#include <bendlab/energies/core/objective.hpp>

#include <algorithm>
#include <cmath>

#include <bendlab/common/error.hpp>

namespace bendlab {

Objective::Objective(int num_vertices) : Objective(DofLayout{num_vertices, 0}) {}

Objective::Objective(const DofLayout& layout) : layout_(layout) {
  BENDLAB_REQUIRE(layout.num_vertices >= 0 && layout.num_scalars >= 0, "a layout of ", layout.num_vertices,
                  " vertices and ", layout.num_scalars, " scalar unknowns: both must be >= 0");
}

namespace {
// Every stencil node of a term must exist in the objective; `kind` ("term", "force term") names it in the error.
void require_nodes_in_range(const ElementList& list, const char* kind, const std::string& name,
                            const DofLayout& layout) {
  for (int e = 0; e < list.num_elements; ++e)
    for (int k = 0; k < list.stencil_size; ++k)
      BENDLAB_REQUIRE(list.element(e)[k] >= 0 && list.element(e)[k] < layout.num_nodes(), kind, " `", name,
                      "` element ", e, " uses node ", list.element(e)[k], " but the objective has ",
                      layout.num_vertices, " vertices and ", layout.num_scalars, " scalar unknowns");
}
}  // namespace

TermBase& Objective::add_term(std::unique_ptr<TermBase> term) {
  BENDLAB_REQUIRE(term != nullptr, "term must not be null");
  if (const std::optional<DofLayout> wanted = term->scalar_layout())
    BENDLAB_REQUIRE(*wanted == layout_, "term `", term->name(), "` was built for ", wanted->num_vertices,
                    " vertices and ", wanted->num_scalars, " scalar unknowns, the objective has ",
                    layout_.num_vertices, " and ", layout_.num_scalars,
                    " (build the objective with the model's layout: registry.hpp, objective_layout)");
  require_nodes_in_range(term->elements(), "term", term->name(), layout_);
  terms_.push_back(std::move(term));
  pattern_.reset();
  return *terms_.back();
}

ForceTermBase& Objective::add_force_term(std::unique_ptr<ForceTermBase> term) {
  BENDLAB_REQUIRE(term != nullptr, "force term must not be null");
  require_nodes_in_range(term->elements(), "force term", term->name(), layout_);
  force_terms_.push_back(std::move(term));
  return *force_terms_.back();
}

void Objective::forces(const Eigen::VectorXd& x, Eigen::VectorXd& f) const {
  check_size(x);
  f.setZero(num_dofs());
  for (const auto& term : force_terms_) term->add_forces(x, f);
}

void Objective::force_jacobian(const Eigen::VectorXd& x, Eigen::VectorXd& f,
                               Eigen::SparseMatrix<double>& jacobian) const {
  check_size(x);
  f.setZero(num_dofs());
  std::vector<Eigen::Triplet<double>> triplets;
  for (const auto& term : force_terms_) term->add_force_jacobian(x, f, triplets);
  jacobian.resize(num_dofs(), num_dofs());
  jacobian.setFromTriplets(triplets.begin(), triplets.end());
}

void Objective::check_size(const Eigen::VectorXd& x) const {
  BENDLAB_REQUIRE(x.size() == num_dofs(), "DOF vector has ", x.size(), " entries, the objective needs ",
                  num_dofs(), " (3 per vertex for ", layout_.num_vertices, " vertices, then ", layout_.num_scalars,
                  " scalar unknowns)");
  // A NaN/Inf position is bad input, not an infeasible state: it is refused here, naming the vertex, instead of
  // surfacing later as an element energy of +inf (which line searches read as "step back") or NaN.
  if (!x.allFinite())
    for (int i = 0; i < x.size(); ++i)
      if (!std::isfinite(x[i])) {
        if (i >= layout_.num_position_dofs())
          throw NumericalError(detail::concat("scalar unknown ", i - layout_.num_position_dofs(),
                                              " (an edge director) is non-finite (", x[i], "); it must be finite"));
        throw NumericalError(detail::concat("position of vertex ", i / 3, " has a non-finite coordinate (",
                                            "xyz"[i % 3], " = ", x[i], "); every coordinate must be finite"));
      }
}

double Objective::value(const Eigen::VectorXd& x) const {
  check_size(x);
  double sum = 0.0;
  for (const auto& term : terms_) sum += term->value(x);
  return sum;
}

std::vector<double> Objective::term_values(const Eigen::VectorXd& x) const {
  check_size(x);
  std::vector<double> values;
  for (const auto& term : terms_) values.push_back(term->value(x));
  return values;
}

double Objective::energy_magnitude(const Eigen::VectorXd& x) const {
  check_size(x);
  double sum = 0.0;
  for (const auto& term : terms_) sum += term->element_values(x).cwiseAbs().sum();
  return sum;
}

double Objective::gradient(const Eigen::VectorXd& x, Eigen::VectorXd& g) const {
  check_size(x);
  g.setZero(num_dofs());
  double sum = 0.0;
  for (const auto& term : terms_) sum += term->add_gradient(x, g);
  return sum;
}

const HessianPattern& Objective::pattern() const {
  if (!pattern_) {
    std::vector<ElementList> lists;
    for (const auto& term : terms_) lists.push_back(term->elements());
    pattern_ = std::make_unique<HessianPattern>(layout_, lists);
    for (const auto& term : terms_) term->bind(*pattern_);
  }
  return *pattern_;
}

double Objective::hessian(const Eigen::VectorXd& x, Eigen::VectorXd& g, Eigen::SparseMatrix<double>& h,
                          const HessianOptions& options) const {
  check_size(x);
  const Eigen::SparseMatrix<double>& structure = pattern().matrix();
  const bool same_structure = h.rows() == structure.rows() && h.cols() == structure.cols() &&
                              h.nonZeros() == structure.nonZeros() && h.isCompressed() &&
                              std::equal(structure.outerIndexPtr(), structure.outerIndexPtr() + structure.cols() + 1,
                                         h.outerIndexPtr()) &&
                              std::equal(structure.innerIndexPtr(),
                                         structure.innerIndexPtr() + structure.nonZeros(), h.innerIndexPtr());
  if (same_structure) {
    std::fill(h.valuePtr(), h.valuePtr() + h.nonZeros(), 0.0);
  } else {
    h = structure;
  }
  g.setZero(num_dofs());
  double sum = 0.0;
  for (const auto& term : terms_) sum += term->add_hessian(x, g, h, options);
  return sum;
}

}  // namespace bendlab
