#include <bendlab/energies/registry.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/bending/discrete_shells.hpp>
#include <bendlab/energies/external/gravity.hpp>
#include <bendlab/energies/membrane/stvk_triangle.hpp>

namespace bendlab {

std::string to_string(ModelKind kind) {
  switch (kind) {
    case ModelKind::Membrane: return "membrane";
    case ModelKind::Bending: return "bending";
    case ModelKind::External: return "external";
  }
  return "?";
}

const std::vector<ModelInfo>& model_registry() {
  static const std::vector<ModelInfo> registry = {
      {"stvk", "StVK constant-strain triangle membrane (plane stress)", ModelKind::Membrane,
       "triangle (3 vertices)", "St. Venant-Kirchhoff material, e.g. Bonet & Wood, Nonlinear Continuum Mechanics",
       "E [Pa], nu [-], thickness h [m]; lambda = E nu/(1-nu^2), mu = E/(2(1+nu))", make_stvk_term},
      {"GH+03", "discrete shells hinge bending", ModelKind::Bending, "hinge (4 vertices)",
       "Grinspun, Hirani, Desbrun & Schroeder, Discrete Shells, SCA 2003",
       "D = E h^3/(12(1-nu^2)) [N m] (or given); k_B = D/6 (exact on equilateral meshes)",
       make_discrete_shells_term},
      {"gravity", "gravity on lumped vertex masses", ModelKind::External, "triangle (3 vertices)",
       "-", "areal density rho_A [kg/m^2]; g = (0, 0, -9.81) m/s^2", make_gravity_term},
  };
  return registry;
}

const ModelInfo& find_model(const std::string& id) {
  std::string valid;
  for (const ModelInfo& m : model_registry()) {
    if (m.id == id) return m;
    valid += (valid.empty() ? "" : ", ") + m.id;
  }
  throw ParameterError(detail::concat("unknown model id '", id, "'; valid ids: ", valid));
}

}  // namespace bendlab
