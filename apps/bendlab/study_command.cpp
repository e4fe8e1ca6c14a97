#include <iostream>

#include <bendlab/study/study_runner.hpp>

#include "commands.hpp"

namespace bendlab::app {

Command add_study_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "study",
      "speed against error: every model of the registry on every pattern it supports, at several resolutions, on "
      "the study's problems (cylinder, sphere cap, cantilever under self-weight, Cusick drape); writes "
      "OUT/<problem>.csv, OUT/meta.json, OUT/checks.txt (scripts/study turns them into the report); exit 1 when "
      "a check fails");
  auto o = std::make_shared<StudyOptions>();
  command->add_flag("--quick", o->quick, "small resolutions (CI, a few minutes)");
  command->add_option("--out", o->out_directory, "output directory")->capture_default_str();
  command->add_option("--cusick-scene", o->cusick_scene, "the Cusick drape scene the drape problem varies")
      ->capture_default_str();
  command->add_option("--problems", o->problems, "only these problems (cylinder, sphere_cap, plate_ss, plate_clamped, cantilever, scordelis_lo, cusick)")
      ->delimiter(',');
  command->add_option("--models", o->models, "only these model ids (default: the whole registry)")->delimiter(',');
  return {command, [o] {
            o->log = &std::cout;
            const StudyResult r = run_study(*o);
            std::cout << r.runs << " runs, " << r.skipped << " model/problem pairs skipped, " << r.seconds
                      << " s; checks: " << (r.failures.empty() ? "all hold" : "FAILED") << " (" << o->out_directory
                      << "/checks.txt)\n";
            for (const std::string& f : r.failures) std::cout << "  FAIL " << f << "\n";
            return r.failures.empty() ? 0 : 1;
          }};
}

}  // namespace bendlab::app
