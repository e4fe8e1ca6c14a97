// Assembly: the sparse Hessian is the dense sum of the element Hessians, and results do not depend on the number
// of threads (bitwise).
#include <bendlab/energies/core/objective.hpp>

#include <omp.h>

#include <random>

#include <catch2/catch.hpp>

#include <bendlab/energies/bending/discrete_shells.hpp>
#include <bendlab/energies/membrane/stvk_triangle.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/topology.hpp>

#include "test_support.hpp"

using namespace bendlab;

namespace {

struct Sheet {
  TriangleMesh mesh;
  MeshTopology topology;
  Material material;
  Objective objective;
  Eigen::VectorXd x;  // a random deformed state
};

std::unique_ptr<Sheet> make_sheet(int n) {
  auto s = std::unique_ptr<Sheet>(new Sheet{make_rectangle(1.0, 0.8, n, n, TriangulationPattern::Jittered, 0.25, 5),
                                            {}, {}, Objective(0), {}});
  s->topology = build_topology(s->mesh.F, s->mesh.num_vertices());
  s->objective = Objective(s->mesh.num_vertices());
  const ModelContext context{s->mesh, s->topology, s->material};
  s->objective.add_term(make_stvk_term(context));
  s->objective.add_term(make_discrete_shells_term(context));
  std::mt19937 rng(11);
  s->x = test::perturbed(as_dof_vector(s->mesh.V), 0.3 / n, rng);
  return s;
}

// Dense sum of element Hessians of one term, from the element evaluator directly.
template <class E>
void add_dense(const TermBase& base, const Eigen::VectorXd& x, Eigen::MatrixXd& dense, Eigen::VectorXd& grad) {
  const auto& term = dynamic_cast<const Term<E>&>(base);
  constexpr int n = ElementTraits<E>::kNumVertices;
  for (int e = 0; e < term.num_elements(); ++e) {
    typename ElementTraits<E>::DofVector g;
    typename ElementTraits<E>::DofMatrix h;
    ElementEvaluator<E>::hessian(term.gather(x, e), term.rests()[e], term.params(), g, h);
    const auto& s = term.stencils()[e];
    for (int a = 0; a < n; ++a) {
      grad.segment<3>(3 * s[a]) += g.template segment<3>(3 * a);
      for (int b = 0; b < n; ++b) dense.block<3, 3>(3 * s[a], 3 * s[b]) += h.template block<3, 3>(3 * a, 3 * b);
    }
  }
}

}  // namespace

TEST_CASE("sparse Hessian equals the dense sum of element Hessians", "[energies][core]") {
  auto s = make_sheet(6);
  Eigen::VectorXd g;
  Eigen::SparseMatrix<double> h;
  const double e = s->objective.hessian(s->x, g, h);

  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(s->objective.num_dofs(), s->objective.num_dofs());
  Eigen::VectorXd grad = Eigen::VectorXd::Zero(s->objective.num_dofs());
  add_dense<StVKTriangle>(*s->objective.terms()[0], s->x, dense, grad);
  add_dense<DiscreteShells>(*s->objective.terms()[1], s->x, dense, grad);

  // The same numbers summed in a different order (colour order vs element order): equal up to a few ulps of
  // the largest entry.
  const Eigen::MatrixXd sparse = Eigen::MatrixXd(h);
  CHECK((sparse - dense).cwiseAbs().maxCoeff() <= 1e-13 * dense.cwiseAbs().maxCoeff());
  CHECK((g - grad).cwiseAbs().maxCoeff() <= 1e-13 * grad.cwiseAbs().maxCoeff());
  CHECK(e == Approx(s->objective.value(s->x)).epsilon(1e-14));
  // Exactly symmetric: element Hessians are symmetrised and blocks (a,b), (b,a) are written from one matrix.
  CHECK((sparse - sparse.transpose()).cwiseAbs().maxCoeff() == 0.0);
  // Every stored entry of the pattern belongs to a pair of vertices that share an element, so no entry of the
  // dense sum lies outside the pattern.
  Eigen::MatrixXd outside = dense;
  for (int k = 0; k < h.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(h, k); it; ++it) outside(it.row(), it.col()) = 0.0;
  CHECK(outside.cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("evaluation is bitwise identical for 1 and 2 threads", "[energies][core]") {
  auto s = make_sheet(12);
  const int saved = omp_get_max_threads();
  auto evaluate = [&](int threads) {
    omp_set_num_threads(threads);
    Eigen::VectorXd g;
    Eigen::SparseMatrix<double> h;
    const double e = s->objective.hessian(s->x, g, h, HessianOptions{true});
    Eigen::VectorXd g2;
    const double e2 = s->objective.gradient(s->x, g2);
    return std::tuple{e, g, Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(h.valuePtr(), h.nonZeros())), e2, g2};
  };
  const auto one = evaluate(1);
  const auto two = evaluate(2);
  omp_set_num_threads(saved);
  CHECK(std::get<0>(one) == std::get<0>(two));
  CHECK((std::get<1>(one).array() == std::get<1>(two).array()).all());
  CHECK((std::get<2>(one).array() == std::get<2>(two).array()).all());
  CHECK(std::get<3>(one) == std::get<3>(two));
  CHECK((std::get<4>(one).array() == std::get<4>(two).array()).all());
}

TEST_CASE("PSD projection makes the assembled Hessian positive semidefinite", "[energies][core]") {
  auto s = make_sheet(4);
  Eigen::VectorXd g;
  Eigen::SparseMatrix<double> exact, projected;
  s->objective.hessian(s->x, g, exact);
  s->objective.hessian(s->x, g, projected, HessianOptions{true});
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig_exact{Eigen::MatrixXd(exact)};
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig_projected{Eigen::MatrixXd(projected)};
  const double scale = eig_exact.eigenvalues().cwiseAbs().maxCoeff();
  // The random state is far from rest, so the exact Hessian is indefinite; the projected one is PSD up to the
  // round-off of the eigen-decomposition (a few ε of the largest eigenvalue).
  CHECK(eig_exact.eigenvalues().minCoeff() < -1e-6 * scale);
  CHECK(eig_projected.eigenvalues().minCoeff() >= -1e-12 * scale);
}

TEST_CASE("Objective rejects a DOF vector of the wrong size", "[energies][core]") {
  auto s = make_sheet(2);
  Eigen::VectorXd g;
  REQUIRE_THROWS_AS(s->objective.gradient(Eigen::VectorXd::Zero(5), g), PreconditionError);
}
