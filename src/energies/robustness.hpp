#pragma once
/// \file
/// The hard cases every model is run through (docs/robustness.md), and what each model does on each:
/// works (finite energy and derivatives, derivative check passes where it applies) or stops with a clear
/// bendlab::Error naming the element. A silent NaN is a failure. `bendlab robustness` prints the table.

#include <string>
#include <vector>

#include <bendlab/energies/registry.hpp>

namespace bendlab {

/// What a model did on one hard case.
struct HardCaseOutcome {
  enum class Kind {
    Works,       ///< finite energy, gradient and Hessian (and the derivative check passed where it is run)
    ClearError,  ///< stopped with a bendlab::Error whose message names the element
    Failure,     ///< a silent NaN/Inf, an error that names no element, a failed derivative check, or a crash
  };
  Kind kind = Kind::Failure;
  std::string detail;  ///< the measured facts or the error message
};

std::string to_string(HardCaseOutcome::Kind kind);

/// One hard case: a name, what is expected of every model, and the function that runs it.
struct HardCase {
  std::string name;
  std::string expectation;  ///< "works", "clear error", or "works or clear error"
  HardCaseOutcome (*run)(const ModelInfo& model);
  /// Only bending models are run (e.g. a fold through π: gravity's energy rightly changes sign there).
  bool bending_only = false;
  bool applies_to(const ModelInfo& model) const { return !bending_only || model.kind == ModelKind::Bending; }
};

/// The hard cases, in table order: flat state (θ = 0 exactly), fold near +π and −π, a fold through π, a sliver
/// rest triangle, a collapsed deformed triangle, coincident deformed vertices, an inverted triangle, NaN and Inf
/// positions, a 10⁸ stiffness ratio (E large, D from a tiny thickness).
const std::vector<HardCase>& hard_cases();

/// The table (Markdown) of every model in the registry against every hard case.
std::string robustness_table();

}  // namespace bendlab
