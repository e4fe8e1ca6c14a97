#include "commands.hpp"

namespace bendlab::app {

void MaterialOptions::add_to(CLI::App& command) {
  command.add_option("--E", material.youngs_modulus, "Young's modulus E in Pa")->capture_default_str();
  command.add_option("--nu", material.poisson_ratio, "Poisson ratio nu, in (-1, 0.5)")->capture_default_str();
  command.add_option("--thickness", material.thickness, "thickness h in m")->capture_default_str();
  command.add_option("--D", bending_stiffness,
                     "bending stiffness D in N*m (J); replaces E h^3/(12(1-nu^2)) for bending models");
  command.add_option("--density", material.areal_density, "areal density in kg/m^2")->capture_default_str();
}

Material MaterialOptions::resolve() const {
  Material m = material;
  if (bending_stiffness != 0.0) m.bending_stiffness_override = bending_stiffness;
  m.validate();
  return m;
}

}  // namespace bendlab::app
