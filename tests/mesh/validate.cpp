#include <bendlab/mesh/validate.hpp>

#include <limits>

#include <catch2/catch.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/mesh/generators.hpp>

using namespace bendlab;
using Catch::Matchers::Contains;

namespace {

// A unit square of two triangles: a valid mesh to break in one way at a time.
TriangleMesh square() {
  TriangleMesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  m.F.resize(2, 3);
  m.F << 0, 1, 2,  //
      0, 2, 3;
  return m;
}

MeshProblemKind kind_of(const TriangleMesh& m) {
  const auto problem = find_mesh_problem(m);
  REQUIRE(problem.has_value());
  return problem->kind;
}

}  // namespace

TEST_CASE("validate_mesh accepts every generated mesh", "[mesh]") {
  for (const auto p : {TriangulationPattern::Regular, TriangulationPattern::Alternating,
                       TriangulationPattern::CrissCross, TriangulationPattern::Jittered})
    REQUIRE_NOTHROW(validate_mesh(make_rectangle(1.0, 2.0, 6, 9, p, 0.44)));
  REQUIRE_NOTHROW(validate_mesh(make_equilateral_sheet(1.0, 1.0, 0.1)));
  REQUIRE_NOTHROW(validate_mesh(make_disk(1.0, 6, 5)));
  REQUIRE_NOTHROW(validate_mesh(make_cylinder(1.0, 3.0, 10, 4)));
  REQUIRE_NOTHROW(validate_mesh(make_icosphere(1.0, 3)));
  REQUIRE_NOTHROW(validate_mesh(make_torus(2.0, 0.5, 12, 8)));
  REQUIRE_FALSE(find_mesh_problem(square()).has_value());
}

TEST_CASE("validate_mesh is scale-free: tiny and huge meshes pass", "[mesh]") {
  for (const double scale : {1e-8, 1e8, 1e-200, 1e200}) {  // beyond 1e±154, squared lengths over/underflow
    TriangleMesh m = make_icosphere(1.0, 2);
    m.V *= scale;
    REQUIRE_NOTHROW(validate_mesh(m));
  }
}

TEST_CASE("validate_mesh allows unreferenced vertices", "[mesh]") {
  TriangleMesh m = square();
  m.V.conservativeResize(5, 3);
  m.V.row(4) << 7, 7, 7;
  REQUIRE_NOTHROW(validate_mesh(m));
}

TEST_CASE("validate_mesh: each problem is found and named", "[mesh]") {
  SECTION("empty mesh") {
    TriangleMesh m;
    REQUIRE(kind_of(m) == MeshProblemKind::EmptyMesh);
    REQUIRE_THROWS_AS(validate_mesh(m), MeshError);
    REQUIRE_THROWS_WITH(validate_mesh(m), Contains("empty") && Contains("0 faces"));
    TriangleMesh no_faces = square();
    no_faces.F.resize(0, 3);
    REQUIRE(kind_of(no_faces) == MeshProblemKind::EmptyMesh);
  }
  SECTION("NaN coordinate") {
    TriangleMesh m = square();
    m.V(2, 1) = std::numeric_limits<double>::quiet_NaN();
    REQUIRE(kind_of(m) == MeshProblemKind::NonFiniteCoordinate);
    REQUIRE(find_mesh_problem(m)->vertex == 2);
    REQUIRE_THROWS_WITH(validate_mesh(m), Contains("vertex 2") && Contains("y = nan") && Contains("finite"));
  }
  SECTION("Inf coordinate") {
    TriangleMesh m = square();
    m.V(3, 2) = -std::numeric_limits<double>::infinity();
    REQUIRE_THROWS_WITH(validate_mesh(m), Contains("vertex 3") && Contains("z = -inf"));
  }
  SECTION("vertex index out of range") {
    TriangleMesh m = square();
    m.F(1, 2) = 4;
    REQUIRE(kind_of(m) == MeshProblemKind::IndexOutOfRange);
    REQUIRE(find_mesh_problem(m)->faces == std::vector<int>{1});
    REQUIRE_THROWS_WITH(validate_mesh(m), Contains("face 1, corner 2") && Contains("index 4") &&
                                              Contains("0 to 3"));
    m.F(1, 2) = -1;
    REQUIRE_THROWS_WITH(validate_mesh(m), Contains("face 1, corner 2") && Contains("index -1"));
  }
  SECTION("repeated vertex in a face") {
    TriangleMesh m = square();
    m.F.row(1) << 0, 2, 0;
    REQUIRE(kind_of(m) == MeshProblemKind::RepeatedVertex);
    REQUIRE_THROWS_WITH(validate_mesh(m), Contains("face 1") && Contains("vertex 0 twice"));
  }
  SECTION("zero-area face (collinear vertices)") {
    TriangleMesh m = square();
    m.V.row(3) << 0.5, 0.5, 0.0;  // on the diagonal 0–2: face 1 collapses
    REQUIRE(kind_of(m) == MeshProblemKind::ZeroAreaFace);
    REQUIRE_THROWS_WITH(validate_mesh(m), Contains("face 1") && Contains("zero area") && Contains("1e-14"));
  }
  SECTION("zero-area face (coincident vertices)") {
    TriangleMesh m = square();
    m.V.row(1) = m.V.row(0);
    m.V.row(2) = m.V.row(0);
    REQUIRE_THROWS_WITH(validate_mesh(m), Contains("face 0") && Contains("zero area"));
  }
  SECTION("a thin but valid sliver passes") {
    TriangleMesh m = square();
    m.V.row(3) << 0.5, 0.5 + 1e-10, 0.0;  // |cross| ≈ 1.4e-10 > 1e-14 · 2
    REQUIRE_NOTHROW(validate_mesh(m));
  }
  SECTION("duplicate face, same orientation") {
    TriangleMesh m = square();
    m.F.conservativeResize(3, 3);
    m.F.row(2) << 2, 3, 0;
    REQUIRE(kind_of(m) == MeshProblemKind::DuplicateFace);
    REQUIRE_THROWS_WITH(validate_mesh(m), Contains("faces 1 and 2") && Contains("{0, 2, 3}"));
  }
  SECTION("duplicate face, reversed orientation") {
    TriangleMesh m = square();
    m.F.conservativeResize(3, 3);
    m.F.row(2) << 0, 3, 2;
    REQUIRE_THROWS_WITH(validate_mesh(m), Contains("faces 1 and 2") && Contains("same vertices"));
  }
  SECTION("non-manifold edge") {
    TriangleMesh m = square();
    m.V.conservativeResize(5, 3);
    m.V.row(4) << 0.5, 0.5, 1.0;
    m.F.conservativeResize(3, 3);
    m.F.row(2) << 0, 4, 2;  // a fin on the diagonal 0–2
    REQUIRE(kind_of(m) == MeshProblemKind::NonManifoldEdge);
    REQUIRE(find_mesh_problem(m)->faces == std::vector<int>{0, 1, 2});
    REQUIRE_THROWS_WITH(validate_mesh(m), Contains("edge (0, 2)") && Contains("3 faces") && Contains("0, 1, 2"));
  }
  SECTION("inconsistent orientation") {
    TriangleMesh m = square();
    m.F.row(1) << 0, 3, 2;  // flipped: traverses 2 → 0, as face 0 does
    REQUIRE(kind_of(m) == MeshProblemKind::InconsistentOrientation);
    REQUIRE(find_mesh_problem(m)->faces == std::vector<int>{0, 1});
    REQUIRE_THROWS_WITH(validate_mesh(m), Contains("faces 0 and 1") && Contains("2 -> 0") &&
                                              Contains("opposite directions"));
  }
  SECTION("non-manifold vertex (two fans touching at a vertex)") {
    TriangleMesh m = square();
    m.V.conservativeResize(6, 3);
    m.V.row(4) << 2, 1, 0;
    m.V.row(5) << 2, 2, 0;
    m.F.conservativeResize(3, 3);
    m.F.row(2) << 2, 4, 5;  // touches the square only at vertex 2
    REQUIRE(kind_of(m) == MeshProblemKind::NonManifoldVertex);
    REQUIRE(find_mesh_problem(m)->vertex == 2);
    REQUIRE_THROWS_WITH(validate_mesh(m), Contains("vertex 2") && Contains("fan"));
  }
  SECTION("the first problem in check order is reported") {
    TriangleMesh m = square();
    m.F.row(1) << 0, 3, 2;                                     // orientation problem ...
    m.V(0, 0) = std::numeric_limits<double>::quiet_NaN();      // ... but a NaN comes first
    REQUIRE(kind_of(m) == MeshProblemKind::NonFiniteCoordinate);
  }
}

TEST_CASE("MeshProblemKind names", "[mesh]") {
  REQUIRE(to_string(MeshProblemKind::NonManifoldEdge) == "non-manifold edge");
  REQUIRE(to_string(MeshProblemKind::InconsistentOrientation) == "inconsistent orientation");
}
