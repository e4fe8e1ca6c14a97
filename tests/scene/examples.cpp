// The example scenes (examples/scenes/), each run end to end by run_scene at a CI size — its mesh coarsened, its
// physics unchanged — with a result asserted that physics fixes: a bound from the minimum-energy principle or
// from inextensibility, a closed form, or a band documented in docs/scenes.md. Then the obstacle scenes under the
// gradient back ends, which must never end through the obstacle.
#include <cmath>
#include <filesystem>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <variant>

#include <catch2/catch.hpp>

#include <bendlab/mesh/obj_io.hpp>
#include <bendlab/scene/scene_builder.hpp>
#include <bendlab/scene/scene_parser.hpp>
#include <bendlab/scene/scene_runner.hpp>

using namespace bendlab;

namespace {
const std::string kExamples = "../../examples/scenes/";
constexpr double kG = 9.81;  // m/s², the scenes' |gravity|

// Every example scene has a TEST_CASE below; a new scene must get one ("every example scene has a test").
const std::set<std::string> kTested = {"cantilever_clamped", "cusick_drape",  "cusick_drape_director_annulus",
                                       "cusick_drape_lattice", "pinned_sheet", "sheet_release",
                                       "sphere_drape",         "table_corner"};

Scene example(const std::string& name) { return read_scene(kExamples + name + ".json"); }

// An empty scratch directory for one run's outputs.
std::string scratch_directory(const std::string& name) {
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("bendlab_test_examples_" + name)).string();
  for (const char* suffix : {"", ".failed", ".interrupted"}) std::filesystem::remove_all(dir + suffix);
  return dir;
}

struct Run {
  nlohmann::json result;
  TriangleMesh rest, final_state;
  double energy(const std::string& term) const { return result["energies_J"][term].get<double>(); }
  double total_energy() const {  // E(x) − fᵀx: every term and the dead loads
    double sum = 0.0;
    for (const auto& [name, value] : result["energies_J"].items()) sum += value.get<double>();
    return sum;
  }
  double lowest_z() const { return final_state.V.col(2).minCoeff(); }
};

// Runs the scene; the result must be usable. Converged or not, its files are where result.json says.
Run run(const Scene& s, const std::string& name) {
  std::ostringstream log;
  Run r;
  r.result = run_scene(s, scratch_directory(name), log);
  INFO(log.str());
  REQUIRE(r.result["usable"].get<bool>());
  const std::string dir = r.result["output_directory"].get<std::string>();
  r.rest = read_obj(dir + "/rest.obj");
  r.final_state = read_obj(dir + "/final.obj");
  return r;
}

void require_converged(const Run& r) {
  REQUIRE(r.result["status"].get<std::string>() == "converged");
  if (r.result.contains("stability")) CHECK_FALSE(r.result["stability"]["saddle"].get<bool>());
}

// The Cusick scenes' common physics (docs/scenes.md, "The Cusick drape"): a 15 cm disk clamped to the 9 cm
// support edge, B = 5.8e-6 N·m, ρ_A = 0.187 kg/m²: bending length c = (B/(ρ_A g))^(1/3) = 1.47 cm against the
// 6 cm overhang. The fabric is all but inextensible (strain ρ_A g L/(E h) ≈ 1e-4; 1e-3 allowed below), so
//  - no rim point lies farther out than the flat rim (0.15 m) nor inside the support edge (0.09 m);
//  - nothing hangs lower than the overhang, 6 cm; and with c a quarter of the overhang the fabric droops by more
//    than half of it (every drape measured here, at any mesh: 5.4–5.9 cm);
//  - the 8-fold start on an 8-fold mesh gives 8 nodes (every run of this protocol, docs/scenes.md);
//  - DC lies below the mesh-converged 0.5116 ± 0.0030 (every coarse mesh measured converges to it from below);
//  - the drape lowered the energy below that of the flat specimen (0, up to the 1 mm start's tiny bending energy).
void check_cusick_drape(const Run& r) {
  require_converged(r);
  const nlohmann::json& c = r.result["cusick"];
  const double dc = c["drape_coefficient"].get<double>();
  INFO("DC " << dc << ", nodes " << c["nodes"] << ", rim radius " << c["rim_radius_min_m"] << " to "
             << c["rim_radius_max_m"] << " m, lowest z " << c["lowest_z_m"] << " m");
  CHECK(c["nodes"].get<int>() == 8);
  CHECK(c["rim_radius_min_m"].get<double>() >= 0.09);
  CHECK(c["rim_radius_max_m"].get<double>() <= 0.15 * (1.0 + 1e-3));
  CHECK(c["lowest_z_m"].get<double>() >= -0.06 * (1.0 + 1e-3));
  CHECK(c["lowest_z_m"].get<double>() < -0.03);
  CHECK(dc > 0.0);
  CHECK(dc < 0.5116 + 0.0030);
  CHECK(r.total_energy() < 0.0);
}
}  // namespace

TEST_CASE("Example scenes: every example scene has a test here", "[scene][examples]") {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kExamples)) {
    if (entry.path().extension() != ".json") continue;
    INFO(entry.path().string());
    CHECK(kTested.count(entry.path().stem().string()) == 1);
    ++count;
  }
  CHECK(count == static_cast<int>(kTested.size()));
}

TEST_CASE("Example pinned_sheet: the drape is lower than the sheet hanging flat, and no lower than inextensibility "
          "allows", "[scene][examples]") {
  // 0.5 m square, pinned at (0, 0, 0) and (0.5, 0, 0), at 8 × 8 cells (pins: vertices 0 and 8). The sheet turned
  // about the pin axis to hang flat and vertical is an isometry — zero strain, zero hinge angles, so zero elastic
  // energy, exactly, on the discrete mesh too — with dead-load energy −M g L/2 (the lumped masses ρ_A Ā/3 integrate
  // the linear height exactly): the drape, a minimum reached from above it, must lie at or below it. And a point at
  // material depth v below the pin line is within its material distances of both pins, so it can hang at most v
  // (times 1 + strain) below them: the dead-load energy is at least −M g L/2 (1 + ε) and the lowest point at least
  // −L (1 + ε). ε = 2e-2 bounds the strain (measured at most 2e-3 at the pins; ρ_A g L/(E h) = 1e-3).
  Scene s = example("pinned_sheet");
  s.mesh.nx = s.mesh.ny = 8;
  s.constraints.pins = {0, 8};
  const Run r = run(s, "pinned_sheet");
  require_converged(r);
  const double L = 0.5, M = s.material.areal_density * L * L, eps = 2e-2;
  INFO("total " << r.total_energy() << " J, dead loads " << r.energy("dead_loads") << " J, -M g L/2 = "
                << -M * kG * L / 2 << " J, lowest z " << r.lowest_z() << " m");
  CHECK(r.total_energy() <= -M * kG * L / 2);
  CHECK(r.energy("dead_loads") >= -M * kG * L / 2 * (1.0 + eps));
  CHECK(r.lowest_z() >= -L * (1.0 + eps));
  // Limp (bending length (D/(ρ_A g))^(1/3) = 2.3 cm ≪ L): it hangs down to within a few bending lengths of L.
  CHECK(r.lowest_z() < -0.9 * L);
  CHECK(r.final_state.V.col(2).maxCoeff() <= 1e-12);  // nothing rises above the pins
}

TEST_CASE("Example sheet_release: backward Euler only dissipates, and the sheet falls", "[scene][examples]") {
  // The pinned sheet released from flat and at rest (E = 0: no strain, no bending, height 0), 5 frames of 1/60 s
  // at 8 × 8 cells. Backward Euler adds no energy (its numerical damping only removes it, docs/solvers.md), so
  // E_potential + E_kinetic ≤ 0 at every frame; under gravity alone the sheet gains speed and loses height: the
  // potential falls and the kinetic energy grows frame by frame over this first twelfth of a second (the swing's
  // quarter period is ~ (π/2)·√(L/g) ≈ 0.35 s).
  Scene s = example("sheet_release");
  s.mesh.nx = s.mesh.ny = 8;
  s.constraints.pins = {0, 8};
  s.dynamics->frames = 5;
  const Run r = run(s, "sheet_release");
  REQUIRE(r.result["status"].get<std::string>() == "converged");
  CHECK(r.result["unconverged_steps"].get<int>() == 0);
  const nlohmann::json& frames = r.result["frames"];
  REQUIRE(frames.size() == 5);
  double potential = 0.0, kinetic = 0.0;
  for (const auto& f : frames) {
    const double ep = f["potential_J"].get<double>(), ek = f["kinetic_J"].get<double>();
    INFO("t = " << f["time_s"] << " s: potential " << ep << " J, kinetic " << ek << " J");
    // Round-off of the energies, ~1e-16 J·(number of terms), is far below this 1e-12 J.
    CHECK(ep + ek <= 1e-12);
    CHECK(ep < potential);
    CHECK(ek > kinetic);
    potential = ep;
    kinetic = ek;
  }
  CHECK(r.lowest_z() < 0.0);
}

TEST_CASE("Example table_corner: the sheet lies on the table and its overhang hangs below the top",
          "[scene][examples][contact]") {
  // 0.4 m square pinned at one corner above a table whose corner is at (0.2, 0.2), top at z = −2 mm, at 8 × 8.
  Scene s = example("table_corner");
  s.mesh.nx = s.mesh.ny = 8;
  s.constraints.pins = {0};
  const Run r = run(s, "table_corner");
  require_converged(r);
  REQUIRE(s.obstacles.size() == 1);
  const auto& box = std::get<BoxObstacle>(s.obstacles[0].obstacle);
  int overhang = 0;
  for (int v = 0; v < r.final_state.num_vertices(); ++v) {
    const Eigen::Vector3d x = r.final_state.V.row(v).transpose();
    INFO("vertex " << v << " at " << x.transpose());
    CHECK(signed_distance<double>(s.obstacles[0].obstacle, Vec3<double>(x)) > 0.0);  // never inside the table
    if (x.x() > box.max.x() + 0.01 || x.y() > box.max.y() + 0.01) {  // clear of the table's edges by 1 cm
      CHECK(x.z() < box.max.z());  // unsupported: it hangs below the top
      ++overhang;
    }
  }
  CHECK(overhang > 0);
  // The table carries the sheet: the contact barrier is active, and the drape lowered the energy below the flat
  // start's 0.
  CHECK(r.energy("obstacle-box") > 0.0);
  CHECK(r.total_energy() < 0.0);
  CHECK(r.final_state.V.row(0) == r.rest.V.row(0));  // the pin
}

TEST_CASE("Example sphere_drape: the sheet held over the ball drapes round it, outside it, down past its equator",
          "[scene][examples][contact]") {
  // 0.4 m square held at its centre 2 mm above the top of a ball of radius 0.1 m, at 8 × 8. Every vertex outside
  // the ball; the corners, 0.28 m of sheet from the held centre, hang lower than the ball's centre (the sheet's
  // bending length, 2.3 cm, is a fraction of the ball's radius: it wraps round it) and no lower than 0.28 m below
  // the held point (inextensible, strain ≪ 1e-2).
  Scene s = example("sphere_drape");
  s.mesh.nx = s.mesh.ny = 8;
  const Run r = run(s, "sphere_drape");
  require_converged(r);
  REQUIRE(s.obstacles.size() == 1);
  const auto& ball = std::get<SphereObstacle>(s.obstacles[0].obstacle);
  for (int v = 0; v < r.final_state.num_vertices(); ++v) {
    const Eigen::Vector3d x = r.final_state.V.row(v).transpose();
    INFO("vertex " << v << " at " << x.transpose());
    CHECK((x - ball.centre).norm() > ball.radius);
  }
  const double corner_distance = std::sqrt(2.0) * 0.2;
  INFO("lowest z " << r.lowest_z() << " m, ball centre at z = " << ball.centre.z() << " m");
  CHECK(r.lowest_z() < ball.centre.z());
  CHECK(r.lowest_z() >= -corner_distance * (1.0 + 1e-2));
  CHECK(r.energy("obstacle-sphere") > 0.0);  // the ball carries the sheet
}

TEST_CASE("Example cantilever_clamped: the heavy strip hangs from its clamp as the tension boundary layer says",
          "[scene][examples]") {
  // 20 cm × 5 cm strip, B = 5.8e-6 N·m, ρ_A = 0.187 kg/m², clamped horizontal at x = 0 by one row (the director
  // shell's clamp), at 16 × 4 cells. α = ρ_A g L³/B = 2530: the strip hangs straight down except in a boundary
  // layer at the root, where the tension T = ρ_A g L (per unit width) turns it. There B φ'' = T sin φ (φ from
  // the vertical), whose solution from φ = π/2 is tan(φ/4) = tan(π/8) e^(−s/ℓ), ℓ = √(B/T) = 3.98 mm: the tip
  // sits √2 ℓ = 5.6 mm out from the clamp and 2ℓ(1 − cos(π/4)) = 2.3 mm short of L below it, plus the stretch
  // ρ_A g L²/(2 E h) = 0.04 mm (E h = 1000 N/m). Discretisation: ℓ is a third of a 12.5 mm cell; measured 0.3 mm
  // off in the drop and 3 mm in the offset. Allowed: 2 mm and 7 mm.
  Scene s = example("cantilever_clamped");
  s.mesh.nx = 16;
  s.mesh.ny = 4;
  const Run r = run(s, "cantilever_clamped");
  require_converged(r);
  const double L = 0.2, T = s.material.areal_density * kG * L;
  const double ell = std::sqrt(*s.material.bending_stiffness_override / T);
  const double drop = L - 2.0 * ell * (1.0 - std::cos(std::numbers::pi / 4)) + s.material.areal_density * kG * L * L /
                                                                          (2.0 * s.material.youngs_modulus *
                                                                           s.material.thickness);
  const double offset = std::sqrt(2.0) * ell;
  int tips = 0;
  for (int v = 0; v < r.rest.num_vertices(); ++v) {
    const Eigen::RowVector3d x = r.final_state.V.row(v);
    if (r.rest.V(v, 0) == 0.0) CHECK(x == r.rest.V.row(v));  // the clamped row
    if (std::abs(r.rest.V(v, 0) - L) > 1e-12) continue;
    INFO("tip vertex " << v << " at " << x << "; boundary layer: x = " << offset << " m, z = " << -drop << " m");
    CHECK(std::abs(-x.z() - drop) < 2e-3);
    CHECK(std::abs(x.x() - offset) < 7e-3);
    ++tips;
  }
  CHECK(tips == s.mesh.ny + 1);
}

TEST_CASE("Example cusick_drape: the Cusick drape at 10 rings", "[scene][examples][cusick][slow]") {
  // The default scene with 10 instead of 30 rings (441 vertices); measured DC 0.252, 8 nodes (docs/scenes.md,
  // "Bending rigidity").
  Scene s = example("cusick_drape");
  s.mesh.rings = 10;
  check_cusick_drape(run(s, "cusick_drape"));
}

TEST_CASE("Example cusick_drape_lattice: the polar-lattice drape at 6 cells", "[scene][examples][cusick][slow]") {
  // The scene's protocol on its lattice, 6 radial cells from the support edge plus one inside
  // (mesh_specimen_as_annulus) and 48 segments instead of 24 and 480.
  Scene s = example("cusick_drape_lattice");
  mesh_specimen_as_annulus(s.mesh, 0.09, 6, 48);
  check_cusick_drape(run(s, "cusick_drape_lattice"));
}

TEST_CASE("Example cusick_drape_director_annulus: the director shell's drape at 6 cells",
          "[scene][examples][cusick][slow]") {
  // The annulus from the support edge with its inner boundary clamped by one row, 6 radial cells and 48 segments
  // instead of 16 and 320.
  Scene s = example("cusick_drape_director_annulus");
  s.mesh.rings = 6;
  s.mesh.segments = 48;
  check_cusick_drape(run(s, "cusick_drape_director_annulus"));
}

TEST_CASE("Obstacle example scenes: NLopt and Ceres end above the obstacle, never through it", "[scene][contact]") {
  // The table-corner and sphere-drape scenes at 8 × 8 cells, solved by the gradient back ends, which take no step
  // bound: their evaluator refuses a trial whose path crosses the obstacle (free_dof_evaluator.hpp). The sheets
  // start flat above the obstacle, so a vertex that ends under it (below the table top within its footprint, or
  // below the ball, within the middle of its shadow) went through it. Asserted: none does, and none is inside
  // (signed distance > 0). Convergence is not asserted: 300 iterations (a few seconds) is not enough for these
  // back ends on contact (docs/scenes.md, "obstacles"), and the property holds for every state they return.
  // At this size the scenes' obstacles are too thick for a trial step to jump: this test passes with the crossing
  // check disabled too; the next one does not.
  const std::string backend = GENERATE(std::string("nlopt-lbfgs"), std::string("ceres-lbfgs"));
  const std::string name = GENERATE(std::string("table_corner"), std::string("sphere_drape"));
  Scene s = example(name);
  s.mesh.nx = s.mesh.ny = 8;
  for (int& pin : s.constraints.pins) pin = std::min(pin, 8);  // the table's pin 0; the ball's sheet: a held disk
  s.static_solve->solver.backend = solver_backend_from_string(backend);
  s.static_solve->solver.max_iterations = 300;
  s.static_solve->stability = false;
  REQUIRE(s.obstacles.size() == 1);
  const Obstacle& obstacle = s.obstacles[0].obstacle;
  const auto under = [&](const Eigen::Vector3d& x) {
    if (const auto* box = std::get_if<BoxObstacle>(&obstacle))
      return x.x() > box->min.x() && x.x() < box->max.x() && x.y() > box->min.y() && x.y() < box->max.y() &&
             x.z() < box->max.z();
    // Under the ball: below it within the central half of its shadow. (Not the whole shadow: the held sheet wraps
    // the ball and hangs from its equator, a hair inside the shadow's edge.)
    const auto& ball = std::get<SphereObstacle>(obstacle);
    const double r = (x - ball.centre).head<2>().norm();
    return r < 0.5 * ball.radius && x.z() < ball.centre.z() - std::sqrt(ball.radius * ball.radius - r * r);
  };
  INFO(backend << " on " << name);
  const Run r = run(s, "obstacle_" + backend + "_" + name);
  for (int v = 0; v < r.final_state.num_vertices(); ++v) {
    const Eigen::Vector3d x = r.final_state.V.row(v).transpose();
    INFO("vertex " << v << " at " << x.transpose());
    CHECK(signed_distance<double>(obstacle, Vec3<double>(x)) > 0.0);
    CHECK_FALSE(under(x));
  }
}

TEST_CASE("Obstacle example scene: a heavy mat on a thin plate does not tunnel through it under NLopt or Ceres",
          "[scene][contact]") {
  // The table-corner scene with its table top a 2 mm plate (z from −4 to −2 mm) and the sheet a heavy mat
  // (ρ_A = 20 kg/m², 100× the cloth: a rubber mat), 8 × 8 cells, solved by the gradient back ends. Their trial
  // steps grow with the load, and the barrier (κ ∝ m g d̂) is zero beyond d̂: a trial that moves the part over
  // the table more than 5 mm down (the 2 mm gap, the 2 mm plate, d̂ = 1 mm) lands under the plate at a lower
  // energy, which the barrier alone would accept. Without the crossing check of free_dof_evaluator.hpp both back ends do (measured with the check
  // disabled: 15 of the 16 vertices that start at least one cell inside the plate's edges — all but the pin — end
  // 6–25 cm below it, the sheet hanging through the plate from its pin); with it they end on top. Such a vertex
  // could otherwise reach the underside only by travelling >= 5 cm round the edge, which the pinned sheet does not.
  const std::string backend = GENERATE(std::string("nlopt-lbfgs"), std::string("ceres-lbfgs"));
  Scene s = example("table_corner");
  s.mesh.nx = s.mesh.ny = 8;
  s.constraints.pins = {0};
  s.material.areal_density = 20.0;
  for (EnergySpec& e : s.energies) e.material.areal_density = 20.0;
  REQUIRE(s.obstacles.size() == 1);
  auto& plate = std::get<BoxObstacle>(s.obstacles[0].obstacle);
  plate.min.z() = plate.max.z() - 0.002;
  s.static_solve->solver.backend = solver_backend_from_string(backend);
  s.static_solve->solver.max_iterations = 300;
  s.static_solve->stability = false;
  INFO(backend);
  const Run r = run(s, "obstacle_plate_" + backend);
  CHECK(r.result["solver"]["obstacle_crossings"].get<int>() > 0);  // long trials were proposed and refused
  const double cell = 0.05;
  int inside = 0;
  for (int v = 0; v < r.rest.num_vertices(); ++v) {
    if (r.rest.V(v, 0) > plate.max.x() - cell + 1e-12 || r.rest.V(v, 1) > plate.max.y() - cell + 1e-12) continue;
    ++inside;
    INFO("vertex " << v << " (rest " << r.rest.V.row(v) << ") at " << r.final_state.V.row(v));
    CHECK(r.final_state.V(v, 2) > plate.min.z());
  }
  CHECK(inside == 16);  // the 4 × 4 vertices at x, y <= 0.15 m
}
