#include <bendlab/energies/core/material.hpp>

#include <cmath>

#include <bendlab/common/error.hpp>

namespace bendlab {

namespace {
void require(bool ok, const char* field, double value, const char* valid) {
  if (!ok) throw ParameterError(detail::concat("material.", field, " = ", value, " is invalid: must be ", valid));
}
}  // namespace

void Material::validate() const {
  require(std::isfinite(youngs_modulus) && youngs_modulus > 0.0, "youngs_modulus", youngs_modulus,
          "finite and > 0 (Pa)");
  require(std::isfinite(poisson_ratio) && poisson_ratio > -1.0 && poisson_ratio < 0.5, "poisson_ratio",
          poisson_ratio, "in (-1, 0.5)");
  require(std::isfinite(thickness) && thickness > 0.0, "thickness", thickness, "finite and > 0 (m)");
  require(std::isfinite(areal_density) && areal_density >= 0.0, "areal_density", areal_density,
          "finite and >= 0 (kg/m^2)");
  if (bending_stiffness_override)
    require(std::isfinite(*bending_stiffness_override) && *bending_stiffness_override > 0.0, "bending_stiffness",
            *bending_stiffness_override, "finite and > 0 (N*m)");
}

}  // namespace bendlab
