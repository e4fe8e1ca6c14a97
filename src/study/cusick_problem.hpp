#pragma once
/// \file
/// Study problem 5, drape: the Cusick drape test (examples/scenes/cusick_drape.json, docs/scenes.md) with the
/// scene's bending model replaced by each model in turn, on two meshes of the specimen at several resolutions n:
/// "disk" — the scene's graded 8-fold disk at n rings (multiples of 5: only then is a ring on the 9 cm support
/// edge) — and "annulus" — the graded polar lattice with the same radial spacing (0.4·n cells outside the
/// support, one inside for the clamp) and as many rim vertices (8·n per ring); drape coefficient DC against a
/// mesh-converged reference.
///
/// The reference (cusick_reference()) is KL-midedge + stvk on the annulus, extrapolated from the refinement study
/// of docs/scenes.md ("Drape convergence") on the 8-node drape. Every run starts on that branch
/// (initial_state.perturbation_mode = its node count), but the drape has several stable equilibria and a model or
/// a coarse mesh may still end in another: each row's note gives the run's node count, and a row with another
/// count has an error |DC − DC_ref| that contains the difference between two drapes. The grid (thread) models
/// cannot run: neither mesh has a quad grid.

#include <string>

#include <bendlab/study/study_problem.hpp>

namespace bendlab {

/// The measured reference of the study (docs/scenes.md, "Drape convergence", which has the command): the DC of
/// `model` + stvk on `mesh` started in perturbation_mode `nodes` (an n-fold start), extrapolated from a refinement
/// sequence whose finest mesh has `finest_cells` radial cells, and the band around it (absolute).
struct CusickReference {
  std::string model;
  std::string mesh;  ///< how the refinement sequence was meshed, for the report
  int finest_cells;
  int nodes;
  double drape_coefficient;
  double discretisation_error;
};
const CusickReference& cusick_reference();

class CusickProblem final : public StudyProblem {
 public:
  /// \param scene_path        the Cusick scene (its bending term, the energy of kind Bending, is replaced)
  /// \param out_directory     each run writes its result.json and log there, in <model>_<pattern>_<n>/
  CusickProblem(std::string scene_path, std::string out_directory);
  std::string name() const override { return "cusick"; }
  std::string quantity() const override;
  std::string reference_source() const override;
  std::vector<int> resolutions(bool quick) const override;
  std::vector<std::string> patterns(const ModelInfo& model) const override;
  std::optional<std::string> skip_reason(const ModelInfo& model) const override;
  StudyRun run(const ModelInfo& model, const std::string& pattern, int resolution) const override;
  void finish(std::vector<StudyRun>& runs) const override;

 private:
  std::string scene_path_, out_directory_;
};

}  // namespace bendlab
