#include <bendlab/study/cusick_problem.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <filesystem>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/calibration.hpp>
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
  // Measured (docs/scenes.md, "Drape convergence": scripts/cusick_convergence.py on the default scene, i.e.
  // KL-midedge + stvk on the 8-fold disk graded towards the support edge with p = 2, cos(8φ) start, 20 load
  // steps): DC 0.4052, 0.4500, 0.4585, 0.4771 at 20/30/40/50 rings. KL-midedge because it is the most accurate
  // bending model that runs on the disk mesh with no calibration constant (docs/models.md; GH+03 depends on the
  // triangulation). The sequence still rises (by 0.045, 0.009, 0.019), so it is not converged and no order can be
  // fitted: the stated error is the last change, an estimate, not a bound.
  static const CusickReference reference{"KL-midedge", 50, 8, 0.4771, 0.019};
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
                "DC = %.4f +- %.3f of %s + stvk at %d rings on its %d-node drape (the default scene's protocol: "
                "8-fold disk graded towards the support edge, perturbation_mode %d, 20 load steps), measured in "
                "docs/scenes.md (Drape convergence); +- is the DC change of the last refinement step (an estimate: "
                "the sequence is not converged). A run that falls into another node count (see its note) is "
                "another drape",
                ref.drape_coefficient, ref.discretisation_error, ref.model.c_str(), ref.rings, ref.nodes, ref.nodes);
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

std::vector<std::string> CusickProblem::patterns(const ModelInfo& model) const { return {"disk"}; }

std::optional<std::string> CusickProblem::skip_reason(const ModelInfo& model) const {
  if (auto reason = non_bending_reason(model)) return reason;
  if (needs_quad_grid(model)) return "grid model: the Cusick specimen is a disk mesh, which has no quad grid";
  return std::nullopt;
}

StudyRun CusickProblem::run(const ModelInfo& model, const std::string& pattern, int resolution) const {
  Scene scene = read_scene(scene_path_);
  scene.mesh.rings = resolution;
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
  const std::string dir = out_directory_ + "/" + safe(model.id) + "_" + std::to_string(resolution);
  std::filesystem::create_directories(dir);
  std::ofstream log(dir + "/log.txt");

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
  std::snprintf(text, sizeof text, "; reference %s %d rings %d nodes DC = %.4f +- %.3f", ref.model.c_str(), ref.rings,
                ref.nodes, ref.drape_coefficient, ref.discretisation_error);
  for (StudyRun& r : runs) {
    if (r.skipped) continue;
    r.reference = ref.drape_coefficient;
    if (std::isfinite(r.quantity)) r.error = std::abs(r.quantity - ref.drape_coefficient);
    r.note += text;
  }
}

}  // namespace bendlab
