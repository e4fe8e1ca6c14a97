#pragma once
// The subcommands of the `bendlab` tool. Each registers its options on a CLI11 subcommand and returns the
// function that runs it (the process exit code, one of the kExit* below).

#include <functional>

#include <CLI/CLI.hpp>

#include <bendlab/energies/core/material.hpp>

namespace bendlab::app {

/// The exit codes of every command (README.md, `bendlab --help`).
inline constexpr int kExitSuccess = 0;      ///< done; for `run`: the solve converged
inline constexpr int kExitFailed = 1;       ///< a check failed, or the solve did not converge (status in result.json)
inline constexpr int kExitBadInput = 2;     ///< bad input: a message names what is wrong and what would be valid
inline constexpr int kExitInternalError = 3;  ///< a bug ("internal error ... please report")
inline constexpr int kExitInterrupted = 130;  ///< stopped by SIGINT or SIGTERM (128 + SIGINT, the shell's value)
inline constexpr const char* kExitCodes =
    "Exit codes: 0 success (run: converged); 1 a check failed or the solve did not converge (run: the status is in "
    "result.json); 2 bad input (the message names what and where); 3 internal error (a bug: please report it); "
    "130 interrupted (SIGINT or SIGTERM; run: the last good state is in DIR.interrupted/).";

/// A registered subcommand and the function that runs it after parsing.
struct Command {
  CLI::App* subcommand;
  std::function<int()> run;
};

Command add_models_command(CLI::App& app);
Command add_energy_command(CLI::App& app);
Command add_check_derivatives_command(CLI::App& app);
Command add_calibrate_command(CLI::App& app);
Command add_roll_demo_command(CLI::App& app);
Command add_robustness_command(CLI::App& app);
Command add_curvature_command(CLI::App& app);
Command add_run_command(CLI::App& app);
Command add_study_command(CLI::App& app);

/// Creates `path` and its parents for a command's --out; FileError (bad input) naming the path and the cause.
void create_output_directory(const std::string& path);

/// Material options shared by the commands: --E, --nu, --thickness, --D, --density (SI units in the help).
struct MaterialOptions {
  Material material;
  double bending_stiffness = 0.0;  // --D; 0 = derived from E, nu, thickness
  void add_to(CLI::App& command);
  /// The material after validation (throws ParameterError naming the option).
  Material resolve() const;
};

}  // namespace bendlab::app
