#include <bendlab/energies/shell/subdivision_shell.hpp>

#include <cmath>
#include <string>
#include <utility>

#include <bendlab/energies/shell/loop_patch.hpp>

namespace bendlab {

template class Term<SubdivisionShellElement<12>>;
template class Term<SubdivisionShellElement<18>>;
template class Term<SubdivisionShellElement<30>>;

namespace {

struct QuadraturePoint {
  double v, w, weight;  // parameter and weight on the reference triangle of area ½
};

std::vector<QuadraturePoint> quadrature_points(ShellQuadrature rule) {
  if (rule == ShellQuadrature::OnePoint) return {{1.0 / 3.0, 1.0 / 3.0, 0.5}};
  return {{1.0 / 6.0, 1.0 / 6.0, 1.0 / 6.0}, {2.0 / 3.0, 1.0 / 6.0, 1.0 / 6.0}, {1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0}};
}

void validate(const SubdivisionShellParams& p) {
  const auto require = [](bool ok, const char* field, double value, const char* valid) {
    if (!ok) throw ParameterError(detail::concat("COS00: ", field, " = ", value, " is invalid: must be ", valid));
  };
  require(std::isfinite(p.membrane_stiffness) && p.membrane_stiffness >= 0.0, "membrane_stiffness",
          p.membrane_stiffness, "finite and >= 0 (N/m)");
  require(std::isfinite(p.bending_stiffness) && p.bending_stiffness >= 0.0, "bending_stiffness",
          p.bending_stiffness, "finite and >= 0 (N*m)");
  require(std::isfinite(p.poisson_ratio) && p.poisson_ratio > -1.0 && p.poisson_ratio < 0.5, "poisson_ratio",
          p.poisson_ratio, "in (-1, 0.5)");
}

// The rest data of a quadrature point of `face` from its rest surface derivatives y (15, m) and quadrature weight.
// y must be computed as the Term computes it (ElementEvaluator::reduce), so that at the rest state the strains are
// exactly zero: the energy and its gradient vanish bitwise there.
ShellPointRest point_rest(const Eigen::Matrix<double, 15, 1>& y, double weight, int face) {
  const Eigen::Vector3d a1 = y.segment<3>(0), a2 = y.segment<3>(3);
  const double jacobian = a1.cross(a2).norm();
  if (!(jacobian > 1e-12 * a1.norm() * a2.norm()))
    throw MeshError(detail::concat("COS00: the rest limit surface of face ", face, " is degenerate at a quadrature ",
                                   "point (|a1 x a2| = ", jacobian, " m^2); check the rest mesh for collapsed or ",
                                   "folded faces around it"));
  const FundamentalForms<double> f = fundamental_forms<double>(a1, a2, y.segment<3>(6), y.segment<3>(9),
                                                               y.segment<3>(12));
  ShellPointRest rest;
  rest.area_weight = weight * jacobian;
  Eigen::Matrix2d metric;
  metric << f.a11, f.a12, f.a12, f.a22;
  rest.metric_inverse = metric.inverse();
  rest.metric = {f.a11, f.a12, f.a22};
  rest.curvature = {f.b11, f.b12, f.b22};
  return rest;
}

}  // namespace

SubdivisionShellTerm::SubdivisionShellTerm(const TriangleMesh& rest, const MeshTopology& topology,
                                           SubdivisionShellParams params, ShellQuadrature quadrature,
                                           std::string name)
    : name_(std::move(name)) {
  validate(params);
  const int num_vertices = rest.num_vertices();
  if (static_cast<int>(topology.one_rings.size()) != num_vertices)
    throw MeshError(detail::concat("COS00: topology has ", topology.one_rings.size(), " vertices, the rest mesh ",
                                   num_vertices));
  // Per bucket: stencils (padded with the first vertex) and rests.
  std::array<std::vector<std::vector<int>>, kShellBuckets.size()> stencils;
  struct PointData {
    Eigen::MatrixXd weights;  // 5 derivative rows
    double quadrature_weight;
    int face;
  };
  std::array<std::vector<PointData>, kShellBuckets.size()> points;
  std::array<std::vector<int>, kShellBuckets.size()> members;
  std::vector<std::vector<int>> all_stencils;
  std::size_t widest = 0;
  for (int f = 0; f < rest.num_faces(); ++f)
    for (const QuadraturePoint& q : quadrature_points(quadrature)) {
      const LimitPointWeights lw = loop_limit_point(rest, topology, f, q.v, q.w);
      const std::size_t n = lw.vertices.size();
      std::size_t b = 0;
      while (b < kShellBuckets.size() && n > static_cast<std::size_t>(kShellBuckets[b])) ++b;
      if (b == kShellBuckets.size())
        throw MeshError(detail::concat("COS00: face ", f, " has a control net of ", n, " vertices; at most ",
                                       kShellBuckets.back(), " are supported (lower the valence of its corners)"));
      stencils[b].push_back(lw.vertices);
      points[b].push_back({lw.weights.bottomRows(5), q.weight, f});
      members[b].push_back(num_elements_);
      all_stencils.push_back(lw.vertices);
      widest = std::max(widest, static_cast<std::size_t>(kShellBuckets[b]));
      ++num_elements_;
    }
  const auto build = [&](auto& bucket, std::size_t b) {
    constexpr int kN = std::remove_reference_t<decltype(*bucket.term)>::kN;
    using Element = SubdivisionShellElement<kN>;
    std::vector<std::array<int, kN>> s;
    std::vector<typename Element::Rest> r;
    for (std::size_t e = 0; e < stencils[b].size(); ++e) {
      std::array<int, kN> padded;
      padded.fill(stencils[b][e].front());
      std::copy(stencils[b][e].begin(), stencils[b][e].end(), padded.begin());
      s.push_back(padded);
      const PointData& point = points[b][e];
      typename Element::Rest element{ShellPointRest{}, Eigen::Matrix<double, 5, kN>::Zero()};
      element.weights.leftCols(point.weights.cols()) = point.weights;
      Eigen::Matrix<double, 3 * kN, 1> q;
      for (int k = 0; k < kN; ++k) q.template segment<3>(3 * k) = rest.V.row(padded[k]).transpose();
      element.point = point_rest(ElementEvaluator<Element>::reduce(q, element), point.quadrature_weight, point.face);
      r.push_back(std::move(element));
    }
    bucket.term = std::make_unique<Term<Element>>(detail::concat(name_, " (control nets of <= ", kN, " vertices)"),
                                                  std::move(s), std::move(r), num_vertices, params);
    bucket.elements = members[b];
  };
  build(std::get<0>(buckets_), 0);
  build(std::get<1>(buckets_), 1);
  build(std::get<2>(buckets_), 2);
  stencil_size_ = static_cast<int>(std::max<std::size_t>(widest, 1));
  padded_.reserve(all_stencils.size() * stencil_size_);
  for (const std::vector<int>& s : all_stencils)
    for (int k = 0; k < stencil_size_; ++k) padded_.push_back(k < static_cast<int>(s.size()) ? s[k] : s.front());
}

Eigen::VectorXd SubdivisionShellTerm::element_values(const Eigen::VectorXd& x) const {
  Eigen::VectorXd values(num_elements_);
  for_each_bucket([&](const auto& term, const std::vector<int>& elements) {
    const Eigen::VectorXd v = term.element_values(x);
    for (std::size_t k = 0; k < elements.size(); ++k) values[elements[k]] = v[static_cast<int>(k)];
  });
  return values;
}

double SubdivisionShellTerm::value(const Eigen::VectorXd& x) const {
  double sum = 0.0;
  for_each_bucket([&](const auto& term, const std::vector<int>&) { sum += term.value(x); });
  return sum;
}

double SubdivisionShellTerm::add_gradient(const Eigen::VectorXd& x, Eigen::VectorXd& g) const {
  double sum = 0.0;
  for_each_bucket([&](const auto& term, const std::vector<int>&) { sum += term.add_gradient(x, g); });
  return sum;
}

double SubdivisionShellTerm::add_hessian(const Eigen::VectorXd& x, Eigen::VectorXd& g,
                                         Eigen::SparseMatrix<double>& h, const HessianOptions& options) const {
  double sum = 0.0;
  for_each_bucket([&](const auto& term, const std::vector<int>&) { sum += term.add_hessian(x, g, h, options); });
  return sum;
}

void SubdivisionShellTerm::bind(const HessianPattern& pattern) {
  std::apply([&](auto&... bucket) { (bucket.term->bind(pattern), ...); }, buckets_);
}

std::unique_ptr<TermBase> make_subdivision_shell_term(const ModelContext& context) {
  return std::make_unique<SubdivisionShellTerm>(context.rest, context.topology,
                                                SubdivisionShellParams::from(context.material),
                                                ShellQuadrature::OnePoint, "COS00 shell");
}

std::unique_ptr<TermBase> make_subdivision_bending_term(const ModelContext& context) {
  SubdivisionShellParams params = SubdivisionShellParams::from(context.material);
  params.membrane_stiffness = 0.0;
  return std::make_unique<SubdivisionShellTerm>(context.rest, context.topology, params, ShellQuadrature::OnePoint,
                                                "COS00");
}

std::unique_ptr<TermBase> make_subdivision_membrane_term(const ModelContext& context) {
  SubdivisionShellParams params = SubdivisionShellParams::from(context.material);
  params.bending_stiffness = 0.0;
  return std::make_unique<SubdivisionShellTerm>(context.rest, context.topology, params, ShellQuadrature::OnePoint,
                                                "COS00-membrane");
}

}  // namespace bendlab
