#pragma once
/// \file
/// The catalogue of models: every energy the library has, by id, with what `bendlab models` prints and the
/// factory that builds its term for a mesh. Adding a model is one entry in registry.cpp.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <bendlab/energies/core/model.hpp>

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
  std::function<std::unique_ptr<TermBase>(const ModelContext&)> make;
};

/// All models, in catalogue order.
const std::vector<ModelInfo>& model_registry();

/// The model with this id; throws ParameterError listing the valid ids.
const ModelInfo& find_model(const std::string& id);

}  // namespace bendlab
