#pragma once
/// \file
/// Physical parameters of a thin sheet (SI units) and the constants every model derives from them.

#include <optional>
#include <string>

namespace bendlab {

/// Isotropic thin-sheet material. Every bending model maps these to its own constants so that it approaches the
/// same Kirchhoff plate energy ∫ D/2 [(κ1+κ2)² − 2(1−ν)κ1κ2] dA (docs/design.md, "Calibration and conventions").
struct Material {
  double youngs_modulus = 2.0e6;  ///< E in Pa. Default: a woven cotton-like cloth, Eh = 1000 N/m at h = 0.5 mm.
  double poisson_ratio = 0.3;     ///< ν, dimensionless, in (−1, 0.5).
  double thickness = 5.0e-4;      ///< h in m, > 0.
  double areal_density = 0.2;     ///< ρ_A in kg/m², ≥ 0 (mass per unit rest area).
  /// D in N·m (= J). When set, replaces E h³/(12(1−ν²)) for the bending models (e.g. a measured fabric
  /// bending rigidity B); membrane models still use E, ν, h.
  std::optional<double> bending_stiffness_override;

  /// Bending stiffness D = E h³ / (12 (1 − ν²)) in N·m, or the override.
  double bending_stiffness() const {
    if (bending_stiffness_override) return *bending_stiffness_override;
    return youngs_modulus * thickness * thickness * thickness / (12.0 * (1.0 - poisson_ratio * poisson_ratio));
  }
  /// Plane-stress Lamé constant λ = E ν / (1 − ν²) in Pa (the 2-D constant, not the 3-D one).
  double lame_lambda() const { return youngs_modulus * poisson_ratio / (1.0 - poisson_ratio * poisson_ratio); }
  /// Shear modulus μ = E / (2 (1 + ν)) in Pa.
  double lame_mu() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }

  /// Throws ParameterError naming the first field outside its valid range (and the range).
  void validate() const;
};

}  // namespace bendlab
