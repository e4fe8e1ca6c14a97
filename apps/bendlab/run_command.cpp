// `bendlab run SCENE.json --out DIR`: builds the scene, solves or integrates it with a progress line, writes the
// final state, frames and result.json. SIGINT (Ctrl-C) or SIGTERM stops at the next iteration, time step or phase
// and still writes the last good state (to DIR.interrupted/, exit 130); a second one ends the process at once.
#include <csignal>
#include <iostream>

#include <bendlab/scene/scene_parser.hpp>
#include <bendlab/scene/scene_runner.hpp>
#include <bendlab/solvers/solver_summary.hpp>

#include "commands.hpp"

namespace bendlab::app {

namespace {
// The first SIGINT or SIGTERM requests a stop; a second one ends the process at once with the default action
// (for a run stuck in a long factorization). Only async-signal-safe calls here: an atomic store, signal, raise.
extern "C" void request_stop(int signal_number) {
  if (scene_stop_requested().exchange(true)) {
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
  }
}

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = request_stop;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // a write interrupted by the signal resumes instead of failing with EINTR
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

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
  command->add_option("--out", *out,
                      "output directory: replaced by a converged run; a run that does not converge writes "
                      "DIR.failed/, an interrupted one DIR.interrupted/, and leaves DIR as it was")
      ->capture_default_str();
  command->footer(kExitCodes);
  return {command, [scene_path, out] {
            scene_stop_requested() = false;
            install_stop_handlers();  // before reading: a stop while the scene is read or built is honoured too
            const Scene scene = read_scene(*scene_path);
            const nlohmann::json result = run_scene(scene, *out, std::cout);
            std::signal(SIGINT, SIG_DFL);
            std::signal(SIGTERM, SIG_DFL);
            const std::string status = result["status"].get<std::string>();
            std::cout << "status: " << status << " (" << result["seconds"].get<double>() << " s)\n";
            if (result.contains("message")) std::cout << "  " << result["message"].get<std::string>() << "\n";
            if (result.contains("cusick"))
              std::cout << "Cusick drape coefficient DC = " << result["cusick"]["drape_coefficient"].get<double>()
                        << ", nodes = " << result["cusick"]["nodes"].get<int>() << "\n";
            const std::string where = result["output_directory"].get<std::string>();
            if (result.contains("vertices"))  // the scene was built: its files were written
              std::cout << "wrote " << where << "/{" << written_files(scene) << "}\n";
            else
              std::cout << "wrote " << where << "/result.json\n";
            if (status == to_string(SolverStatus::Converged)) return kExitSuccess;
            std::cout << "not converged: " << *out << " was left as it was\n";
            return status == "interrupted" ? kExitInterrupted : kExitFailed;
          }};
}

}  // namespace bendlab::app
