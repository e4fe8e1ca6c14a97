// The hand-derived Hessians of bench/hand_derived.hpp (the benchmark yardstick) equal the AD core's, and the
// alternative AD strategies of bench/strategies.hpp equal it too, so that the benchmarks compare equal work.
#include <random>

#include <catch2/catch.hpp>

#include <bendlab/energies/core/element_energy.hpp>

#include "bench/hand_derived.hpp"
#include "bending/fixtures.hpp"
#include "test_support.hpp"

using namespace bendlab;

namespace {

// Relative difference max|a − b| / max|b|. The tolerance 1e-10 (issue 7) sits far above the round-off of both
// computations (a few hundred operations on O(1)-conditioned quantities: ~1e-14 relative) and far below any
// formula error (a wrong term changes entries at O(1) relative).
template <class A, class B>
double relative_difference(const A& a, const B& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

constexpr double kTolerance = 1e-10;

// Compares value, gradient and Hessian of `hand` with the core's at q.
template <class E, class Hand>
void require_equal_to_core(const Eigen::VectorXd& rest_x, const Eigen::VectorXd& x, Hand hand) {
  using Tr = ElementTraits<E>;
  const typename E::Params params = E::Params::from(Material{});
  const typename E::Rest rest = E::make_rest(rest_x, params);
  const typename Tr::DofVector q = x;
  typename Tr::DofVector g, g_ref, g_alt;
  typename Tr::DofMatrix h, h_ref, h_alt;
  const double e = hand(q, rest, params, g, h);
  const double e_ref = ElementEvaluator<E>::hessian(q, rest, params, g_ref, h_ref);
  // Near a stationary state (the rest state) energy and gradient are round-off, with no relative digits: they
  // are compared on the scales H ℓ² and H ℓ that a change of the positions by the element size ℓ gives them.
  double size = 0.0;
  for (int i = 3; i < Tr::kNumDofs; ++i) size = std::max(size, std::abs(q[i] - q[i % 3]));
  const double h_max = h_ref.cwiseAbs().maxCoeff();
  CHECK(std::abs(e - e_ref) <= kTolerance * std::max(std::abs(e_ref), h_max * size * size));
  CHECK((g - g_ref).cwiseAbs().maxCoeff() <= kTolerance * std::max(g_ref.cwiseAbs().maxCoeff(), h_max * size));
  CHECK(relative_difference(h, h_ref) <= kTolerance);
  // The alternative strategies measured in bench/ compute the same derivatives.
  bench::nested_jet_full<E>(q, rest, params, g_alt, h_alt);
  CHECK(relative_difference(h_alt, h_ref) <= kTolerance);
  bench::nested_jet_reduced<E>(q, rest, params, g_alt, h_alt);
  CHECK(relative_difference(h_alt, h_ref) <= kTolerance);
  bench::second_order_base<E>(q, rest, params, g_alt, h_alt);
  CHECK(relative_difference(h_alt, h_ref) <= kTolerance);
  // The core's Hessian is exactly symmetric, as assembled Hessians must be (tests/energies/core/objective.cpp).
  CHECK((h_ref - h_ref.transpose()).cwiseAbs().maxCoeff() == 0.0);
  std::mt19937 rng(7);
  const typename Tr::DofVector d = test::perturbed(Eigen::VectorXd::Zero(Tr::kNumDofs), 1.0, rng);
  typename Tr::DofVector hd;
  bench::hessian_vector<E>(q, d, rest, params, hd);
  CHECK(relative_difference(hd, h_ref * d) <= kTolerance);
}

}  // namespace

TEST_CASE("hand-derived GH+03 hinge Hessian equals the AD core", "[energies][core][bench]") {
  std::mt19937 rng(11);
  // Flat and curved rests; random states, and the hard cases flat (θ = 0) and near the fold (θ → π).
  for (double rest_angle : {0.0, 0.4, -1.2}) {
    const Eigen::VectorXd rest = test::hinge(rest_angle);
    for (int trial = 0; trial < 4; ++trial) {
      INFO("rest angle " << rest_angle << ", trial " << trial);
      require_equal_to_core<DiscreteShells>(rest, test::perturbed(rest, 3e-3, rng), bench::discrete_shells_hand);
    }
    for (double angle : {0.0, 2.0, 3.1}) {
      INFO("rest angle " << rest_angle << ", angle " << angle);
      require_equal_to_core<DiscreteShells>(rest, test::hinge(angle), bench::discrete_shells_hand);
    }
  }
}

TEST_CASE("hand-derived StVK triangle Hessian equals the AD core", "[energies][core][bench]") {
  std::mt19937 rng(12);
  Eigen::VectorXd rest(9);
  rest << 0, 0, 0, 0.01, 0, 0, 0.004, 0.009, 0;
  // Stretched, compressed and rotated-and-sheared states, and the rest state itself (zero stress).
  require_equal_to_core<StVKTriangle>(rest, rest, bench::stvk_hand);
  for (double amplitude : {1e-4, 3e-3, 8e-3}) {
    for (int trial = 0; trial < 4; ++trial) {
      INFO("amplitude " << amplitude << ", trial " << trial);
      const Eigen::VectorXd x = test::rigid_motion(test::perturbed(rest, amplitude, rng),
                                                   test::random_rotation(rng), Eigen::Vector3d(0.1, -0.2, 0.3));
      require_equal_to_core<StVKTriangle>(rest, x, bench::stvk_hand);
    }
  }
}
