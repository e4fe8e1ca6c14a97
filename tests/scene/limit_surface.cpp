// A subdivision shell's outputs (ModelInfo::control_net): the result is the limit surface, the control net beside.
#include <filesystem>
#include <set>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>

#include <bendlab/mesh/obj_io.hpp>
#include <bendlab/scene/scene_parser.hpp>
#include <bendlab/scene/scene_runner.hpp>

using namespace bendlab;

TEST_CASE("COS00 scenes write the limit surface as the result and the control net beside it", "[scene][outputs]") {
  // A 0.2 m square of 4 × 4 regular cells (interior valence 6), simply supported on its rim, under gravity.
  const std::string scene = R"({"mesh": {"generator": "rectangle", "width": 0.2, "height": 0.2, "nx": 4, "ny": 4},
      "material": {"youngs_modulus": 1.0e6, "thickness": 1.0e-3, "areal_density": 5.0},
      "energies": [{"model": "COS00-membrane"}, {"model": "COS00"}],
      "constraints": {"supports": [{"type": "simple", "boundary": "outer"}]},
      "loads": {"gravity": [0, 0, -9.81]}, "outputs": {"vtk": false}})";
  const std::string dir = (std::filesystem::temp_directory_path() / "bendlab_limit_surface_test").string();
  std::filesystem::remove_all(dir);
  std::ostringstream log;
  const nlohmann::json result = run_scene(parse_scene_text(scene), dir, log);
  INFO(log.str());
  REQUIRE(result.at("status") == "converged");
  const TriangleMesh limit = read_obj(dir + "/final.obj"), net = read_obj(dir + "/final_control_net.obj");
  REQUIRE(std::filesystem::exists(dir + "/rest_control_net.obj"));
  REQUIRE(limit.num_vertices() == net.num_vertices());
  // Loop's limit position of a valence-6 vertex is (6 x + Σ ring)/12 (Loop 1987; the limit mask's weights at
  // n = 6: χ = 1/(6 + 3/(8·3/8)) = 1/12): the centre vertex 12 of the 5 × 5 grid, from the net's own numbers.
  std::set<int> ring;
  for (int f = 0; f < net.num_faces(); ++f)
    for (int k = 0; k < 3; ++k)
      if (net.F(f, k) == 12)
        for (int j = 0; j < 3; ++j)
          if (net.F(f, j) != 12) ring.insert(net.F(f, j));
  REQUIRE(ring.size() == 6);
  Eigen::RowVector3d expected = 6.0 * net.V.row(12);
  for (int v : ring) expected += net.V.row(v);
  expected /= 12.0;
  // OBJ round trip is exact (17 significant digits); the mask's sum rounds at a few ulps of 0.2 m.
  CHECK((limit.V.row(12) - expected).norm() < 1e-15);
  CHECK(net.V(12, 2) < 0.0);                            // the net sags under gravity,
  CHECK(limit.V(12, 2) != Approx(net.V(12, 2)).epsilon(1e-6));  // and its limit surface is not the net
  std::filesystem::remove_all(dir);
}
