// Every model of the registry through every hard case: it works, or stops with a clear error naming the
// element — never a silent NaN, a crash, or a failed derivative check. New models are covered automatically.
#include <bendlab/energies/robustness.hpp>

#include <string>

#include <catch2/catch.hpp>

using namespace bendlab;

TEST_CASE("every model survives every hard case", "[energies][robustness]") {
  for (const ModelInfo& model : model_registry())
    for (const HardCase& hard_case : hard_cases()) {
      if (!hard_case.applies_to(model)) continue;
      const HardCaseOutcome outcome = hard_case.run(model);
      INFO("model " << model.id << ", hard case '" << hard_case.name << "': " << to_string(outcome.kind) << ": "
                    << outcome.detail);
      // A known limitation (ModelInfo::known_failures) is asserted, so that the entry is removed once it is fixed.
      if (model.known_failures.contains("hard case: " + hard_case.name)) {
        CHECK(outcome.kind == HardCaseOutcome::Kind::Failure);
        continue;
      }
      CHECK(outcome.kind != HardCaseOutcome::Kind::Failure);
      if (hard_case.expectation == "works") CHECK(outcome.kind == HardCaseOutcome::Kind::Works);
      if (hard_case.expectation == "clear error") CHECK(outcome.kind == HardCaseOutcome::Kind::ClearError);
    }
}
