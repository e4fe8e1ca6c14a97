// The linear shell obstacle course (src/scene/shell_course.hpp): every problem on the regular, jittered and
// unstructured meshes at several resolutions with each bending model named on the command line (with the stvk
// membrane), written as docs/results/shell_course.csv and a Markdown convergence table docs/results/shell_course.md.
//
//   build/bench/studies/shell_course [--models KL-midedge,COS00,GH+03,KL-director-tan,KL-director-sin] [--max-n 32]
//                                    [--n 4,8,16,32] [--only SUBSTRING] [--cos00 limit|control] [--out docs/results]
//
// --n lists the resolutions (default 4, 8, ... up to --max-n); --only keeps the problems whose label contains
// SUBSTRING (e.g. "cylinder"; the files are then shell_course_<SUBSTRING>.*); --cos00 limit (default) solves COS00
// as the complete Cirak et al. shell (membrane COS00-membrane, point loads and the measured displacement on the
// limit surface: shell_solve_options_for), --cos00 control as before: the stvk membrane on the control mesh, loads
// and measurement at the control vertices. The clamped plate is clamped as each model can express it
// (plate_clamp_for: the director shells by one held row with their boundary directors at rest, the others by two
// held rows).
// A model the registry does not have, or whose factory rejects a problem's mesh, appears in the table as skipped
// with the reason. The hand-written reading <out>/<stem>_reading.md, when it exists, is copied verbatim to the top
// of the Markdown file; below it a summary of the observed convergence (computed here from the runs), then the
// tables.

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <bendlab/common/error.hpp>
#include <bendlab/scene/shell_course.hpp>

using namespace bendlab;

namespace {

struct Series {
  std::string label;
  std::function<ShellProblem(int n, const std::string& model)> make;
};

struct Run {
  int n = 0;
  double normalised = 0.0;
};

struct Options {
  std::string models = "KL-midedge,COS00,GH+03,KL-director-tan,KL-director-sin";
  std::string out_dir = "docs/results", n_list, only, cos00 = "limit";
  int max_n = 32;
  std::string command = "build/bench/studies/shell_course";
};

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// The problems in the order of the tables, each on the three course meshes.
std::vector<Series> course_series() {
  struct Problem {
    std::string label;
    std::function<ShellProblem(int, CourseMesh, const std::string&)> make;
  };
  const std::vector<Problem> problems = {
      {"plate, simply supported",
       [](int n, CourseMesh m, const std::string&) { return square_plate_problem(PlateSupport::Simple, n, m); }},
      {"plate, clamped",
       [](int n, CourseMesh m, const std::string& model) {
         return square_plate_problem(plate_clamp_for(model), n, m);
       }},
      {"Scordelis-Lo", [](int n, CourseMesh m, const std::string&) { return scordelis_lo_problem(n, m); }},
      {"pinched cylinder", [](int n, CourseMesh m, const std::string&) { return pinched_cylinder_problem(n, m); }},
      {"pinched hemisphere",
       [](int n, CourseMesh m, const std::string&) { return pinched_hemisphere_problem(n, m); }},
  };
  std::vector<Series> out;
  for (const Problem& p : problems)
    for (CourseMesh mesh : {CourseMesh::Regular, CourseMesh::Jittered, CourseMesh::Unstructured})
      out.push_back({p.label + ", " + to_string(mesh), [make = p.make, mesh](int n, const std::string& model) {
                       return make(n, mesh, model);
                     }});
  return out;
}

// The 1-minute load average (/proc/loadavg), or -1 where there is none.
double load_average() {
  std::ifstream in("/proc/loadavg");
  double one = -1.0;
  in >> one;
  return in ? one : -1.0;
}

// The hand-written reading, verbatim, or nothing.
std::string reading(const std::string& path) {
  std::ifstream in(path);
  if (!in) return {};
  std::stringstream text;
  text << in.rdbuf();
  return text.str() + "\n";
}

// One line of the convergence summary from the three finest runs v1, v2, v3 (n, 2n, 4n when the resolutions
// double): the two finest values; the factor by which the error |v − 1| fell between them and its order
// log(factor)/log(n ratio), marked when the values cross 1 (then the factor says nothing about convergence); and,
// without the reference, the order of the differences log(|v2 − v1|/|v3 − v2|)/log 2 and the limit they
// extrapolate to, v3 + (v3 − v2)/(2^p − 1) — or "not monotone" when the differences change sign ("–" unless the
// three resolutions double).
std::string summary_row(const std::string& label, const std::string& model, const std::vector<Run>& runs) {
  if (runs.size() < 2) return {};
  const Run& coarse = runs[runs.size() - 2];
  const Run& fine = runs.back();
  const double e0 = std::abs(coarse.normalised - 1.0), e1 = std::abs(fine.normalised - 1.0);
  const double factor = e0 / e1, order = std::log(factor) / std::log(static_cast<double>(fine.n) / coarse.n);
  const bool crossed = (coarse.normalised - 1.0) * (fine.normalised - 1.0) < 0.0;
  char self[96] = "–";
  const bool doubling = runs.size() >= 3 && coarse.n == 2 * runs[runs.size() - 3].n && fine.n == 2 * coarse.n;
  if (doubling) {
    const double d1 = coarse.normalised - runs[runs.size() - 3].normalised, d2 = fine.normalised - coarse.normalised;
    const double p = std::log2(std::abs(d1) / std::abs(d2));
    if (d1 * d2 <= 0.0)
      std::snprintf(self, sizeof self, "not monotone");
    else if (p > 0.0)
      std::snprintf(self, sizeof self, "%.2f → %.4f", p, fine.normalised + d2 / (std::pow(2.0, p) - 1.0));
    else
      std::snprintf(self, sizeof self, "%.2f (differences growing)", p);
  }
  char row[320];
  std::snprintf(row, sizeof row, "| %s | %s | %.4f (n = %d) | %.4f (n = %d) | %.2f | %.2f%s | %s |\n", label.c_str(),
                model.c_str(), coarse.normalised, coarse.n, fine.normalised, fine.n, factor, order,
                crossed ? " (crossed 1)" : "", self);
  return row;
}

int usage_error(const std::string& message) {
  std::cerr << "shell_course: " << message << "\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    o.command += " " + arg;
    if (i + 1 >= argc)
      return usage_error(arg + " needs a value (--models LIST, --max-n N, --n LIST, --only TEXT, --cos00 "
                               "limit|control, --out DIR)");
    const std::string value = argv[++i];
    o.command += " " + value;
    if (arg == "--models") o.models = value;
    else if (arg == "--out") o.out_dir = value;
    else if (arg == "--max-n") o.max_n = std::atoi(value.c_str());
    else if (arg == "--n") o.n_list = value;
    else if (arg == "--only") o.only = value;
    else if (arg == "--cos00") o.cos00 = value;
    else return usage_error("unknown option " + arg + " (valid: --models, --max-n, --n, --only, --cos00, --out)");
  }
  if (o.max_n < 4) return usage_error("--max-n must be an integer >= 4");
  if (o.cos00 != "limit" && o.cos00 != "control")
    return usage_error("--cos00 " + o.cos00 + " is invalid (valid: limit, control)");
  std::vector<int> resolutions;
  if (o.n_list.empty())
    for (int n = 4; n <= o.max_n; n *= 2) resolutions.push_back(n);
  for (const std::string& item : split(o.n_list)) {
    const int n = std::atoi(item.c_str());
    if (n < 2 || n % 2 != 0) return usage_error("--n " + item + " is invalid (each resolution an even integer >= 2)");
    resolutions.push_back(n);
  }
  const std::vector<std::string> models = split(o.models);
  std::string stem = "shell_course";  // with --only: shell_course_<SUBSTRING, non-alphanumerics as '_'>
  if (!o.only.empty()) stem += "_" + o.only;
  for (char& c : stem)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  std::ofstream csv(o.out_dir + "/" + stem + ".csv");
  if (!csv) return usage_error("cannot write to " + o.out_dir + " (does the directory exist?)");
  csv << "problem,model,n,free_dofs,value,reference,normalised,converged,skipped\n";

  const double load_before = load_average();
  const auto started = std::chrono::steady_clock::now();
  std::ostringstream tables, summary;
  try {
    for (const Series& s : course_series()) {
      if (s.label.find(o.only) == std::string::npos) continue;
      const ShellProblem first = s.make(4, "KL-midedge");
      tables << "## " << s.label << "\n\nReference " << first.reference << " (" << first.source << ").";
      if (first.name == "plate-clamped")
        tables << " KL-director-tan/-sin: one row held, the boundary directors at rest (PlateSupport::ClampEdges); "
                  "the other models: two rows held (ClampTwoRows).";
      tables << "\n\n| model | n | DOFs | value | normalised | seconds |\n|---|---|---|---|---|---|\n";
      for (const std::string& model : models) {
        const ShellSolveOptions options = o.cos00 == "limit" ? shell_solve_options_for(model) : ShellSolveOptions{};
        std::vector<Run> runs;
        for (int n : resolutions) {
          const ShellProblem p = s.make(n, model);
          const auto start = std::chrono::steady_clock::now();
          const ShellResult r = solve_shell_problem(p, model, options);
          const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          csv << '"' << s.label << "\"," << model << ',' << n << ',' << r.num_free_dofs << ',' << r.value << ','
              << p.reference << ',' << r.normalised << ',' << r.converged << ",\"" << r.skipped << "\"\n";
          if (!r.skipped.empty()) {
            tables << "| " << model << " | – | – | skipped: " << r.skipped << " | – | – |\n";
            break;
          }
          char row[160];
          std::snprintf(row, sizeof row, "| %s | %d | %d | %.5g | %.4f%s | %.1f |\n", model.c_str(), n,
                        r.num_free_dofs, r.value, r.normalised, r.converged ? "" : " (not converged)", seconds);
          tables << row;
          if (r.converged) runs.push_back({n, r.normalised});
          std::fprintf(stderr, "%-36s %-16s n = %3d  %.4f  (%.1f s)\n", s.label.c_str(), model.c_str(), n,
                       r.normalised, seconds);
        }
        summary << summary_row(s.label, model, runs);
      }
      tables << "\n";
    }
  } catch (const Error& e) {
    std::cerr << "shell_course: " << e.what() << "\n";
    return 1;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const double load_after = load_average();

  std::ofstream md(o.out_dir + "/" + stem + ".md");
  if (!md) return usage_error("cannot write to " + o.out_dir + " (does the directory exist?)");
  md << "# Linear shell obstacle course\n\n" << reading(o.out_dir + "/" + stem + "_reading.md");
  md << "Measured displacement / published reference (1 = exact), stvk membrane plus the bending model"
     << (o.cos00 == "limit" ? " (COS00: the complete Cirak et al. shell, COS00-membrane, point loads and the "
                              "measured displacement on the limit surface)"
                            : " (COS00 too, loads and measurement at the control vertices)")
     << ", full models (no symmetry planes), on the regular, jittered and unstructured meshes (CourseMesh); "
        "seconds: wall time of the solve; n = cells along a side of the customary quarter (plates: the whole "
        "plate; pinched cylinder: the eighth; unstructured: the edge length that matches it, shell_course.hpp), "
        "DOFs = free DOFs of the full model (a director shell's directors included). Problem definitions, loads, "
        "supports and sources: src/scene/shell_course.hpp. Regenerate with\n\n    "
     << o.command << "\n\n";
  char machine[200];
  std::snprintf(machine, sizeof machine,
                "Machine: 2 cores shared with other jobs, 1-minute load average %.2f at the start and %.2f at the "
                "end; %.0f s wall for the whole run.\n\n",
                load_before, load_after, wall);
  md << machine;
  md << "## Observed convergence\n\nComputed from the tables below: the two finest converged runs of each model on "
        "each series; the factor by which the error |normalised − 1| fell between them and its order "
        "log(factor)/log(n ratio), marked where the values crossed 1; and, from the three finest runs without the "
        "reference, the order p of their differences and the limit it extrapolates to (v + Δv/(2^p − 1)), or "
        "\"not monotone\".\n\n| series | model | coarser | finer | error factor | order | differences: order → "
        "limit |\n|---|---|---|---|---|---|---|\n"
     << summary.str() << "\n"
     << tables.str();
  return 0;
}
