#include <bendlab/study/cylinder_problem.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/calibration.hpp>
#include <bendlab/solvers/edge_unknowns.hpp>
#include <bendlab/study/bending_evaluation.hpp>

namespace bendlab {

namespace {
constexpr double kRadius = 0.5;  // m, as the calibration tables of docs/models.md
}  // namespace

std::pair<std::string, int> split_direction(const std::string& pattern) {
  const std::size_t slash = pattern.find('/');
  if (slash == std::string::npos) return {pattern, 0};
  const std::string variant = pattern.substr(slash + 1);
  if (variant.size() < 4 || variant.substr(variant.size() - 3) != "deg")
    throw ParameterError(detail::concat("study pattern '", pattern, "': the variant after '/' must be <degrees>deg"));
  return {pattern.substr(0, slash), std::stoi(variant.substr(0, variant.size() - 3))};
}

std::string CylinderProblem::quantity() const {
  return "ratio E_model / E_Kirchhoff of a 1 m x 1 m sheet rolled isometrically onto R = 0.5 m (a small-deflection "
         "model: deflected by w = s^2/(2R), its cylinder); error = |ratio - 1|";
}

std::string CylinderProblem::reference_source() const {
  return "Kirchhoff plate energy of a cylinder, (D/2)(1/R^2) per unit area (K = 0; e.g. Timoshenko & "
         "Woinowsky-Krieger, Theory of Plates and Shells, 1959, ch. 1): ratio 1";
}

std::vector<int> CylinderProblem::resolutions(bool quick) const {
  if (quick) return {8, 16};
  return {8, 16, 32, 64};
}

std::vector<std::string> CylinderProblem::patterns(const ModelInfo& model) const {
  std::vector<std::string> out;
  for (const std::string& p : sheet_patterns(model)) {
    out.push_back(p + "/0deg");
    out.push_back(p + "/45deg");
  }
  return out;
}

StudyRun CylinderProblem::run(const ModelInfo& model, const std::string& pattern, int resolution) const {
  const auto [mesh_pattern, degrees] = split_direction(pattern);
  const double direction = degrees * std::numbers::pi / 180.0;
  const TriangleMesh sheet = calibration_sheet(mesh_pattern, resolution);
  const std::optional<QuadGrid> grid = calibration_grid(mesh_pattern, resolution);
  const QuadGrid* g = grid ? &*grid : nullptr;
  const Material material;  // the default material, as the calibration tables of docs/models.md
  const CylinderCalibration c =
      cylinder_calibration(model, sheet, material, kRadius, direction, g, [](const Objective& o, Eigen::VectorXd& x) {
        minimise_scalar_unknowns(o, x);
      });
  const BendingEvaluation e =
      evaluate_bending(model, sheet, g, material, calibration_cylinder(model, sheet.V, kRadius, direction));
  return energy_ratio_run(model, pattern, resolution, e, c.ratio);
}

std::optional<std::string> CylinderProblem::error_must_fall(const ModelInfo& model,
                                                            const std::string& pattern) const {
  // Where docs/design.md ("Lattice identities") and the tables of docs/models.md say the model's constant is exact, the
  // ratio converges to 1 at first order in 1/n (the hinge-free boundary strip): its error must fall.
  const auto [mesh_pattern, degrees] = split_direction(pattern);
  const bool axis = degrees == 0;
  const auto exact_on = [&](ExactLattice lattice) {
    return std::ranges::find(model.exact_lattices, lattice) != model.exact_lattices.end();
  };
  if (model.consistency == MeshConsistency::AnyMesh)
    return "converges to Kirchhoff on every mesh (ModelInfo::consistency; the boundary layer of the free "
           "directors falls as 1/n, docs/models.md)";
  if (mesh_pattern == "equilateral" && exact_on(ExactLattice::Equilateral))
    return "calibrated exactly on the equilateral lattice, every direction (docs/design.md, lattice identities)";
  if (mesh_pattern == "regular" && axis && exact_on(ExactLattice::RightIsoscelesGridAxis))
    return "calibrated exactly on the right-isosceles lattice bent about a grid axis "
           "(docs/design.md, lattice identities)";
  if (mesh_pattern == "regular" && axis && exact_on(ExactLattice::SquareGridAxis))
    return "thread models are exact on the square grid bent about a grid axis (docs/design.md, lattice identities)";
  return std::nullopt;
}

}  // namespace bendlab
