// The Cusick drape, clamp motion and load stepping, run end to end at small sizes (the example scenes, each with
// an asserted result: examples.cpp).
#include <cmath>
#include <filesystem>
#include <sstream>

#include <catch2/catch.hpp>

#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/obj_io.hpp>
#include <bendlab/scene/scene_builder.hpp>
#include <bendlab/scene/scene_parser.hpp>
#include <bendlab/scene/scene_runner.hpp>

using namespace bendlab;

namespace {
const std::string kExamples = "../../examples/scenes/";

std::string scratch_directory_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("bendlab_test_scene_" + name)).string();
}

// An empty scratch directory for one test's outputs.
std::string scratch_directory(const std::string& name) {
  const std::string dir = scratch_directory_path(name);
  for (const char* suffix : {"", ".failed", ".interrupted"}) std::filesystem::remove_all(dir + suffix);
  return dir;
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

// The default scene's drape on the polar-lattice annulus (docs/scenes.md, "Drape convergence"): `cells` radial
// cells from the 9 cm support edge to the rim, one more inside it for the clamp, 20·cells vertices per ring, the
// scene's grading.
Scene cusick_annulus(int cells) {
  Scene s = read_scene(kExamples + "cusick_drape.json");
  mesh_specimen_as_annulus(s.mesh, 0.09, cells, 20 * cells);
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

TEST_CASE("Cusick drape: the drape coefficient falls as the bending rigidity falls", "[scene][cusick][slow]") {
  // Four rigidities around the measured knits of Wang et al. 2011 (3.6e-6 to 3.1e-5 N m as B = ke/4, docs/scenes.md).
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

TEST_CASE("Cusick drape: every back end settles into the same drape from near it", "[scene][cusick][slow]") {
  // From the flat start the back ends follow different paths and can end in different stable drapes (measured on
  // the earlier scene, GH+03 from a random start:
  // Newton DC 0.55 with 7 nodes, NLopt L-BFGS DC 0.78 with 2 nodes and 40 % more energy, both with a positive
  // smallest Hessian eigenvalue; docs/scenes.md) — real fabrics have several stable drapes too. What must not
  // depend on the back end is the equilibrium itself: started from Newton's drape perturbed by 0.1 mm, each back
  // end must come back to it.
  const std::string dir = scratch_directory("backend_reference");
  std::ostringstream log;
  const nlohmann::json reference = run_scene(cusick(10, 5.8e-6), dir, log);
  REQUIRE(reference["usable"].get<bool>());
  const double dc = reference["cusick"]["drape_coefficient"].get<double>();
  for (const std::string backend : {"newton", "nlopt-lbfgs", "ceres-lbfgs"}) {
    Scene s = cusick(10, 5.8e-6, backend);
    s.initial_state.positions_obj = dir + "/final.obj";
    s.initial_state.perturbation = 1e-4;
    s.initial_state.perturbation_mode = 0;  // a random 0.1 mm kick, not one along the drape's own 8-fold symmetry
    s.static_solve->load_steps = 1;  // the start already carries the whole load
    s.static_solve->solver.max_iterations = 20000;
    const nlohmann::json r = run(s, "backend_" + backend);
    INFO(backend << ": DC " << r["cusick"]["drape_coefficient"].get<double>() << " vs Newton " << dc);
    // The gradient back ends stop at |g| ~ 1e-7 J/m; with the smallest stiffness ~1e-2 J/m² that leaves the
    // positions within ~1e-5 m, which moves the shadow's 0.8 m outline by as much: ΔDC ~ 0.8·1e-5/0.045 ≈ 2e-4.
    // 2e-3 allows a factor 10.
    CHECK(r["cusick"]["drape_coefficient"].get<double>() == Approx(dc).margin(2e-3));
    CHECK(r["cusick"]["nodes"].get<int>() == reference["cusick"]["nodes"].get<int>());
  }
}

TEST_CASE("Cusick drape: on the polar lattice one drape converges under refinement", "[scene][cusick][slow]") {
  // docs/scenes.md, "Drape convergence": on the lattice KL-midedge is consistent, and one drape carried to meshes
  // of 16 … 64 cells converges (observed orders 1.5–2.7) to DC = 0.5116 ± 0.0030, from below. At CI size: the
  // scene's protocol (cos(8φ) start, 20 load steps) at 8 cells, its drape carried to 12 and 16 cells
  // (initial_state.transfer, the whole load at once, exact-Hessian Newton: the lattice's soft rotation mode
  // makes the projected Hessian crawl). Error ~ C·n^−p with p >= 1 makes the second change at most
  // (12^−p − 16^−p)/(8^−p − 12^−p) <= 1/2 of the first (p = 1: exactly 1/2; p = 2: 0.39). Measured: DC 0.4202,
  // 0.4726, 0.4837 (ratio 0.21), 8 nodes each, 32 s in all.
  const std::string source = scratch_directory("annulus_8");
  std::ostringstream log;
  const nlohmann::json coarse = run_scene(cusick_annulus(8), source, log);
  INFO(log.str());
  REQUIRE(coarse["usable"].get<bool>());
  std::vector<double> dc{coarse["cusick"]["drape_coefficient"].get<double>()};
  CHECK(coarse["cusick"]["nodes"].get<int>() == 8);
  for (int cells : {12, 16}) {
    Scene s = cusick_annulus(cells);
    s.initial_state = {};
    s.initial_state.transfer_rest_obj = source + "/rest.obj";
    s.initial_state.transfer_positions_obj = source + "/final.obj";
    s.static_solve->load_steps = 1;
    s.static_solve->solver.psd = PsdStrategy::DiagonalShift;
    const nlohmann::json r = run(s, "annulus_" + std::to_string(cells));
    CHECK(r["cusick"]["nodes"].get<int>() == 8);
    dc.push_back(r["cusick"]["drape_coefficient"].get<double>());
  }
  INFO("DC at 8, 12, 16 cells: " << dc[0] << ", " << dc[1] << ", " << dc[2]);
  CHECK(dc[0] < dc[1]);
  CHECK(dc[1] < dc[2]);
  CHECK(dc[2] < 0.5116 + 0.0030);  // below the converged value, as every measured mesh of the sequence
  CHECK(dc[2] - dc[1] <= 0.5 * (dc[1] - dc[0]));
}

TEST_CASE("Annular plate clamped at its inner edge: KL-midedge on the polar lattice converges to Kirchhoff",
          "[scene][cusick]") {
  // The Cusick geometry in the linear regime: the annulus 9–15 cm clamped at 9 cm under a tiny uniform load q
  // (gravity ×1e-6, so w ≈ 0.6 µm ≪ t_eq = 0.25 mm: the membrane's nonlinear stiffening, ∝ (w/t_eq)², is
  // ~1e-5). Axisymmetric Kirchhoff plate: D∇⁴w = q, w = q r⁴/(64D) + c1 + c2 r² + c3 ln r + c4 r² ln r with
  // w(a) = w'(a) = 0, M_r(b) ∝ w'' + ν w'/r = 0 and Q_r(b) ∝ (w'' + w'/r)' = 0 (Timoshenko & Woinowsky-Krieger,
  // Theory of Plates and Shells, §17); solved here for the c's, written independently of the library.
  const double D = 5.8e-6, nu = 0.3, q = 0.187 * 9.81e-6, a = 0.09, b = 0.15;
  const auto basis = [](double r) {  // rows: the value and first three r-derivatives of (1, r², ln r, r² ln r)
    const double l = std::log(r);
    Eigen::Matrix4d m;
    m << 1, r * r, l, r * r * l,  //
        0, 2 * r, 1 / r, 2 * r * l + r,  //
        0, 2, -1 / (r * r), 2 * l + 3,  //
        0, 0, 2 / (r * r * r), 2 / r;
    return m;
  };
  const auto particular = [&](double r) -> Eigen::Vector4d {  // the same four of q r⁴/(64 D)
    return Eigen::Vector4d(r * r * r * r, 4 * r * r * r, 12 * r * r, 24 * r) * (q / (64 * D));
  };
  const Eigen::Matrix4d A = basis(a), B = basis(b);
  const Eigen::Vector4d pa = particular(a), pb = particular(b);
  Eigen::Matrix4d system;
  system.row(0) = A.row(0);
  system.row(1) = A.row(1);
  system.row(2) = B.row(2) + nu / b * B.row(1);
  system.row(3) = B.row(3) + B.row(2) / b - B.row(1) / (b * b);
  const Eigen::Vector4d rhs(-pa[0], -pa[1], -(pb[2] + nu / b * pb[1]), -(pb[3] + pb[2] / b - pb[1] / (b * b)));
  const Eigen::Vector4d c = system.fullPivLu().solve(rhs);
  const double w_rim = pb[0] + B.row(0).dot(c);  // 5.616e-7 m
  REQUIRE(w_rim > 0.0);

  // Uniform rings (no grading): the two-row clamp holds the first free row's slope at half the true clamp's
  // (docs/models.md, KL-midedge), an O(h) error; so the rim deflection's error must halve with the cells.
  std::vector<double> error;
  for (int cells : {8, 16}) {
    Scene s = cusick_annulus(cells);
    s.mesh.grading_radius = 0.0;
    s.loads.gravity = Eigen::Vector3d(0.0, 0.0, -9.81e-6);
    s.initial_state = {};
    s.static_solve->load_steps = 1;
    const nlohmann::json r = run(s, "annular_plate_" + std::to_string(cells));
    error.push_back(-r["cusick"]["lowest_z_m"].get<double>() / w_rim - 1.0);
  }
  INFO("relative error of the rim deflection at 8, 16 cells: " << error[0] << ", " << error[1]);
  // Measured 0.263 and 0.129 (and 0.064 at 32 cells): ratio 2.04, first order with a small second-order part.
  CHECK(error[0] > 0.0);  // too compliant, as the half clamp must be
  CHECK(error[0] / error[1] == Approx(2.0).margin(0.2));
  CHECK(error[1] < 0.15);
}

TEST_CASE("Scene clamp motion: a strip whose right clamp is lifted bends into a point-symmetric S", "[scene]") {
  // Strip 0.3 × 0.05 m, 30 × 5 cells (the regular triangulation is invariant under the half-turn
  // (x, y, z) → (0.3 − x, 0.05 − y, h − z) about the strip's centre line), both ends clamped two columns deep,
  // the right clamp lifted by h = 2 cm over 4 steps. The equilibrium is unique and stable, so it has the
  // problem's symmetry: vertex (i, j) sits at the half-turn of vertex (30 − i, 5 − j).
  const std::string text = R"({
    "mesh": {"generator": "rectangle", "width": 0.3, "height": 0.05, "nx": 30, "ny": 5},
    "energies": [{"model": "stvk"}, {"model": "GH+03"}],
    "constraints": {"clamp_boxes": [
      {"min": [-1, -1, -1], "max": [0.01, 1, 1]},
      {"min": [0.29, -1, -1], "max": [1, 1, 1], "motion": {"translation": [0, 0, 0.02]}}]},
    "solver": {"load_steps": 4, "gradient_tolerance": 1e-10}
  })";
  const Scene s = parse_scene_text(text);
  std::ostringstream log;
  const nlohmann::json r = run_scene(s, scratch_directory("clamp_motion"), log);
  INFO(log.str());
  REQUIRE(r["usable"].get<bool>());
  REQUIRE(r["motion_steps"].size() == 4);
  const TriangleMesh final_state = read_obj(scratch_directory_path("clamp_motion") + "/final.obj");
  double asymmetry = 0.0;
  for (int j = 0; j <= 5; ++j)
    for (int i = 0; i <= 30; ++i) {
      const int v = j * 31 + i, w = (5 - j) * 31 + (30 - i);
      const Eigen::Vector3d half_turn(0.3, 0.05, 0.02);
      asymmetry = std::max(asymmetry, (final_state.V.row(v) + final_state.V.row(w) - half_turn.transpose()).norm());
      if (i >= 29) CHECK(final_state.V(v, 2) == Approx(0.02).epsilon(1e-12));  // the lifted clamp, exactly
      if (i <= 1) CHECK(final_state.V(v, 2) == 0.0);                          // the fixed clamp
    }
  // Each step is solved to |g| <= 1e-10·|g0| (Newton's exact-Hessian tail converges quadratically past it), and
  // the stability check reports a smallest stiffness of 0.025 J/m², so the positions are within |g|/0.025 of
  // the symmetric equilibrium — round-off level; measured 2e-12 m. 1e-9 m (5e-8 of the lift) catches any
  // asymmetry the motion or the held sets could introduce (an off-by-one column would give millimetres).
  CHECK(asymmetry < 1e-9);
  CHECK(r["energies_J"]["GH+03"].get<double>() > 0.0);
}

TEST_CASE("Load stepping: result.json's solver holds the totals over the steps", "[scene]") {
  // The study and scripts read the cost of a solve from "solver" whether or not the loads were stepped.
  Scene s = read_scene(kExamples + "pinned_sheet.json");
  s.mesh.nx = s.mesh.ny = 6;
  s.constraints.pins = {0, 6};
  s.static_solve->load_steps = 3;
  s.static_solve->stability = false;
  const nlohmann::json r = run(s, "load_step_totals");
  REQUIRE(r["load_steps"].size() == 3);
  int iterations = 0;
  for (const auto& step : r["load_steps"]) iterations += step["iterations"].get<int>();
  CHECK(r["solver"]["iterations"].get<int>() == iterations);
  CHECK(iterations >= 3);  // at least one Newton step per load step: each step changes the load
  CHECK(r["solver"]["status"].get<std::string>() == "converged");
  CHECK(r["solver"]["seconds"].get<double>() > 0.0);
  CHECK(r["solver"]["linear_solver_seconds"].get<double>() <= r["solver"]["seconds"].get<double>());
}
