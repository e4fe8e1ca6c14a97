#include <iostream>

#include <nlohmann/json.hpp>

#include <bendlab/energies/registry.hpp>

#include "commands.hpp"

namespace bendlab::app {

Command add_models_command(CLI::App& app) {
  auto* command = app.add_subcommand("models", "list every model id with its stencil, citation and parameters");
  auto json = std::make_shared<bool>(false);
  command->add_flag("--json", *json, "print JSON instead of text");
  return {command, [json] {
    nlohmann::json out = nlohmann::json::array();
    for (const ModelInfo& m : model_registry()) {
      if (*json) {
        out.push_back({{"id", m.id}, {"name", m.name}, {"kind", to_string(m.kind)}, {"stencil", m.stencil},
                       {"citation", m.citation}, {"parameters", m.parameters}});
      } else {
        std::cout << m.id << "  (" << to_string(m.kind) << ")  " << m.name << "\n"
                  << "    stencil:    " << m.stencil << "\n"
                  << "    citation:   " << m.citation << "\n"
                  << "    parameters: " << m.parameters << "\n";
      }
    }
    if (*json) std::cout << out.dump(2) << "\n";
    return 0;
  }};
}

}  // namespace bendlab::app
