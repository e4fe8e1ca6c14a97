// Faults found by the hostile-input survey of issue 19 that need the library, not only the CLI
// (tests/cli/hostile.py has the rest): a force model resting on an obstacle, and where a run's files go.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/mesh/obj_io.hpp>
#include <bendlab/scene/json_reader.hpp>
#include <bendlab/scene/scene_parser.hpp>
#include <bendlab/scene/scene_runner.hpp>

using namespace bendlab;

namespace {
std::string scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("bendlab_test_faults_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(dir.string() + ".failed");
  return dir.string();
}

// A free 0.2 m sheet 2 cm above a plane falls under gravity onto it (backward Euler, 20 steps of 0.04 s; the free
// fall takes 0.064 s, so the first steps' Newton iterates reach far behind the plane). With a force model present
// each step is solved by the residual Newton. Measured before the fix: the BMF03 sheet ended at z = -3.30 m,
// in free fall through the plane (the 0.01 s step did not show it: no iterate jumped the barrier).
std::string falling_sheet(const std::string& bending) {
  return R"({"mesh": {"generator": "rectangle", "width": 0.2, "height": 0.2, "nx": 6, "ny": 6},
             "material": {"youngs_modulus": 2.0e6, "poisson_ratio": 0.3, "thickness": 5.0e-4, "areal_density": 0.2},
             "energies": [{"model": "stvk"}, {"model": ")" +
         bending + R"("}],
             "loads": {"gravity": [0, 0, -9.81]},
             "obstacles": [{"type": "plane", "point": [0, 0, -0.02], "normal": [0, 0, 1]}],
             "integrator": {"method": "backward-euler", "dt": 0.04, "frames": 20, "steps_per_frame": 1},
             "outputs": {"frames": false, "vtk": false}})";
}
}  // namespace

TEST_CASE("A sheet with the BMF03 force model rests on a plane like one with GH+03 (the residual Newton's step bound)") {
  // Before issue 19 the residual Newton's line search ignored the obstacle's step bound and accepted trial
  // states behind the plane: the BMF03 sheet fell through it while the GH+03 one (energy Newton) rested on it.
  for (const std::string bending : {"BMF03", "GH+03"}) {
    INFO(bending);
    std::ostringstream log;
    const nlohmann::json r = run_scene(parse_scene_text(falling_sheet(bending)), scratch(bending), log);
    REQUIRE(r["status"] == "converged");
    const TriangleMesh final_state = read_obj(r["output_directory"].get<std::string>() + "/final.obj");
    // On the plane, not through it: the barrier keeps every vertex strictly above z = -0.02 m. And it did fall:
    // the sheet started at z = 0, and resting means within the barrier's activation distance (default 1 mm
    // scale; 5 mm is a loose bound) of the plane.
    CHECK(final_state.V.col(2).minCoeff() > -0.02);
    CHECK(final_state.V.col(2).maxCoeff() < -0.015);
  }
}

TEST_CASE("A run that does not converge leaves the output directory as it was and writes DIR.failed") {
  const std::string dir = scratch("unconverged");
  std::filesystem::create_directories(dir);
  { std::ofstream(dir + "/previous.txt") << "the previous result\n"; }
  Scene scene = parse_scene_text(falling_sheet("GH+03"));
  scene.dynamics->integrator.newton.max_iterations = 1;  // a falling step needs more than one iteration
  std::ostringstream log;
  const nlohmann::json r = run_scene(scene, dir, log);
  CHECK(r["status"] == "iteration-limit");
  CHECK(r["unconverged_steps"].get<int>() >= 1);  // the falling steps (resting ones converge in one)
  CHECK(r["output_directory"] == dir + ".failed");
  CHECK(std::filesystem::exists(dir + ".failed/result.json"));
  CHECK(std::filesystem::exists(dir + "/previous.txt"));
  CHECK(!std::filesystem::exists(dir + "/result.json"));
}

TEST_CASE("An output directory that cannot be made is a FileError naming it, before any work") {
  const std::string file = scratch("a_file");
  { std::ofstream(file) << "x"; }
  std::ostringstream log;
  const Scene scene = parse_scene_text(falling_sheet("GH+03"));
  CHECK_THROWS_WITH(run_scene(scene, file, log), Catch::Contains("exists and is not a directory"));
  CHECK_THROWS_WITH(run_scene(scene, file + "/below", log), Catch::Contains("Not a directory"));
  CHECK_THROWS_AS(run_scene(scene, "", log), FileError);
  CHECK(log.str().empty());  // nothing was built
  std::filesystem::remove(file);
}

TEST_CASE("A bad value nested 100 000 deep is quoted as a bounded excerpt, not dumped recursively") {
  // parse_scene on a document built in memory (no text, so no depth check before it): the error path must
  // not recurse through the value (a recursive dump of it overflowed the stack).
  nlohmann::json deep = nlohmann::json::array();
  for (int k = 0; k < 100000; ++k) deep = nlohmann::json::array({std::move(deep)});
  nlohmann::json document = nlohmann::json::parse(R"({"mesh": {"generator": "disk"}, "energies": [{"model": "stvk"}]})");
  document["name"] = std::move(deep);
  try {
    parse_scene(document);
    FAIL("a nested array as the name was accepted");
  } catch (const ParameterError& e) {
    const std::string message = e.what();
    CHECK_THAT(message, Catch::Contains("name: expected a string, got array [[[[…]]]]"));
    CHECK(message.size() < 200);
  }
}

TEST_CASE("json_excerpt: at most the budget, containers beyond depth 3 elided") {
  CHECK(json_excerpt(nlohmann::json::parse("[1, [2, [3, [4, [5]]]]]")) == "[1, [2, [3, […]]]]");
  CHECK(json_excerpt(nlohmann::json("short")) == "\"short\"");
  const std::string long_text = json_excerpt(nlohmann::json(std::string(1000, 'x')));
  CHECK(long_text.size() < 100);
  nlohmann::json wide = nlohmann::json::array();
  for (int k = 0; k < 1000; ++k) wide.push_back(k);
  const std::string cut = json_excerpt(wide);
  CHECK(cut.size() < 100);
  CHECK_THAT(cut, Catch::EndsWith(", …]"));
}
