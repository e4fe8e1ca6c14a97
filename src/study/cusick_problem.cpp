#include <bendlab/study/cusick_problem.hpp>

#include <algorithm>
#include <cmath>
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

CusickProblem::CusickProblem(std::string scene_path, std::string out_directory, std::string reference_model)
    : scene_path_(std::move(scene_path)),
      out_directory_(std::move(out_directory)),
      reference_model_(std::move(reference_model)) {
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
  return "DC of " + reference_model_ +
         " on the finest disk mesh of this study (NOT mesh-converged: several stable drapes, docs/scenes.md; the "
         "spread of the reference model over the ring counts is in each row's note)";
}

std::vector<int> CusickProblem::resolutions(bool quick) const {
  // Multiples of 5 only: ring k lies at k·15 cm/rings, so only then is a ring exactly on the 9 cm edge of the
  // support (docs/scenes.md); at 6 or 8 rings the held region is the 7.5 cm disk and the specimen hangs from a
  // smaller support — a different test (measured: DC 0.31 and 0.39 for GH+03 against 0.55 at 10 rings).
  if (quick) return {5};
  return {5, 10, 15};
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
  const StudyRun* ref = nullptr;
  double lo = INFINITY, hi = -INFINITY;
  for (const StudyRun& r : runs) {
    if (r.skipped || r.model != reference_model_ || !std::isfinite(r.quantity)) continue;
    if (!ref || r.resolution > ref->resolution) ref = &r;
    lo = std::min(lo, r.quantity);
    hi = std::max(hi, r.quantity);
  }
  if (!ref) {
    for (StudyRun& r : runs)
      if (!r.skipped) r.note += "; no reference: " + reference_model_ + " has no converged run";
    return;
  }
  const double value = ref->quantity;
  char text[200];
  std::snprintf(text, sizeof text, "; reference %s at %d rings DC = %.4f; its spread over the rings: %.4f-%.4f",
                reference_model_.c_str(), ref->resolution, value, lo, hi);
  for (StudyRun& r : runs) {
    if (r.skipped) continue;
    r.reference = value;
    if (std::isfinite(r.quantity)) r.error = std::abs(r.quantity - value);
    r.note += text;
  }
}

}  // namespace bendlab
