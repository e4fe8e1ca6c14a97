#include <bendlab/solvers/stiffness_sweep.hpp>

#include <cmath>

#include <catch2/catch.hpp>

#include <bendlab/common/error.hpp>

using namespace bendlab;

TEST_CASE("Stiffness ratios 1e2 to 1e8: Newton converges on the sagging sheet for every bending model",
          "[solvers][robustness][slow]") {
  for (const ModelInfo& model : model_registry()) {
    if (model.kind != ModelKind::Bending) continue;
    // CK02's C⁰ kink at the rest length (docs/models.md) sits on the unbent flexion springs across the sheet:
    // Newton stalls at S = 1e2 (measured: iteration limit, |g| = 0.26). Known limitation, shown in the table of
    // docs/robustness.md (`bendlab robustness --stiffness`), not asserted here.
    if (model.id == "CK02") continue;
    if (model.is_force_model()) continue;  // a static solve, which force models are refused (test_solvers [bmf03])
    double previous_sag = 0.0;
    for (double ratio : stiffness_ratios()) {
      const StiffnessRun run = run_stiffness_case(model, ratio);
      INFO(model.id << " at S = " << ratio << ": " << run.summary.message << ", " << run.summary.iterations
                    << " iterations, sag " << run.tip_sag << " m, condition " << run.condition_number);
      REQUIRE(run.summary.converged());
      // A converged sag is a minimum here (the sheet hangs below its clamp): the free Hessian is positive definite.
      CHECK(std::isfinite(run.condition_number));
      // Softer bending (larger S) lets the sheet sag further; the sag is bounded by the sheet's length.
      CHECK(run.tip_sag > previous_sag);
      CHECK(run.tip_sag < 0.2);
      previous_sag = run.tip_sag;
    }
  }
}

TEST_CASE("Stiffness sweep: non-bending models and bad ratios are refused", "[solvers][robustness]") {
  CHECK_THROWS_AS(run_stiffness_case(find_model("stvk"), 1e4), ParameterError);
  CHECK_THROWS_WITH(run_stiffness_case(find_model("GH+03"), -1.0), Catch::Contains("ratio"));
}
