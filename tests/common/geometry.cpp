#include <bendlab/common/geometry.hpp>

#include <numbers>
#include <random>

#include <catch2/catch.hpp>

using namespace bendlab;

namespace {
// The unit hinge of topology.hpp: edge (0,0,0)–(1,0,0), apex x2 in the z = 0 plane (normal +z), apex x3 rotated
// about the edge by α below the plane — a "mountain" fold by α.
std::array<Eigen::Vector3d, 4> folded_hinge(double alpha) {
  return {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0.5, 1, 0),
          Eigen::Vector3d(0.5, -std::cos(alpha), -std::sin(alpha))};
}
}  // namespace

TEST_CASE("hinge_angle is the signed fold angle, in the half-open interval from -pi to pi", "[energies][core]") {
  for (double alpha : {0.0, 1e-12, -1e-12, 0.3, -0.3, 1.5, -2.0, 3.1, -3.1, std::numbers::pi - 1e-9}) {
    const auto x = folded_hinge(alpha);
    // atan2 of exact sin/cos products: a few ulps.
    CHECK(hinge_angle<double>(x[0], x[1], x[2], x[3]) == Approx(alpha).margin(1e-14));
  }
  const auto x = folded_hinge(std::numbers::pi);
  CHECK(std::abs(hinge_angle<double>(x[0], x[1], x[2], x[3])) == Approx(std::numbers::pi).margin(1e-14));
}

TEST_CASE("Jet gradient of hinge_angle equals the closed form", "[energies][core]") {
  // Closed form (docs/design.md, "The hinge and its angle"; equal to Bridson et al. 2003's u-vectors):
  //   ∇x2 θ = −|e| N0/|N0|²,  ∇x3 θ = −|e| N1/|N1|²,
  //   ∇x0 θ = −(1−σ2)∇x2θ − (1−σ3)∇x3θ,  ∇x1 θ = −σ2∇x2θ − σ3∇x3θ,  σj = (xj − x0)·e/|e|².
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  using Jet = ceres::Jet<double, 12>;
  for (int trial = 0; trial < 20; ++trial) {
    auto x = folded_hinge(2.0 * u(rng) * 4);
    for (auto& p : x) p += Eigen::Vector3d(u(rng), u(rng), u(rng));
    std::array<Vec3<Jet>, 4> xj;
    for (int k = 0; k < 4; ++k)
      for (int c = 0; c < 3; ++c) xj[k][c] = Jet(x[k][c], 3 * k + c);
    const Jet theta = hinge_angle<Jet>(xj[0], xj[1], xj[2], xj[3]);

    const Eigen::Vector3d e = x[1] - x[0];
    const Eigen::Vector3d n0 = e.cross(x[2] - x[0]);
    const Eigen::Vector3d n1 = (x[0] - x[1]).cross(x[3] - x[1]);
    const double s2 = (x[2] - x[0]).dot(e) / e.squaredNorm();
    const double s3 = (x[3] - x[0]).dot(e) / e.squaredNorm();
    const Eigen::Vector3d g2 = -e.norm() * n0 / n0.squaredNorm();
    const Eigen::Vector3d g3 = -e.norm() * n1 / n1.squaredNorm();
    const Eigen::Vector3d g0 = -(1 - s2) * g2 - (1 - s3) * g3;
    const Eigen::Vector3d g1 = -s2 * g2 - s3 * g3;
    Eigen::Matrix<double, 12, 1> expected;
    expected << g0, g1, g2, g3;
    // Both are exact formulas evaluated in double: agreement to ~1e-13 relative (condition of the hinge).
    CHECK((theta.v - expected).norm() <= 1e-12 * expected.norm());
  }
}

TEST_CASE("wrap_angle keeps differences in the half-open interval from -pi to pi", "[energies][core]") {
  constexpr double pi = std::numbers::pi;
  CHECK(wrap_angle(pi + 0.1) == Approx(-pi + 0.1));
  CHECK(wrap_angle(-pi - 0.1) == Approx(pi - 0.1));
  CHECK(wrap_angle(0.5) == 0.5);
  CHECK(wrap_angle(-pi) == Approx(pi));
}

TEST_CASE("cotangent and triangle_area of a right isosceles triangle", "[energies][core]") {
  const Eigen::Vector3d u(1, 0, 0), v(0, 1, 0), w(1, 1, 0);
  CHECK(triangle_area<double>(u, v) == Approx(0.5));
  CHECK(cotangent<double>(u, v) == Approx(0.0).margin(1e-16));  // 90°
  CHECK(cotangent<double>(u, w) == Approx(1.0));                // 45°
}
