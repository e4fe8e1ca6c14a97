#include <bendlab/study/study_problem.hpp>

#include <bendlab/energies/calibration.hpp>

namespace bendlab {

std::vector<std::string> sheet_patterns(const ModelInfo& model) {
  if (model.needs_quad_grid) return {"regular", "jittered"};
  return {"regular", "alternating", "criss-cross", "jittered", "equilateral"};
}

std::optional<std::string> non_bending_reason(const ModelInfo& model) {
  if (model.kind == ModelKind::Bending) return std::nullopt;
  return to_string(model.kind) + " model: it has no bending energy to compare (the problems that need a membrane "
                                 "or a load name theirs)";
}

std::optional<std::string> StudyProblem::skip_reason(const ModelInfo& model) const {
  return non_bending_reason(model);
}

}  // namespace bendlab
