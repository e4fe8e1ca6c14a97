#pragma once
/// \file
/// Study problem 1b, geometry: the 1 m × 1 m calibration sheet of each pattern (flat rest state) mapped onto a
/// sphere of radius R = 5 m, bending energy against the Kirchhoff value.
///
/// No flat sheet maps isometrically onto a sphere, so the map is chosen to make the reference unambiguous: the
/// inverse Lambert azimuthal equal-area projection about the sheet's centroid (Snyder, Map Projections — A
/// Working Manual, USGS Prof. Paper 1395, 1987, §24), which preserves area. The Kirchhoff density on a sphere,
/// κ1 = κ2 = 1/R, is (D/2)[(κ1+κ2)² − 2(1−ν)κ1κ2] = (1+ν)D/R², and with an area-preserving map its integral
/// is (1+ν)(D/R²)·(rest area) exactly. The map stretches the sheet (radial factor 1/cos(φ/2), tangential
/// cos(φ/2), φ the polar angle): at R = 5 m the largest strain, at the corners, is 1 − cos(φ/2) ≈ 2.5e-3 — the
/// size of the ambiguity of a flat-rest bending model on a non-isometric deformation.
///
/// This problem sees the Gaussian term 2(1−ν)κ1κ2, which the cylinder does not: a model with effective Poisson
/// ratio ν_eff converges to the ratio (1+ν_eff)/(1+ν), e.g. (docs/design.md, "Calibration and conventions"; ν = 0.3)
/// the hinge models on the equilateral lattice (ν_eff = −1/3) to 0.51, the squared-mean-curvature models (ν_eff = 1) to
/// 1.54, the thread models (no κ1κ2 coupling, ν_eff = 0) to 0.77; only a full Kirchhoff–Love model reaches 1.

#include <bendlab/study/study_problem.hpp>

namespace bendlab {

class SphereCapProblem final : public StudyProblem {
 public:
  std::string name() const override { return "sphere_cap"; }
  std::string quantity() const override;
  std::string reference_source() const override;
  std::vector<int> resolutions(bool quick) const override;
  std::vector<std::string> patterns(const ModelInfo& model) const override { return sheet_patterns(model); }
  StudyRun run(const ModelInfo& model, const std::string& pattern, int resolution) const override;
};

/// Maps the flat positions `flat` (z = 0, #V by 3) onto the sphere of radius R (m) touching the plane at the
/// centroid c from above (centre c + R·e_z), by the inverse Lambert azimuthal equal-area projection: a point at
/// distance ρ from c along u goes to polar angle φ = 2 asin(ρ/(2R)), to c + R sin φ·u + R(1 − cos φ)·e_z.
/// Areas are preserved. Throws ParameterError unless R > 0 and every ρ ≤ 2R.
Positions map_onto_sphere(const Positions& flat, double radius);

}  // namespace bendlab
