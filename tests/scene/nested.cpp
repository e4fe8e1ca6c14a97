// Nested iteration (initial_state.nested): the scene solved on coarser meshes first, each drape the start of the
// next mesh; and the Richardson extrapolation its result reports (common/richardson.hpp).
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/common/richardson.hpp>
#include <bendlab/scene/scene_parser.hpp>
#include <bendlab/scene/scene_runner.hpp>

using namespace bendlab;
using Catch::Matchers::Contains;

TEST_CASE("Richardson: exact power laws give back their order, limit and band", "[scene][nested]") {
  // f = f∞ + C h^p sampled exactly: the fit must return p and f∞ to round-off (the bisection runs to 2^-200 of
  // its bracket; the rest is a few ulps), and the band is then 1.25 times the finest value's true error.
  struct Case {
    double p, c, h1, h2, h3;
  };
  for (const Case& k : {Case{2.0, -0.2, 0.4, 0.2, 0.1}, Case{1.5, 0.3, 0.3, 0.2, 0.12}, Case{1.0, 1.0, 1.0, 0.5, 0.4}}) {
    const auto f = [&](double h) { return 0.5 + k.c * std::pow(h, k.p); };
    const auto fit = richardson_fit(k.h1, f(k.h1), k.h2, f(k.h2), k.h3, f(k.h3));
    REQUIRE(fit);
    CHECK(std::abs(fit->order - k.p) < 1e-9);
    CHECK(std::abs(fit->value - 0.5) < 1e-12);
    CHECK(std::abs(fit->gci - 1.25 * std::abs(f(k.h3) - 0.5)) < 1e-12);
  }
}

TEST_CASE("Richardson: oscillating, stalled or unordered sequences have no fit", "[scene][nested]") {
  CHECK_FALSE(richardson_fit(0.4, 0.50, 0.2, 0.52, 0.1, 0.51));  // the changes differ in sign
  CHECK_FALSE(richardson_fit(0.4, 0.50, 0.2, 0.50, 0.1, 0.51));  // a zero change
  CHECK_FALSE(richardson_fit(0.1, 0.50, 0.2, 0.52, 0.4, 0.53));  // sizes not decreasing
  CHECK_FALSE(richardson_fit(0.4, 0.50, 0.2, 0.52, 0.0, 0.53));  // a zero size
}

namespace {
// A 0.2 m × 0.05 m fabric strip clamped by one row at x = 0 (the director shell), sagging under its own weight;
// `nested` is the initial_state member or empty.
std::string strip_scene(const std::string& nested) {
  return R"({"mesh": {"generator": "rectangle", "width": 0.2, "height": 0.05, "nx": 16, "ny": 4},
             "material": {"youngs_modulus": 2.0e6, "poisson_ratio": 0.3, "thickness": 5.0e-4,
                          "areal_density": 0.187, "bending_stiffness": 5.8e-6},
             "energies": [{"model": "stvk"}, {"model": "KL-director-tan"}],
             "constraints": {"supports": [{"type": "clamp", "box": {"min": [0, 0, 0], "max": [0, 0.05, 0]}}]},
             "loads": {"gravity": [0, 0, -9.81]},
             "solver": {"backend": "newton", "load_steps": 4, "gradient_tolerance": 1e-10},
             "outputs": {"vtk": false})" +
         (nested.empty() ? "" : R"(, "initial_state": {"nested": )" + nested + "}") + "}";
}

std::string parse_error(const std::string& text) {
  try {
    parse_scene_text(text);
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST_CASE("Nested iteration: each level is the scene's mesh with its members replaced", "[scene][nested]") {
  const Scene s = parse_scene_text(strip_scene(R"([{"nx": 4, "ny": 1}, {"nx": 8, "ny": 2}])"));
  REQUIRE(s.initial_state.nested_meshes.size() == 2);
  CHECK(s.initial_state.nested_meshes[0].nx == 4);
  CHECK(s.initial_state.nested_meshes[1].ny == 2);
  CHECK(s.initial_state.nested_meshes[1].width == 0.2);  // kept from the scene's mesh
  CHECK(s.mesh.nx == 16);
}

TEST_CASE("Nested iteration: what it cannot be combined with is a clear error", "[scene][nested]") {
  CHECK_THAT(parse_error(strip_scene(R"([{"nx": 4, "colour": 1}])")), Contains("initial_state.nested[0]") &&
                                                                          Contains("colour"));
  CHECK_THAT(parse_error(strip_scene(R"([{"nx": -4}])")), Contains("initial_state.nested[0].nx"));
  std::string pinned = strip_scene(R"([{"nx": 4}])");
  pinned.replace(pinned.find(R"("supports")"), 0, R"("pins": [0], )");
  CHECK_THAT(parse_error(pinned), Contains("region"));
  std::string with_transfer = strip_scene(R"([{"nx": 4}], "positions_obj": "x.obj")");
  CHECK_THAT(parse_error(with_transfer), Contains("nested") && Contains("positions_obj"));
}

TEST_CASE("Nested iteration: the levels lead to the equilibrium a direct solve finds", "[scene][nested]") {
  // The strip's sag is a unique (stable, single-branch) equilibrium: started from the coarser meshes' drapes
  // with the whole load at once, the 16 × 4 mesh must end where its own load-stepped solve from flat ends — to
  // the solver's tolerance (|g| ≤ 1e-10·|g0|: positions within ~1e-9 of the strip's 2 cm sag, asserted at 1e-7
  // relative on the energy).
  const std::string root = (std::filesystem::temp_directory_path() / "bendlab_nested_test").string();
  std::filesystem::remove_all(root);
  std::ostringstream log;
  const nlohmann::json direct = run_scene(parse_scene_text(strip_scene("")), root + "/direct", log);
  const nlohmann::json nested =
      run_scene(parse_scene_text(strip_scene(R"([{"nx": 4, "ny": 1}, {"nx": 8, "ny": 2}])")), root + "/nested", log);
  INFO(log.str());
  REQUIRE(direct.at("status") == "converged");
  REQUIRE(nested.at("status") == "converged");
  const auto total = [](const nlohmann::json& r) {
    double e = 0.0;
    for (const auto& [name, value] : r.at("energies_J").items()) e += value.get<double>();
    return e;
  };
  CHECK(std::abs(total(nested) / total(direct) - 1.0) < 1e-7);
  REQUIRE(nested.at("nested").size() == 3);
  CHECK(nested["nested"][0]["vertices"] == 10);  // 5 × 2
  CHECK(nested["nested"][2]["vertices"] == direct.at("vertices"));
  // Each coarse level's own output, beside the scene's.
  CHECK(std::filesystem::exists(root + "/nested/nested/level0/result.json"));
  CHECK(std::filesystem::exists(root + "/nested/nested/level1/final.obj"));
  // The final solve starts from the transferred drape, with the whole load at once (one load step).
  CHECK(nested.at("solver").at("iterations").get<int>() < direct.at("solver").at("iterations").get<int>());
  std::filesystem::remove_all(root);
}
