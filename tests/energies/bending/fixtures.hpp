#pragma once
// Shared fixtures of the bending-model tests: one hinge folded isometrically, one thread triple or flexion pair
// with a prescribed turning angle, and the cylinder-calibration convergence check of a hinge model on the
// equilateral lattice.

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include <bendlab/energies/calibration.hpp>
#include <bendlab/energies/model_check.hpp>
#include <bendlab/energies/registry.hpp>

namespace bendlab::test {

/// The hinge of topology.hpp with edge (0,0,0)–(ℓ,0,0), apex x2 = (0.45ℓ, 0.9ℓ, 0) and apex x3 = (0.6ℓ, −1.1ℓ, 0)
/// rotated about the edge by α below the plane: an isometric mountain fold, θ = α; ℓ = 1 cm.
/// Rest heights 0.9ℓ and 1.1ℓ, rest areas 0.45ℓ² and 0.55ℓ².
inline Eigen::VectorXd hinge(double alpha, double l = 0.01) {
  Eigen::VectorXd x(12);
  x << 0, 0, 0, l, 0, 0, 0.45 * l, 0.9 * l, 0, 0.6 * l, -1.1 * l * std::cos(alpha), -1.1 * l * std::sin(alpha);
  return x;
}

/// Three nodes x−, x0, x+ of a thread: segments of lengths a0 and a1, the second turned by φ in the xz-plane
/// (turning angle φ).
inline Eigen::VectorXd thread(double phi, double a0 = 0.01, double a1 = 0.01) {
  Eigen::VectorXd x(9);
  x << -a0, 0, 0, 0, 0, 0, a1 * std::cos(phi), 0, a1 * std::sin(phi);
  return x;
}

/// A unit grid node triple's ends, spaced d apart along x: a flexion spring of current length d.
inline Eigen::VectorXd spring(double d) {
  Eigen::VectorXd x(6);
  x << 0, 0, 0, d, 0, 0;
  return x;
}

/// Equilateral sheets (1 m × 1 m, edge 1/n, n = 8…64) rolled onto R = 0.5 m in three directions: for a hinge model
/// calibrated on the equilateral lattice the interior density is exact and the boundary strip without hinges
/// costs a share proportional to 1/n, so the error must fall at first order — observed order in [0.8, 1.2] (the
/// jagged cut of the rotated square moves it off 1; GH+03 measured 0.89–1.04) — and the order-1 Richardson
/// extrapolation must be within `tolerance` of 1. Returns the extrapolated ratios.
inline std::vector<double> require_equilateral_calibration(const std::string& id, double tolerance) {
  const ModelInfo& model = find_model(id);
  std::vector<double> extrapolated;
  for (double direction : {0.0, 0.25 * std::numbers::pi, 0.5 * std::numbers::pi}) {
    std::vector<double> ratios;
    for (int n : {8, 16, 32, 64})
      ratios.push_back(
          cylinder_calibration(model, calibration_sheet("equilateral", n), Material{}, 0.5, direction).ratio);
    for (std::size_t i = 1; i < ratios.size(); ++i) {
      const double order = std::log2(std::abs(1.0 - ratios[i - 1]) / std::abs(1.0 - ratios[i]));
      INFO(id << ": direction " << direction << ", n = " << (8 << i) << ": ratio " << ratios[i] << ", order "
              << order);
      CHECK(order >= 0.8);
      CHECK(order <= 1.2);
    }
    extrapolated.push_back(2.0 * ratios[3] - ratios[2]);
    CHECK(extrapolated.back() == Approx(1.0).margin(tolerance));
  }
  return extrapolated;
}

/// The cylinder ratio of grid model `id` on the square n × n grid of the unit square ("regular" rectangle), or on
/// a `width` × 1 m rectangle of n × n cells, rolled onto R = 0.5 m along direction ψ.
inline double grid_calibration(const std::string& id, int n, double direction, double width = 1.0) {
  const TriangleMesh sheet = make_rectangle(width, 1.0, n, n);
  const QuadGrid grid = quad_grid_view(n, n);
  return cylinder_calibration(find_model(id), sheet, Material{}, 0.5, direction, &grid).ratio;
}

/// The grid term of model `id` on the derivative-check sheet with its quad grid: what
/// `bendlab check-derivatives --model ID` runs, and must pass.
inline void require_grid_term_derivatives(const std::string& id) {
  const QuadGrid grid = derivative_check_grid();
  const DerivativeCheckReport r = check_model_derivatives(find_model(id), derivative_check_sheet(), Material{}, 1, &grid);
  INFO(r.log());
  CHECK(r.passed);
}

}  // namespace bendlab::test
