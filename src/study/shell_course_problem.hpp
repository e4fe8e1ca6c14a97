#pragma once
/// \file
/// Study problems 2 and 4, from the linear shell obstacle course (scene/shell_course.hpp): the simply supported
/// and the clamped square plate under uniform load (Timoshenko coefficients), and the Scordelis–Lo roof (a curved
/// rest state). Each run solves the course's problem with the `stvk` membrane plus the bending model, on the
/// regular and the jittered triangulation; error = |w/w_ref − 1|. The clamped plate is clamped as the model can
/// express it (plate_clamp_for: the director shells by their boundary clamp, the others by two held rows).

#include <bendlab/study/study_problem.hpp>

namespace bendlab {

class ShellCourseProblem final : public StudyProblem {
 public:
  enum class Kind { SimplySupportedPlate, ClampedPlate, ScordelisLo };
  explicit ShellCourseProblem(Kind kind) : kind_(kind) {}

  std::string name() const override;
  std::string quantity() const override;
  std::string reference_source() const override;
  std::vector<int> resolutions(bool quick) const override;
  std::vector<std::string> patterns(const ModelInfo& model) const override;
  std::optional<std::string> skip_reason(const ModelInfo& model) const override;
  StudyRun run(const ModelInfo& model, const std::string& pattern, int resolution) const override;
  std::optional<std::string> error_must_fall(const ModelInfo& model, const std::string& pattern) const override;

 private:
  Kind kind_;
};

}  // namespace bendlab
