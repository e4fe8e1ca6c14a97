// Every model of the registry through every hard case: it works, or stops with a clear error naming the
// element — never a silent NaN, a crash, or a failed derivative check. New models are covered automatically.
#include <bendlab/energies/robustness.hpp>

#include <set>
#include <string>
#include <utility>

#include <catch2/catch.hpp>

using namespace bendlab;

// Known limitations, asserted so that the table stays honest (and this list is updated when one is fixed).
// CK02 (Choi & Ko 2002): the energy switches from the buckled-arc law to a linear spring at d = L, a C⁰ kink;
// every unbent flexion spring of a flat (or partly flat) sheet sits exactly on it, so derivatives do not exist
// there and the derivative check fails (docs/models.md, CK02; tests/energies/bending/choi_ko.cpp).
const std::set<std::pair<std::string, std::string>> kKnownFailures = {
    {"CK02", "flat (theta = 0 exactly)"}, {"CK02", "fold to +(pi - 0.01)"}, {"CK02", "fold to -(pi - 0.01)"}};

TEST_CASE("every model survives every hard case", "[energies][robustness]") {
  for (const ModelInfo& model : model_registry())
    for (const HardCase& hard_case : hard_cases()) {
      if (!hard_case.applies_to(model)) continue;
      const HardCaseOutcome outcome = hard_case.run(model);
      INFO("model " << model.id << ", hard case '" << hard_case.name << "': " << to_string(outcome.kind) << ": "
                    << outcome.detail);
      if (kKnownFailures.count({model.id, hard_case.name})) {
        CHECK(outcome.kind == HardCaseOutcome::Kind::Failure);  // fixed? then remove it from kKnownFailures
        continue;
      }
      CHECK(outcome.kind != HardCaseOutcome::Kind::Failure);
      if (hard_case.expectation == "works") CHECK(outcome.kind == HardCaseOutcome::Kind::Works);
      if (hard_case.expectation == "clear error") CHECK(outcome.kind == HardCaseOutcome::Kind::ClearError);
    }
}
