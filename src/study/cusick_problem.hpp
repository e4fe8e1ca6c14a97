#pragma once
/// \file
/// Study problem 5, drape: the Cusick drape test (examples/scenes/cusick_drape.json, docs/scenes.md) with the
/// scene's bending model replaced by each model in turn and its disk mesh at several ring counts; drape
/// coefficient DC against the DC of a stated reference model on the finest mesh of the study.
///
/// The reference is NOT mesh-converged, and cannot honestly be called so: docs/scenes.md measured DC =
/// 0.549/0.571/0.503/0.477/0.492 for GH+03 at 10/15/20/30/40 rings, because the drape has several stable
/// equilibria (node counts) and which one a solve picks depends on the mesh. The study therefore reports the
/// reference as "model M at the finest ring count", the spread of M's DC over the study's ring counts in every
/// row's note, and the error as the absolute DC difference |DC − DC_ref| — of the same size as that spread
/// for every model, M included. The grid (thread) models cannot run: the specimen is a disk mesh, which has no
/// quad grid.

#include <string>

#include <bendlab/study/study_problem.hpp>

namespace bendlab {

class CusickProblem final : public StudyProblem {
 public:
  /// \param scene_path        the Cusick scene (its bending term, the energy of kind Bending, is replaced)
  /// \param out_directory     each run writes its result.json and log there, in <model>_<rings>/
  /// \param reference_model   the model whose finest-mesh DC is the reference (default GH+03, the scene's)
  CusickProblem(std::string scene_path, std::string out_directory, std::string reference_model = "GH+03");
  std::string name() const override { return "cusick"; }
  std::string quantity() const override;
  std::string reference_source() const override;
  std::vector<int> resolutions(bool quick) const override;
  std::vector<std::string> patterns(const ModelInfo& model) const override;
  std::optional<std::string> skip_reason(const ModelInfo& model) const override;
  StudyRun run(const ModelInfo& model, const std::string& pattern, int resolution) const override;
  void finish(std::vector<StudyRun>& runs) const override;

 private:
  std::string scene_path_, out_directory_, reference_model_;
};

}  // namespace bendlab
