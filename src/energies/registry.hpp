#pragma once
/// \file
/// The catalogue of models: every energy the library has, by id, with what `bendlab models` prints and the
/// factory that builds its term for a mesh. Adding a built-in model is one entry in registry.cpp; a user's model
/// is added at run time with register_model.

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <bendlab/energies/core/model.hpp>
#include <bendlab/energies/core/objective.hpp>

namespace bendlab {

enum class ModelKind { Membrane, Bending, External };

std::string to_string(ModelKind kind);

/// On which meshes a bending model converges to the Kirchhoff–Love continuum under refinement (measured:
/// docs/models.md, the cylinder and sphere tables).
enum class MeshConsistency {
  /// A calibrated discrete model: its constant is right only on the lattices of ModelInfo::exact_lattices, and
  /// elsewhere its error does not vanish with the mesh.
  CalibratedLattices,
  /// A continuum discretisation that converges on regular (translation-invariant, valence-6) meshes only
  /// (KL-midedge, COS00): on jittered or criss-cross meshes it keeps an O(1) error.
  RegularMeshes,
  /// Converges on every mesh, unstructured ones included (the director shells).
  AnyMesh,
};

std::string to_string(MeshConsistency consistency);

/// The lattices on which a calibrated model's constant is exact for a rolled cylinder (docs/design.md, "Lattice
/// identities"): there its energy converges to Kirchhoff's as the boundary strip shrinks.
enum class ExactLattice {
  Equilateral,             ///< the equilateral lattice, bent about any direction
  RightIsoscelesGridAxis,  ///< the right-isosceles ("regular") lattice bent about a grid axis
  SquareGridAxis,          ///< the square quad grid bent about a grid axis (thread models)
};

std::string to_string(ExactLattice lattice);

struct ModelInfo {
  std::string id;          ///< e.g. "GH+03"
  std::string name;        ///< e.g. "discrete shells hinge bending"
  ModelKind kind;
  std::string stencil;     ///< e.g. "hinge (4 vertices)"
  std::string citation;    ///< the paper
  std::string parameters;  ///< which material parameters it reads, with units, and its calibration
  /// The energy term's factory. A force model (make_force set) has no energy: its `make` throws ParameterError
  /// saying so, and every caller that builds energies skips or refuses it (is_force_model).
  std::function<std::unique_ptr<TermBase>(const ModelContext&)> make;
  /// Force models only (core/force_term.hpp, e.g. BMF03): the factory of the force term; empty for energies.
  std::function<std::unique_ptr<ForceTermBase>(const ModelContext&)> make_force = {};
  bool is_force_model() const { return static_cast<bool>(make_force); }
  /// The model's term has one scalar unknown per mesh edge (the director shells): an objective with it needs
  /// the layout of objective_layout.
  bool edge_unknowns = false;
  /// The model can clamp a boundary edge itself — hold its tangent plane with one row of vertices held
  /// (ModelContext::clamped_edges; the director shells). A model without it can only hold positions on a
  /// boundary loop (a simple support) and approximate a clamp by holding an area (two rows of vertices).
  bool boundary_clamp = false;
  /// A grid (thread) model: its stencils come from the quad grid (ModelContext::grid), so it runs only on meshes
  /// made as grids (the rectangle generator, an OBJ with a detected quad grid); its factory refuses other meshes.
  bool needs_quad_grid = false;
  /// A linear (small-deflection) plate: its energy is a function of the out-of-plane displacement from a flat
  /// rest state, not of rotation-invariant geometry, so a rigid rotation of a bent sheet changes it. Calibration
  /// and the studies deflect it by w = s²/(2R) instead of rolling it isometrically.
  bool small_deflection = false;
  /// Its factory accepts only a planar rest mesh (a constant Hessian, or w measured from the rest plane).
  bool flat_rest_only = false;
  /// Its unknowns are the control net of a subdivision surface, and the surface it describes is the net's limit
  /// surface (COS00, COS00-membrane): scene outputs and measurements (the Cusick metrics) use that surface.
  bool control_net = false;
  /// Bending models: the meshes on which it converges to the continuum (docs/models.md).
  MeshConsistency consistency = MeshConsistency::CalibratedLattices;
  /// Calibrated models: where their constant is exact (asserted by the study: the cylinder error must fall there).
  std::vector<ExactLattice> exact_lattices = {};
  /// Measured failures, by check — a study problem's name ("cantilever", src/study) or "hard case: <name>"
  /// (energies/robustness.hpp) — with what fails and the likely cause. Those checks fail when such a run works,
  /// so an entry cannot go stale.
  std::map<std::string, std::string> known_failures = {};
};

/// All models, in catalogue order.
const std::vector<ModelInfo>& model_registry();

/// Adds a model to the catalogue (a user's own energy, examples/custom_energy): afterwards find_model, scenes and
/// the derivative checker know its id. Throws ParameterError for an empty id or factory, or an id already taken.
/// Not thread-safe: register models before using the registry from several threads.
void register_model(ModelInfo model);

/// The model with this id; throws ParameterError listing the valid ids.
const ModelInfo& find_model(const std::string& id);

/// The unknowns of an objective over the context's rest mesh with these models: the vertex positions, and one
/// scalar per mesh edge when any model has edge unknowns (ModelInfo::edge_unknowns). Throws what find_model
/// throws.
DofLayout objective_layout(const ModelContext& context, const std::vector<std::string>& model_ids);

/// The Objective over the context's rest mesh (objective_layout) with one term per model id, in order (a force model's as a force
/// term, Objective::add_force_term) — e.g. a membrane and a
/// bending model, {"stvk", "GH+03"}. Throws what find_model and the models' factories throw (ParameterError for
/// an unknown id or a missing quad grid, MeshError naming the element the rest mesh fails at).
Objective make_objective(const ModelContext& context, const std::vector<std::string>& model_ids);

}  // namespace bendlab
