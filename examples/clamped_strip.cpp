// A strip clamped at both ends whose right clamp is bent (turned about −y and placed on the circle of curvature
// bend/ℓ tangent to the left clamp: pure bending of an inextensible strip) or twisted about the strip's axis and
// lifted (stretching-dominated) — a problem every
// term of which is a sum of squares (stvk with ν >= 0, GH+03), so that Ceres' Levenberg–Marquardt on residuals
// (ceres-lm) can take it — solved by each back end named on the command line from the same start, with a summary
// table: status, iterations, evaluations, wall time, final |g| and the distance to the first back end's result.
//
//   examples/clamped_strip [--nx 64] [--ny 16] [--bend 0.8 | --twist 0.6 --lift 0.02] [--tolerance 1e-8]
//                          [--function-tolerance 1e-14] [--log]
//                          [backend ...]            (default back ends: newton ceres-lm; --help: the options)
//
// Geometry: 0.2 m × 0.05 m, nx × ny cells (regular), E = 1 MPa, ν = 0.3, h = 1 mm. Clamps: the first two node
// columns at rest; the last two turned by `bend` rad about −y (ℓ = free length between the inner clamp columns),
// or by `twist` rad about the x axis through the end's centre and lifted by `lift` m (solvers/clamp_motion.hpp).
// Default: --bend 0.8. The start is the rest state with the right clamp moved.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/registry.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/topology.hpp>
#include <bendlab/solvers/clamp_motion.hpp>
#include <bendlab/solvers/static_solver.hpp>

using namespace bendlab;

int main(int argc, char** argv) {
  int nx = 64, ny = 16;
  double bend = 0.0, twist = 0.0, lift = 0.0, tolerance = 1e-8, function_tolerance = 1e-14;
  bool log = false;
  std::vector<std::string> backends{"newton", "ceres-lm"};
  CLI::App app{"A strip clamped at both ends, its right clamp bent (pure bending) or twisted and lifted "
               "(stretching), solved by each back end from the same start; prints a comparison table"};
  app.add_option("--nx", nx, "cells along the 0.2 m strip")->check(CLI::Range(1, 4096))->capture_default_str();
  app.add_option("--ny", ny, "cells across the 0.05 m strip")->check(CLI::Range(1, 4096))->capture_default_str();
  auto* bend_option = app.add_option("--bend", bend, "turn of the right clamp about -y, rad (default 0.8 without "
                                                     "--twist and --lift)");
  auto* twist_option = app.add_option("--twist", twist, "turn of the right clamp about the strip's axis, rad");
  auto* lift_option = app.add_option("--lift", lift, "lift of the right clamp, m");
  bend_option->excludes(twist_option)->excludes(lift_option);
  app.add_option("--tolerance", tolerance, "relative gradient-norm tolerance")->capture_default_str();
  app.add_option("--function-tolerance", function_tolerance, "relative energy-change tolerance (0: off)")
      ->capture_default_str();
  app.add_flag("--log", log, "print every back end's per-iteration log");
  app.add_option("backends", backends, "back ends to run, the first the reference of |x - x1|")
      ->check(CLI::Validator(
          [](std::string& name) {  // solver_backend_from_string knows the names, and lists them when one is wrong
            try {
              solver_backend_from_string(name);
              return std::string();
            } catch (const ParameterError& e) {
              return std::string(e.what());
            }
          },
          "BACKEND"))
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // 2: bad input, as the bendlab tool
  }
  if (bend == 0.0 && twist == 0.0 && lift == 0.0) bend = 0.8;
  try {
    const double width = 0.2, height = 0.05;
    const TriangleMesh mesh = make_rectangle(width, height, nx, ny);
    const MeshTopology topology = build_topology(mesh.F, mesh.num_vertices());
    Material m;
    m.youngs_modulus = 1e6;
    m.thickness = 1e-3;
    const ModelContext context{mesh, topology, m};
    Objective objective(mesh.num_vertices());
    objective.add_term(find_model("stvk").make(context));
    objective.add_term(find_model("GH+03").make(context));
    std::vector<int> clamped, right;
    for (int j = 0; j <= ny; ++j) {
      clamped.insert(clamped.end(), {j * (nx + 1), j * (nx + 1) + 1});
      right.insert(right.end(), {j * (nx + 1) + nx - 1, j * (nx + 1) + nx});
    }
    for (int v : right) clamped.push_back(v);
    const Eigen::VectorXd rest = as_dof_vector(mesh.V);
    Eigen::VectorXd start = rest;
    ClampMotion motion;
    if (bend != 0.0) {
      const double a = width / nx, r = (width - 2.0 * a) / bend;
      const Eigen::Vector3d pivot(width - a, 0.0, 0.0);
      const Eigen::Vector3d end(a + r * std::sin(bend), 0.0, r * (1.0 - std::cos(bend)));
      motion = linear_clamp_motion(-Eigen::Vector3d::UnitY(), bend, pivot, end - pivot);
    } else {
      motion = linear_clamp_motion(Eigen::Vector3d::UnitX(), twist, Eigen::Vector3d(width, height / 2, 0.0),
                                   Eigen::Vector3d(0.0, 0.0, lift));
    }
    apply_clamp_motion(motion, right, clamp_rest_positions(right, rest), 1.0, start);
    const DofMap dofs(3 * mesh.num_vertices(), vertex_dofs(clamped));
    const ObjectiveFunction f(objective);
    std::printf("strip %d x %d cells, %d free DOFs, bend %.3f rad, twist %.3f rad, lift %.3f m, gradient "
                "tolerance %.1e\n", nx, ny, dofs.num_free(), bend, twist, lift, tolerance);
    std::printf("%-10s %-16s %6s %8s %8s %8s %9s %9s %11s %20s %11s\n", "backend", "status", "iter", "E-evals",
                "g-evals", "H-evals", "time [s]", "lin [s]", "|g| [J/m]", "E [J]", "|x-x1| [m]");
    Eigen::VectorXd first;
    for (const std::string& name : backends) {
      SolverOptions o;
      o.backend = solver_backend_from_string(name);
      o.gradient_tolerance = tolerance;
      o.function_tolerance = function_tolerance;
      o.max_iterations = 20000;
      if (log) o.log = &std::cout;
      Eigen::VectorXd x = start;
      const SolverSummary s = solve_static(f, dofs, x, o);
      if (first.size() == 0) first = x;
      std::printf("%-10s %-16s %6d %8d %8d %8d %9.3f %9.3f %11.3e %20.13e %11.3e\n", name.c_str(),
                  to_string(s.status).c_str(), s.iterations, s.function_evaluations, s.gradient_evaluations,
                  s.hessian_evaluations, s.seconds, s.linear_solver_seconds, s.final_gradient_norm, s.final_energy,
                  (x - first).norm());
    }
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
