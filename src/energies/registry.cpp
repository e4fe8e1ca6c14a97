#include <bendlab/energies/registry.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/bending/baraff_witkin.hpp>
#include <bendlab/energies/bending/breen.hpp>
#include <bendlab/energies/bending/bridson_force.hpp>
#include <bendlab/energies/bending/choi_ko.hpp>
#include <bendlab/energies/bending/discrete_shells.hpp>
#include <bendlab/energies/bending/eberhardt.hpp>
#include <bendlab/energies/bending/eischen_bigliani.hpp>
#include <bendlab/energies/bending/etzmuss.hpp>
#include <bendlab/energies/bending/kirchhoff_plate.hpp>
#include <bendlab/energies/bending/kl_director.hpp>
#include <bendlab/energies/bending/kl_midedge.hpp>
#include <bendlab/energies/bending/mean_curvature.hpp>
#include <bendlab/energies/bending/quadratic_bending.hpp>
#include <bendlab/energies/bending/umbrella.hpp>
#include <bendlab/energies/bending/volino.hpp>
#include <bendlab/energies/external/gravity.hpp>
#include <bendlab/energies/membrane/neo_hookean_triangle.hpp>
#include <bendlab/energies/membrane/stvk_triangle.hpp>
#include <bendlab/energies/shell/subdivision_shell.hpp>

namespace bendlab {

std::string to_string(ModelKind kind) {
  switch (kind) {
    case ModelKind::Membrane: return "membrane";
    case ModelKind::Bending: return "bending";
    case ModelKind::External: return "external";
  }
  return "?";
}

namespace {
// The `make` of a force model: there is no energy term to build.
[[noreturn]] std::unique_ptr<TermBase> refuse_energy_of_force_model(const std::string& id) {
  throw ParameterError(detail::concat("model ", id, " is a force model (no energy): it cannot be minimised or "
                                      "evaluated as an energy; run it by dynamics (backward Euler, BDF2) or use "
                                      "its forces (Objective::add_force_term, make_objective)"));
}

// The catalogue, built-in models first; register_model appends.
std::vector<ModelInfo>& mutable_registry() {
  static std::vector<ModelInfo> registry = {
      {"stvk", "StVK constant-strain triangle membrane (plane stress)", ModelKind::Membrane,
       "triangle (3 vertices)", "St. Venant-Kirchhoff material, e.g. Bonet & Wood, Nonlinear Continuum Mechanics",
       "E [Pa], nu [-], thickness h [m]; lambda = E nu/(1-nu^2), mu = E/(2(1+nu))", make_stvk_term},
      {"neohookean", "compressible neo-Hookean constant-strain triangle membrane (barrier against collapse)",
       ModelKind::Membrane, "triangle (3 vertices)",
       "compressible neo-Hookean material, e.g. Bonet & Wood, Nonlinear Continuum Mechanics, 6.4.3",
       "E [Pa], nu [-], thickness h [m]; plane-stress lambda, mu as stvk (same small-strain membrane)",
       make_neo_hookean_term},
      {"GH+03", "discrete shells hinge bending", ModelKind::Bending, "hinge (4 vertices)",
       "Grinspun, Hirani, Desbrun & Schroeder, Discrete Shells, SCA 2003",
       "D = E h^3/(12(1-nu^2)) [N m] (or given); k_B = D/6 (exact on equilateral meshes)",
       make_discrete_shells_term},
      {"KL-midedge", "Kirchhoff-Love shell bending, second fundamental form from mid-edge normals (sin form)",
       ModelKind::Bending, "face + 3 neighbouring apexes (6 vertices)",
       "Grinspun, Gingold, Reisman & Zorin, Computing Discrete Shape Operators on General Meshes, EG 2006; "
       "Weischedel 2012 (PhD thesis, Goettingen); Chen, Sastry, van Rees & Vouga, SIGGRAPH 2018",
       "D [N m], nu [-]; W = A (D/2)[nu (tr M)^2 + (1-nu) tr M^2], M = I_rest^-1 (II - II_rest); no calibration "
       "constant; boundary directors minimised out (moment-free edges); pair with the stvk membrane",
       make_kl_midedge_term},
      {"KL-director-tan",
       "Kirchhoff-Love shell bending, mid-edge normals with one director unknown per edge (tan form)",
       ModelKind::Bending, "face + 3 neighbouring apexes (6 vertices) + 3 edge directors",
       "Chen, Sastry, van Rees & Vouga, Physical simulation of environmentally induced thin shell deformation, "
       "SIGGRAPH 2018",
       "D [N m], nu [-]; as KL-midedge with c_i = 2 h_i tan(theta_i/2 + s_i phi_e), phi_e [rad] solved for; no "
       "calibration constant; clamp = boundary directors held at 0, free/simple edge = directors free",
       [](const ModelContext& c) { return make_kl_director_term(c, DirectorForm::Tan); }, {}, true, true},
      {"KL-director-sin",
       "Kirchhoff-Love shell bending, mid-edge normals with one director unknown per edge (sin form)",
       ModelKind::Bending, "face + 3 neighbouring apexes (6 vertices) + 3 edge directors",
       "Weischedel, A discrete geometric view on shear-deformable shell models, PhD thesis, Goettingen 2012",
       "D [N m], nu [-]; as KL-director-tan with sin in place of tan (no fold barrier)",
       [](const ModelContext& c) { return make_kl_director_term(c, DirectorForm::Sin); }, {}, true, true},
      {"BW98", "Baraff-Witkin bend condition, quadratic in the dihedral angle", ModelKind::Bending,
       "hinge (4 vertices)", "Baraff & Witkin, Large Steps in Cloth Simulation, SIGGRAPH 1998, sec. 4.3",
       "D [N m]; E = k/2 (theta - theta_rest)^2 per hinge, k = 2D/sqrt(3) [J] (exact on equilateral meshes)",
       make_baraff_witkin_term},
      {"VCMT95", "Volino et al. dihedral circle curvature, smoothly capped", ModelKind::Bending, "hinge (4 vertices)",
       "Volino, Courchesne & Magnenat-Thalmann, Versatile and Efficient Techniques for Simulating Cloth and Other "
       "Deformable Objects, SIGGRAPH 1995 (reconstruction)",
       "D [N m], thickness h [m]; kappa = tan(theta/2)/d, d = c min(h0, h1), c = 1/3; "
       "kappa_max = 1/h [1/m] (tanh cap); k_v = 12 c^2 D [J] (exact on equilateral meshes)",
       make_volino_term},
      {"EKS03", "FEM (rest cotangent) Laplacian projected onto the vertex normals, squared change",
       ModelKind::Bending, "vertex one-ring (valence 2-12)",
       "Etzmuss, Keckeisen & Strasser, A Fast Finite Element Solution for Cloth Modelling, Pacific Graphics 2003 "
       "(reconstruction)",
       "D [N m]; E = k/2 A (S - S_rest)^2 per vertex, S = n.(L x)/A (L rest cotangent stiffness, A barycentric "
       "rest area), k = D [J]",
       make_etzmuss_term},
      {"MDSB03", "mean-curvature normal (cotangent, mixed Voronoi area), squared change of kappa1 + kappa2",
       ModelKind::Bending, "vertex one-ring (valence 2-12)",
       "Meyer, Desbrun, Schroeder & Barr, Discrete Differential-Geometry Operators for Triangulated 2-Manifolds, "
       "VisMath 2002",
       "D [N m]; E = k/2 A_M (S - S_rest)^2 per vertex, S = n.K (K current cotangent mean-curvature normal, rest "
       "mixed area A_M), k = D [J]",
       make_mean_curvature_term},
      {"Tau95", "umbrella (uniform Laplacian) operator projected on the vertex normal, squared",
       ModelKind::Bending, "vertex one-ring (valence 2-12)",
       "Taubin, A Signal Processing Approach to Fair Surface Design, SIGGRAPH 1995",
       "D [N m]; E = k/2 (U.n - u_rest)^2 per vertex, k = 8 sqrt(3) D / l^2 [J/m^2] with l the mean rest edge "
       "length (exact on equilateral meshes; resolution dependent)",
       make_umbrella_term},
      {"BWH+06", "Bergou et al. quadratic (isometric) bending, constant Hessian assembled once", ModelKind::Bending,
       "hinge (4 vertices)",
       "Bergou, Wardetzky, Harmon, Zorin & Grinspun, A Quadratic Bending Model for Inextensible Surfaces, SGP 2006",
       "D [N m]; k = D/3 [J]; rest cotangent weights; flat rest state only", make_quadratic_bending_term},
      {"KP-linear", "linear Kirchhoff plate (small deflection, biharmonic), for verification", ModelKind::Bending,
       "triangle + the 3 vertices opposite its edges (6 nodes; quadratic fit of w)",
       "Phaal & Calladine, A simple class of finite elements for plate and shell problems I, IJNME 35, 1992",
       "D [N m], nu [-]; w = (x - X).n; continuum plate, no calibration; planar rest only; not rotation invariant",
       make_kirchhoff_plate_term},
      {"BMF03", "Bridson-Marino-Fedkiw bending forces, sin(theta/2) scaling (force model, no energy)",
       ModelKind::Bending, "hinge (4 vertices)",
       "Bridson, Marino & Fedkiw, Simulation of Clothing with Folds and Wrinkles, SCA 2003, sec. 4",
       "D [N m]; F = k |E|^2/(|N1|+|N2|) (sin(theta/2) - sin(theta0/2)) u, k = 4D [J]; non-conservative: "
       "dynamics only, static solves refuse it",
       [](const ModelContext&) { return refuse_energy_of_force_model("BMF03"); }, make_bridson_force_term},
      {"COS00", "Loop-subdivision Kirchhoff-Love thin shell, bending on the limit surface", ModelKind::Bending,
       "Loop patch: face control net (12 vertices regular, N+6 with one valence-N corner)",
       "Cirak, Ortiz & Schroeder, Subdivision Surfaces: a New Paradigm for Thin-Shell Finite-Element Analysis, "
       "IJNME 47, 2000; Loop 1987; Stam 1998",
       "D = E h^3/(12(1-nu^2)) [N m] (or given), nu [-]; continuum Kirchhoff-Love, no calibration; one-point "
       "quadrature; bending only: pair it with a membrane (COS00-membrane for the full shell, or stvk); boundary: "
       "reflected ghost vertices (pin the boundary: simply supported; also the next row: clamped)",
       make_subdivision_bending_term},
      {"COS00-membrane", "Loop-subdivision thin shell membrane (StVK on the limit surface's metric)",
       ModelKind::Membrane, "Loop patch: face control net (12 vertices regular, N+6 with one valence-N corner)",
       "Cirak, Ortiz & Schroeder, IJNME 47, 2000",
       "E [Pa], nu [-], h [m]: membrane stiffness E h/(1-nu^2) [N/m]; one-point quadrature",
       make_subdivision_membrane_term},
      {"BHW94", "Breen et al. thread bending, circle through three grid nodes, linear moment law",
       ModelKind::Bending, "quad grid thread triple (3 nodes)",
       "Breen, House & Wozny, Predicting the Drape of Woven Cloth Using Interacting Particles, SIGGRAPH 1994",
       "D [N m]; U = D/2 l w kappa^2 per node and thread (l rest length, w strip width) [J]; needs a quad grid",
       make_breen_term},
      {"EWS96", "Eberhardt et al. thread bending, angle of consecutive grid edges (linear law)", ModelKind::Bending,
       "quad grid thread triple (3 nodes)",
       "Eberhardt, Weber & Strasser, A Fast, Flexible, Particle-System Model for Cloth Draping, IEEE CG&A 16(5), "
       "1996",
       "D [N m]; U = c/2 phi^2 per node and thread, c = D [J] (exact on square grids); needs a quad grid",
       make_eberhardt_term},
      {"EB00", "Eischen & Bigliani linear beam, angle of consecutive grid edges", ModelKind::Bending,
       "quad grid thread triple (3 nodes)",
       "Eischen & Bigliani, Continuum versus Particle Representations, in House & Breen (eds.), Cloth Modeling "
       "and Animation, 2000",
       "D [N m]; U = EI/2 phi^2/l per node and thread, EI = D w [N m^2] (w strip width); needs a quad grid",
       make_eischen_bigliani_term},
      {"CK02", "Choi & Ko flexion springs, buckled circular arc in compression, linear in tension",
       ModelKind::Bending, "quad grid skip-one spring (2 nodes)",
       "Choi & Ko, Stable but Responsive Cloth, SIGGRAPH 2002",
       "D [N m], E [Pa], h [m]; k_b = D w/2 [J m], k_s = E h w/L [N/m] (w strip width, L rest length); kink at "
       "d = L; needs a quad grid",
       make_choi_ko_term},
      {"gravity", "gravity on lumped vertex masses", ModelKind::External, "triangle (3 vertices)",
       "-", "areal density rho_A [kg/m^2]; g = (0, 0, -9.81) m/s^2", make_gravity_term},
  };
  return registry;
}
}  // namespace

const std::vector<ModelInfo>& model_registry() { return mutable_registry(); }

void register_model(ModelInfo model) {
  if (model.id.empty() || !model.make)
    throw ParameterError("register_model: a model needs a non-empty id and a factory (make)");
  for (const ModelInfo& m : mutable_registry())
    if (m.id == model.id)
      throw ParameterError(detail::concat("register_model: the id '", model.id, "' is taken (", m.name,
                                          "); choose another"));
  mutable_registry().push_back(std::move(model));
}

const ModelInfo& find_model(const std::string& id) {
  std::string valid;
  for (const ModelInfo& m : model_registry()) {
    if (m.id == id) return m;
    valid += (valid.empty() ? "" : ", ") + m.id;
  }
  throw ParameterError(detail::concat("unknown model id '", id, "'; valid ids: ", valid));
}

DofLayout objective_layout(const ModelContext& context, const std::vector<std::string>& model_ids) {
  DofLayout layout{context.rest.num_vertices(), 0};
  for (const std::string& id : model_ids)
    if (find_model(id).edge_unknowns) layout = director_layout(context.rest, context.topology);
  return layout;
}

Objective make_objective(const ModelContext& context, const std::vector<std::string>& model_ids) {
  Objective objective(objective_layout(context, model_ids));
  for (const std::string& id : model_ids) {
    const ModelInfo& model = find_model(id);
    if (model.is_force_model())
      objective.add_force_term(model.make_force(context));
    else
      objective.add_term(model.make(context));
  }
  return objective;
}

}  // namespace bendlab
