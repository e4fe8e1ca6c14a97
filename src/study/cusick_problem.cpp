#include <bendlab/study/cusick_problem.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <filesystem>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/calibration.hpp>
#include <bendlab/scene/scene_builder.hpp>
#include <bendlab/scene/scene_parser.hpp>
#include <bendlab/scene/scene_runner.hpp>

namespace bendlab {

namespace {
// The file-system-safe form of a model id ("GH+03" → "GH+03", "KL-midedge" stays; '/' would nest).
std::string safe(std::string id) {
  std::replace(id.begin(), id.end(), '/', '_');
  return id;
}
}  // namespace

const CusickReference& cusick_reference() {
  // Measured (docs/scenes.md, "Drape convergence": scripts/cusick_convergence.py --annulus … --extrapolate):
  // KL-midedge + stvk on the polar-lattice annulus graded towards the support edge (p = 2), every mesh started
  // from the 60-ring disk's 8-node drape: DC 0.4766, 0.4983, 0.5041, 0.5065, 0.5079, 0.5087, 0.5092 at
  // 16/24/32/40/48/56/64 radial cells outside the support (observed order 1.55 through the last three).
  // KL-midedge because it has no calibration constant and is consistent on a lattice (docs/models.md) — on the
  // disk's mixed triangle shapes it is not, and its DC there creeps (0.50 at 80 rings). The value is the
  // Richardson extrapolation through the three finest meshes with their observed order, the error Roache's grid
  // convergence index of the finest (safety factor 1.25): a convergence-based band.
  static const CusickReference reference{
      "KL-midedge", "polar-lattice annulus graded towards the support edge (p = 2), 20 n vertices per ring",
      64, 8, 0.5116, 0.0030};
  return reference;
}

CusickProblem::CusickProblem(std::string scene_path, std::string out_directory)
    : scene_path_(std::move(scene_path)), out_directory_(std::move(out_directory)) {
  const Scene scene = read_scene(scene_path_);  // fail now, with the parser's message, not in the first run
  if (!scene.outputs.cusick || !scene.static_solve || scene.mesh.kind != MeshSpec::Kind::Disk)
    throw ParameterError(detail::concat("study cusick: the scene ", scene_path_, " must be a static solve on a disk "
                                        "mesh with outputs.cusick (as examples/scenes/cusick_drape.json)"));
}

std::string CusickProblem::quantity() const {
  return "Cusick drape coefficient DC of the 30 cm specimen on the 18 cm support (" + scene_path_ +
         "); error = |DC - DC_ref| (absolute)";
}

std::string CusickProblem::reference_source() const {
  const CusickReference& ref = cusick_reference();
  char text[800];
  std::snprintf(text, sizeof text,
                "DC = %.4f +- %.4f of %s + stvk on its %d-node drape: Richardson extrapolation (observed order) of a "
                "refinement sequence up to %d radial cells on the %s; +- is Roache's grid convergence index of the "
                "finest mesh (docs/scenes.md, Drape convergence). A run that falls into another node count (see its "
                "note) is another drape",
                ref.drape_coefficient, ref.discretisation_error, ref.model.c_str(), ref.nodes, ref.finest_cells,
                ref.mesh.c_str());
  return text;
}

std::vector<int> CusickProblem::resolutions(bool quick) const {
  // Multiples of 5 only: ring k lies at 15 cm·g(k/rings) (the scene's grading keeps g(0.6) = 0.6), so only then
  // is a ring exactly on the 9 cm edge of the support (docs/scenes.md); at 6 or 8 rings the held region is a
  // smaller disk and the specimen hangs from a smaller support — a different test. Four resolutions, up to 30
  // rings (the default scene's).
  if (quick) return {5};
  return {10, 15, 20, 30};
}

std::vector<std::string> CusickProblem::patterns(const ModelInfo& model) const { return {"disk", "annulus"}; }

std::optional<std::string> CusickProblem::skip_reason(const ModelInfo& model) const {
  if (auto reason = non_bending_reason(model)) return reason;
  if (model.needs_quad_grid) return "grid model: the Cusick specimen is a disk mesh, which has no quad grid";
  return std::nullopt;
}

StudyRun CusickProblem::run(const ModelInfo& model, const std::string& pattern, int resolution) const {
  Scene scene = read_scene(scene_path_);
  scene.mesh.rings = resolution;
  // The annulus with the disk's radial spacing (0.4·n cells between the 9 cm support edge and the 15 cm rim) and
  // its rim ring's vertex count (8·n).
  if (pattern == "annulus")
    mesh_specimen_as_annulus(scene.mesh, scene.outputs.cusick->support_radius, 2 * resolution / 5, 8 * resolution);
  bool replaced = false;
  for (EnergySpec& e : scene.energies)
    if (find_model(e.model).kind == ModelKind::Bending) {
      e.model = model.id;
      replaced = true;
    }
  if (!replaced) scene.energies.push_back({model.id, scene.material});
  // Every model starts on the reference's branch (an n-fold cos(nφ) start, n = the reference's node count), so
  // |DC − DC_ref| compares one drape, not whichever of the several stable drapes a random start falls into
  // (measured: KL-midedge at 20 rings from the scene's random seed 1 ends in another 8-node drape, DC 0.475 and
  // 0.20 mJ more energy than the cos(8φ) one; docs/scenes.md).
  scene.initial_state.perturbation_mode = cusick_reference().nodes;
  scene.static_solve->stability = false;  // not part of the time to the solution
  scene.static_solve->solver.max_iterations = 1000;
  scene.outputs.obj = scene.outputs.vtk = false;
  const std::string dir = out_directory_ + "/" + safe(model.id) + "_" + pattern + "_" + std::to_string(resolution);
  // The log beside the run's directory, not in it: run_scene replaces the directory as a whole when it ends.
  std::filesystem::create_directories(out_directory_);
  std::ofstream log(dir + ".log.txt");

  StudyRun r;
  r.model = model.id;
  r.pattern = pattern;
  r.resolution = resolution;
  try {
    const nlohmann::json result = run_scene(scene, dir, log);
    const nlohmann::json& s = result.at("solver");
    r.dofs = result.at("free_dofs").get<int>();
    r.converged = s.at("status").get<std::string>() == "converged";
    r.iterations = s.at("iterations").get<int>();
    r.seconds = s.at("seconds").get<double>();
    r.linear_solve_seconds = s.at("linear_solver_seconds").get<double>();
    // The solver reports its total and its linear-solve part; the rest is evaluation, assembly and line search.
    r.evaluation_seconds = r.seconds - r.linear_solve_seconds;
    if (r.converged) r.quantity = result.at("cusick").at("drape_coefficient").get<double>();
    r.note = "nodes = " + std::to_string(result.at("cusick").at("nodes").get<int>());
    if (!r.converged) r.note += "; solver: " + s.at("message").get<std::string>();
  } catch (const Error& e) {
    r.converged = false;
    r.note = std::string("run failed: ") + e.what();
  }
  return r;
}

void CusickProblem::finish(std::vector<StudyRun>& runs) const {
  const CusickReference& ref = cusick_reference();
  char text[160];
  std::snprintf(text, sizeof text, "; reference %s annulus %d nodes DC = %.4f +- %.4f", ref.model.c_str(), ref.nodes,
                ref.drape_coefficient, ref.discretisation_error);
  for (StudyRun& r : runs) {
    if (r.skipped) continue;
    r.reference = ref.drape_coefficient;
    if (std::isfinite(r.quantity)) r.error = std::abs(r.quantity - ref.drape_coefficient);
    r.note += text;
  }
}

}  // namespace bendlab
