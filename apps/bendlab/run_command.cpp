// `bendlab run SCENE.json --out DIR`: builds the scene, solves or integrates it with a progress line, writes the
// final state, frames and result.json. Ctrl-C stops at the next iteration or frame and still writes the state.
#include <csignal>
#include <iostream>

#include <bendlab/scene/scene_parser.hpp>
#include <bendlab/scene/scene_runner.hpp>

#include "commands.hpp"

namespace bendlab::app {

namespace {
extern "C" void request_stop(int) { scene_stop_requested() = true; }

// The files run_scene writes for this scene's `outputs` (obj and vtk can each be switched off).
std::string written_files(const Scene& scene) {
  const OutputSpec& o = scene.outputs;
  std::string files;
  if (o.obj) files += "rest.obj, final.obj, ";
  if (o.vtk) files += "final.vtk, ";
  if (scene.dynamics && o.frames && (o.obj || o.vtk)) files += "frames/, ";
  return files + "result.json";
}
}  // namespace

Command add_run_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "run", "run a scene file (JSON, docs/scenes.md): static drape or dynamics; writes DIR/rest.obj, final.obj, "
             "final.vtk (energy density per term in J/m^2, curvature in 1/m and 1/m^2, displacement in m, "
             "residual force in N), frames/ (dynamics) and result.json");
  auto scene_path = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("out");
  command->add_option("scene", *scene_path, "scene file (JSON)")->required();
  command->add_option("--out", *out, "output directory (created)")->capture_default_str();
  return {command, [scene_path, out] {
            const Scene scene = read_scene(*scene_path);
            std::signal(SIGINT, request_stop);
            const nlohmann::json result = run_scene(scene, *out, std::cout);
            std::signal(SIGINT, SIG_DFL);
            std::cout << "status: " << result["status"].get<std::string>() << " (" << result["seconds"].get<double>()
                      << " s)\n";
            if (result.contains("cusick"))
              std::cout << "Cusick drape coefficient DC = " << result["cusick"]["drape_coefficient"].get<double>()
                        << ", nodes = " << result["cusick"]["nodes"].get<int>() << "\n";
            std::cout << "wrote " << *out << "/{" << written_files(scene) << "}\n";
            return result["usable"].get<bool>() ? 0 : 1;
          }};
}

}  // namespace bendlab::app
