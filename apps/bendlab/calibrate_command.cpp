#include <iostream>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/calibration.hpp>
#include <bendlab/energies/registry.hpp>
#include <bendlab/solvers/edge_unknowns.hpp>

#include "commands.hpp"

namespace bendlab::app {

namespace {
struct CalibrateOptions {
  std::string model;
  std::vector<int> resolutions{8, 16, 32, 64};
  MaterialOptions material;
};
}  // namespace

Command add_calibrate_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "calibrate",
      "cylinder calibration of a bending model: energy / Kirchhoff energy (D/2)(1/R^2)*Area of a 1 m x 1 m sheet "
      "rolled onto R = 0.5 m, per triangulation pattern, bending direction and resolution (Markdown table)");
  auto o = std::make_shared<CalibrateOptions>();
  command->add_option("--model", o->model, "bending model id (see `bendlab models`)")->required();
  command->add_option("--resolutions", o->resolutions, "cells per side; the last two must double")
      ->delimiter(',')
      ->capture_default_str();
  o->material.add_to(*command);
  return {command, [o] {
            const ModelInfo& model = find_model(o->model);
            if (model.kind != ModelKind::Bending)
              throw ParameterError(detail::concat("calibrate: model '", model.id, "' is a ", to_string(model.kind),
                                                  " model; the cylinder calibration is for bending models"));
            if (o->resolutions.size() < 2 || o->resolutions.back() != 2 * o->resolutions[o->resolutions.size() - 2])
              throw ParameterError("calibrate: --resolutions needs at least two values, the last two doubling "
                                   "(e.g. 8,16,32,64)");
            for (int n : o->resolutions)
              if (n < 2 || n > 512)
                throw ParameterError(detail::concat("calibrate: resolution ", n, " is outside [2, 512]"));
            // Director models: their directors minimised on every rolled sheet (all free).
            std::cout << cylinder_calibration_table(model, o->material.resolve(), o->resolutions,
                                                    [](const Objective& objective, Eigen::VectorXd& x) {
                                                      minimise_scalar_unknowns(objective, x);
                                                    });
            return 0;
          }};
}

}  // namespace bendlab::app
