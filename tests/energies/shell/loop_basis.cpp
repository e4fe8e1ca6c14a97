// The regular Loop patch basis (src/energies/shell/loop_basis.hpp), checked by the properties that define a
// quartic box-spline patch rather than against the polynomial listing it was typed from.

#include <array>
#include <cmath>
#include <map>
#include <random>

#include <catch2/catch.hpp>

#include <bendlab/energies/shell/loop_basis.hpp>

using namespace bendlab;

namespace {

// Sample points of the patch triangle, corners, edges and interior.
std::vector<std::array<double, 2>> sample_points() {
  std::vector<std::array<double, 2>> points;
  for (int i = 0; i <= 6; ++i)
    for (int j = 0; i + j <= 6; ++j) points.push_back({i / 6.0, j / 6.0});
  points.push_back({0.137, 0.291});
  return points;
}

// Round-off of sums of 12 terms of size ≤ 1 (values) or ≤ ~10 (second derivatives): a few ulps of 10.
constexpr double kTolerance = 1e-13;

}  // namespace

TEST_CASE("Loop basis: partition of unity and linear precision", "[energies][shell]") {
  for (const auto& [v, w] : sample_points()) {
    const LoopBasis b = loop_box_spline_basis(v, w);
    INFO("(v, w) = (" << v << ", " << w << ")");
    CHECK(b.value.sum() == Approx(1.0).margin(kTolerance));
    CHECK(b.value.minCoeff() >= -kTolerance);  // box splines are non-negative
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    Eigen::Matrix2d jacobian = Eigen::Matrix2d::Zero();
    for (int i = 0; i < 12; ++i) {
      const Eigen::Vector2d lattice(kLoopPatchLattice[i][0], kLoopPatchLattice[i][1]);
      position += b.value[i] * lattice;
      jacobian += lattice * b.first.row(i);
    }
    // Σ N_I (α_I, β_I) = (v, w): the lattice positions of the listing are the right ones.
    CHECK(position[0] == Approx(v).margin(kTolerance));
    CHECK(position[1] == Approx(w).margin(kTolerance));
    CHECK((jacobian - Eigen::Matrix2d::Identity()).norm() <= kTolerance);
    CHECK(b.first.colwise().sum().norm() <= kTolerance);
    CHECK(b.second.colwise().sum().norm() <= kTolerance);
  }
}

TEST_CASE("Loop basis: exact first and second derivatives of quadratics", "[energies][shell]") {
  // Box splines reproduce quadratics up to a constant (Σ N_I q(x_I) = q(x) + c, c from the spline's second
  // moments), so the derivatives of the interpolant of any quadratic are exact: what makes the curvature exact.
  const std::array<std::array<double, 6>, 3> quadratics = {{{0.3, -1.2, 0.7, 2.0, -0.5, 1.5},
                                                            {0, 0, 0, 1, 0, 0},
                                                            {0, 0, 0, 0, 1, 0}}};
  for (const auto& c : quadratics) {
    // q(α, β) = c0 + c1 α + c2 β + c3 α² + c4 αβ + c5 β²
    const auto q = [&](double a, double b) { return c[0] + c[1] * a + c[2] * b + c[3] * a * a + c[4] * a * b + c[5] * b * b; };
    double offset = 0.0;
    for (const auto& [v, w] : sample_points()) {
      const LoopBasis b = loop_box_spline_basis(v, w);
      double s = 0.0, sv = 0.0, sw = 0.0, svv = 0.0, svw = 0.0, sww = 0.0;
      for (int i = 0; i < 12; ++i) {
        const double qi = q(kLoopPatchLattice[i][0], kLoopPatchLattice[i][1]);
        s += b.value[i] * qi;
        sv += b.first(i, 0) * qi;
        sw += b.first(i, 1) * qi;
        svv += b.second(i, 0) * qi;
        svw += b.second(i, 1) * qi;
        sww += b.second(i, 2) * qi;
      }
      INFO("(v, w) = (" << v << ", " << w << ")");
      CHECK(sv == Approx(c[1] + 2.0 * c[3] * v + c[4] * w).margin(kTolerance));
      CHECK(sw == Approx(c[2] + c[4] * v + 2.0 * c[5] * w).margin(kTolerance));
      CHECK(svv == Approx(2.0 * c[3]).margin(kTolerance));
      CHECK(svw == Approx(c[4]).margin(kTolerance));
      CHECK(sww == Approx(2.0 * c[5]).margin(kTolerance));
      // …and the value is off by one constant over the whole patch.
      if (v == 0.0 && w == 0.0) offset = s - q(v, w);
      CHECK(s - q(v, w) == Approx(offset).margin(kTolerance));
    }
  }
}

TEST_CASE("Loop basis: valence-6 limit mask at a corner", "[energies][shell]") {
  // The limit position of a valence-6 vertex is ½ x + (1/12) Σ neighbours (Loop 1987; Hoppe et al., SIGGRAPH 94,
  // limit mask χ = 1/(3/(8β) + n) with β = 1/16, n = 6).
  const LoopBasis b = loop_box_spline_basis(0.0, 0.0);
  for (int i = 0; i < 12; ++i) {
    const int a = kLoopPatchLattice[i][0], c = kLoopPatchLattice[i][1];
    const bool centre = a == 0 && c == 0;
    const bool neighbour = !centre && std::abs(a) <= 1 && std::abs(c) <= 1 && std::abs(a + c) <= 1;
    INFO("control vertex " << i << " at (" << a << ", " << c << ")");
    CHECK(b.value[i] == Approx(centre ? 0.5 : neighbour ? 1.0 / 12.0 : 0.0).margin(kTolerance));
  }
}

TEST_CASE("Loop basis: C2 continuity across each patch edge", "[energies][shell]") {
  // Random values on the lattice. The patch across each edge of the standard triangle is its image under the
  // point reflection x ↦ 2m − x through the edge midpoint m (a symmetry of the triangular lattice that maps the
  // "up" triangle onto the neighbouring "down" one), so its surface at x is Σ N_I(2m − x) f(2m − x_I): value and
  // second derivatives keep their sign, first derivatives flip.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::map<std::pair<int, int>, double> f;
  for (int a = -4; a <= 5; ++a)
    for (int c = -4; c <= 5; ++c) f[{a, c}] = u(rng);
  const auto surface = [&](const Eigen::Vector2d& m2, double v, double w, bool reflected) {
    const Eigen::Vector2d p = reflected ? Eigen::Vector2d(m2 - Eigen::Vector2d(v, w)) : Eigen::Vector2d(v, w);
    const LoopBasis b = loop_box_spline_basis(p[0], p[1]);
    Eigen::Matrix<double, 6, 1> s = Eigen::Matrix<double, 6, 1>::Zero();
    for (int i = 0; i < 12; ++i) {
      int a = kLoopPatchLattice[i][0], c = kLoopPatchLattice[i][1];
      if (reflected) {
        a = static_cast<int>(m2[0]) - a;
        c = static_cast<int>(m2[1]) - c;
      }
      const double fi = f.at({a, c});
      s[0] += b.value[i] * fi;
      s.segment<2>(1) += (reflected ? -1.0 : 1.0) * fi * b.first.row(i).transpose();
      s.segment<3>(3) += fi * b.second.row(i).transpose();
    }
    return s;
  };
  // Edges w = 0, v = 0 and u = 0 with twice their midpoints.
  const std::array<std::pair<Eigen::Vector2d, Eigen::Vector2d>, 3> edges = {
      {{Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 0)}, {Eigen::Vector2d(0, 1), Eigen::Vector2d(0, 1)},
       {Eigen::Vector2d(1, 1), Eigen::Vector2d(1, -1)}}};
  for (const auto& [m2, direction] : edges)
    for (double t : {0.1, 0.37, 0.8}) {
      const Eigen::Vector2d start = m2 == Eigen::Vector2d(1, 1) ? Eigen::Vector2d(0, 1) : Eigen::Vector2d(0, 0);
      const Eigen::Vector2d p = start + t * direction;
      const Eigen::Matrix<double, 6, 1> inside = surface(m2, p[0], p[1], false);
      const Eigen::Matrix<double, 6, 1> across = surface(m2, p[0], p[1], true);
      INFO("edge through (" << m2.transpose() / 2 << "), t = " << t << ": " << inside.transpose() << " vs "
                            << across.transpose());
      CHECK((inside - across).norm() <= 1e-12);  // values ≤ 1, second derivatives ≤ ~20: round-off
    }
}
