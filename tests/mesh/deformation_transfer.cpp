#include <bendlab/mesh/deformation_transfer.hpp>

#include <catch2/catch.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/mesh/generators.hpp>

using namespace bendlab;

namespace {
// Round-off of a few operations on O(1) numbers: 1e-14 is ~50 ulp.
constexpr double kRoundOff = 1e-14;

Eigen::Vector3d point(const Eigen::Vector3d& w, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                      const Eigen::Vector3d& c) {
  return w[0] * a + w[1] * b + w[2] * c;
}
}  // namespace

TEST_CASE("closest_point_barycentric: the foot of the perpendicular inside, the boundary outside",
          "[mesh][transfer]") {
  const Eigen::Vector3d a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  SECTION("above the interior: the projection") {
    const Eigen::Vector3d w = closest_point_barycentric({0.5, 0.25, 3.0}, a, b, c);
    CHECK((point(w, a, b, c) - Eigen::Vector3d(0.5, 0.25, 0)).norm() < kRoundOff);
    CHECK(w.sum() == Approx(1.0).margin(kRoundOff));
  }
  SECTION("beyond an edge: the foot on that edge") {
    const Eigen::Vector3d w = closest_point_barycentric({1.0, -1.0, 0.5}, a, b, c);
    CHECK((point(w, a, b, c) - Eigen::Vector3d(1, 0, 0)).norm() < kRoundOff);
    CHECK(w[2] == 0.0);
  }
  SECTION("beyond the hypotenuse") {
    const Eigen::Vector3d w = closest_point_barycentric({2.0, 2.0, 0.0}, a, b, c);
    CHECK((point(w, a, b, c) - Eigen::Vector3d(1, 1, 0)).norm() < kRoundOff);
  }
  SECTION("beyond a corner: the corner") {
    const Eigen::Vector3d w = closest_point_barycentric({-1.0, -3.0, 1.0}, a, b, c);
    CHECK((w - Eigen::Vector3d(1, 0, 0)).norm() < kRoundOff);
  }
  SECTION("a degenerate (collinear) triangle: the closest point of its segment") {
    const Eigen::Vector3d w = closest_point_barycentric({1.5, 1.0, 0.0}, a, b, Eigen::Vector3d(1, 0, 0));
    CHECK((point(w, a, b, Eigen::Vector3d(1, 0, 0)) - Eigen::Vector3d(1.5, 0, 0)).norm() < kRoundOff);
    CHECK((w.array() >= 0.0).all());
  }
}

TEST_CASE("transfer_deformation: affine deformations exactly, coincident vertices keep their positions",
          "[mesh][transfer]") {
  // Coarse 4 × 3 and fine 12 × 9 grids of the same 0.3 × 0.2 m sheet, so every fine vertex lies on the coarse
  // surface and every coarse vertex is a fine one. The piecewise-linear interpolant is exact for an affine map.
  const TriangleMesh coarse = make_rectangle(0.3, 0.2, 4, 3, TriangulationPattern::Alternating);
  const TriangleMesh fine = make_rectangle(0.3, 0.2, 12, 9, TriangulationPattern::CrissCross);
  Eigen::Matrix3d A;
  A << 0.9, 0.2, -0.1, 0.05, 1.1, 0.3, 0.4, -0.2, 0.7;
  const Eigen::RowVector3d t(0.01, -0.02, 0.5);
  const Positions deformed = (coarse.V * A.transpose()).rowwise() + t;
  const Positions moved = transfer_deformation(coarse, deformed, fine.V, 1e-12);
  const Positions exact = (fine.V * A.transpose()).rowwise() + t;
  CHECK((moved - exact).cwiseAbs().maxCoeff() < kRoundOff);

  SECTION("a nonlinear deformation: the coarse positions at the coincident vertices") {
    Positions bent = coarse.V;
    for (int v = 0; v < bent.rows(); ++v) bent(v, 2) = std::sin(20.0 * coarse.V(v, 0)) * coarse.V(v, 1);
    const Positions m = transfer_deformation(coarse, bent, fine.V, 1e-12);
    // Coarse node (i, j) is fine node (3i, 3j): vertex 3j·13 + 3i of the fine grid.
    for (int j = 0; j <= 3; ++j)
      for (int i = 0; i <= 4; ++i)
        CHECK((m.row(3 * j * 13 + 3 * i) - bent.row(j * 5 + i)).norm() < kRoundOff);
  }
}

TEST_CASE("transfer_deformation: a vertex off the source's rest surface keeps its own rest position plus the "
          "displacement of its closest point",
          "[mesh][transfer]") {
  // A fine disk's rim lies outside the coarse disk's inscribed polygon (by the sagitta); with a zero displacement
  // it must stay exactly at rest, not be pulled onto the coarse polygon.
  const TriangleMesh coarse = make_disk(0.15, 5);
  const TriangleMesh fine = make_disk(0.15, 10);
  const Positions moved = transfer_deformation(coarse, coarse.V, fine.V, 0.01);
  CHECK((moved - fine.V).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("transfer_deformation: refuses meshes of different surfaces and mismatched inputs", "[mesh][transfer]") {
  const TriangleMesh coarse = make_rectangle(0.3, 0.2, 4, 3, TriangulationPattern::Regular);
  Positions far = coarse.V;
  far(5, 2) = 0.05;  // 5 cm off the sheet
  CHECK_THROWS_WITH(transfer_deformation(coarse, coarse.V, far, 0.01),
                    Catch::Contains("vertex 5") && Catch::Contains("same rest surface"));
  CHECK_THROWS_WITH(transfer_deformation(coarse, coarse.V.topRows(3), coarse.V, 0.01),
                    Catch::Contains("deformed positions"));
  CHECK_THROWS_AS(transfer_deformation(coarse, coarse.V, coarse.V, -1.0), ParameterError);
}
