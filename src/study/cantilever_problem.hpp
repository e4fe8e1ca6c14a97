#pragma once
/// \file
/// Study problem 3, large deflection: a strip of length L = 0.2 m and width b = L/8, clamped horizontally at
/// one end, bending under its own weight; tip deflection against the heavy elastica (heavy_elastica.hpp).
///
/// Material: E = 3e8 Pa, ν = 0, h = 0.5 mm, ρ_A = 0.2 kg/m² — ν = 0 so that the strip's stiffness EI = D·b has
/// no wide-plate/narrow-beam ambiguity (D against E h³/12: they differ by 1/(1−ν²)) and no anticlastic curvature.
/// Then α = ρ_A g L³/D = 5.02: the linear theory (α/8 = 0.63 L) overestimates the deflection by about a third,
/// while the tip angle stays well short of vertical. The membrane (stvk, E h = 1.5e5 N/m) stretches by
/// ρ_A g L/(E h) ≈ 3e-6: the inextensible reference is right to that order.
///
/// Mesh: the rectangle [−Δx, L] × [0, b] with n + 1 cells along x (Δx = L/n) and max(2, n/8) across; the vertices
/// with x ≤ Δx/2 (the columns x = −Δx and x = 0, which hold the first cells' triangles and so the slope) are
/// clamped, so the free length is L from the clamp line x = 0. Load: gravity, in 10 load steps (Newton,
/// hybrid PSD handling, |g| ≤ 1e-8 |g0| per step). Measured: the mean downward displacement of the tip vertices
/// (rest x = L). The equilateral sheet is not run: its ends are zigzags, so it has neither a clamp line nor a tip
/// edge. The grid models run on the rectangle's quad grid ("regular") and its jittered version.

#include <bendlab/study/study_problem.hpp>

namespace bendlab {

class CantileverProblem final : public StudyProblem {
 public:
  std::string name() const override { return "cantilever"; }
  std::string quantity() const override;
  std::string reference_source() const override;
  std::vector<int> resolutions(bool quick) const override;
  std::vector<std::string> patterns(const ModelInfo& model) const override;
  StudyRun run(const ModelInfo& model, const std::string& pattern, int resolution) const override;
  std::optional<std::string> error_must_fall(const ModelInfo& model, const std::string& pattern) const override;
};

}  // namespace bendlab
