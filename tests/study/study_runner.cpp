// The study runner's helpers (src/study/study_runner.hpp, cylinder_problem.hpp); the whole quick study is the
// ctest test study_quick.
#include <catch2/catch.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/study/cylinder_problem.hpp>
#include <bendlab/study/study_runner.hpp>

using namespace bendlab;

TEST_CASE("csv fields are quoted when they hold a separator", "[study]") {
  CHECK(csv_field("GH+03") == "GH+03");
  CHECK(csv_field("a, b") == "\"a, b\"");
  CHECK(csv_field("say \"x\"") == "\"say \"\"x\"\"\"");
}

TEST_CASE("study patterns carry the bending direction", "[study]") {
  CHECK(split_direction("regular/45deg") == std::pair<std::string, int>{"regular", 45});
  CHECK(split_direction("equilateral") == std::pair<std::string, int>{"equilateral", 0});
  CHECK_THROWS_AS(split_direction("regular/45"), ParameterError);
}

TEST_CASE("the study refuses unknown problems and models by name", "[study]") {
  StudyOptions o;
  o.out_directory = "/tmp/bendlab_test_study_names";
  o.cusick_scene = "../../examples/scenes/cusick_drape.json";
  o.problems = {"plate"};
  CHECK_THROWS_AS(run_study(o), ParameterError);
  o.problems = {"cylinder"};
  o.models = {"GH03"};
  CHECK_THROWS_AS(run_study(o), ParameterError);
}

TEST_CASE("the study skips models that cannot do a problem and says why", "[study]") {
  StudyOptions o;
  o.quick = true;
  o.out_directory = "/tmp/bendlab_test_study_skip";
  o.cusick_scene = "../../examples/scenes/cusick_drape.json";
  o.problems = {"cylinder"};
  o.models = {"stvk", "GH+03"};
  const StudyResult r = run_study(o);
  CHECK(r.skipped == 1);                 // stvk: a membrane
  CHECK(r.runs == 10 * 2);               // GH+03: 5 patterns x 2 directions x 2 quick resolutions
  CHECK(r.failures.empty());
}
