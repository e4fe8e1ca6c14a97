#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/calibration.hpp>
#include <bendlab/energies/model_check.hpp>
#include <bendlab/energies/registry.hpp>
#include <bendlab/mesh/obj_io.hpp>
#include <bendlab/mesh/quad_grid_detection.hpp>

#include "commands.hpp"

namespace bendlab::app {

namespace {
struct CheckOptions {
  std::string model;
  bool all = false;
  std::string mesh;
  unsigned seed = 1;
  MaterialOptions material;
  bool json = false;
  bool verbose = false;
};

nlohmann::json series_json(const TaylorSeries& s) {
  return {{"slope", s.slope}, {"decades", s.decades}, {"expected_order", s.expected_order}, {"exact", s.exact},
          {"passed", s.passed}, {"h", s.h}, {"remainder", s.remainder}};
}
// "slope 2.00", or "exact" when every remainder is at round-off (a linear or quadratic energy has no slope).
std::string slope_text(const TaylorSeries& s) {
  if (s.exact) return "exact";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "slope %.2f", s.slope);
  return buffer;
}
}  // namespace

Command add_check_derivatives_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "check-derivatives",
      "Taylor tests (gradient remainder ~h^2, Hessian remainders ~h^3 and ~h^2) and central differences of a "
      "model's gradient (J/m) and Hessian (J/m^2) on a generic deformed state; exit 1 when a check fails");
  auto o = std::make_shared<CheckOptions>();
  auto* model = command->add_option("--model", o->model, "model id (see `bendlab models`)");
  command->add_flag("--all", o->all, "check every model of the catalogue")->excludes(model);
  command->add_option("--mesh", o->mesh, "rest mesh (OBJ, metres); default: a 4 x 3 cm jittered sheet")
      ->check(CLI::ExistingFile);
  command->add_option("--seed", o->seed, "seed of the deformed state and of the test direction")->capture_default_str();
  o->material.add_to(*command);
  command->add_flag("--json", o->json, "print JSON (with the remainder tables)");
  command->add_flag("--verbose,-v", o->verbose, "print the remainder table of every model");
  return {command, [o] {
            if (!o->all && o->model.empty())
              throw ParameterError("check-derivatives: give --model ID or --all (see `bendlab models`)");
            std::vector<const ModelInfo*> models;
            if (o->all) {
              for (const ModelInfo& m : model_registry()) models.push_back(&m);
            } else {
              models.push_back(&find_model(o->model));
            }
            const Material material = o->material.resolve();
            const TriangleMesh rest = o->mesh.empty() ? derivative_check_sheet() : read_obj(o->mesh);
            // The default sheet is a rectangle with a quad grid (for the grid models); an OBJ mesh has one when it
            // has make_rectangle's vertex layout (find_quad_grid).
            const std::optional<QuadGrid> grid =
                o->mesh.empty() ? std::optional<QuadGrid>(derivative_check_grid()) : find_quad_grid(rest);
            bool all_passed = true;
            nlohmann::json out = nlohmann::json::array();
            for (const ModelInfo* m : models) {
              if (o->all && !grid && m->needs_quad_grid) {  // --all on an OBJ mesh: say so, do not abort
                if (!o->json)
                  std::printf("%-8s SKIP  needs a structured quad grid; --mesh has none (not make_rectangle's vertex "
                              "layout)\n", m->id.c_str());
                continue;
              }
              const DerivativeCheckReport r = check_model_derivatives(*m, rest, material, o->seed, grid ? &*grid : nullptr);
              all_passed = all_passed && r.passed;
              if (o->json) {
                out.push_back({{"model", m->id}, {"passed", r.passed}, {"energy_J", r.energy},
                               {"gradient_norm_J_per_m", r.gradient_norm}, {"length_scale_m", r.length_scale},
                               {"gradient", series_json(r.gradient)}, {"hessian", series_json(r.hessian)},
                               {"hessian_via_gradient", series_json(r.hessian_gradient)},
                               {"central_difference_error", r.central_difference_error}});
                if (r.has_forces) {
                  out.back()["force_norm_N"] = r.force_norm;
                  out.back()["force_jacobian"] = series_json(r.force_jacobian);
                  out.back()["force_central_difference_error"] = r.force_central_difference_error;
                }
              } else if (r.has_forces) {
                std::printf("%-8s %s  force model (no energy): force-jacobian %s, force central-difference error "
                            "%.1e\n",
                            m->id.c_str(), r.passed ? "PASS" : "FAIL", slope_text(r.force_jacobian).c_str(),
                            r.force_central_difference_error);
                if (o->verbose || !r.passed) std::cout << r.log() << "\n";
              } else {
                std::printf("%-8s %s  gradient %s, hessian %s, hessian-via-gradient %s, central-difference error "
                            "%.1e\n",
                            m->id.c_str(), r.passed ? "PASS" : "FAIL", slope_text(r.gradient).c_str(),
                            slope_text(r.hessian).c_str(), slope_text(r.hessian_gradient).c_str(),
                            r.central_difference_error);
                if (o->verbose || !r.passed) std::cout << r.log() << "\n";
              }
            }
            if (o->json) std::cout << out.dump(2) << "\n";
            return all_passed ? 0 : 1;
          }};
}

}  // namespace bendlab::app
