// The closed-form derivatives of the core's primitives (src/energies/core/primitives.hpp) against AD of their
// templated definitions, and the element evaluator's chain rule through them against AD of the whole energy.
#include <random>

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include <bendlab/energies/bending/baraff_witkin.hpp>
#include <bendlab/energies/bending/discrete_shells.hpp>
#include <bendlab/energies/bending/volino.hpp>
#include <bendlab/energies/core/element_energy.hpp>
#include <bendlab/energies/membrane/stvk_triangle.hpp>

#include "bending/fixtures.hpp"
#include "test_support.hpp"

using namespace bendlab;

namespace {

// Relative difference max|a − b| / max|b|. 1e-10: both sides are a few hundred operations on O(1)-conditioned
// quantities (round-off ~1e-14 relative); a wrong term in a closed form changes entries at O(1) relative.
constexpr double kTolerance = 1e-10;

template <class A, class B>
double relative_difference(const A& a, const B& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

// y, ∂y/∂z and ∂²y_k/∂z² of primitive P at z by the second-order scalar through P::from_base.
template <class P, class Rest>
void require_closed_form_equals_ad(const Eigen::Matrix<double, P::Base::kNumVariables, 1>& z, const Rest& rest) {
  constexpr int kZ = P::Base::kNumVariables;
  using Scalar = SecondOrder<kZ>;
  Eigen::Matrix<Scalar, kZ, 1> zs;
  for (int i = 0; i < kZ; ++i) zs[i] = Scalar(z[i], i);
  const auto ys = P::template from_base<Scalar>(zs, rest);
  const auto lin = P::linearize(z, rest, true);
  Eigen::Matrix<double, P::kNumVariables, kZ> jacobian_ad;
  for (int k = 0; k < P::kNumVariables; ++k) {
    // The same expression, rounded differently (the second-order scalar divides through reciprocals): a few
    // ulps of O(1) quantities (θ in rad; C of O(1) deformation gradients).
    CHECK(std::abs(lin.y[k] - ys[k].a) <= 1e-14 * std::max(1.0, std::abs(ys[k].a)));
    for (int i = 0; i < kZ; ++i) jacobian_ad(k, i) = ys[k].g[i];
  }
  CHECK(relative_difference(P::jacobian_in_base(lin), jacobian_ad) <= kTolerance);
  // The chain rule with random outer derivatives gy, hy: Jᵀ hy J + Σ gy_k ∇²y_k against the AD Hessians.
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  Eigen::Matrix<double, P::kNumVariables, 1> gy;
  Eigen::Matrix<double, P::kNumVariables, P::kNumVariables> hy;
  for (int k = 0; k < P::kNumVariables; ++k) gy[k] = normal(rng);
  for (int k = 0; k < P::kNumVariables; ++k)
    for (int l = k; l < P::kNumVariables; ++l) hy(k, l) = hy(l, k) = normal(rng);
  Eigen::Matrix<double, kZ, kZ> expected = jacobian_ad.transpose() * hy * jacobian_ad;
  for (int k = 0; k < P::kNumVariables; ++k)
    for (int i = 0; i < kZ; ++i)
      for (int j = i; j < kZ; ++j) {
        const double second = gy[k] * ys[k].h[Scalar::packed_index(i, j)];
        expected(i, j) += second;
        if (j != i) expected(j, i) += second;
      }
  const auto h = P::hessian_in_base(lin, gy, hy, false);
  CHECK(relative_difference(h, expected) <= kTolerance);
  CHECK((h - h.transpose()).cwiseAbs().maxCoeff() == 0.0);  // assembled Hessians must be exactly symmetric
  CHECK(relative_difference(P::gradient_in_base(lin, gy), (jacobian_ad.transpose() * gy).eval()) <= kTolerance);
}

// The element evaluator through the primitive against the second-order scalar through the whole energy
// (InBaseVariables: AD differentiates the primitive too), at the DOFs x.
template <class E>
void require_evaluator_equals_ad(const Eigen::VectorXd& rest_x, const Eigen::VectorXd& x) {
  using Tr = ElementTraits<E>;
  const typename E::Params params = E::Params::from(Material{});
  const typename E::Rest rest = E::make_rest(rest_x, params);
  const typename Tr::DofVector q = x;
  typename Tr::DofVector g, g_ad, g_first;
  typename Tr::DofMatrix h, h_ad;
  const double e = ElementEvaluator<E>::hessian(q, rest, params, g, h);
  const double e_ad = ElementEvaluator<InBaseVariables<E>>::hessian(q, rest, params, g_ad, h_ad);
  const double e_first = ElementEvaluator<E>::gradient(q, rest, params, g_first);
  // At the rest state energy and gradient are round-off: compared on the scales H·ℓ² and H·ℓ that moving the
  // positions by the element size ℓ = 1 cm gives them (the fixtures' size).
  const double h_max = h_ad.cwiseAbs().maxCoeff();
  const double e_scale = std::max(std::abs(e_ad), 1e-4 * h_max);
  CHECK(std::abs(e - e_ad) <= kTolerance * e_scale);
  CHECK(std::abs(e_first - e_ad) <= kTolerance * e_scale);
  const double g_scale = std::max(g_ad.cwiseAbs().maxCoeff(), 0.01 * h_max);
  CHECK((g - g_ad).cwiseAbs().maxCoeff() <= kTolerance * g_scale);
  CHECK((g_first - g_ad).cwiseAbs().maxCoeff() <= kTolerance * g_scale);
  CHECK(relative_difference(h, h_ad) <= kTolerance);
  CHECK((h - h.transpose()).cwiseAbs().maxCoeff() == 0.0);
}

// The smallest eigenvalue of h relative to its largest magnitude.
template <int K>
double relative_min_eigenvalue(const Eigen::Matrix<double, K, K>& h) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, K, K>> eig(h);
  return eig.eigenvalues().minCoeff() / eig.eigenvalues().cwiseAbs().maxCoeff();
}

Eigen::VectorXd triangle_rest() {
  Eigen::VectorXd rest(9);
  rest << 0, 0, 0, 0.01, 0, 0, 0.004, 0.009, 0;
  return rest;
}

}  // namespace

TEST_CASE("HingeAngle: closed-form derivatives of θ equal AD of hinge_angle", "[energies][core][primitives]") {
  std::mt19937 rng(21);
  const DiscreteShells::Rest unused{};
  // Generic hinges, and the hard cases flat (θ = 0 exactly), near and at a full fold (θ → π), negative folds.
  for (double angle : {0.0, 1e-9, 0.3, -0.8, 2.0, 3.1, -3.14159, std::numbers::pi}) {
    for (int trial = 0; trial < 3; ++trial) {
      INFO("angle " << angle << ", trial " << trial);
      const Eigen::VectorXd x = trial == 0 ? test::hinge(angle) : test::perturbed(test::hinge(angle), 2e-3, rng);
      const Eigen::Matrix<double, 9, 1> z = EdgeVectorsFromFirst<4>::jacobian(unused) * Eigen::Matrix<double, 12, 1>(x);
      require_closed_form_equals_ad<HingeAngle>(z, unused);
    }
  }
}

TEST_CASE("RightCauchyGreen: closed-form derivatives of C equal AD of FᵀF", "[energies][core][primitives]") {
  std::mt19937 rng(22);
  const TriangleRest unused{};
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 8; ++trial) {
    Eigen::Matrix<double, 6, 1> f;
    for (int i = 0; i < 6; ++i) f[i] = normal(rng);
    require_closed_form_equals_ad<RightCauchyGreen>(f, unused);
  }
}

TEST_CASE("Hinge models through HingeAngle equal AD through the whole energy", "[energies][core][primitives]") {
  std::mt19937 rng(23);
  for (double rest_angle : {0.0, 0.4, -1.2}) {
    const Eigen::VectorXd rest = test::hinge(rest_angle);
    for (double angle : {rest_angle, 0.0, 2.0, -2.5}) {
      INFO("rest angle " << rest_angle << ", angle " << angle);
      const Eigen::VectorXd x = test::perturbed(test::hinge(angle), 1e-3, rng);
      require_evaluator_equals_ad<DiscreteShells>(rest, x);
      require_evaluator_equals_ad<BaraffWitkinBending>(rest, x);
      require_evaluator_equals_ad<VolinoBending>(rest, x);
    }
  }
}

TEST_CASE("StVK through RightCauchyGreen equals AD through F", "[energies][core][primitives]") {
  std::mt19937 rng(24);
  const Eigen::VectorXd rest = triangle_rest();
  require_evaluator_equals_ad<StVKTriangle>(rest, rest);
  for (double amplitude : {1e-4, 3e-3, 8e-3}) {
    for (int trial = 0; trial < 3; ++trial) {
      INFO("amplitude " << amplitude << ", trial " << trial);
      const Eigen::VectorXd x = test::rigid_motion(test::perturbed(rest, amplitude, rng), test::random_rotation(rng),
                                                   Eigen::Vector3d(0.1, -0.2, 0.3));
      require_evaluator_equals_ad<StVKTriangle>(rest, x);
    }
  }
}

TEST_CASE("Residual Jacobians through primitives satisfy Jᵀr = ∇E", "[energies][core][primitives]") {
  // E = ½|r|² gives ∇E = Jᵀ r exactly: an independent check of ResidualEvaluator's chain rule.
  std::mt19937 rng(25);
  const auto check = [](auto model, const Eigen::VectorXd& rest_x, const Eigen::VectorXd& x) {
    using E = decltype(model);
    using Tr = ElementTraits<E>;
    const typename E::Params params = E::Params::from(Material{});
    const typename E::Rest rest = E::make_rest(rest_x, params);
    const typename Tr::DofVector q = x;
    double r[E::kNumResiduals];
    Eigen::Matrix<double, E::kNumResiduals, Tr::kNumDofs, Eigen::RowMajor> j;
    ResidualEvaluator<E>::evaluate(q, rest, params, r, j.data());
    const Eigen::Matrix<double, E::kNumResiduals, 1> rv = Eigen::Map<Eigen::Matrix<double, E::kNumResiduals, 1>>(r);
    typename Tr::DofVector g;
    ElementEvaluator<E>::gradient(q, rest, params, g);
    CHECK(relative_difference((j.transpose() * rv).eval(), g) <= kTolerance);
  };
  for (int trial = 0; trial < 4; ++trial) {
    check(DiscreteShells{}, test::hinge(0.3), test::perturbed(test::hinge(1.1), 1e-3, rng));
    check(BaraffWitkinBending{}, test::hinge(-0.2), test::perturbed(test::hinge(0.7), 1e-3, rng));
    check(StVKTriangle{}, triangle_rest(), test::perturbed(triangle_rest(), 2e-3, rng));
  }
}

TEST_CASE("PSD handling through primitives: PSD, and exact where the curvature term allows", "[energies][core][primitives]") {
  std::mt19937 rng(26);
  // 1e-12 relative: the eigenvalues of a PSD matrix assembled from ~100 products come out at −1e-15 or so.
  constexpr double kPsdTolerance = 1e-12;
  const DiscreteShells::Params hinge_params = DiscreteShells::Params::from(Material{});
  for (double angle : {0.0, 0.9, -2.0, 3.0}) {
    const Eigen::VectorXd rest_x = test::hinge(0.3);
    const DiscreteShells::Rest rest = DiscreteShells::make_rest(rest_x, hinge_params);
    const Eigen::Matrix<double, 12, 1> q = test::perturbed(test::hinge(angle), 1e-3, rng);
    Eigen::Matrix<double, 12, 1> g, g_exact;
    Eigen::Matrix<double, 12, 12> h, h_exact;
    ElementEvaluator<DiscreteShells>::hessian(q, rest, hinge_params, g, h, true);
    ElementEvaluator<DiscreteShells>::hessian(q, rest, hinge_params, g_exact, h_exact, false);
    CHECK(relative_min_eigenvalue<12>(h) >= -kPsdTolerance);
    CHECK(g == g_exact);  // projection changes the Hessian only
  }
  // At the rest angle ψ′ = 0: the Gauss–Newton matrix is the exact Hessian.
  {
    const Eigen::Matrix<double, 12, 1> q = test::hinge(0.3);
    const DiscreteShells::Rest rest = DiscreteShells::make_rest(q, hinge_params);
    Eigen::Matrix<double, 12, 1> g;
    Eigen::Matrix<double, 12, 12> h, h_exact;
    ElementEvaluator<DiscreteShells>::hessian(q, rest, hinge_params, g, h, true);
    ElementEvaluator<DiscreteShells>::hessian(q, rest, hinge_params, g, h_exact, false);
    CHECK(relative_difference(h, h_exact) <= kTolerance);
  }
  // StVK: stretched (tension: M PSD, projection exact) and compressed (M indefinite: projected, PSD).
  const StVKTriangle::Params stvk_params = StVKTriangle::Params::from(Material{});
  const Eigen::VectorXd rest_x = triangle_rest();
  const StVKTriangle::Rest rest = StVKTriangle::make_rest(rest_x, stvk_params);
  for (double stretch : {1.05, 0.9, 0.5}) {
    INFO("stretch " << stretch);
    Eigen::VectorXd x = rest_x;
    x[3] *= stretch;  // x1 moves along the edge: stretch < 1 compresses the triangle along x
    x[6] *= stretch;
    const Eigen::Matrix<double, 9, 1> q = test::perturbed(x, 1e-5, rng);
    Eigen::Matrix<double, 9, 1> g;
    Eigen::Matrix<double, 9, 9> h, h_exact;
    ElementEvaluator<StVKTriangle>::hessian(q, rest, stvk_params, g, h, true);
    ElementEvaluator<StVKTriangle>::hessian(q, rest, stvk_params, g, h_exact, false);
    CHECK(relative_min_eigenvalue<9>(h) >= -kPsdTolerance);
    if (stretch > 1.0) {
      CHECK(relative_difference(h, h_exact) <= kTolerance);
    } else {
      CHECK(relative_min_eigenvalue<9>(h_exact) < -1e-6);  // the case is a real test: the exact H is indefinite
    }
  }
}

TEST_CASE("RightCauchyGreen::project_to_psd_2x2 equals the eigen-solver's projection", "[energies][core][primitives]") {
  std::mt19937 rng(27);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Matrix2d m;
    m(0, 0) = normal(rng);
    m(1, 1) = trial % 5 == 0 ? m(0, 0) : normal(rng);  // repeated diagonal: the eigenvector formulas' edge case
    m(0, 1) = m(1, 0) = trial % 7 == 0 ? 0.0 : normal(rng);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(m);
    const Eigen::Matrix2d expected =
        eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).asDiagonal() * eig.eigenvectors().transpose();
    const Eigen::Matrix2d p = RightCauchyGreen::project_to_psd_2x2(m);
    // Absolute on the scale of m: a projection that keeps nothing is exactly 0.
    INFO("m = " << m);
    CHECK((p - expected).cwiseAbs().maxCoeff() <= 1e-14 * m.cwiseAbs().maxCoeff());
  }
}
