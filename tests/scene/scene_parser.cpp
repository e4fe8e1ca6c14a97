#include <cmath>
#include <filesystem>
#include <string>

#include <catch2/catch.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/registry.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/obj_io.hpp>
#include <bendlab/scene/scene_builder.hpp>
#include <bendlab/scene/scene_parser.hpp>

using namespace bendlab;
using Catch::Matchers::Contains;

namespace {
// A small valid scene; tests splice one field into it.
std::string scene_with(const std::string& extra, const std::string& energies = R"([{"model": "stvk"}])") {
  return R"({"mesh": {"generator": "rectangle", "width": 0.1, "height": 0.1, "nx": 2, "ny": 2},
             "energies": )" + energies + (extra.empty() ? "" : ", " + extra) + "}";
}

// The parser's message for a bad scene text ("no error" when it parses).
std::string error_of(const std::string& text) {
  try {
    parse_scene_text(text);
  } catch (const ParameterError& e) {
    return std::string(e.what());
  }
  return std::string("no error");
}
}  // namespace

TEST_CASE("Scene parser: a minimal scene gets the documented defaults", "[scene]") {
  const Scene s = parse_scene_text(scene_with(""));
  CHECK(s.name == "scene");
  CHECK(s.mesh.kind == MeshSpec::Kind::Rectangle);
  CHECK(s.mesh.nx == 2);
  REQUIRE(s.energies.size() == 1);
  CHECK(s.energies[0].model == "stvk");
  CHECK(s.material.youngs_modulus == Material{}.youngs_modulus);
  REQUIRE(s.static_solve);
  CHECK_FALSE(s.dynamics);
  CHECK(s.static_solve->load_steps == 1);
  CHECK(s.static_solve->solver.backend == SolverBackend::Newton);
  CHECK_FALSE(s.loads.gravity);
}

TEST_CASE("Scene parser: per-term material and the KES bending-rigidity unit", "[scene]") {
  const Scene s = parse_scene_text(scene_with(R"("material": {"bending_rigidity_kes": 0.059})",
                                              R"([{"model": "stvk"}, {"model": "GH+03", "material": {"bending_stiffness": 2e-5}}])"));
  // 1 gf cm²/cm = 9.80665e-3 N × 1e-4 m² / 1e-2 m = 9.80665e-5 N m (the KES-FB2 unit per unit width).
  CHECK(s.material.bending_stiffness() == Approx(0.059 * 9.80665e-5).epsilon(1e-15));
  CHECK(s.energies[0].material.bending_stiffness() == Approx(0.059 * 9.80665e-5).epsilon(1e-15));
  CHECK(s.energies[1].material.bending_stiffness() == 2e-5);
}

TEST_CASE("Scene parser: errors name the field path, the bad value and the valid choices", "[scene]") {
  CHECK_THAT(error_of(scene_with("", R"([{"model": "stvk"}, {"model": "XX"}])")),
             Contains("energies[1].model") && Contains("\"XX\"") && Contains("GH+03"));
  CHECK_THAT(error_of(scene_with("", R"([{"model": "gravity"}])")), Contains("energies[0].model") && Contains("loads"));
  CHECK_THAT(error_of(scene_with(R"("material": {"poisson_ratio": 0.5})")),
             Contains("material.poisson_ratio") && Contains("0.5") && Contains("(-1, 0.5)"));
  CHECK_THAT(error_of(scene_with(R"("material": {"thickness": 0})")), Contains("material.thickness"));
  CHECK_THAT(error_of(scene_with(R"("material": {"thickness": "thin"})")),
             Contains("material.thickness") && Contains("expected a number"));
  CHECK_THAT(error_of(scene_with(R"("solver": {"backend": "magic"})")),
             Contains("solver.backend") && Contains("nlopt-lbfgs"));
  CHECK_THAT(error_of(scene_with(R"("solver": {"max_iteration": 10})")),
             Contains("solver") && Contains("unknown key") && Contains("max_iteration") && Contains("max_iterations"));
  CHECK_THAT(error_of(scene_with(R"("colour": "red")")), Contains("unknown key") && Contains("colour"));
  CHECK_THAT(error_of(scene_with(R"("solver": {}, "integrator": {})")), Contains("not both"));
  CHECK_THAT(error_of(scene_with(R"("material": {"bending_stiffness": 1e-5, "bending_rigidity_kes": 0.1})")),
             Contains("not both"));
  CHECK_THAT(error_of(scene_with(R"("loads": {"gravity": [0, -9.81]})")),
             Contains("loads.gravity") && Contains("3 numbers"));
  CHECK_THAT(error_of(scene_with(R"("integrator": {"dt": -0.1})")), Contains("integrator.dt"));
  CHECK_THAT(error_of(R"({"energies": [{"model": "stvk"}]})"), Contains("mesh") && Contains("missing"));
  CHECK_THAT(error_of(R"({"mesh": {"generator": "disk", "rings": 0}, "energies": [{"model": "stvk"}]})"),
             Contains("mesh.rings") && Contains("[1, 2000]"));
  // The generated-mesh size limit (kMaxSceneVertices = 2e6): 1413 × 1413 cells (1414² = 1999396 vertices) pass,
  // 1414 × 1414 cells (1415² = 2002225) do not; an equilateral sheet 1 m wide with 1 µm edges (~1.2e12 vertices) is refused before the
  // generator allocates anything.
  CHECK_NOTHROW(parse_scene_text(R"({"mesh": {"generator": "rectangle", "nx": 1413, "ny": 1413},
                                     "energies": [{"model": "stvk"}]})"));
  CHECK_THAT(error_of(R"({"mesh": {"generator": "rectangle", "nx": 1414, "ny": 1414}, "energies": [{"model": "stvk"}]})"),
             Contains("mesh.generator") && Contains("2002225") && Contains("2000000"));
  CHECK_THAT(error_of(R"({"mesh": {"generator": "equilateral", "width": 1, "height": 1, "edge_length": 1e-6},
                          "energies": [{"model": "stvk"}]})"),
             Contains("mesh.generator") && Contains("vertices"));
  CHECK_THAT(error_of(R"({"mesh": {"generator": "torus"}, "energies": [{"model": "stvk"}]})"),
             Contains("mesh.generator") && Contains("disk"));
  CHECK_THAT(error_of(scene_with("", "[]")), Contains("energies") && Contains("at least one"));
  CHECK_THAT(error_of("{\"mesh\": "), Contains("not valid JSON"));
  // nlohmann::json reports a number beyond the double range as out_of_range, not parse_error (found by the
  // scene-parser fuzzer's seed corpus: it escaped as an unexpected exception type).
  CHECK_THAT(error_of(scene_with(R"("loads": {"gravity": [0, 0, 1e999]})")),
             Contains("not valid JSON") && Contains("1e999"));
  CHECK_THAT(error_of("[1, 2]"), Contains("expected a JSON object"));
}

TEST_CASE("Scene builder: only the named terms are built - supports and loads are checked against the mesh",
          "[scene]") {
  const Scene s = parse_scene_text(scene_with(R"("constraints": {"pins": [0, 2]}, "loads": {"gravity": [0, 0, -10]})",
                                              R"([{"model": "stvk"}, {"model": "BW98"}])"));
  const auto b = build_scene(s);
  REQUIRE(b->objective.terms().size() == 2);
  CHECK(b->objective.terms()[0]->name() == "stvk");
  CHECK(b->objective.terms()[1]->name() == "BW98");
  CHECK(b->fixed_vertices == std::vector<int>{0, 2});
  CHECK(b->dofs.num_free() == 3 * (9 - 2));
  // Gravity: Σ f_z = −g·ρ_A·area (default ρ_A = 0.2 kg/m², area 0.01 m²); no horizontal force.
  double fz = 0.0, fxy = 0.0;
  for (int v = 0; v < 9; ++v) fz += b->load[3 * v + 2], fxy += std::abs(b->load[3 * v]) + std::abs(b->load[3 * v + 1]);
  CHECK(fz == Approx(-10.0 * 0.2 * 0.01).epsilon(1e-14));
  CHECK(fxy == 0.0);

  auto build_error = [](const std::string& text) {
    try {
      build_scene(parse_scene_text(text));
    } catch (const ParameterError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(build_error(scene_with(R"("constraints": {"pins": [0, 9]})")),
             Contains("constraints.pins[1]") && Contains("[0, 9)"));
  CHECK_THAT(build_error(scene_with(R"("constraints": {"clamp_disks": [{"center": [5, 5], "radius": 0.01}]})")),
             Contains("constraints.clamp_disks[0]"));
  CHECK_THAT(build_error(R"({"mesh": {"generator": "disk", "radius": 0.1, "rings": 2}, "energies": [{"model": "EWS96"}]})"),
             Contains("energies[0].model") && Contains("quad-grid"));
  CHECK_THAT(build_error(scene_with(R"("loads": {"point_loads": [{"vertex": 12, "force": [0, 0, 1]}]})")),
             Contains("loads.point_loads[0].vertex"));
}

TEST_CASE("Scene builder: perturbation_mode n starts every free vertex at z = a·cos(nφ), supports untouched",
          "[scene]") {
  // A 4-ring disk (61 vertices) clamped within 1.5 cm, a = 1 mm, n = 6. The start is a closed form of the rest
  // positions, so the only error is round-off in atan2/cos (a few ulps of a): margin 1e-15 m = 1e-12·a.
  const Scene s = parse_scene_text(R"({"mesh": {"generator": "disk", "radius": 0.04, "rings": 4},
      "energies": [{"model": "stvk"}], "constraints": {"clamp_disks": [{"center": [0, 0], "radius": 0.015}]},
      "initial_state": {"perturbation": 1e-3, "perturbation_mode": 6, "seed": 7}})");
  REQUIRE(s.initial_state.perturbation_mode == 6);
  const auto b = build_scene(s);
  int free = 0;
  for (int v = 0; v < b->rest.num_vertices(); ++v) {
    const double x = b->rest.V(v, 0), y = b->rest.V(v, 1);
    const bool held = b->dofs.is_fixed(3 * v + 2);
    const double expected = held ? 0.0 : 1e-3 * std::cos(6.0 * std::atan2(y, x));
    INFO("vertex " << v << " at (" << x << ", " << y << ")");
    CHECK(b->start[3 * v + 2] == Approx(expected).margin(1e-15));
    free += held ? 0 : 1;
  }
  CHECK(free == 61 - 7);  // ring k at k cm: rings 0 and 1 (1 + 6 vertices) lie within the 1.5 cm clamp
  CHECK_THROWS_WITH(parse_scene_text(scene_with(R"("initial_state": {"perturbation_mode": -1})")),
                    Contains("initial_state.perturbation_mode"));
}

TEST_CASE("Scene builder: initial_state.transfer starts from another mesh's solution of the same sheet",
          "[scene][transfer]") {
  // A 2 × 2-cell solution sheared by the affine map z = 0.3·x + 0.1·y carried to the scene's 4 × 4 cells: the
  // piecewise-linear transfer is exact for an affine displacement, so the start is that map at every vertex up to
  // round-off (1e-15 m on 0.1 m coordinates, ~50 ulp).
  const std::string dir = (std::filesystem::temp_directory_path() / "bendlab_scene_transfer").string();
  std::filesystem::create_directories(dir);
  const TriangleMesh coarse = make_rectangle(0.1, 0.1, 2, 2);
  TriangleMesh sheared = coarse;
  sheared.V.col(2) = 0.3 * coarse.V.col(0) + 0.1 * coarse.V.col(1);
  write_obj(dir + "/rest.obj", coarse);
  write_obj(dir + "/final.obj", sheared);
  const std::string transfer =
      R"("initial_state": {"transfer": {"rest_obj": ")" + dir + R"(/rest.obj", "positions_obj": ")" + dir + R"(/final.obj"}})";
  const Scene s = parse_scene_text(R"({"mesh": {"generator": "rectangle", "width": 0.1, "height": 0.1, "nx": 4, "ny": 4},
      "energies": [{"model": "stvk"}], "constraints": {"pins": [24]}, )" + transfer + "}");
  const auto b = build_scene(s);
  for (int v = 0; v < b->rest.num_vertices(); ++v) {
    INFO("vertex " << v);
    // The pinned corner (0.1, 0.1) stays at rest, where the constraint holds it, not at the transferred z = 0.04.
    const double z = v == 24 ? 0.0 : 0.3 * b->rest.V(v, 0) + 0.1 * b->rest.V(v, 1);
    CHECK(b->start[3 * v] == Approx(b->rest.V(v, 0)).margin(1e-15));
    CHECK(b->start[3 * v + 2] == Approx(z).margin(1e-15));
  }
  // Another surface (a sheet 10 cm higher) is refused with the vertex named; so are both start sources at once.
  TriangleMesh lifted = coarse;
  lifted.V.col(2).array() += 0.1;
  write_obj(dir + "/lifted.obj", lifted);
  const std::string lifted_transfer =
      R"("initial_state": {"transfer": {"rest_obj": ")" + dir + R"(/lifted.obj", "positions_obj": ")" + dir + R"(/lifted.obj"}})";
  CHECK_THROWS_WITH(build_scene(parse_scene_text(scene_with(lifted_transfer))),
                    Contains("initial_state.transfer") && Contains("vertex 0") && Contains("same rest surface"));
  CHECK_THROWS_WITH(parse_scene_text(scene_with(
                        R"("initial_state": {"positions_obj": "a.obj", "transfer": {"rest_obj": "a.obj", "positions_obj": "b.obj"}})")),
                    Contains("initial_state.transfer") && Contains("positions_obj"));
  CHECK_THROWS_WITH(parse_scene_text(scene_with(R"("initial_state": {"transfer": {"rest_obj": "a.obj"}})")),
                    Contains("initial_state.transfer.positions_obj"));
}

TEST_CASE("register_model: a user's model is valid in scenes - a taken id or an empty factory is refused",
          "[scene]") {
  ModelInfo copy = find_model("GH+03");
  copy.id = "TEST-HINGE";
  register_model(copy);
  const Scene s = parse_scene_text(scene_with("", R"([{"model": "stvk"}, {"model": "TEST-HINGE"}])"));
  const auto b = build_scene(s);
  CHECK(b->objective.terms().size() == 2);
  CHECK_THROWS_WITH(register_model(copy), Contains("TEST-HINGE") && Contains("taken"));
  copy.id = "TEST-EMPTY";
  copy.make = nullptr;
  CHECK_THROWS_AS(register_model(copy), ParameterError);
}

TEST_CASE("Scene parser: the annulus generator, its grading and its errors", "[scene]") {
  // 4 radial cells from 8 to 16 cm (2 cm each), 24 vertices per ring; clamping r <= 10 cm holds rings 0 and 1.
  const Scene s = parse_scene_text(R"({"mesh": {"generator": "annulus", "inner_radius": 0.08, "radius": 0.16,
      "rings": 4, "segments": 24, "grading": {"radius": 0.1, "exponent": 2}},
      "energies": [{"model": "stvk"}, {"model": "KL-midedge"}],
      "constraints": {"clamp_disks": [{"center": [0, 0], "radius": 0.1}]}})");
  CHECK(s.mesh.kind == MeshSpec::Kind::Annulus);
  const auto b = build_scene(s);
  REQUIRE(b->rest.num_vertices() == 5 * 24);
  REQUIRE(b->rest.num_faces() == 2 * 4 * 24);
  CHECK(b->fixed_vertices.size() == 2 * 24);
  // The grading keeps the ring on its focus circle and moves ring 2 (12 cm, s = 0.75 of the 16 cm radius, focus
  // s0 = 0.625) to 16 cm·(s0 + (1 − s0)·((0.75 − s0)/(1 − s0))²) = 0.10666… m.
  CHECK(b->rest.V.row(24).norm() == Approx(0.1).margin(1e-15));
  CHECK(b->rest.V.row(48).norm() == Approx(0.16 * (0.625 + 0.375 * std::pow(0.125 / 0.375, 2))).margin(1e-15));
  CHECK_THAT(error_of(R"({"mesh": {"generator": "annulus", "radius": 0.1}, "energies": [{"model": "stvk"}]})"),
             Contains("mesh.inner_radius"));
  CHECK_THAT(error_of(R"({"mesh": {"generator": "annulus", "inner_radius": 0.2, "radius": 0.1},
                          "energies": [{"model": "stvk"}]})"),
             Contains("mesh.inner_radius") && Contains("0.2"));
  CHECK_THAT(error_of(R"({"mesh": {"generator": "annulus", "inner_radius": 0.05, "segments": 2},
                          "energies": [{"model": "stvk"}]})"),
             Contains("mesh.segments") && Contains("[3, 1000000]"));
  // The Cusick specimen as an annulus: 6 cells of 1 cm from the 9 cm support edge to the 15 cm rim, one inside.
  MeshSpec specimen;
  mesh_specimen_as_annulus(specimen, 0.09, 6, 120);
  CHECK(specimen.kind == MeshSpec::Kind::Annulus);
  CHECK(specimen.inner_radius == Approx(0.08).margin(1e-15));
  CHECK(specimen.rings == 7);
  CHECK(specimen.segments == 120);
  CHECK(make_scene_mesh(specimen).V.row(120).norm() == Approx(0.09).margin(1e-15));
  CHECK_THROWS_WITH(mesh_specimen_as_annulus(specimen, 0.2, 6, 120), Contains("support_radius"));
  CHECK_THROWS_WITH(mesh_specimen_as_annulus(specimen, 0.09, 0, 120), Contains("cells >= 1"));
}

TEST_CASE("Scene parser: the unstructured generators, their keys and their errors", "[scene]") {
  const Scene r = parse_scene_text(R"({"mesh": {"generator": "unstructured-rectangle", "width": 0.5, "height": 0.25,
      "edge_length": 0.05, "seed": 3}, "energies": [{"model": "stvk"}]})");
  CHECK(r.mesh.kind == MeshSpec::Kind::UnstructuredRectangle);
  CHECK(r.mesh.seed == 3u);
  // The scene's mesh is the library generator's, for the same keys.
  const TriangleMesh rect = make_scene_mesh(r.mesh);
  const TriangleMesh direct = make_unstructured_rectangle(0.5, 0.25, 0.05, 3);
  CHECK(rect.V == direct.V);
  CHECK(rect.F == direct.F);
  CHECK(rect.num_vertices() <= generated_vertex_bound(r.mesh));

  // The Cusick specimen refined towards its 9 cm support edge; seed defaults to 1.
  const Scene d = parse_scene_text(R"({"mesh": {"generator": "unstructured-disk", "radius": 0.15,
      "edge_length": 0.02, "grading": {"radius": 0.09, "width": 0.04, "ratio": 0.25}},
      "energies": [{"model": "stvk"}, {"model": "KL-midedge"}],
      "constraints": {"clamp_disks": [{"center": [0, 0], "radius": 0.09}]}})");
  CHECK(d.mesh.kind == MeshSpec::Kind::UnstructuredDisk);
  CHECK(d.mesh.seed == 1u);
  REQUIRE(d.mesh.sizing.has_value());
  CHECK(d.mesh.sizing->focus_radius == 0.09);
  CHECK(d.mesh.sizing->width == 0.04);
  CHECK(d.mesh.sizing->ratio == 0.25);
  const auto b = build_scene(d);
  CHECK(b->rest.V == make_unstructured_disk(0.15, 0.02, 1, RadialSizing{0.09, 0.04, 0.25}).V);
  CHECK(b->rest.num_vertices() <= generated_vertex_bound(d.mesh));
  CHECK(!b->fixed_vertices.empty());

  const auto mesh_error = [](const std::string& mesh) {
    return error_of(R"({"mesh": )" + mesh + R"(, "energies": [{"model": "stvk"}]})");
  };
  CHECK_THAT(mesh_error(R"({"generator": "unstructured-rectangle", "width": 0.5, "height": 0.25,
                            "edge_length": 0.25})"),
             Contains("mesh.edge_length") && Contains("0.125"));
  CHECK_THAT(mesh_error(R"({"generator": "unstructured-rectangle", "width": 0})"), Contains("mesh.width"));
  CHECK_THAT(mesh_error(R"({"generator": "unstructured-rectangle", "seed": -1})"), Contains("mesh.seed"));
  CHECK_THAT(mesh_error(R"({"generator": "unstructured-rectangle", "nx": 4})"),
             Contains("unknown key") && Contains("nx"));
  CHECK_THAT(mesh_error(R"({"generator": "unstructured-disk", "radius": 0.25, "edge_length": 0.25})"),
             Contains("mesh.edge_length") && Contains("0.125"));
  CHECK_THAT(mesh_error(R"({"generator": "unstructured-disk",
                            "grading": {"radius": 0.2, "width": 0.1, "ratio": 0.5}})"),
             Contains("mesh.grading.radius") && Contains("0.2"));
  CHECK_THAT(mesh_error(R"({"generator": "unstructured-disk", "edge_length": 0.01,
                            "grading": {"radius": 0.09, "width": 0.01, "ratio": 0.5}})"),
             Contains("mesh.grading.width") && Contains("0.02"));
  CHECK_THAT(mesh_error(R"({"generator": "unstructured-disk", "grading": {"radius": 0.09, "width": 0.1, "ratio": 0}})"),
             Contains("mesh.grading.ratio") && Contains("0.05"));
  CHECK_THAT(mesh_error(R"({"generator": "unstructured-disk", "grading": {"radius": 0.09, "width": 0.1}})"),
             Contains("mesh.grading.ratio") && Contains("missing"));
  CHECK_THAT(mesh_error(R"({"generator": "unstructured-disk", "grading": {"radius": 0.09, "width": 0.1, "ratio": 0.5,
                            "exponent": 2}})"),
             Contains("unknown key") && Contains("exponent"));
  // The size limit is checked on the estimate before generating: 1 m² at 0.5 mm is ~7e6 vertices by the bound.
  CHECK_THAT(mesh_error(R"({"generator": "unstructured-rectangle", "width": 1, "height": 1, "edge_length": 0.0005})"),
             Contains("mesh.generator") && Contains("2000000"));
  CHECK_THAT(mesh_error(R"({"generator": "unstructured-disk", "radius": 1, "edge_length": 0.0005})"),
             Contains("mesh.generator") && Contains("2000000"));
}
