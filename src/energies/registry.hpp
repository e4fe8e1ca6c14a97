#pragma once
/// \file
/// The catalogue of models: every energy the library has, by id, with what `bendlab models` prints and the
/// factory that builds its term for a mesh. Adding a built-in model is one entry in registry.cpp; a user's model
/// is added at run time with register_model.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <bendlab/energies/core/model.hpp>
#include <bendlab/energies/core/objective.hpp>

namespace bendlab {

enum class ModelKind { Membrane, Bending, External };

std::string to_string(ModelKind kind);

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
