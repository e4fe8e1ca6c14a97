#pragma once
// Shared helpers of the energy tests: random configurations, rigid motions, single-element objectives, and the
// one property check that every element energy must pass (derivatives, rigid-motion invariance).

#include <memory>
#include <random>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include <bendlab/energies/core/derivative_check.hpp>
#include <bendlab/energies/core/objective.hpp>
#include <bendlab/energies/core/term.hpp>

namespace bendlab::test {

/// A uniformly random rotation (from a random unit quaternion).
inline Eigen::Matrix3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
  return q.normalized().toRotationMatrix();
}

/// x ↦ R x + t applied to every vertex of a DOF vector.
inline Eigen::VectorXd rigid_motion(const Eigen::VectorXd& x, const Eigen::Matrix3d& r, const Eigen::Vector3d& t) {
  Eigen::VectorXd y(x.size());
  for (int i = 0; i < x.size() / 3; ++i) y.segment<3>(3 * i) = r * x.segment<3>(3 * i) + t;
  return y;
}

/// x plus independent uniform perturbations in [−amplitude, amplitude].
inline Eigen::VectorXd perturbed(const Eigen::VectorXd& x, double amplitude, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  Eigen::VectorXd y = x;
  for (int i = 0; i < y.size(); ++i) y[i] += u(rng);
  return y;
}

/// An objective holding a single element of energy E: vertices 0 … N−1, rest state `rest`.
template <class E>
Objective single_element_objective(const Eigen::VectorXd& rest, const typename E::Params& params) {
  constexpr int n = ElementTraits<E>::kNumVertices;
  std::array<int, n> stencil;
  for (int k = 0; k < n; ++k) stencil[k] = k;
  Objective objective(n);
  objective.add_term(std::make_unique<Term<E>>("element", std::vector{stencil}, rest, params));
  return objective;
}

/// Asserts that the derivative check passes at x, printing its table when it does not.
inline void require_derivatives_pass(const Objective& objective, const Eigen::VectorXd& x,
                                     const DerivativeCheckOptions& options = {}) {
  const DerivativeCheckReport report = check_derivatives(objective, x, options);
  INFO(report.log());
  CHECK(report.gradient.passed);
  CHECK(report.hessian.passed);
  CHECK(report.hessian_gradient.passed);
  CHECK(report.central_difference_passed);
  REQUIRE(report.passed);
}

/// Asserts rigid-motion invariance of `objective` at x: the energy is unchanged under a random rotation plus
/// translation (relative 1e-12: a few ulps per operation over the ~100 operations of an element energy), and the
/// gradient carries no net force and no net torque (relative to |x|·|g|, same reason).
inline void require_rigid_motion_invariance(const Objective& objective, const Eigen::VectorXd& x,
                                            std::mt19937& rng) {
  const double e0 = objective.value(x);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::Matrix3d r = random_rotation(rng);
    const Eigen::Vector3d t = Eigen::Vector3d::Random();
    const double e1 = objective.value(rigid_motion(x, r, t));
    CHECK(std::abs(e1 - e0) <= 1e-12 * std::max(std::abs(e0), 1e-300) + 1e-300);
  }
  Eigen::VectorXd g;
  objective.gradient(x, g);
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
  double scale = 0.0;
  for (int i = 0; i < x.size() / 3; ++i) {
    force += g.segment<3>(3 * i);
    torque += x.segment<3>(3 * i).cross(g.segment<3>(3 * i));
    scale += x.segment<3>(3 * i).norm() * g.segment<3>(3 * i).norm();
  }
  CHECK(force.norm() <= 1e-12 * g.cwiseAbs().sum() + 1e-300);
  CHECK(torque.norm() <= 1e-12 * scale + 1e-300);
}

}  // namespace bendlab::test
