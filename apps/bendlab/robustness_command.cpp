#include <iostream>

#include <bendlab/energies/robustness.hpp>
#include <bendlab/solvers/stiffness_sweep.hpp>

#include "commands.hpp"

namespace bendlab::app {

Command add_robustness_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "robustness", "run every model through the hard cases (flat and folded hinges, slivers, collapsed, inverted "
                    "and coincident elements, NaN/Inf input) and print the outcome table (Markdown); with "
                    "--details, each outcome's measurements or error message; exit 1 if any outcome is a failure");
  auto details = std::make_shared<bool>(false);
  command->add_flag("--details", *details, "print every outcome's detail below the table");
  auto stiffness = std::make_shared<bool>(false);
  command->add_flag("--stiffness", *stiffness,
                    "instead: the stiffness-ratio case (S = E h L^2/D from 1e2 to 1e8, a 0.2 m sheet clamped along "
                    "one edge sagging under gravity, Newton from flat) for every bending model: iterations, "
                    "condition number of the free Hessian at the solution, tip sag in m; exit 1 if a solve did "
                    "not converge");
  return {command, [details, stiffness] {
            if (*stiffness) {
              const std::string table = stiffness_sweep_table(stiffness_ratios());
              std::cout << table;
              return table.find("**") == std::string::npos ? 0 : 1;
            }
            bool failure = false;
            std::string notes;
            std::cout << robustness_table();
            for (const HardCase& c : hard_cases())
              for (const ModelInfo& m : model_registry()) {
                if (!c.applies_to(m)) continue;
                const HardCaseOutcome o = c.run(m);
                failure = failure || o.kind == HardCaseOutcome::Kind::Failure;
                if (*details || o.kind == HardCaseOutcome::Kind::Failure)
                  notes += "- " + m.id + ", " + c.name + ": " + to_string(o.kind) + ": " + o.detail + "\n";
              }
            if (!notes.empty()) std::cout << "\n" << notes;
            return failure ? 1 : 0;
          }};
}

}  // namespace bendlab::app
