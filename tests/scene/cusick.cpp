// The Cusick drape and the example scenes, run end to end at small sizes.
#include <filesystem>
#include <sstream>

#include <catch2/catch.hpp>

#include <bendlab/scene/scene_parser.hpp>
#include <bendlab/scene/scene_runner.hpp>

using namespace bendlab;

namespace {
const std::string kExamples = "../../examples/scenes/";

std::string scratch_directory(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("bendlab_test_scene_" + name);
  std::filesystem::remove_all(dir);
  return dir.string();
}

// The default scene at `rings` rings (Δr = 15 cm / rings; a multiple of 5 puts a ring on the 9 cm clamp edge),
// with the bending rigidity B (N m) and back end given.
Scene cusick(int rings, double bending_rigidity, const std::string& backend = "newton") {
  Scene s = read_scene(kExamples + "cusick_drape.json");
  s.mesh.rings = rings;
  for (EnergySpec& e : s.energies) e.material.bending_stiffness_override = bending_rigidity;
  s.material.bending_stiffness_override = bending_rigidity;
  s.static_solve->solver.backend = solver_backend_from_string(backend);
  s.static_solve->stability = false;
  return s;
}

nlohmann::json run(const Scene& s, const std::string& name) {
  std::ostringstream log;
  const nlohmann::json r = run_scene(s, scratch_directory(name), log);
  INFO(log.str());
  REQUIRE(r["usable"].get<bool>());
  return r;
}
}  // namespace

TEST_CASE("Every example scene parses, and runs at a small size", "[scene][examples]") {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kExamples)) {
    if (entry.path().extension() != ".json") continue;
    Scene s = read_scene(entry.path().string());
    s.mesh.rings = std::min(s.mesh.rings, 10);
    s.mesh.nx = std::min(s.mesh.nx, 8), s.mesh.ny = std::min(s.mesh.ny, 8);
    for (int& pin : s.constraints.pins) pin = std::min(pin, 8);  // the corner pins of a 20-cell edge → 8 cells
    if (s.dynamics) s.dynamics->frames = std::min(s.dynamics->frames, 5);
    INFO(entry.path().string());
    const nlohmann::json r = run(s, entry.path().stem().string());
    CHECK(std::isfinite(r["energies_J"]["dead_loads"].get<double>()));
    ++count;
  }
  CHECK(count >= 3);
}

TEST_CASE("Cusick drape: the drape coefficient falls as the bending rigidity falls", "[scene][cusick]") {
  // Four rigidities around the measured knits of ../shared/FABRICS.md (Wang et al. 2011: 3.6e-6 to 3.1e-5 N m).
  // DC is a function of the bending length c = (B/(ρ_A g))^(1/3) against the 6 cm overhang; the four values
  // below span c = 1.1 … 3.0 cm. A stiffer fabric supports more of its overhang: DC must rise with B.
  const double rigidities[] = {2e-6, 5.8e-6, 1.6e-5, 4e-5};
  double previous = -1.0;
  for (double b : rigidities) {
    const nlohmann::json r = run(cusick(10, b), "dc_monotone");
    const double dc = r["cusick"]["drape_coefficient"].get<double>();
    INFO("B = " << b << " N m: DC = " << dc);
    CHECK(dc > 0.0);
    CHECK(dc < 1.0);
    CHECK(dc > previous);
    previous = dc;
  }
}
