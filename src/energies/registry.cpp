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

std::string to_string(MeshConsistency consistency) {
  switch (consistency) {
    case MeshConsistency::CalibratedLattices: return "calibrated lattices";
    case MeshConsistency::RegularMeshes: return "regular meshes";
    case MeshConsistency::AnyMesh: return "any mesh";
  }
  return "?";
}

std::string to_string(ExactLattice lattice) {
  switch (lattice) {
    case ExactLattice::Equilateral: return "equilateral";
    case ExactLattice::RightIsoscelesGridAxis: return "right-isosceles, grid axis";
    case ExactLattice::SquareGridAxis: return "square grid, grid axis";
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

// CK02's known failure in the hard cases (energies/robustness.hpp).
constexpr const char* kCK02Kink =
    "the energy switches from the buckled-arc law to a linear spring at d = L, a C0 kink; every unbent flexion "
    "spring of a flat (or partly flat) sheet sits exactly on it, so derivatives do not exist there and the "
    "derivative check fails (docs/models.md, CK02; tests/energies/bending/choi_ko.cpp)";

// The catalogue, built-in models first; register_model appends.
std::vector<ModelInfo>& mutable_registry() {
  static std::vector<ModelInfo> registry = {
      {.id = "stvk",
       .name = "StVK constant-strain triangle membrane (plane stress)",
       .kind = ModelKind::Membrane,
       .stencil = "triangle (3 vertices)",
       .citation = "St. Venant-Kirchhoff material, e.g. Bonet & Wood, Nonlinear Continuum Mechanics",
       .parameters = "E [Pa], nu [-], thickness h [m]; lambda = E nu/(1-nu^2), mu = E/(2(1+nu))",
       .make = make_stvk_term},
      {.id = "neohookean",
       .name = "compressible neo-Hookean constant-strain triangle membrane (barrier against collapse)",
       .kind = ModelKind::Membrane,
       .stencil = "triangle (3 vertices)",
       .citation = "compressible neo-Hookean material, e.g. Bonet & Wood, Nonlinear Continuum Mechanics, 6.4.3",
       .parameters = "E [Pa], nu [-], thickness h [m]; plane-stress lambda, mu as stvk (same small-strain membrane)",
       .make = make_neo_hookean_term},
      {.id = "GH+03",
       .name = "discrete shells hinge bending",
       .kind = ModelKind::Bending,
       .stencil = "hinge (4 vertices)",
       .citation = "Grinspun, Hirani, Desbrun & Schroeder, Discrete Shells, SCA 2003",
       .parameters = "D = E h^3/(12(1-nu^2)) [N m] (or given); k_B = D/6 (exact on equilateral meshes)",
       .make = make_discrete_shells_term,
       .exact_lattices = {ExactLattice::Equilateral, ExactLattice::RightIsoscelesGridAxis}},
      {.id = "KL-midedge",
       .name = "Kirchhoff-Love shell bending, second fundamental form from mid-edge normals (sin form)",
       .kind = ModelKind::Bending,
       .stencil = "face + 3 neighbouring apexes (6 vertices)",
       .citation = "Grinspun, Gingold, Reisman & Zorin, Computing Discrete Shape Operators on General Meshes, EG "
          "2006; Weischedel 2012 (PhD thesis, Goettingen); Chen, Sastry, van Rees & Vouga, SIGGRAPH 2018",
       .parameters = "D [N m], nu [-]; W = A (D/2)[nu (tr M)^2 + (1-nu) tr M^2], M = I_rest^-1 (II - II_rest); no "
          "calibration constant; boundary directors minimised out (moment-free edges); pair with the stvk membrane",
       .make = make_kl_midedge_term,
       .consistency = MeshConsistency::RegularMeshes},
      {.id = "KL-director-tan",
       .name = "Kirchhoff-Love shell bending, mid-edge normals with one director unknown per edge (tan form)",
       .kind = ModelKind::Bending,
       .stencil = "face + 3 neighbouring apexes (6 vertices) + 3 edge directors",
       .citation = "Chen, Sastry, van Rees & Vouga, Physical simulation of environmentally induced thin shell "
          "deformation, SIGGRAPH 2018",
       .parameters = "D [N m], nu [-]; as KL-midedge with c_i = 2 h_i tan(theta_i/2 + s_i phi_e), phi_e [rad] solved "
          "for; no calibration constant; clamp = boundary directors held at 0, free/simple edge = directors free",
       .make = [](const ModelContext& c) { return make_kl_director_term(c, DirectorForm::Tan); },
       .edge_unknowns = true,
       .boundary_clamp = true,
       .consistency = MeshConsistency::AnyMesh},
      {.id = "KL-director-sin",
       .name = "Kirchhoff-Love shell bending, mid-edge normals with one director unknown per edge (sin form)",
       .kind = ModelKind::Bending,
       .stencil = "face + 3 neighbouring apexes (6 vertices) + 3 edge directors",
       .citation = "Weischedel, A discrete geometric view on shear-deformable shell models, PhD thesis, Goettingen "
          "2012",
       .parameters = "D [N m], nu [-]; as KL-director-tan with sin in place of tan (no fold barrier)",
       .make = [](const ModelContext& c) { return make_kl_director_term(c, DirectorForm::Sin); },
       .edge_unknowns = true,
       .boundary_clamp = true,
       .consistency = MeshConsistency::AnyMesh},
      {.id = "BW98",
       .name = "Baraff-Witkin bend condition, quadratic in the dihedral angle",
       .kind = ModelKind::Bending,
       .stencil = "hinge (4 vertices)",
       .citation = "Baraff & Witkin, Large Steps in Cloth Simulation, SIGGRAPH 1998, sec. 4.3",
       .parameters = "D [N m]; E = k/2 (theta - theta_rest)^2 per hinge, k = 2D/sqrt(3) [J] (exact on equilateral "
          "meshes)",
       .make = make_baraff_witkin_term,
       .exact_lattices = {ExactLattice::Equilateral}},
      {.id = "VCMT95",
       .name = "Volino et al. dihedral circle curvature, smoothly capped",
       .kind = ModelKind::Bending,
       .stencil = "hinge (4 vertices)",
       .citation = "Volino, Courchesne & Magnenat-Thalmann, Versatile and Efficient Techniques for Simulating Cloth "
          "and Other Deformable Objects, SIGGRAPH 1995 (reconstruction)",
       .parameters = "D [N m], thickness h [m]; kappa = tan(theta/2)/d, d = c min(h0, h1), c = 1/3; kappa_max = 1/h "
          "[1/m] (tanh cap); k_v = 12 c^2 D [J] (exact on equilateral meshes)",
       .make = make_volino_term,
       .exact_lattices = {ExactLattice::Equilateral}},
      {.id = "EKS03",
       .name = "FEM (rest cotangent) Laplacian projected onto the vertex normals, squared change",
       .kind = ModelKind::Bending,
       .stencil = "vertex one-ring (valence 2-12)",
       .citation = "Etzmuss, Keckeisen & Strasser, A Fast Finite Element Solution for Cloth Modelling, Pacific "
          "Graphics 2003 (reconstruction)",
       .parameters = "D [N m]; E = k/2 A (S - S_rest)^2 per vertex, S = n.(L x)/A (L rest cotangent stiffness, A "
          "barycentric rest area), k = D [J]",
       .make = make_etzmuss_term,
       .exact_lattices = {ExactLattice::Equilateral}},
      {.id = "MDSB03",
       .name = "mean-curvature normal (cotangent, mixed Voronoi area), squared change of kappa1 + kappa2",
       .kind = ModelKind::Bending,
       .stencil = "vertex one-ring (valence 2-12)",
       .citation = "Meyer, Desbrun, Schroeder & Barr, Discrete Differential-Geometry Operators for Triangulated "
          "2-Manifolds, VisMath 2002",
       .parameters = "D [N m]; E = k/2 A_M (S - S_rest)^2 per vertex, S = n.K (K current cotangent mean-curvature "
          "normal, rest mixed area A_M), k = D [J]",
       .make = make_mean_curvature_term,
       .exact_lattices = {ExactLattice::Equilateral}},
      {.id = "Tau95",
       .name = "umbrella (uniform Laplacian) operator projected on the vertex normal, squared",
       .kind = ModelKind::Bending,
       .stencil = "vertex one-ring (valence 2-12)",
       .citation = "Taubin, A Signal Processing Approach to Fair Surface Design, SIGGRAPH 1995",
       .parameters = "D [N m]; E = k/2 (U.n - u_rest)^2 per vertex, k = 8 sqrt(3) D / l^2 [J/m^2] with l the mean "
          "rest edge length (exact on equilateral meshes; resolution dependent)",
       .make = make_umbrella_term,
       .exact_lattices = {ExactLattice::Equilateral}},
      {.id = "BWH+06",
       .name = "Bergou et al. quadratic (isometric) bending, constant Hessian assembled once",
       .kind = ModelKind::Bending,
       .stencil = "hinge (4 vertices)",
       .citation = "Bergou, Wardetzky, Harmon, Zorin & Grinspun, A Quadratic Bending Model for Inextensible "
          "Surfaces, SGP 2006",
       .parameters = "D [N m]; k = D/3 [J]; rest cotangent weights; flat rest state only",
       .make = make_quadratic_bending_term,
       .flat_rest_only = true,
       .exact_lattices = {ExactLattice::Equilateral, ExactLattice::RightIsoscelesGridAxis}},
      {.id = "KP-linear",
       .name = "linear Kirchhoff plate (small deflection, biharmonic), for verification",
       .kind = ModelKind::Bending,
       .stencil = "triangle + the 3 vertices opposite its edges (6 nodes; quadratic fit of w)",
       .citation = "Phaal & Calladine, A simple class of finite elements for plate and shell problems I, IJNME 35, "
          "1992",
       .parameters = "D [N m], nu [-]; w = (x - X).n; continuum plate, no calibration; planar rest only; not "
          "rotation invariant",
       .make = make_kirchhoff_plate_term,
       .small_deflection = true,
       .flat_rest_only = true},
      {.id = "BMF03",
       .name = "Bridson-Marino-Fedkiw bending forces, sin(theta/2) scaling (force model, no energy)",
       .kind = ModelKind::Bending,
       .stencil = "hinge (4 vertices)",
       .citation = "Bridson, Marino & Fedkiw, Simulation of Clothing with Folds and Wrinkles, SCA 2003, sec. 4",
       .parameters = "D [N m]; F = k |E|^2/(|N1|+|N2|) (sin(theta/2) - sin(theta0/2)) u, k = 4D [J]; "
          "non-conservative: dynamics only, static solves refuse it",
       .make = [](const ModelContext&) { return refuse_energy_of_force_model("BMF03"); },
       .make_force = make_bridson_force_term},
      {.id = "COS00",
       .name = "Loop-subdivision Kirchhoff-Love thin shell, bending on the limit surface",
       .kind = ModelKind::Bending,
       .stencil = "Loop patch: face control net (12 vertices regular, N+6 with one valence-N corner)",
       .citation = "Cirak, Ortiz & Schroeder, Subdivision Surfaces: a New Paradigm for Thin-Shell Finite-Element "
          "Analysis, IJNME 47, 2000; Loop 1987; Stam 1998",
       .parameters = "D = E h^3/(12(1-nu^2)) [N m] (or given), nu [-]; continuum Kirchhoff-Love, no calibration; "
          "one-point quadrature; bending only: pair it with a membrane (COS00-membrane for the full shell, or stvk); "
          "boundary: reflected ghost vertices (pin the boundary: simply supported; also the next row: clamped)",
       .make = make_subdivision_bending_term,
       .control_net = true,
       .consistency = MeshConsistency::RegularMeshes},
      {.id = "COS00-membrane",
       .name = "Loop-subdivision thin shell membrane (StVK on the limit surface's metric)",
       .kind = ModelKind::Membrane,
       .stencil = "Loop patch: face control net (12 vertices regular, N+6 with one valence-N corner)",
       .citation = "Cirak, Ortiz & Schroeder, IJNME 47, 2000",
       .parameters = "E [Pa], nu [-], h [m]: membrane stiffness E h/(1-nu^2) [N/m]; one-point quadrature",
       .make = make_subdivision_membrane_term,
       .control_net = true},
      {.id = "BHW94",
       .name = "Breen et al. thread bending, circle through three grid nodes, linear moment law",
       .kind = ModelKind::Bending,
       .stencil = "quad grid thread triple (3 nodes)",
       .citation = "Breen, House & Wozny, Predicting the Drape of Woven Cloth Using Interacting Particles, SIGGRAPH "
          "1994",
       .parameters = "D [N m]; U = D/2 l w kappa^2 per node and thread (l rest length, w strip width) [J]; needs a "
          "quad grid",
       .make = make_breen_term,
       .needs_quad_grid = true,
       .exact_lattices = {ExactLattice::SquareGridAxis}},
      {.id = "EWS96",
       .name = "Eberhardt et al. thread bending, angle of consecutive grid edges (linear law)",
       .kind = ModelKind::Bending,
       .stencil = "quad grid thread triple (3 nodes)",
       .citation = "Eberhardt, Weber & Strasser, A Fast, Flexible, Particle-System Model for Cloth Draping, IEEE "
          "CG&A 16(5), 1996",
       .parameters = "D [N m]; U = c/2 phi^2 per node and thread, c = D [J] (exact on square grids); needs a quad "
          "grid",
       .make = make_eberhardt_term,
       .needs_quad_grid = true,
       .exact_lattices = {ExactLattice::SquareGridAxis}},
      {.id = "EB00",
       .name = "Eischen & Bigliani linear beam, angle of consecutive grid edges",
       .kind = ModelKind::Bending,
       .stencil = "quad grid thread triple (3 nodes)",
       .citation = "Eischen & Bigliani, Continuum versus Particle Representations, in House & Breen (eds.), Cloth "
          "Modeling and Animation, 2000",
       .parameters = "D [N m]; U = EI/2 phi^2/l per node and thread, EI = D w [N m^2] (w strip width); needs a quad "
          "grid",
       .make = make_eischen_bigliani_term,
       .needs_quad_grid = true,
       .exact_lattices = {ExactLattice::SquareGridAxis}},
      {.id = "CK02",
       .name = "Choi & Ko flexion springs, buckled circular arc in compression, linear in tension",
       .kind = ModelKind::Bending,
       .stencil = "quad grid skip-one spring (2 nodes)",
       .citation = "Choi & Ko, Stable but Responsive Cloth, SIGGRAPH 2002",
       .parameters = "D [N m], E [Pa], h [m]; k_b = D w/2 [J m], k_s = E h w/L [N/m] (w strip width, L rest length); "
          "kink at d = L; needs a quad grid",
       .make = make_choi_ko_term,
       .needs_quad_grid = true,
       .exact_lattices = {ExactLattice::SquareGridAxis},
       .known_failures = {{"cantilever",
                         "Newton reaches its iteration limit in the load steps (measured); CK02's energy has a kink "
                         "at d = L, where the flexion spring switches from the buckled-arc law to the tension law "
                         "(docs/models.md, CK02), the likely cause (not verified)"},
                          {"hard case: flat (theta = 0 exactly)", kCK02Kink},
                          {"hard case: fold to +(pi - 0.01)", kCK02Kink},
                          {"hard case: fold to -(pi - 0.01)", kCK02Kink}}},
      {.id = "gravity",
       .name = "gravity on lumped vertex masses",
       .kind = ModelKind::External,
       .stencil = "triangle (3 vertices)",
       .citation = "-",
       .parameters = "areal density rho_A [kg/m^2]; g = (0, 0, -9.81) m/s^2",
       .make = make_gravity_term},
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
