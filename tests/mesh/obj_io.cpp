#include <bendlab/mesh/obj_io.hpp>

#include <cmath>
#include <cstring>
#include <random>

#include <catch2/catch.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/mesh/generators.hpp>

#include "test_support.hpp"

using namespace bendlab;
using Catch::Matchers::Contains;

namespace {

const std::string kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";  // three vertices, lines 1-3

}  // namespace

TEST_CASE("write_obj -> read_obj round trip is bit-exact", "[mesh]") {
  test::TempDir dir;
  TriangleMesh m = make_rectangle(1.0, 1.0, 9, 7, TriangulationPattern::Jittered, 0.4, 3);
  // Values that need all 17 digits over many decades. (Heights beyond the cell size would make slivers, which
  // read_obj refuses.)
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int v = 0; v < m.num_vertices(); ++v) m.V(v, 2) = u(rng) * std::pow(10.0, -static_cast<int>(rng() % 20));
  m.V(0, 2) = 1.0 / 3.0;
  m.V(1, 2) = -0.0;
  // Extreme values on unreferenced vertices, which read_obj keeps.
  const int first_extra = m.num_vertices();
  m.V.conservativeResize(first_extra + 3, 3);
  m.V.row(first_extra) << 5e-324, -1.7976931348623157e308, 2.2250738585072014e-308;  // subnormal, max, min normal
  m.V.row(first_extra + 1) << 1e-300, 123456789012345678.0, -9.8765432109876543e-5;
  m.V.row(first_extra + 2) << 0.1, 0.2, 0.30000000000000004;
  const std::string path = dir.file("round trip.obj");  // a space in the name on purpose
  write_obj(path, m);
  const TriangleMesh back = read_obj(path);
  REQUIRE(back.F == m.F);
  REQUIRE(back.V.rows() == m.V.rows());
  for (int v = 0; v < m.num_vertices(); ++v)
    for (int d = 0; d < 3; ++d) REQUIRE(std::memcmp(&back.V(v, d), &m.V(v, d), sizeof(double)) == 0);
  REQUIRE(test::read_text(path).rfind("# bendlab OBJ", 0) == 0);

  // Closed surfaces too.
  const TriangleMesh sphere = make_icosphere(0.3, 2);
  write_obj(dir.file("sphere.obj"), sphere);
  const TriangleMesh sphere_back = read_obj(dir.file("sphere.obj"));
  REQUIRE(sphere_back.V == sphere.V);
  REQUIRE(sphere_back.F == sphere.F);
}

TEST_CASE("read_obj: the forms OBJ files come in", "[mesh]") {
  SECTION("v/t/n corners, normals and texture coordinates ignored, comments, blank lines") {
    const TriangleMesh m = read_obj_from_string(
        "# a comment\n\nvt 0 0\nvn 0 0 1\n" + kTriangle + "v 1 1 0\nf 1/1/1 2/1/1 3/1/1\nf 2//1 4//1 3//1\n",
        "forms.obj");
    REQUIRE(m.num_vertices() == 4);
    REQUIRE(m.num_faces() == 2);
    REQUIRE(m.F.row(1) == Eigen::RowVector3i(1, 3, 2));
  }
  SECTION("negative (relative) indices") {
    const TriangleMesh m = read_obj_from_string(kTriangle + "f -3 -2 -1\n", "rel.obj");
    REQUIRE(m.F.row(0) == Eigen::RowVector3i(0, 1, 2));
  }
  SECTION("a relative index counts back from the vertices above its line, not from the file's last vertex") {
    const TriangleMesh m = read_obj_from_string(kTriangle + "f -3 -2 -1\nv 1 1 0\nf -3 -1 -2\n", "rel2.obj");
    REQUIRE(m.F.row(0) == Eigen::RowVector3i(0, 1, 2));
    REQUIRE(m.F.row(1) == Eigen::RowVector3i(1, 3, 2));
  }
  SECTION("several objects and groups merge into one mesh, faces in file order") {
    const TriangleMesh m = read_obj_from_string("o first\n" + kTriangle + "f 1 2 3\ng second\nv 1 1 0\nusemtl x\n"
                                                                         "f 2 4 3\no third\nv 2 0 0\nf 2 5 4\n",
                                                "groups.obj");
    REQUIRE(m.num_faces() == 3);
    REQUIRE(m.F.row(2) == Eigen::RowVector3i(1, 4, 3));
  }
  SECTION("CRLF line endings, tabs, a leading '+', extra vertex colour values") {
    const TriangleMesh m =
        read_obj_from_string("v\t+0 0 0 1 0 0\r\nv 1 0 0\r\nv 0 1.5e0 0\r\nf 1 2 3\r\n", "crlf.obj");
    REQUIRE(m.num_faces() == 1);
    REQUIRE(m.V(2, 1) == 1.5);
  }
  SECTION("a UTF-8 byte-order mark before the first vertex") {
    const TriangleMesh m = read_obj_from_string("\xEF\xBB\xBF" + kTriangle + "f 1 2 3\n", "bom.obj");
    REQUIRE(m.num_vertices() == 3);
    REQUIRE(m.V.row(1) == Eigen::RowVector3d(1, 0, 0));
  }
  SECTION("unreferenced vertices are kept") {
    const TriangleMesh m = read_obj_from_string(kTriangle + "v 5 5 5\nf 1 2 3\n", "extra.obj");
    REQUIRE(m.num_vertices() == 4);
  }
}

TEST_CASE("read_obj: malformed files give FileError with the line", "[mesh]") {
  test::TempDir dir;
  SECTION("missing file") {
    const std::string path = dir.file("does_not_exist.obj");
    REQUIRE_THROWS_AS(read_obj(path), FileError);
    REQUIRE_THROWS_WITH(read_obj(path), Contains(path) && Contains("cannot open"));
  }
  SECTION("a directory") { REQUIRE_THROWS_WITH(read_obj(dir.file("")), Contains("directory")); }
  SECTION("truncated vertex line") {
    const std::string path = dir.write("truncated.obj", "v 0 0 0\nv 1 0 0\nv 0 1\nf 1 2 3\n");
    REQUIRE_THROWS_AS(read_obj(path), FileError);
    REQUIRE_THROWS_WITH(read_obj(path), Contains(path) && Contains("line 3") && Contains("3 coordinates"));
  }
  SECTION("file cut off in the middle of a face line") {
    const std::string path = dir.write("cut.obj", kTriangle + "f 1 2");
    REQUIRE_THROWS_WITH(read_obj(path), Contains("line 4") && Contains("3 vertex indices"));
  }
  SECTION("face with 2 vertices") {
    REQUIRE_THROWS_AS(read_obj_from_string(kTriangle + "f 1 2\n", "two.obj"), FileError);
    REQUIRE_THROWS_WITH(read_obj_from_string(kTriangle + "f 1 2\n", "two.obj"),
                        Contains("two.obj") && Contains("line 4") && Contains("has 2"));
  }
  SECTION("quad face is refused, not triangulated") {
    const std::string text = kTriangle + "v 1 1 0\nf 1 2 3\nf 2 4 3 1\n";
    REQUIRE_THROWS_AS(read_obj_from_string(text, "quad.obj"), FileError);
    REQUIRE_THROWS_WITH(read_obj_from_string(text, "quad.obj"),
                        Contains("line 6") && Contains("face 1 has 4 vertices") && Contains("not triangulated"));
  }
  SECTION("index 0") {
    REQUIRE_THROWS_WITH(read_obj_from_string(kTriangle + "f 0 1 2\n", "zero.obj"),
                        Contains("line 4") && Contains("index 0") && Contains("start at 1"));
  }
  SECTION("negative index out of range") {
    REQUIRE_THROWS_WITH(read_obj_from_string(kTriangle + "f -1 -2 -4\n", "neg.obj"),
                        Contains("line 4") && Contains("-4") && Contains("-1 to -3"));
  }
  SECTION("negative index out of range, with vertices defined below the line") {
    // Relative indices count the 3 vertices above line 4; the fourth, on line 5, does not make -4 valid.
    REQUIRE_THROWS_WITH(read_obj_from_string(kTriangle + "f -1 -2 -4\nv 1 1 0\n", "neg2.obj"),
                        Contains("line 4") && Contains("-4") && Contains("-1 to -3"));
  }
  SECTION("positive index out of range") {
    REQUIRE_THROWS_WITH(read_obj_from_string(kTriangle + "\nf 1 2 9\n", "pos.obj"),
                        Contains("line 5") && Contains("index 9") && Contains("1 to 3"));
  }
  SECTION("non-numeric coordinate (tinyobjloader alone would read 0)") {
    const std::string path = dir.write("abc.obj", "v 0 0 0\nv 1 abc 2\nv 0 1 0\nf 1 2 3\n");
    REQUIRE_THROWS_AS(read_obj(path), FileError);
    REQUIRE_THROWS_WITH(read_obj(path), Contains("line 2") && Contains("\"abc\" is not a number"));
  }
  SECTION("non-numeric index") {
    REQUIRE_THROWS_WITH(read_obj_from_string(kTriangle + "f 1 two 3\n", "word.obj"),
                        Contains("line 4") && Contains("\"two\""));
    REQUIRE_THROWS_WITH(read_obj_from_string(kTriangle + "f 1 2.5 3\n", "float.obj"), Contains("line 4"));
  }
  SECTION("comment after a statement") {
    REQUIRE_THROWS_WITH(read_obj_from_string(kTriangle + "f 1 2 3 # the face\n", "comment.obj"),
                        Contains("line 4") && Contains("comment"));
  }
  SECTION("malformed corner") {
    REQUIRE_THROWS_WITH(read_obj_from_string(kTriangle + "f 1/x 2 3\n", "corner.obj"),
                        Contains("line 4") && Contains("1/x"));
    for (const char* corner : {"1/", "1/1/", "1//", "1/1/1/1", "/1", "1.0"})
      REQUIRE_THROWS_WITH(read_obj_from_string(kTriangle + "vt 0 0\nvn 0 0 1\nf " + corner + " 2 3\n", "c.obj"),
                          Contains("line 6") && Contains(std::string("\"") + corner + "\" is not a valid face corner"));
  }
  SECTION("texture index 0, reported by tinyobjloader with its line") {
    REQUIRE_THROWS_WITH(read_obj_from_string("vt 0 0\n" + kTriangle + "f 1/0 2/1 3/1\n", "vt.obj"),
                        Contains("vt.obj") && Contains("line 5"));
  }
  SECTION("no faces") {
    REQUIRE_THROWS_AS(read_obj_from_string(kTriangle, "nofaces.obj"), FileError);
    REQUIRE_THROWS_WITH(read_obj_from_string(kTriangle, "nofaces.obj"), Contains("no faces"));
    REQUIRE_THROWS_WITH(read_obj_from_string("", "empty.obj"), Contains("empty.obj") && Contains("no faces"));
  }
}

TEST_CASE("read_obj: invalid meshes give MeshError with the path and the lines", "[mesh]") {
  SECTION("non-manifold edge") {
    const std::string text = kTriangle + "v 0 0 1\nv 0 0 -1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n";
    REQUIRE_THROWS_AS(read_obj_from_string(text, "fin.obj"), MeshError);
    REQUIRE_THROWS_WITH(read_obj_from_string(text, "fin.obj"),
                        Contains("fin.obj: ") && Contains("edge (0, 1)") && Contains("face 2 is line 8"));
  }
  SECTION("NaN coordinate") {
    REQUIRE_THROWS_WITH(read_obj_from_string("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "nan.obj"),
                        Contains("vertex 1") && Contains("vertex 1 is line 2"));
  }
  SECTION("inconsistent orientation") {
    const std::string text = kTriangle + "v 1 1 0\nf 1 2 3\nf 2 3 4\n";
    REQUIRE_THROWS_WITH(read_obj_from_string(text, "flip.obj"),
                        Contains("faces 0 and 1") && Contains("face 0 is line 5, face 1 is line 6"));
  }
}

TEST_CASE("write_obj: errors", "[mesh]") {
  test::TempDir dir;
  const TriangleMesh m = make_rectangle(1.0, 1.0, 1, 1);
  REQUIRE_THROWS_AS(write_obj(dir.file("no/such/dir/m.obj"), m), FileError);
  REQUIRE_THROWS_WITH(write_obj(dir.file("no/such/dir/m.obj"), m), Contains("no/such/dir/m.obj"));
  TriangleMesh bad = m;
  bad.F(1, 2) = 17;
  REQUIRE_THROWS_AS(write_obj(dir.file("bad.obj"), bad), MeshError);
}
