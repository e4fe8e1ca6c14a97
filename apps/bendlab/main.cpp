// bendlab: command-line tool of the bendlab library. Parses, calls the library, reports. Exit codes (kExitCodes,
// README.md): 0 success (for `run`: converged), 1 a check failed or the solve did not converge, 2 bad input (a
// clear message on stderr names what is wrong), 3 an internal error (a bug: please report it), 130 interrupted.
#include <cstring>
#include <iostream>
#include <new>

#include <bendlab/common/error.hpp>

#include "commands.hpp"

int main(int argc, char** argv) {
  using namespace bendlab::app;
  CLI::App app{"bendlab: bending and stretching of thin flexible objects (energies in J, lengths in m)"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "help for every subcommand");
  app.footer(kExitCodes);
  const std::vector<Command> commands = {add_models_command(app), add_energy_command(app),
                                         add_check_derivatives_command(app), add_calibrate_command(app),
                                         add_curvature_command(app),
                                         add_roll_demo_command(app), add_robustness_command(app),
                                         add_run_command(app),
                                         add_study_command(app)};
  // CLI11 calls an unknown command a missing one ("A subcommand is required"): name it and list the valid ones.
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    std::string valid;
    for (const Command& command : commands) {
      known = known || command.subcommand->get_name() == argv[1];
      valid += (valid.empty() ? "" : ", ") + command.subcommand->get_name();
    }
    if (!known) {
      std::cerr << "bendlab: error: unknown command '" << argv[1] << "'; valid commands: " << valid
                << " (bendlab --help describes them)\n";
      return kExitBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitSuccess : kExitBadInput;
  }
  try {
    for (const Command& command : commands)
      if (command.subcommand->parsed()) return command.run();
  } catch (const bendlab::PreconditionError& e) {  // a bendlab::Error, but the library's fault, not the input's
    std::cerr << "bendlab: internal error (a bug; please report it with the command and its input): " << e.what()
              << "\n";
    return kExitInternalError;
  } catch (const bendlab::Error& e) {
    std::cerr << "bendlab: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    std::cerr << "bendlab: error: out of memory (the scene or mesh is too large for this machine)\n";
    return kExitInternalError;
  } catch (const std::exception& e) {
    std::cerr << "bendlab: internal error (a bug; please report it with the command and its input): " << e.what()
              << "\n";
    return kExitInternalError;
  }
  return kExitBadInput;
}
