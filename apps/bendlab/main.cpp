// bendlab: command-line tool of the bendlab library. Parses, calls the library, reports. Exit codes: 0 success,
// 1 a check failed, 2 bad input (a clear message on stderr names what is wrong).
#include <iostream>

#include <bendlab/common/error.hpp>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"bendlab: bending and stretching of thin flexible objects (energies in J, lengths in m)"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "help for every subcommand");
  using namespace bendlab::app;
  const std::vector<Command> commands = {add_models_command(app), add_energy_command(app),
                                         add_check_derivatives_command(app), add_calibrate_command(app),
                                         add_curvature_command(app),
                                         add_roll_demo_command(app), add_robustness_command(app),
                                         add_sheet_command(app), add_run_command(app),
                                         add_study_command(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    for (const Command& command : commands)
      if (command.subcommand->parsed()) return command.run();
  } catch (const bendlab::Error& e) {
    std::cerr << "bendlab: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "bendlab: internal error: " << e.what() << "\n";
    return 3;
  }
  return 2;
}
