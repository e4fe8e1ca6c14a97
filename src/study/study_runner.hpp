#pragma once
/// \file
/// Runs the speed-against-error study: every problem (study_problem.hpp) × every model id of the registry ×
/// the patterns and resolutions the problem gives it; writes one CSV per problem, a meta.json (machine, load,
/// options, times) and checks.txt (what the study asserts, and whether it holds).

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include <bendlab/study/study_problem.hpp>

namespace bendlab {

struct StudyOptions {
  bool quick = false;                     ///< small resolutions (CI): every problem's resolutions(true)
  std::string out_directory = "out/study";
  std::string cusick_scene = "examples/scenes/cusick_drape.json";
  std::vector<std::string> problems;      ///< only these problems (names); empty = all
  std::vector<std::string> models;        ///< only these model ids; empty = the whole registry
  std::ostream* log = nullptr;            ///< one progress line per run when set
};

/// The study's problems, in report order: cylinder, sphere_cap, cantilever, cusick. New problems (the plates
/// and the Scordelis–Lo roof of the shell work) are added here.
std::vector<std::unique_ptr<StudyProblem>> study_problems(const StudyOptions& options);

struct StudyResult {
  std::vector<std::string> failures;  ///< the checks that failed (empty: all hold)
  int runs = 0, skipped = 0;
  double seconds = 0.0;
};

/// Runs the study and writes OUT/<problem>.csv, OUT/meta.json and OUT/checks.txt. The checks: every run that
/// was not skipped gives a finite error; where a problem's error_must_fall says theory demands it, the error at
/// the finest resolution is below the error at the coarsest. Throws ParameterError for an unknown problem or
/// model name in the filters, FileError when the output cannot be written.
StudyResult run_study(const StudyOptions& options);

/// A CSV field: as is, or double-quoted (quotes doubled) when it holds a comma, a quote or a newline (RFC 4180).
std::string csv_field(const std::string& text);

}  // namespace bendlab
