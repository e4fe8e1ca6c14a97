#include <bendlab/study/sphere_cap_problem.hpp>

#include <cmath>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/calibration.hpp>
#include <bendlab/mesh/face_areas.hpp>
#include <bendlab/study/bending_evaluation.hpp>

namespace bendlab {

namespace {
constexpr double kRadius = 5.0;  // m: strain of the equal-area map ≤ 2.5e-3 on the unit sheet (header)
}  // namespace

Positions map_onto_sphere(const Positions& flat, double radius) {
  if (!(radius > 0.0) || !std::isfinite(radius))
    throw ParameterError(detail::concat("map_onto_sphere: radius = ", radius, " must be finite and > 0 (m)"));
  const Eigen::RowVector3d centroid = flat.colwise().mean();
  Positions out(flat.rows(), 3);
  for (int i = 0; i < flat.rows(); ++i) {
    const Eigen::RowVector3d p = flat.row(i) - centroid;
    const double rho = std::hypot(p[0], p[1]);
    if (rho > 2.0 * radius)
      throw ParameterError(detail::concat("map_onto_sphere: vertex ", i, " is ", rho, " m from the centroid, more "
                                          "than the sphere's diameter 2R = ", 2.0 * radius, " m"));
    const double phi = 2.0 * std::asin(rho / (2.0 * radius));
    const Eigen::RowVector3d u = rho > 0.0 ? Eigen::RowVector3d(p[0] / rho, p[1] / rho, 0.0)
                                           : Eigen::RowVector3d(1.0, 0.0, 0.0);
    out.row(i) = centroid + radius * std::sin(phi) * u + Eigen::RowVector3d(0.0, 0.0, radius * (1.0 - std::cos(phi)));
  }
  return out;
}

std::string SphereCapProblem::quantity() const {
  return "ratio E_model / E_Kirchhoff of a 1 m x 1 m flat-rest sheet mapped equal-area onto a sphere R = 5 m "
         "(nu = 0.3); error = |ratio - 1|";
}

std::string SphereCapProblem::reference_source() const {
  return "Kirchhoff plate energy (D/2)[(k1+k2)^2 - 2(1-nu)k1k2] = (1+nu)D/R^2 per unit area on a sphere "
         "(Timoshenko & Woinowsky-Krieger 1959, ch. 1), integrated exactly over an equal-area map (Lambert; Snyder "
         "1987): ratio 1";
}

std::vector<int> SphereCapProblem::resolutions(bool quick) const {
  if (quick) return {8, 16};
  return {8, 16, 32, 64};
}

StudyRun SphereCapProblem::run(const ModelInfo& model, const std::string& pattern, int resolution) const {
  const TriangleMesh sheet = calibration_sheet(pattern, resolution);
  const std::optional<QuadGrid> grid = calibration_grid(pattern, resolution);
  const Material material;  // ν = 0.3 (the default): the reference depends on ν, the ratio not on D
  const BendingEvaluation e =
      evaluate_bending(model, sheet, grid ? &*grid : nullptr, material, map_onto_sphere(sheet.V, kRadius));
  const double kirchhoff =
      (1.0 + material.poisson_ratio) * material.bending_stiffness() / (kRadius * kRadius) * face_areas(sheet).sum();
  return energy_ratio_run(model, pattern, resolution, e, e.energy / kirchhoff);
}

}  // namespace bendlab
