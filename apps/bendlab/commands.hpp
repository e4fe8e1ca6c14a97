#pragma once
// The subcommands of the `bendlab` tool. Each registers its options on a CLI11 subcommand and returns the
// function that runs it (the process exit code: 0 success, 1 a check failed, 2 bad input).

#include <functional>

#include <CLI/CLI.hpp>

#include <bendlab/energies/core/material.hpp>

namespace bendlab::app {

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
Command add_sheet_command(CLI::App& app);
Command add_run_command(CLI::App& app);
Command add_study_command(CLI::App& app);

/// Material options shared by the commands: --E, --nu, --thickness, --D, --density (SI units in the help).
struct MaterialOptions {
  Material material;
  double bending_stiffness = 0.0;  // --D; 0 = derived from E, nu, thickness
  void add_to(CLI::App& command);
  /// The material after validation (throws ParameterError naming the option).
  Material resolve() const;
};

}  // namespace bendlab::app
