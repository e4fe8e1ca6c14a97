// Stretched-sheet wrinkling (issue 8): a sheet clamped at its short ends and stretched wrinkles in the middle,
// with a wavelength of the Cerda–Mahadevan scaling (docs/robustness.md, "Stretched-sheet wrinkling").
#include <cmath>

#include <catch2/catch.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/solvers/wrinkling.hpp>

using namespace bendlab;

TEST_CASE("Cerda-Mahadevan wavelength is 2*pi*(B/K)^(1/4) with T = E t gamma, K = T pi^2 / L^2",
          "[solvers][wrinkling]") {
  // The derivation of PRL 90, 074302 (2003), evaluated independently of the closed form: B = E t³/(12(1 − ν²)),
  // T = E t γ, K = T π²/L², λ = 2π (B/K)^{1/4}. Both are a few roundings apart: 1e-12 relative.
  const double E = 1e6, L = 0.254, t = 1.016e-4, nu = 0.45;
  for (double gamma : {0.05, 0.1, 0.2}) {
    const double B = E * t * t * t / (12.0 * (1.0 - nu * nu)), K = E * t * gamma * M_PI * M_PI / (L * L);
    CHECK(cerda_mahadevan_wavelength(L, t, nu, gamma) == Approx(2.0 * M_PI * std::pow(B / K, 0.25)).epsilon(1e-12));
  }
  CHECK_THROWS_AS(cerda_mahadevan_wavelength(L, t, 0.6, 0.1), ParameterError);
  CHECK_THROWS_AS(cerda_mahadevan_wavelength(L, t, nu, 0.0), ParameterError);
}

TEST_CASE("measure_wavelength recovers a sampled sinusoid to the secant-root error", "[solvers][wrinkling]") {
  // w = 1e-4·sin(k(y − y0)) on the middle samples, sampled every h, and ±1e-9 m round-off wiggles on flat edge
  // zones (they cross zero at every sample and must be ignored). The linear-interpolation root of the sine
  // between samples at y0 − s·h and y0 + (1 − s)·h misses y0 by (kh)²h/6 · s(1 − s)(1 − 2s) + O((kh)⁴h), at most
  // (kh)²h/(36√3); each end of the crossing span can miss by that, so |Δλ| ≤ 4·that/(n − 1), with 10 % margin
  // for the O((kh)⁴) term.
  const double lambda = 0.018, h = lambda / 9.0, k = 2.0 * M_PI / lambda, y0 = 0.0123;
  const int samples = 60, edge = 10;
  Eigen::VectorXd y(samples), w(samples);
  for (int j = 0; j < samples; ++j) {
    y[j] = j * h;
    const bool flat = j < edge || j >= samples - edge;
    w[j] = flat ? 1e-9 * (j % 2 == 0 ? 1.0 : -1.0) : 1e-4 * std::sin(k * (y[j] - y0));
  }
  const WavelengthMeasurement m = measure_wavelength(y, w);
  // The sine zone [10h, 49h] holds 9 zeros (y0 + mλ/2, m = 1..9); the outermost may fall outside its outermost
  // extrema. The 20 wiggle crossings of the edge zones must not count.
  CHECK(m.crossings >= 7);
  CHECK(m.crossings <= 9);
  const double bound = 1.1 * 4.0 * (k * h) * (k * h) * h / (36.0 * std::sqrt(3.0)) / (m.crossings - 1);
  CHECK(std::abs(m.wavelength - lambda) <= bound);
  CHECK(m.amplitude <= 1e-4);
  CHECK(m.amplitude > 1e-4 * std::cos(k * h / 2.0));  // a sample lies within h/2 of every crest
  CHECK_THROWS_AS(measure_wavelength(y.head(2), w.head(2)), ParameterError);
}

TEST_CASE("Stretched-sheet wrinkling: a clamped sheet stretched by 10 % wrinkles at the Cerda-Mahadevan scale",
          "[solvers][wrinkling][slow]") {
  // The documented geometry (L/W = 2.5, W/t = 1000, ν = 0.45), KL-midedge, on the table's cross-section
  // resolution (48 cells across) but half the cells along the length, where the wrinkles vary slowly.
  WrinklingOptions options;
  options.nx = 20;
  options.ny = 48;
  const WrinklingRun run = run_wrinkling_case(options);
  INFO("lambda " << run.measured.wavelength << " m (" << run.measured.crossings << " crossings), CM "
                 << run.cm_wavelength << " m, amplitude " << run.measured.amplitude << " m, " << run.kicks
                 << " kicks, " << run.iterations << " iterations; " << run.message << "; " << run.stability.message);
  REQUIRE(run.converged);
  // A stable equilibrium: no eigenvalue of the exact free Hessian below −1e-8·mean|diag H| (check_stability).
  REQUIRE(run.stability.success);
  CHECK_FALSE(run.stability.saddle);
  // Wrinkles formed: the out-of-plane amplitude is far above the perturbation a = 1e-2·t (≈ 1e-6 m). 100 a
  // still excludes a state that only kept its perturbation; measured amplitude ≈ 0.2 mm ≈ 200 a.
  CHECK(run.measured.amplitude > 100.0 * run.perturbation);
  CHECK(run.measured.crossings >= 3);
  // λ against CM. CM takes the wrinkle envelope as a half sine over the whole clamp-to-clamp length L (the
  // "foundation" K = Tπ²/L²). The wrinkled zone of an L/W = 2.5 sheet is only its middle part, where the
  // clamps' restraint leaves transverse compression (Nayyar et al. 2011), and λ ∝ ℓ^{1/2} in the zone length ℓ:
  // ℓ ∈ [L/4, L] gives λ ∈ [0.5, 1]·λ_CM. The secant measurement adds < 1 % (test above), 10 % margin on top;
  // mesh-scale wrinkles (2 cells, 0.24 λ_CM at 24 cells across) fail this.
  CHECK(run.measured.wavelength > 0.5 * run.cm_wavelength);
  CHECK(run.measured.wavelength < 1.1 * run.cm_wavelength);
}
