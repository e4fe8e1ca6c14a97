#pragma once
/// \file
/// The speed-against-error study (issue 9): the interface one problem of the study implements. A problem builds
/// one run for a model id, a mesh pattern and a resolution, solves it (or evaluates it), and returns the DOFs,
/// the wall time and its parts, the measured quantity, and its error against a reference whose source the
/// problem names. The runner (study_runner.hpp) iterates over the model registry, so a new model joins every
/// problem automatically; a model that cannot do a problem is skipped with the problem's reason.
///
/// Adding a problem (e.g. the square plates and the Scordelis–Lo roof of the shell branch) is one class that
/// implements StudyProblem, in its own file, and one line in study_problems() (study_runner.cpp).

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <bendlab/energies/registry.hpp>

namespace bendlab {

/// One run of one problem: what the CSV of that problem holds per line.
struct StudyRun {
  std::string model;        ///< registry id (the bending model; membranes are named in the problem)
  std::string pattern;      ///< mesh pattern, e.g. "regular", "equilateral", "disk"; may carry a variant ("/45deg")
  int resolution = 0;       ///< the problem's resolution parameter (cells per side, cells along a strip, rings)
  int dofs = 0;             ///< free DOFs of the solve (all DOFs for evaluation-only problems)
  bool converged = false;   ///< the solve reached its tolerance (evaluation-only problems: true)
  int iterations = 0;       ///< Newton iterations, summed over load steps (0 for evaluation-only problems)
  double seconds = 0.0;     ///< wall time from the built model to the converged result, s
  /// Wall time in energy, gradient and Hessian evaluations and assembly (line-search trials included), s.
  double evaluation_seconds = 0.0;
  double linear_solve_seconds = 0.0;  ///< wall time in factorizations and solves of the Newton systems, s
  double quantity = std::numeric_limits<double>::quiet_NaN();   ///< the measured value (unit: the problem's)
  double reference = std::numeric_limits<double>::quiet_NaN();  ///< the reference value, same unit
  /// The error the plots use: |quantity − reference| / |reference| unless the problem says otherwise.
  double error = std::numeric_limits<double>::quiet_NaN();
  std::string note;         ///< why a run was skipped or failed, or what else to know about it
  bool skipped = false;     ///< true: not run (note says why); no numbers
};

/// A problem of the study.
class StudyProblem {
 public:
  virtual ~StudyProblem() = default;
  /// Short name, also the CSV file name: "cylinder", "sphere_cap", "cantilever", "cusick".
  virtual std::string name() const = 0;
  /// What is measured, with its unit, and how the error is defined.
  virtual std::string quantity() const = 0;
  /// Where the reference value comes from (paper, closed form, converged computation).
  virtual std::string reference_source() const = 0;
  /// The resolutions of the study: small ones in quick mode (CI), the report's otherwise.
  virtual std::vector<int> resolutions(bool quick) const = 0;
  /// The mesh patterns this model is run on (may be empty: then skip_reason says why).
  virtual std::vector<std::string> patterns(const ModelInfo& model) const = 0;
  /// Why this model cannot do this problem, or nothing when it can. Default: non-bending models are skipped
  /// (non_bending_reason below).
  virtual std::optional<std::string> skip_reason(const ModelInfo& model) const;
  /// One run: builds, solves (or evaluates) and measures. Failures of the solve are reported in the returned
  /// run (converged = false, note), not thrown.
  virtual StudyRun run(const ModelInfo& model, const std::string& pattern, int resolution) const = 0;
  /// Called once with all runs of the problem (skipped ones included), for references that come from the runs
  /// themselves (the Cusick drape: the finest mesh of a stated model). Default: nothing.
  virtual void finish(std::vector<StudyRun>& runs) const {}
  /// Whether theory says this run's error must fall as the resolution grows (asserted by the quick mode), and
  /// why; nothing when it does not say so (a bounded bias, a model that depends on the mesh, no theory).
  /// Read from the model's registry facts (ModelInfo: consistency, exact_lattices), not from lists of ids.
  virtual std::optional<std::string> error_must_fall(const ModelInfo& model, const std::string& pattern) const {
    return std::nullopt;
  }
};

/// The mesh patterns a model can be studied on when the problem uses the 1 m calibration sheets
/// (calibration.hpp): every triangulation ("regular", "alternating", "criss-cross", "jittered", "equilateral")
/// for mesh models; for grid models, which only see the quad grid, "regular" (the quad grid) and "jittered" (the
/// jittered grid) — the calibration tables' rows.
std::vector<std::string> sheet_patterns(const ModelInfo& model);

/// The reason every problem of the study skips a non-bending model (membranes and loads have no bending energy
/// to compare), or nothing for a bending model.
std::optional<std::string> non_bending_reason(const ModelInfo& model);

}  // namespace bendlab
