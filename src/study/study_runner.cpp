#include <bendlab/study/study_runner.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/study/cantilever_problem.hpp>
#include <bendlab/study/cusick_problem.hpp>
#include <bendlab/study/cylinder_problem.hpp>
#include <bendlab/study/shell_course_problem.hpp>
#include <bendlab/study/sphere_cap_problem.hpp>

namespace bendlab {

namespace {
using Clock = std::chrono::steady_clock;

std::string first_line_of(const std::string& path, const std::string& prefix) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(prefix, 0) == 0) return line;
  return "";
}

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&t));
  return text;
}

nlohmann::json machine() {
  const char* threads = std::getenv("OMP_NUM_THREADS");
  const char* wait = std::getenv("OMP_WAIT_POLICY");
  const std::string cpu = first_line_of("/proc/cpuinfo", "model name");
  return {{"cpu", cpu.empty() ? "unknown" : cpu.substr(cpu.find(':') + 2)},
          {"hardware_threads", std::thread::hardware_concurrency()},
          {"kernel", read_all("/proc/sys/kernel/osrelease")},
          {"OMP_NUM_THREADS", threads ? threads : "(unset)"},
          {"OMP_WAIT_POLICY", wait ? wait : "(unset)"}};
}

void write_csv(const std::string& path, const StudyProblem& problem, const std::vector<StudyRun>& runs) {
  std::ofstream out(path);
  if (!out) throw FileError("study: cannot write " + path);
  out << "problem,model,pattern,resolution,dofs,converged,iterations,seconds,evaluation_seconds,"
         "linear_solve_seconds,quantity,reference,error,skipped,note,reference_source\n";
  char numbers[256];
  for (const StudyRun& r : runs) {
    std::snprintf(numbers, sizeof numbers, "%d,%d,%d,%d,%.6g,%.6g,%.6g,%.12g,%.12g,%.6g,%d", r.resolution, r.dofs,
                  r.converged ? 1 : 0, r.iterations, r.seconds, r.evaluation_seconds, r.linear_solve_seconds,
                  r.quantity, r.reference, r.error, r.skipped ? 1 : 0);
    out << csv_field(problem.name()) << "," << csv_field(r.model) << "," << csv_field(r.pattern) << "," << numbers
        << "," << csv_field(r.note) << "," << csv_field(problem.reference_source()) << "\n";
  }
}

// The checks of the study on one problem's runs; failures are appended, every check is logged to `checks`.
void check_runs(const StudyProblem& problem, const std::vector<StudyRun>& runs, std::vector<std::string>& failures,
                std::ostream& checks) {
  std::map<std::pair<std::string, std::string>, std::vector<const StudyRun*>> series;
  for (const StudyRun& r : runs) {
    if (r.skipped) continue;
    const std::string run = problem.name() + " " + r.model + " " + r.pattern + " n=" + std::to_string(r.resolution);
    // A model known not to converge on this problem (ModelInfo::known_failures): its runs without a finite error
    // are expected, and one that converges fails the check, so that the entry cannot go stale.
    const ModelInfo& model = find_model(r.model);
    const auto entry = model.known_failures.find(problem.name());
    const std::optional<std::string> known =
        entry == model.known_failures.end() ? std::nullopt : std::optional<std::string>(entry->second);
    if (!std::isfinite(r.error) && known) {
      checks << "expected failure: " << run << " (" << *known << ")\n";
    } else if (!std::isfinite(r.error)) {
      failures.push_back(run + ": no finite error (" + r.note + ")");
      checks << "FAIL finite error: " << failures.back() << "\n";
    } else if (known) {
      failures.push_back(run + ": listed as a known failure but converged; update ModelInfo::known_failures in registry.cpp");
      checks << "FAIL " << failures.back() << "\n";
    }
    series[{r.model, r.pattern}].push_back(&r);
  }
  for (const auto& [key, list] : series) {
    const std::optional<std::string> why = problem.error_must_fall(find_model(key.first), key.second);
    if (!why || list.size() < 2) continue;
    const auto [coarse, fine] = std::minmax_element(
        list.begin(), list.end(), [](const StudyRun* a, const StudyRun* b) { return a->resolution < b->resolution; });
    const bool ok = (*fine)->error < (*coarse)->error;
    char text[512];
    std::snprintf(text, sizeof text, "%s %s %s: error %.4g at n=%d -> %.4g at n=%d must fall (%s)",
                  problem.name().c_str(), key.first.c_str(), key.second.c_str(), (*coarse)->error,
                  (*coarse)->resolution, (*fine)->error, (*fine)->resolution, why->c_str());
    checks << (ok ? "ok   " : "FAIL ") << text << "\n";
    if (!ok) failures.push_back(text);
  }
}
}  // namespace

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::vector<std::unique_ptr<StudyProblem>> study_problems(const StudyOptions& options) {
  std::vector<std::unique_ptr<StudyProblem>> problems;
  problems.push_back(std::make_unique<CylinderProblem>());
  problems.push_back(std::make_unique<SphereCapProblem>());
  problems.push_back(std::make_unique<ShellCourseProblem>(ShellCourseProblem::Kind::SimplySupportedPlate));
  problems.push_back(std::make_unique<ShellCourseProblem>(ShellCourseProblem::Kind::ClampedPlate));
  problems.push_back(std::make_unique<CantileverProblem>());
  problems.push_back(std::make_unique<ShellCourseProblem>(ShellCourseProblem::Kind::ScordelisLo));
  problems.push_back(std::make_unique<CusickProblem>(options.cusick_scene, options.out_directory + "/cusick_runs"));
  return problems;
}

StudyResult run_study(const StudyOptions& options) {
  const Clock::time_point start = Clock::now();
  std::vector<std::unique_ptr<StudyProblem>> problems = study_problems(options);
  for (const std::string& name : options.problems)
    if (std::none_of(problems.begin(), problems.end(), [&](const auto& p) { return p->name() == name; })) {
      std::string valid;
      for (const auto& p : problems) valid += (valid.empty() ? "" : ", ") + p->name();
      throw ParameterError("study: unknown problem '" + name + "'; valid: " + valid);
    }
  for (const std::string& id : options.models) find_model(id);  // throws, listing the valid ids

  std::filesystem::create_directories(options.out_directory);
  const std::string out = options.out_directory + "/";
  std::ofstream checks(out + "checks.txt");
  if (!checks) throw FileError("study: cannot write " + out + "checks.txt");
  const std::string load_before = read_all("/proc/loadavg");
  const std::string started = utc_now();
  StudyResult result;
  nlohmann::json problem_meta = nlohmann::json::array();

  // meta.json is rewritten after every problem, so that an interrupted study still says what it ran and where.
  const auto write_meta = [&](bool complete) {
    const nlohmann::json meta{{"started", started},
                              {"finished", utc_now()},
                              {"complete", complete},
                              {"quick", options.quick},
                              {"seconds", std::chrono::duration<double>(Clock::now() - start).count()},
                              {"runs", result.runs},
                              {"skipped_models", result.skipped},
                              {"failed_checks", result.failures.size()},
                              {"machine", machine()},
                              {"loadavg_before", load_before},
                              {"loadavg_after", read_all("/proc/loadavg")},
                              {"problems", problem_meta}};
    std::ofstream(out + "meta.json") << meta.dump(2) << "\n";
  };

  for (const auto& problem : problems) {
    if (!options.problems.empty() &&
        std::find(options.problems.begin(), options.problems.end(), problem->name()) == options.problems.end())
      continue;
    const Clock::time_point problem_start = Clock::now();
    std::vector<StudyRun> runs;
    for (const ModelInfo& model : model_registry()) {
      if (!options.models.empty() &&
          std::find(options.models.begin(), options.models.end(), model.id) == options.models.end())
        continue;
      // Every study problem is a static equilibrium (an energy minimisation); a force model has no energy.
      const std::optional<std::string> reason =
          model.is_force_model() ? std::optional<std::string>(
                                       "force model (no energy): the study's problems are static equilibria, which "
                                       "it cannot be minimised for; it runs by dynamics (docs/solvers.md)")
                                 : problem->skip_reason(model);
      if (reason) {
        StudyRun r;
        r.model = model.id;
        r.skipped = true;
        r.note = *reason;
        runs.push_back(r);
        ++result.skipped;
        continue;
      }
      for (const std::string& pattern : problem->patterns(model))
        for (int n : problem->resolutions(options.quick)) {
          StudyRun r;
          try {
            r = problem->run(model, pattern, n);
          } catch (const Error& e) {  // a model that cannot be built on this mesh: a result, not a crash
            r.model = model.id;
            r.pattern = pattern;
            r.resolution = n;
            r.note = std::string("failed: ") + e.what();
          }
          ++result.runs;
          if (options.log) {
            // A problem whose reference comes after its runs (finish(): the Cusick drape) has no error yet: the
            // line shows the measured value instead.
            const bool has_error = std::isfinite(r.error) || !std::isfinite(r.quantity);
            char line[256];
            std::snprintf(line, sizeof line, "%-10s %-8s %-20s n=%-4d dofs=%-6d %-4s %8.3f s  %s %.4g",
                          problem->name().c_str(), r.model.c_str(), r.pattern.c_str(), n, r.dofs,
                          r.converged ? "ok" : "FAIL", r.seconds, has_error ? "error" : "value",
                          has_error ? r.error : r.quantity);
            *options.log << line << (r.converged ? "" : "  (" + r.note + ")") << std::endl;
          }
          runs.push_back(std::move(r));
        }
    }
    problem->finish(runs);
    write_csv(out + problem->name() + ".csv", *problem, runs);
    check_runs(*problem, runs, result.failures, checks);
    problem_meta.push_back({{"name", problem->name()},
                            {"quantity", problem->quantity()},
                            {"reference_source", problem->reference_source()},
                            {"resolutions", problem->resolutions(options.quick)},
                            {"seconds", std::chrono::duration<double>(Clock::now() - problem_start).count()}});
    write_meta(false);
  }
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  checks << (result.failures.empty() ? "all checks hold\n" : std::to_string(result.failures.size()) + " failed\n");
  write_meta(true);
  return result;
}

}  // namespace bendlab
