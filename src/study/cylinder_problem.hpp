#pragma once
/// \file
/// Study problem 1a, geometry: the 1 m × 1 m calibration sheet of each pattern rolled isometrically onto a
/// cylinder of radius 0.5 m (calibration.hpp), bending energy against the Kirchhoff value (D/2)(1/R²)·Area.
/// Two bending directions, 0° and 45° to the grid's x axis ("regular/0deg", "regular/45deg"): the spread
/// between them is the model's dependence on mesh orientation.

#include <bendlab/study/study_problem.hpp>

namespace bendlab {

class CylinderProblem final : public StudyProblem {
 public:
  std::string name() const override { return "cylinder"; }
  std::string quantity() const override;
  std::string reference_source() const override;
  std::vector<int> resolutions(bool quick) const override;
  std::vector<std::string> patterns(const ModelInfo& model) const override;
  StudyRun run(const ModelInfo& model, const std::string& pattern, int resolution) const override;
  std::optional<std::string> error_must_fall(const ModelInfo& model, const std::string& pattern) const override;
};

/// Splits a study pattern "regular/45deg" into the mesh pattern ("regular") and the direction in degrees (45);
/// a pattern without "/…deg" has direction 0. Throws ParameterError for a malformed variant.
std::pair<std::string, int> split_direction(const std::string& pattern);

}  // namespace bendlab
