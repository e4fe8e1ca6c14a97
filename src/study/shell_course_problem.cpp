#include <bendlab/study/shell_course_problem.hpp>

#include <chrono>
#include <cmath>

#include <bendlab/energies/calibration.hpp>
#include <bendlab/scene/shell_course.hpp>

namespace bendlab {
namespace {

// The problem for `model` (the clamped plate by the clamp the model expresses: plate_clamp_for).
ShellProblem build(ShellCourseProblem::Kind kind, int n, CourseMesh mesh, const std::string& model_id) {
  switch (kind) {
    case ShellCourseProblem::Kind::SimplySupportedPlate: return square_plate_problem(PlateSupport::Simple, n, mesh);
    case ShellCourseProblem::Kind::ClampedPlate: return square_plate_problem(plate_clamp_for(model_id), n, mesh);
    case ShellCourseProblem::Kind::ScordelisLo: return scordelis_lo_problem(n, mesh);
  }
  return {};
}

}  // namespace

std::string ShellCourseProblem::name() const {
  switch (kind_) {
    case Kind::SimplySupportedPlate: return "plate_ss";
    case Kind::ClampedPlate: return "plate_clamped";
    case Kind::ScordelisLo: return "scordelis_lo";
  }
  return "?";
}

std::string ShellCourseProblem::quantity() const {
  const std::string what = kind_ == Kind::ScordelisLo
                               ? "vertical displacement at the midpoint of a free edge (ft), linear response"
                               : "centre deflection of the unit square plate under q = 1 (m), linear response";
  return what + "; stvk membrane plus the model, Newton at load factor 1e-4 (scene/shell_course.hpp); "
                "error = |w/w_ref - 1|";
}

std::string ShellCourseProblem::reference_source() const {
  return build(kind_, 4, CourseMesh::Regular, "KL-midedge").source;
}

std::vector<int> ShellCourseProblem::resolutions(bool quick) const {
  if (quick) return {4, 8};
  return {4, 8, 16, 32};
}

std::vector<std::string> ShellCourseProblem::patterns(const ModelInfo&) const { return {"regular", "jittered"}; }

std::optional<std::string> ShellCourseProblem::skip_reason(const ModelInfo& model) const {
  if (auto reason = non_bending_reason(model)) return reason;
  if (model.needs_quad_grid)
    return std::string("grid (thread) model: the obstacle-course meshes carry no quad grid (and the roof's rest "
                       "threads are curved out of plane)");
  return std::nullopt;
}

StudyRun ShellCourseProblem::run(const ModelInfo& model, const std::string& pattern, int resolution) const {
  const ShellProblem problem = build(kind_, resolution, course_mesh_from_string(pattern), model.id);
  const auto start = std::chrono::steady_clock::now();
  const ShellResult result = solve_shell_problem(problem, model.id);
  StudyRun run;
  run.model = model.id;
  run.pattern = pattern;
  run.resolution = resolution;
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!result.skipped.empty()) {
    run.skipped = true;
    run.note = result.skipped;
    return run;
  }
  run.dofs = result.num_free_dofs;
  run.converged = result.converged;
  run.quantity = result.value;
  run.reference = problem.reference;
  run.error = std::abs(result.normalised - 1.0);
  run.note = "time includes building the terms; its parts and the iteration count are not recorded by the course";
  return run;
}

std::optional<std::string> ShellCourseProblem::error_must_fall(const ModelInfo& model,
                                                               const std::string& pattern) const {
  // Measured convergence in the course (docs/results/README.md, asserted in tests/scene/shell_course.cpp):
  // KL-midedge converges at second order on the regular simply supported plate, COS00 falls monotonically
  // there from n = 4; both approach the Scordelis–Lo value from below on the regular mesh.
  const bool shell = model.consistency != MeshConsistency::CalibratedLattices;
  if (shell && pattern == "regular" && kind_ != Kind::ClampedPlate)
    return "continuum Kirchhoff-Love shell on a valence-6 mesh: converges (measured orders in docs/results)";
  return std::nullopt;
}

}  // namespace bendlab
