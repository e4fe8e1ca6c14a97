#include <bendlab/mesh/vtk_writer.hpp>

#include <limits>
#include <sstream>
#include <vector>

#include <catch2/catch.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/mesh/generators.hpp>

#include "test_support.hpp"

using namespace bendlab;
using Catch::Matchers::Contains;

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::size_t index_of(const std::vector<std::string>& lines, const std::string& line) {
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i] == line) return i;
  FAIL("line \"" << line << "\" not found");
  return 0;
}

}  // namespace

TEST_CASE("write_vtk: geometry only", "[mesh]") {
  test::TempDir dir;
  const TriangleMesh m = make_rectangle(1.0, 1.0, 2, 1);  // 6 vertices, 4 faces
  const std::string path = dir.file("plain.vtk");
  write_vtk(path, m);
  const auto lines = lines_of(test::read_text(path));
  REQUIRE(lines.size() == 4 + 1 + 6 + 1 + 4);
  REQUIRE(lines[0] == "# vtk DataFile Version 3.0");
  REQUIRE(lines[2] == "ASCII");
  REQUIRE(lines[3] == "DATASET POLYDATA");
  REQUIRE(lines[4] == "POINTS 6 double");
  REQUIRE(lines[5] == "0 0 0");
  REQUIRE(lines[7] == "1 0 0");
  REQUIRE(lines[11] == "POLYGONS 4 16");
  REQUIRE(lines[12] == "3 0 1 4");
  REQUIRE(lines[15] == "3 1 5 4");
}

TEST_CASE("write_vtk: point and cell fields, exact values, sanitised names", "[mesh]") {
  test::TempDir dir;
  const TriangleMesh m = make_icosphere(1.0, 1);  // 42 vertices, 80 faces
  const int nv = m.num_vertices(), nf = m.num_faces();
  VtkFields fields;
  Eigen::VectorXd curvature = Eigen::VectorXd::LinSpaced(nv, 0.0, 1.0);
  curvature[1] = 1.0 / 3.0;
  fields.vertex_scalars.push_back({"mean curvature", curvature});
  fields.vertex_scalars.push_back({"mean_curvature", Eigen::VectorXd::Zero(nv)});  // clashes after sanitising
  fields.vertex_vectors.push_back({"normal", m.V});
  fields.face_scalars.push_back({"energy density", Eigen::VectorXd::Constant(nf, 2.5)});
  Positions face_vectors = Positions::Zero(nf, 3);
  face_vectors(0, 0) = -0.1;
  fields.face_vectors.push_back({"", face_vectors});
  const std::string path = dir.file("fields.vtk");
  write_vtk(path, m, fields);
  const auto lines = lines_of(test::read_text(path));

  const std::size_t point_data = index_of(lines, "POINT_DATA 42");
  const std::size_t cell_data = index_of(lines, "CELL_DATA 80");
  REQUIRE(point_data == 4 + 1 + 42 + 1 + 80);  // right after the geometry
  const std::size_t s1 = index_of(lines, "SCALARS mean_curvature double 1");
  REQUIRE(s1 == point_data + 1);
  REQUIRE(lines[s1 + 1] == "LOOKUP_TABLE default");
  REQUIRE(lines[s1 + 2] == "0");
  REQUIRE(lines[s1 + 3] == "0.33333333333333331");  // 17 significant digits
  REQUIRE(std::stod(lines[s1 + 3]) == 1.0 / 3.0);
  const std::size_t s2 = index_of(lines, "SCALARS mean_curvature_2 double 1");
  REQUIRE(s2 == s1 + 2 + 42);
  const std::size_t v1 = index_of(lines, "VECTORS normal double");
  REQUIRE(v1 == s2 + 2 + 42);
  REQUIRE(cell_data == v1 + 1 + 42);
  const std::size_t c1 = index_of(lines, "SCALARS energy_density double 1");
  REQUIRE(c1 == cell_data + 1);
  REQUIRE(lines[c1 + 2] == "2.5");
  const std::size_t c2 = index_of(lines, "VECTORS field double");
  REQUIRE(c2 == c1 + 2 + 80);
  REQUIRE(lines[c2 + 1] == "-0.10000000000000001 0 0");
  REQUIRE(lines.size() == c2 + 1 + 80);
  // Every data line of a vector section has three numbers.
  for (std::size_t i = v1 + 1; i < v1 + 1 + 42; ++i) {
    std::istringstream in(lines[i]);
    double x, y, z;
    REQUIRE(static_cast<bool>(in >> x >> y >> z));
    REQUIRE(Eigen::Vector3d(x, y, z) == m.V.row(static_cast<int>(i - v1 - 1)).transpose());
  }
}

TEST_CASE("write_vtk: errors name the field and the sizes", "[mesh]") {
  test::TempDir dir;
  const TriangleMesh m = make_rectangle(1.0, 1.0, 2, 2);  // 9 vertices, 8 faces
  const std::string path = dir.file("bad.vtk");
  SECTION("vertex scalar of the wrong size") {
    VtkFields f;
    f.vertex_scalars.push_back({"kappa", Eigen::VectorXd::Zero(8)});
    REQUIRE_THROWS_AS(write_vtk(path, m, f), ParameterError);
    REQUIRE_THROWS_WITH(write_vtk(path, m, f), Contains("\"kappa\"") && Contains("8 values") &&
                                                   Contains("expected 9"));
  }
  SECTION("face vector of the wrong size") {
    VtkFields f;
    f.face_vectors.push_back({"force", Positions::Zero(9, 3)});
    REQUIRE_THROWS_WITH(write_vtk(path, m, f), Contains("\"force\"") && Contains("9 rows") &&
                                                   Contains("expected 8"));
  }
  SECTION("non-finite value") {
    VtkFields f;
    Eigen::VectorXd e = Eigen::VectorXd::Zero(8);
    e[5] = std::numeric_limits<double>::quiet_NaN();
    f.face_scalars.push_back({"energy", e});
    REQUIRE_THROWS_WITH(write_vtk(path, m, f), Contains("\"energy\"") && Contains("face 5"));
  }
  SECTION("non-finite coordinate") {
    TriangleMesh bad = m;
    bad.V(4, 1) = std::numeric_limits<double>::infinity();
    REQUIRE_THROWS_AS(write_vtk(path, bad), MeshError);
    REQUIRE_THROWS_WITH(write_vtk(path, bad), Contains("vertex 4"));
  }
  SECTION("face index out of range") {
    TriangleMesh bad = m;
    bad.F(3, 0) = 9;
    REQUIRE_THROWS_WITH(write_vtk(path, bad), Contains("face 3"));
  }
  SECTION("unwritable path") {
    REQUIRE_THROWS_AS(write_vtk(dir.file("missing/dir/x.vtk"), m), FileError);
    REQUIRE_THROWS_WITH(write_vtk(dir.file("missing/dir/x.vtk"), m), Contains("missing/dir/x.vtk"));
  }
}
