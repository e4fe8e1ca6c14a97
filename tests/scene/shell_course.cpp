#include <bendlab/scene/shell_course.hpp>
#include <bendlab/scene/sze_benchmarks.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/mesh/shell_generators.hpp>
#include <bendlab/mesh/topology.hpp>
#include <bendlab/mesh/validate.hpp>

using namespace bendlab;

namespace {

// Richardson extrapolation of v(n), v(2n) assuming an error ∝ n^−p.
double richardson(double coarse, double fine, double order) {
  const double f = std::pow(2.0, order);
  return (f * fine - coarse) / (f - 1.0);
}

// The observed order from three resolutions n, 2n, 4n.
double observed_order(double v1, double v2, double v4) { return std::log2(std::abs(v2 - v1) / std::abs(v4 - v2)); }

}  // namespace

TEST_CASE("shell course: the curved meshes are valid and lie on their surfaces", "[scene][shell-course]") {
  const TriangleMesh panel = make_cylindrical_panel(25.0, 50.0, 0.7, 6, 4, TriangulationPattern::Jittered);
  CHECK_NOTHROW(validate_mesh(panel));
  for (int v = 0; v < panel.num_vertices(); ++v)
    CHECK(std::hypot(panel.V(v, 0), panel.V(v, 2)) == Approx(25.0).epsilon(1e-12));
  const TriangleMesh band = make_spherical_band(10.0, 0.3, 12, 3);
  CHECK_NOTHROW(validate_mesh(band));
  for (int v = 0; v < band.num_vertices(); ++v) CHECK(band.V.row(v).norm() == Approx(10.0).epsilon(1e-12));
  CHECK_THROWS_AS(make_spherical_band(10.0, 2.0, 12, 3), ParameterError);
  CHECK_THROWS_AS(scordelis_lo_problem(3), ParameterError);
}

TEST_CASE("shell course: KL-midedge simply supported plate converges at second order to Navier", "[scene][shell-course]") {
  // Measured on the regular pattern (docs/results/shell_course.md): w/w_ref = 1.0861, 1.0222, 1.0054 at n = 4, 8,
  // 16, observed order 1.96 and 2.04. The order must be 2 within ±0.2, and the order-2 extrapolation from n = 8, 16
  // (measured 0.9998) within 0.3 % of α = 0.0040624 (Navier series; Timoshenko & Woinowsky-Krieger): with the h²
  // term removed the rest is O(h³), at most half the n = 16 error of 0.54 %.
  double v[3];
  for (int k = 0; k < 3; ++k) {
    const ShellResult r = solve_shell_problem(square_plate_problem(PlateSupport::Simple, 4 << k), "KL-midedge");
    REQUIRE(r.converged);
    v[k] = r.normalised;
  }
  CHECK(observed_order(v[0], v[1], v[2]) == Approx(2.0).margin(0.2));
  CHECK(richardson(v[1], v[2], 2.0) == Approx(1.0).margin(3e-3));
}

TEST_CASE("shell course: KP-linear simply supported plate converges at second order to Navier", "[scene][shell-course]") {
  // The six-node quadratic-fit plate (energies/bending/kirchhoff_plate.hpp) on the regular pattern. Measured
  // (bendlab study --problems plate_ss --models KP-linear): errors 2.06e-2, 5.23e-3, 1.30e-3 at n = 8, 16, 32,
  // observed order 1.97. The patch fit is exact for quadratic w (a consistent, second-order fit of the curvature;
  // Phaal & Calladine 1992 report O(h²) deflections on regular meshes), so the order must be 2 within ±0.2 (the
  // KL-midedge test's band), and the order-2 extrapolation from n = 16, 32 within 0.1 % of α = 0.0040624
  // (Timoshenko & Woinowsky-Krieger, Navier series; the brief's 0.00406): its O(h³) rest is ≲ ¼ of the n = 32 error.
  double v[3];
  for (int k = 0; k < 3; ++k) {
    const ShellResult r = solve_shell_problem(square_plate_problem(PlateSupport::Simple, 8 << k), "KP-linear");
    REQUIRE(r.converged);
    v[k] = r.normalised;
  }
  CHECK(observed_order(v[0], v[1], v[2]) == Approx(2.0).margin(0.2));
  CHECK(richardson(v[1], v[2], 2.0) == Approx(1.0).margin(1e-3));
}

TEST_CASE("shell course: KL-midedge clamped plate converges at first order to Timoshenko", "[scene][shell-course]") {
  // The clamp holds two rows of vertices (square_plate_problem): the first face row beyond the edge is flat, and
  // the mid-edge director of the edge is the bisector of that row and the plate, half the true clamp, so the error
  // is O(h): measured 1.5438, 1.2622, 1.1282 at n = 8, 16, 32 (orders 1.05, 1.03). The order-1 extrapolation from
  // n = 8, 16 (measured 0.981) keeps an O(h²) term of the size of its distance to the n = 16, 32 extrapolation
  // (0.994): within 3 % of α = 0.001265319 (Taylor & Govindjee 2004).
  const ShellResult coarse = solve_shell_problem(square_plate_problem(PlateSupport::ClampTwoRows, 8), "KL-midedge");
  const ShellResult fine = solve_shell_problem(square_plate_problem(PlateSupport::ClampTwoRows, 16), "KL-midedge");
  REQUIRE((coarse.converged && fine.converged));
  CHECK(fine.normalised > 1.0);  // too flexible, from above (the half clamp)
  CHECK(richardson(coarse.normalised, fine.normalised, 1.0) == Approx(1.0).margin(0.03));
}

TEST_CASE("shell course: KL-midedge Scordelis-Lo roof approaches the Kirchhoff-Love value", "[scene][shell-course]") {
  // Measured (regular): 0.7063, 0.8695, 0.9611, 0.9898 of 0.3006 at n = 4, 8, 16, 32; the error's order rises
  // 1.18, 1.74, 1.93 towards 2. The order-2 extrapolation from n = 8, 16 is 0.9916 (still pre-asymptotic: it
  // under-corrects while the order is below 2), from n = 16, 32 0.9994: from n = 8, 16 within 1.5 %, and the
  // roof's free edge moves down.
  const ShellResult coarse = solve_shell_problem(scordelis_lo_problem(8), "KL-midedge");
  const ShellResult fine = solve_shell_problem(scordelis_lo_problem(16), "KL-midedge");
  REQUIRE((coarse.converged && fine.converged));
  CHECK(fine.value > 0.0);
  CHECK(fine.normalised > coarse.normalised);
  CHECK(richardson(coarse.normalised, fine.normalised, 2.0) == Approx(1.0).margin(0.015));
}

TEST_CASE("shell course: KL-midedge pinched hemisphere within the reference's spread", "[scene][shell-course]") {
  // 0.094 (MacNeal & Harder 1985) is computed for the closed hemisphere; sources use 0.093–0.0924 for the 18° hole,
  // about 2 %. Measured 0.9955 and 0.9883 at n = 8 and 16.
  for (int n : {8, 16}) {
    const ShellResult r = solve_shell_problem(pinched_hemisphere_problem(n), "KL-midedge");
    REQUIRE(r.converged);
    CHECK(r.normalised == Approx(1.0).margin(0.02));
  }
}

TEST_CASE("shell course: KL-midedge pinched cylinder converges from above to 1.8248e-5", "[scene][shell-course]") {
  // Measured (regular, docs/results/shell_course.md and the --n 32,48,64,96,128 run in docs/results/README.md):
  // 1.1357, 1.0583, 1.0327, 1.0216 of 1.8248e-5 at n = 16, 32, 48, 64: from above (the mid-edge bending is
  // non-conforming, too flexible, like Morley's triangle), the observed order from n = 32, 48, 64 is 1.40 and the
  // fitted limit 0.9993. The extrapolation from n = 16, 32 with that order (measured 1.011) is asserted within 2 %:
  // between n = 16 and 32 the order is still lower (pre-asymptotic), which leaves it 1 % high.
  const ShellResult coarse = solve_shell_problem(pinched_cylinder_problem(16), "KL-midedge");
  const ShellResult fine = solve_shell_problem(pinched_cylinder_problem(32), "KL-midedge");
  REQUIRE((coarse.converged && fine.converged));
  CHECK(fine.normalised > 1.0);
  CHECK(fine.normalised < coarse.normalised);
  CHECK(richardson(coarse.normalised, fine.normalised, 1.4) == Approx(1.0).margin(0.02));
}

TEST_CASE("shell course: COS00 (complete Cirak shell) Scordelis-Lo roof at the Kirchhoff-Love value",
          "[scene][shell-course]") {
  // COS00 with COS00-membrane (shell_solve_options_for; the load is distributed, so lumped on the control
  // vertices, the displacement measured on the limit surface). Measured (regular): 1.0159, 1.0134, 1.0001, 0.9980 of
  // 0.3006 at n = 4, 8, 16, 32. For a convergence of order >= 1 that is monotone from n = 8 on, the n = 16 error is
  // at most the n = 8 -> 16 change (1.3 %): asserted within 1.5 % at n = 16.
  const ShellResult coarse = solve_shell_problem(scordelis_lo_problem(8), "COS00", shell_solve_options_for("COS00"));
  const ShellResult fine = solve_shell_problem(scordelis_lo_problem(16), "COS00", shell_solve_options_for("COS00"));
  REQUIRE((coarse.converged && fine.converged));
  CHECK(fine.normalised == Approx(1.0).margin(0.015));
  CHECK(std::abs(fine.normalised - 1.0) <= std::abs(coarse.normalised - 1.0));
}

TEST_CASE("shell course: COS00 (complete Cirak shell) pinched hemisphere approaches 0.094 from below",
          "[scene][shell-course]") {
  // Point loads at the limit points, displacement of the limit point (shell_solve_options_for). Measured: 0.7527,
  // 0.9607, 0.9844 at n = 8, 16, 32 — from below, the membrane locking of coarse meshes in this bending-dominated
  // problem. The n = 8 error (24.7 %) falling at order >= 2 (the n = 8 -> 16 ratio is 6.3) leaves at most 6.2 % at
  // n = 16; the reference itself is uncertain by 2 % (0.094 vs 0.0924): asserted within 6 %, from below.
  const ShellSolveOptions options = shell_solve_options_for("COS00");
  const ShellResult coarse = solve_shell_problem(pinched_hemisphere_problem(8), "COS00", options);
  const ShellResult fine = solve_shell_problem(pinched_hemisphere_problem(16), "COS00", options);
  REQUIRE((coarse.converged && fine.converged));
  CHECK(coarse.normalised < fine.normalised);
  CHECK(fine.normalised < 1.0);
  CHECK(fine.normalised == Approx(1.0).margin(0.06));
}

TEST_CASE("shell course: COS00 limit-surface options are the complete shell, other models keep the defaults",
          "[scene][shell-course]") {
  const ShellSolveOptions cos00 = shell_solve_options_for("COS00");
  CHECK(cos00.membrane == "COS00-membrane");
  CHECK(cos00.limit_surface);
  const ShellSolveOptions kl = shell_solve_options_for("KL-midedge");
  CHECK(kl.membrane == "stvk");
  CHECK_FALSE(kl.limit_surface);
  // On the regular hemisphere the two-point measure is nearly the one-point one: the mesh is symmetric under the
  // half turn about z that swaps the east and west loads, but its single diagonal direction breaks the mirror
  // planes the gauge DOFs assume, so the gauged solution carries a small rigid translation along x that u_e·x
  // includes and ½(u_e − u_w)·x does not (measured 5e-6 relative at n = 4): asserted within 1e-4.
  ShellProblem p = pinched_hemisphere_problem(4);
  const ShellResult two_point = solve_shell_problem(p, "KL-midedge");
  p.measured_partner = -1;
  const ShellResult one_point = solve_shell_problem(p, "KL-midedge");
  CHECK(two_point.value == Approx(one_point.value).epsilon(1e-4));
}

TEST_CASE("shell course: a model that cannot be built for a problem is skipped with the reason", "[scene][shell-course]") {
  // BHW94 needs a quad grid.
  const ShellResult grid = solve_shell_problem(square_plate_problem(PlateSupport::Simple, 4), "BHW94");
  CHECK_FALSE(grid.skipped.empty());
  const ShellResult unknown =
      solve_shell_problem(square_plate_problem(PlateSupport::Simple, 4), "no-such-model");
  CHECK_THAT(unknown.skipped, Catch::Contains("unknown model id"));
}

// ---- The director shells on the jittered and unstructured meshes --------------------------------------------
//
// The measured values quoted below are docs/results/shell_course.md's (KL-director-tan; -sin is the same to the
// fourth digit on the plates, whose flat rest makes tan and sin agree to first order, and within 0.5 % on the
// shells). Each test asserts, on both irregular meshes, that the error |w/w_ref − 1| falls between two sizes by at
// least the factor of the order it is measured to have, less a margin, and a bound at the finer size that follows
// from that order.

namespace {

const CourseMesh kIrregular[] = {CourseMesh::Jittered, CourseMesh::Unstructured};

// The converged normalised value of the director shell on `problem`.
double director_value(const ShellProblem& problem, const std::string& model = "KL-director-tan") {
  const ShellResult r = solve_shell_problem(problem, model);
  REQUIRE(r.skipped.empty());
  REQUIRE(r.converged);
  return r.normalised;
}

double error(double normalised) { return std::abs(normalised - 1.0); }

}  // namespace

TEST_CASE("shell course: the director shell's simply supported plate converges at second order on irregular meshes",
          "[scene][shell-course]") {
  // Positions held on the boundary, directors free. Measured at n = 8, 16, 32, 64: jittered 1.0543, 1.0148, 1.0041,
  // 1.0009; unstructured 1.0445, 1.0110, 1.0027, 1.0007 — from above, the error falling 3.6–4.1× per halving
  // (order 1.9–2.1, the director shell's O(h²) of docs/models.md), where KL-midedge stalls at 0.89–0.91 (jittered)
  // and 0.94 (unstructured). Asserted from n = 16 to 32: from above, the error falling by at least 2^1.5 (order >= 1.5),
  // and the order-2 extrapolation (measured 1.0005, 0.9999) within 0.2 % of Navier's α = 0.0040624: four times the
  // larger measured deviation; what the h² term leaves is O(h³).
  for (CourseMesh mesh : kIrregular) {
    INFO(to_string(mesh));
    const double coarse = director_value(square_plate_problem(PlateSupport::Simple, 16, mesh));
    const double fine = director_value(square_plate_problem(PlateSupport::Simple, 32, mesh));
    CHECK(fine > 1.0);
    CHECK(error(fine) < error(coarse) / std::pow(2.0, 1.5));
    CHECK(richardson(coarse, fine, 2.0) == Approx(1.0).margin(2e-3));
  }
}

TEST_CASE("shell course: the director clamp (one row, boundary directors held) converges at second order",
          "[scene][shell-course]") {
  // PlateSupport::ClampEdges: the boundary vertices held and the boundary directors at rest, so the mid-edge normal
  // on the edge is the plate's — the true clamp with one row, where the two-row hold of the position-only models
  // is first order (the KL-midedge test above). Measured at n = 8, 16, 32, 64: jittered 1.3534, 1.0977, 1.0254,
  // 1.0062; unstructured 1.2500, 1.0605, 1.0152, 1.0038 — from above, the error falling 3.6–4.1× per halving.
  // Asserted from n = 16 to 32: from above, falling by at least 2^1.5, and the order-2 extrapolation (measured
  // 1.0013, 1.0001) within 0.5 % of α = 0.001265319 (Taylor & Govindjee 2004): four times the larger deviation.
  for (CourseMesh mesh : kIrregular) {
    INFO(to_string(mesh));
    const double coarse = director_value(square_plate_problem(PlateSupport::ClampEdges, 16, mesh));
    const double fine = director_value(square_plate_problem(PlateSupport::ClampEdges, 32, mesh));
    CHECK(fine > 1.0);
    CHECK(error(fine) < error(coarse) / std::pow(2.0, 1.5));
    CHECK(richardson(coarse, fine, 2.0) == Approx(1.0).margin(5e-3));
  }
}

TEST_CASE("shell course: the director shell's Scordelis-Lo roof converges to the Kirchhoff-Love value on irregular "
          "meshes", "[scene][shell-course]") {
  // Diaphragms and the axial gauge hold positions only; directors free. Measured at n = 16, 32, 64: jittered 0.9583,
  // 0.9887, 0.9970; unstructured 0.9795, 0.9947, 0.9986 — from below, the error falling 3.7–3.9× per halving
  // (order 1.9–2.0), where KL-midedge is 0.934 and 0.938 at n = 32, 0.938 and 0.945 at n = 64. Asserted from n = 16 to 32:
  // from below, falling by at least 2^1.5, and the order-2 extrapolation (measured 0.9988, 0.9998) within 0.5 % of
  // 0.3006: four times the larger deviation.
  for (CourseMesh mesh : kIrregular) {
    INFO(to_string(mesh));
    const double coarse = director_value(scordelis_lo_problem(16, mesh));
    const double fine = director_value(scordelis_lo_problem(32, mesh));
    CHECK(fine < 1.0);
    CHECK(error(fine) < error(coarse) / std::pow(2.0, 1.5));
    CHECK(richardson(coarse, fine, 2.0) == Approx(1.0).margin(5e-3));
  }
}

TEST_CASE("shell course: the director shell's pinched cylinder converges from above on irregular meshes",
          "[scene][shell-course][slow]") {
  // Diaphragms hold positions only, directors free; point loads at vertices exactly at the load points. Measured at
  // n = 16, 32, 64, 128: jittered 1.2673, 1.1212, 1.0421, 1.0148; unstructured 1.2242, 1.0872, 1.0311, 1.0102 —
  // from above (minimising over the directors can only lower KL-midedge's energy at given positions, so the shell
  // is more flexible still than KL-midedge, 1.0586 at n = 32 on the regular mesh), the error falling 2.2–2.6× from
  // 16 to 32 and 2.8–2.9× from 32 to 64: the order rises while the bending boundary layer of width √(Rt) = 30 is
  // resolved; the differences through n = 32, 64, 128 fall at order 1.54 and 1.42 towards 1.0004 and 0.9978
  // (docs/results/shell_course.md). KL-midedge on these meshes passes 1 and keeps falling (0.975, 0.984 at n = 64).
  // Asserted from n = 16 to 32: from above, the error falling by at least 2 (order >= 1, the smaller measured
  // order 1.14 less its margin), so below half the n = 16 error of 27 %: the n = 32 value within 15 %.
  for (CourseMesh mesh : kIrregular) {
    INFO(to_string(mesh));
    const double coarse = director_value(pinched_cylinder_problem(16, mesh));
    const double fine = director_value(pinched_cylinder_problem(32, mesh));
    CHECK(fine > 1.0);
    CHECK(error(fine) < error(coarse) / 2.0);
    CHECK(error(fine) < 0.15);
  }
}

TEST_CASE("shell course: the director shells' pinched hemisphere converges within the reference's spread",
          "[scene][shell-course]") {
  // Free equator and hole, gauge DOFs only. Measured (tan) at n = 8, 16, 32, 64: jittered 1.0509, 1.0070, 0.9940,
  // 0.9940; unstructured 1.0348, 1.0050, 0.9946, 0.9945 — a limit of 0.9945 × 0.094 = 0.0935, between 0.094 (the
  // closed hemisphere, MacNeal & Harder) and the 0.093–0.0924 others give for the 18° hole. Towards it the error
  // falls 4.6× and 3.8× from n = 8 to 16, towards 0.094 7.3× and 7.0× (the values cross the limit's 0.55 % gap).
  // KL-midedge is 0.94 (jittered) and 0.87 (unstructured) at n = 16 and does not approach it. Asserted for tan and
  // sin (sin 1.0631 → 1.0098 jittered, 1.0436 → 1.0071 unstructured) from n = 8 to 16: the error against 0.094
  // falling by at least 2^1.5 (the slower order-2 fall towards the limit, less its margin), and at n = 16 within the
  // reference's 2 % spread.
  for (CourseMesh mesh : kIrregular)
    for (const char* model : {"KL-director-tan", "KL-director-sin"}) {
      INFO(to_string(mesh) << ", " << model);
      const double coarse = director_value(pinched_hemisphere_problem(8, mesh), model);
      const double fine = director_value(pinched_hemisphere_problem(16, mesh), model);
      CHECK(error(fine) < error(coarse) / std::pow(2.0, 1.5));
      CHECK(error(fine) < 0.02);
    }
}

TEST_CASE("shell course: supports by model — the director clamp, and its refusal by the position-only models",
          "[scene][shell-course]") {
  CHECK(plate_clamp_for("KL-director-tan") == PlateSupport::ClampEdges);
  CHECK(plate_clamp_for("KL-director-sin") == PlateSupport::ClampEdges);
  CHECK(plate_clamp_for("KL-midedge") == PlateSupport::ClampTwoRows);
  CHECK(plate_clamp_for("COS00") == PlateSupport::ClampTwoRows);
  CHECK_THROWS_AS(plate_clamp_for("no-such-model"), ParameterError);
  for (CourseMesh mesh : {CourseMesh::Regular, CourseMesh::Jittered, CourseMesh::Unstructured}) {
    INFO(to_string(mesh));
    const ShellProblem clamped = square_plate_problem(PlateSupport::ClampEdges, 4, mesh);
    const ShellProblem simple = square_plate_problem(PlateSupport::Simple, 4, mesh);
    const MeshTopology topology = build_topology(clamped.mesh.F, clamped.mesh.num_vertices());
    // Every boundary edge is clamped, and the same mesh and held positions as the simple support.
    CHECK(clamped.clamped_edges == topology.boundary_edges);
    CHECK(clamped.fixed_dofs == simple.fixed_dofs);
    CHECK(simple.clamped_edges.empty());
    // The free unknowns: the positions of the interior vertices and the directors of every edge, less the
    // clamped ones — a director clamp holds one director per boundary edge and nothing else.
    const int interior_vertices = clamped.mesh.num_vertices() - static_cast<int>(topology.boundary_edges.size());
    const int edges = static_cast<int>(topology.edges.size());
    const ShellResult on_clamp = solve_shell_problem(clamped, "KL-director-tan");
    const ShellResult on_simple = solve_shell_problem(simple, "KL-director-tan");
    CHECK(on_clamp.num_free_dofs == 3 * interior_vertices + edges - static_cast<int>(topology.boundary_edges.size()));
    CHECK(on_simple.num_free_dofs == 3 * interior_vertices + edges);
    CHECK(on_clamp.value < on_simple.value);  // the clamp is stiffer
    // A model that holds only positions on a boundary edge is refused by name, not solved as a simple support.
    for (const char* model : {"KL-midedge", "GH+03", "COS00"}) {
      const ShellResult refused = solve_shell_problem(clamped, model, shell_solve_options_for(model));
      CHECK_THAT(refused.skipped, Catch::Contains(model) && Catch::Contains("tangent plane"));
    }
  }
}

TEST_CASE("shell course: the unstructured meshes put loaded, measured and held vertices on their points and lines",
          "[scene][shell-course]") {
  // Plate: the centre is a vertex (a fixed point of the Delaunay mesh); the held vertices are on the outline.
  const ShellProblem plate = square_plate_problem(PlateSupport::Simple, 8, CourseMesh::Unstructured);
  CHECK(plate.pattern == "unstructured");
  CHECK(plate.mesh.V.row(plate.measured_vertex) == Eigen::RowVector3d(0.5, 0.5, 0.0));
  for (std::size_t k = 0; k < plate.fixed_dofs.size(); ++k) {
    const Eigen::RowVector3d x = plate.mesh.V.row(plate.fixed_dofs[k] / 3);
    CHECK(std::min({x[0], 1.0 - x[0], x[1], 1.0 - x[1]}) == Approx(0.0).margin(1e-15));
  }
  CHECK_NOTHROW(validate_mesh(plate.mesh));
  // Scordelis–Lo: the measured vertex at the free edge's midpoint (an even number of boundary segments), the
  // diaphragm vertices on the ends, and one axial gauge DOF.
  const ShellProblem roof = scordelis_lo_problem(8, CourseMesh::Unstructured);
  const double angle = 40.0 * std::numbers::pi / 180.0;
  const Eigen::RowVector3d midpoint(25.0 * std::sin(angle), 0.0, 25.0 * std::cos(angle));
  CHECK((roof.mesh.V.row(roof.measured_vertex) - midpoint).norm() < 1e-13);
  int axial = 0;
  for (int d : roof.fixed_dofs) {
    if (d % 3 == 1) ++axial;
    else CHECK(std::abs(roof.mesh.V(d / 3, 1)) == Approx(25.0).epsilon(1e-15));  // u_x, u_z on y = ±L/2
  }
  CHECK(axial == 1);
  // Pinched cylinder: the loaded vertices exactly at the load points, the diaphragms on the rims.
  const ShellProblem cylinder = pinched_cylinder_problem(8, CourseMesh::Unstructured);
  CHECK(cylinder.mesh.V.row(cylinder.measured_vertex) == Eigen::RowVector3d(300.0, 0.0, 300.0));
  CHECK(cylinder.mesh.V.row(cylinder.measured_partner) == Eigen::RowVector3d(-300.0, 0.0, 300.0));
  CHECK(cylinder.load[3 * cylinder.measured_vertex] == -1.0);
  CHECK(cylinder.load[3 * cylinder.measured_partner] == 1.0);
  for (int d : cylinder.fixed_dofs)
    if (d != 3 * cylinder.measured_vertex + 2)  // u_z at the load point is the axial gauge
      CHECK((cylinder.mesh.V(d / 3, 2) == 0.0 || cylinder.mesh.V(d / 3, 2) == 600.0));
  CHECK_NOTHROW(validate_mesh(cylinder.mesh));
  // Pinched hemisphere: the four loads on the axes, the rim gauge vertices at azimuth 0° and 90°.
  const ShellProblem band = pinched_hemisphere_problem(8, CourseMesh::Unstructured);
  CHECK(band.mesh.V.row(band.measured_vertex) == Eigen::RowVector3d(10.0, 0.0, 0.0));
  CHECK(band.mesh.V.row(band.measured_partner) == Eigen::RowVector3d(-10.0, 0.0, 0.0));
  const double hole = 18.0 * std::numbers::pi / 180.0;
  const Eigen::RowVector3d rim_east = band.mesh.V.row(band.fixed_dofs[2] / 3);
  const Eigen::RowVector3d rim_north = band.mesh.V.row(band.fixed_dofs[4] / 3);
  CHECK((rim_east - Eigen::RowVector3d(10.0 * std::sin(hole), 0.0, 10.0 * std::cos(hole))).norm() < 1e-13);
  CHECK((rim_north - Eigen::RowVector3d(0.0, 10.0 * std::sin(hole), 10.0 * std::cos(hole))).norm() < 1e-13);
  CHECK_THROWS_AS(pinched_hemisphere_problem(3, CourseMesh::Unstructured), ParameterError);
  CHECK(course_mesh_from_string("unstructured") == CourseMesh::Unstructured);
  CHECK_THROWS_AS(course_mesh_from_string("criss-cross"), ParameterError);
}

TEST_CASE("Sze cantilever: KL-midedge reproduces the tabulated load path", "[scene][sze]") {
  // Sze, Liu & Lo (FEAD 40, 2004), ABAQUS S4R, tabulated at P/P_max = 0.05, 0.1, ..., 1 (sze_cantilever_reference;
  // at P_max = 4: tip −u = 3.286, w = 6.698). The two-row clamp makes the error first order (measured: w = 7.038,
  // 6.870 at nx = 16, 32, errors halving); the order-1 extrapolation from nx = 8, 16 keeps the O(h²) rest. It is
  // asserted at every one of the 20 load steps (they fall on the tabulated rows) within 2 % of the P_max value;
  // measured: at most 0.39 % (−u) and 0.16 % (w) along the path, 0.4 % and 0.2 % at P_max.
  const std::vector<TipPoint> coarse = sze_cantilever_path("KL-midedge", 8);
  const std::vector<TipPoint> fine = sze_cantilever_path("KL-midedge", 16);
  REQUIRE(coarse.size() == 21);
  REQUIRE(fine.size() == 21);
  CHECK(fine.back().load == Approx(4.0));
  for (std::size_t k = 1; k < fine.size(); ++k) {
    REQUIRE((coarse[k].converged && fine[k].converged));
    const SzeReferencePoint ref = interpolate_reference(sze_cantilever_reference(), fine[k].load / 4.0);
    INFO("P = " << fine[k].load);
    CHECK(2.0 * fine[k].minus_u - coarse[k].minus_u == Approx(ref.first).margin(0.02 * 3.286));
    CHECK(2.0 * fine[k].w - coarse[k].w == Approx(ref.second).margin(0.02 * 6.698));
  }
}

TEST_CASE("Sze reference tables: interpolation between rows, range checked", "[scene][sze]") {
  // Midway between the tabulated rows P/P_max = 0.5 (1.604, 4.933) and 0.55 (1.807, 5.202): their mean.
  const SzeReferencePoint mid = interpolate_reference(sze_cantilever_reference(), 0.525);
  CHECK(mid.first == Approx(0.5 * (1.604 + 1.807)).epsilon(1e-12));
  CHECK(mid.second == Approx(0.5 * (4.933 + 5.202)).epsilon(1e-12));
  CHECK(interpolate_reference(sze_slit_annulus_reference(), 1.0).second == Approx(17.528).epsilon(1e-12));
  CHECK_THROWS_AS(interpolate_reference(sze_slit_annulus_reference(), 1.5), ParameterError);
  CHECK_THROWS_AS(interpolate_reference(sze_slit_annulus_reference(), -0.1), ParameterError);
}

TEST_CASE("Sze slit annular plate: KL-midedge along the tabulated load path", "[scene][sze]") {
  // Sze, Liu & Lo (FEAD 40, 2004), ABAQUS S4R, tabulated at 23 load fractions (sze_slit_annulus_reference; at
  // P_max = 0.8: W_A = 13.891, W_B = 17.528). The coarsest mesh the study runs (4 × 32 cells) is measured 4.7 % and
  // 3.6 % low at P_max, the largest deviation along the path (docs/results/README.md); the two-row clamp and the
  // mesh both stiffen it. Asserted within 6 % of the P_max value at each of the 10 load steps (one mesh, 10 steps
  // to keep the test quick; the study uses 40), and below the reference (stiff) from the first step on.
  const std::vector<SlitPlatePoint> path = sze_slit_annulus_path("KL-midedge", 4, 32, 10);
  REQUIRE(path.size() == 11);
  CHECK(path.back().load == Approx(0.8));
  for (std::size_t k = 1; k < path.size(); ++k) {
    REQUIRE(path[k].converged);
    const SzeReferencePoint ref = interpolate_reference(sze_slit_annulus_reference(), path[k].load / 0.8);
    INFO("P = " << path[k].load);
    CHECK(path[k].w_a == Approx(ref.first).margin(0.06 * 13.891));
    CHECK(path[k].w_b == Approx(ref.second).margin(0.06 * 17.528));
    CHECK(path[k].w_a < ref.first);
    CHECK(path[k].w_b < ref.second);
  }
}
