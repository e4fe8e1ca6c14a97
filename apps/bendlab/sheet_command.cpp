// `bendlab sheet`: a square sheet pinned at the two corners of one edge, stvk + a bending model + gravity —
// a static drape by any solver back end, or a dynamic release from horizontal writing frames.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/core/objective.hpp>
#include <bendlab/energies/registry.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/obj_io.hpp>
#include <bendlab/mesh/topology.hpp>
#include <bendlab/mesh/vtk_writer.hpp>
#include <bendlab/scene/scene_runner.hpp>
#include <bendlab/solvers/frame_writer.hpp>
#include <bendlab/solvers/stability.hpp>
#include <bendlab/solvers/static_solver.hpp>
#include <bendlab/solvers/time_integrator.hpp>

#include <bendlab/scene/output_directory.hpp>

#include "commands.hpp"

namespace bendlab::app {

namespace {
struct SheetOptions {
  double size = 0.5;
  int n = 20;
  std::string pattern = "regular";
  std::string bending = "GH+03";
  std::string backend = "newton";
  std::string psd = "hybrid";
  std::string linear_solver = "cholmod-supernodal";
  int max_iterations = 500;
  double gradient_tolerance = 1e-8;
  double max_step = 0.0;
  bool dynamic = false;
  double dt = 0.01;
  int frames = 50;
  int steps_per_frame = 1;
  std::string integrator = "backward-euler";
  double rayleigh_alpha = 0.0;
  double rayleigh_beta = 0.0;
  bool stability = true;
  bool benchmark_linear_solvers = false;
  std::string out = "out/sheet";
  MaterialOptions material;
};

// The measurement behind the default linear solver (docs/solvers.md): the Hessian Newton factorizes — element-
// projected, plus Newton's smallest shift 1e-8·mean|diag| (the flat sheet's rotation about the pin axis is a zero
// mode) — at a state rippled by ±h/10 out of plane (h the cell size) so that the hinges are not all flat.
int benchmark_linear_solvers(const EnergyFunction& energy, const DofMap& dofs, Eigen::VectorXd x, double cell) {
  std::srand(1);
  for (int v = 0; v < x.size() / 3; ++v) x[3 * v + 2] += 0.1 * cell * (2.0 * std::rand() / RAND_MAX - 1.0);
  Eigen::VectorXd g;
  Eigen::SparseMatrix<double> h, hf;
  energy.hessian(x, g, h, HessianOptions{true});
  dofs.restrict_matrix(h, hf);
  const double shift = 1e-8 * hf.diagonal().cwiseAbs().mean();
  for (int i = 0; i < hf.rows(); ++i) hf.coeffRef(i, i) += shift;
  const Eigen::VectorXd b = -dofs.restrict(g);
  std::printf("free DOFs %d, nonzeros %ld\n%-20s %12s %14s %10s %8s %12s\n", static_cast<int>(hf.rows()),
              static_cast<long>(hf.nonZeros()), "solver", "first [s]", "refactor [s]", "solve [s]", "CG-it",
              "residual");
  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  for (LinearSolverType type : {LinearSolverType::CholmodSimplicialLLT, LinearSolverType::CholmodSupernodalLLT,
                                LinearSolverType::SimplicialLDLT, LinearSolverType::ConjugateGradient}) {
    LinearSolver solver(LinearSolverOptions{type});
    auto t0 = Clock::now();
    const bool ok1 = solver.factorize(hf);
    const double first = since(t0);
    double refactor = 1e300;
    for (int k = 0; k < 3; ++k) {  // best of three numeric factorizations with the analysis reused
      t0 = Clock::now();
      solver.factorize(hf);
      refactor = std::min(refactor, since(t0));
    }
    Eigen::VectorXd p;
    t0 = Clock::now();
    const bool ok2 = ok1 && solver.solve(b, p);
    const double solve = since(t0);
    std::printf("%-20s %12.4f %14.4f %10.4f %8d %12.2e%s\n", to_string(type).c_str(), first, refactor, solve,
                solver.last_iterations(), ok2 ? (hf * p - b).norm() / b.norm() : -1.0, ok2 ? "" : "  FAILED");
  }
  return 0;
}
}  // namespace

Command add_sheet_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "sheet", "a square sheet pinned at the two corners of its y = 0 edge under gravity (stvk + bending + "
               "gravity): static drape by any back end, or --dynamic release from horizontal writing frames");
  auto o = std::make_shared<SheetOptions>();
  command->add_option("--size", o->size, "side length in m")->capture_default_str();
  command->add_option("--n", o->n, "cells per side")->capture_default_str();
  command->add_option("--pattern", o->pattern, "triangulation: regular, alternating, criss-cross, jittered")
      ->capture_default_str();
  command->add_option("--bending", o->bending, "bending model id")->capture_default_str();
  command->add_option("--backend", o->backend,
                      "newton, nlopt-lbfgs, nlopt-tnewton, nlopt-mma, ceres-lbfgs, ceres-bfgs, ceres-ncg")
      ->capture_default_str();
  command->add_option("--psd", o->psd,
                      "Newton PSD handling: hybrid (exact Hessian when positive definite, else project), project "
                      "or shift")
      ->capture_default_str();
  command->add_option("--linear-solver", o->linear_solver, "cholmod-simplicial, cholmod-supernodal, eigen-ldlt, cg")
      ->capture_default_str();
  command->add_option("--max-iterations", o->max_iterations, "iteration limit")->capture_default_str();
  command->add_option("--gradient-tolerance", o->gradient_tolerance, "relative gradient-norm tolerance")
      ->capture_default_str();
  command->add_option("--max-step", o->max_step, "Newton: largest coordinate change per step in m (0 = off)")
      ->capture_default_str();
  command->add_flag("--dynamic", o->dynamic, "time integration from the flat state instead of a static solve");
  command->add_option("--dt", o->dt, "time step in s")->capture_default_str();
  command->add_option("--frames", o->frames, "frames to write (dynamic)")->capture_default_str();
  command->add_option("--steps-per-frame", o->steps_per_frame, "time steps per frame")->capture_default_str();
  command->add_option("--integrator", o->integrator, "backward-euler, bdf2, symplectic-euler")->capture_default_str();
  command->add_option("--rayleigh-alpha", o->rayleigh_alpha, "mass-proportional damping in 1/s")->capture_default_str();
  command->add_option("--rayleigh-beta", o->rayleigh_beta, "stiffness-proportional damping in s")->capture_default_str();
  command->add_option("--stability", o->stability, "static: report the smallest Hessian eigenvalues")
      ->capture_default_str();
  command->add_option("--out", o->out, "output directory")->capture_default_str();
  command->add_flag("--benchmark-linear-solvers", o->benchmark_linear_solvers,
                    "time every linear solver on the sheet's free-DOF Hessian (element-projected, at a randomly "
                    "rippled state) and exit");
  o->material.add_to(*command);
  return {command, [o] {
            if (!(o->size > 0.0)) throw ParameterError(detail::concat("sheet: --size ", o->size, " must be > 0"));
            if (o->n < 1 || o->n > 1000) throw ParameterError(detail::concat("sheet: --n ", o->n, " outside [1, 1000]"));
            if (o->frames < 0) throw ParameterError(detail::concat("sheet: --frames ", o->frames, " must be >= 0"));
            if (o->steps_per_frame < 1)
              throw ParameterError(detail::concat("sheet: --steps-per-frame ", o->steps_per_frame, " must be >= 1"));
            const Material material = o->material.resolve();
            const TriangleMesh rest =
                make_rectangle(o->size, o->size, o->n, o->n, pattern_from_string(o->pattern));
            const MeshTopology topology = build_topology(rest.F, rest.num_vertices());
            const ModelContext context{rest, topology, material};
            Objective objective(rest.num_vertices());
            for (const std::string& id : {std::string("stvk"), o->bending, std::string("gravity")})
              objective.add_term(find_model(id).make(context));
            const ObjectiveFunction energy(objective);
            // Pins: the corners (0, 0) and (size, 0), vertices 0 and n (make_rectangle's node numbering).
            const DofMap dofs(3 * rest.num_vertices(), vertex_dofs({0, o->n}));

            SolverOptions so;
            so.backend = solver_backend_from_string(o->backend);
            so.psd = psd_strategy_from_string(o->psd);
            so.linear_solver.type = linear_solver_from_string(o->linear_solver);
            so.max_iterations = o->max_iterations;
            so.gradient_tolerance = o->gradient_tolerance;
            so.max_step = o->max_step;
            if (o->benchmark_linear_solvers) return benchmark_linear_solvers(energy, dofs, as_dof_vector(rest.V), o->size / o->n);
            create_output_directory(o->out);
            const std::string dir = o->out + "/";
            write_obj(dir + "rest.obj", rest);
            nlohmann::json result{{"size_m", o->size},       {"n", o->n},
                                  {"pattern", o->pattern},   {"bending", o->bending},
                                  {"vertices", rest.num_vertices()}, {"free_dofs", dofs.num_free()},
                                  {"pins", {0, o->n}}};

            if (!o->dynamic) {
              so.log = &std::cout;
              Eigen::VectorXd x = as_dof_vector(rest.V);
              std::printf("static drape: %d vertices, %d free DOFs, back end %s\n", rest.num_vertices(),
                          dofs.num_free(), o->backend.c_str());
              const SolverSummary s = solve_static(energy, dofs, x, so);
              std::cout << s.report();
              const TriangleMesh drape{as_positions(x), rest.F};
              write_obj(dir + "drape.obj", drape);
              Eigen::VectorXd g;
              energy.gradient(x, g);
              for (int d : dofs.fixed_dofs()) g[d] = 0.0;  // reactions are not residual forces
              VtkFields fields;
              fields.vertex_vectors.emplace_back("residual_force_N", -as_positions(g));
              write_vtk(dir + "drape.vtk", drape, fields);
              result["summary"] = to_json(s);
              std::vector<nlohmann::json> log;
              for (const IterationRecord& r : s.records)
                log.push_back({{"iteration", r.iteration}, {"energy_J", r.energy}, {"gradient_norm", r.gradient_norm},
                               {"step_length", r.step_length}, {"linear_solve_s", r.linear_solve_seconds},
                               {"psd", r.psd_fix}});
              result["log"] = log;
              const std::vector<double> terms = objective.term_values(x);
              result["term_energies_J"] = {{"stvk", terms[0]}, {o->bending, terms[1]}, {"gravity", terms[2]}};
              result["lowest_z_m"] = drape.V.col(2).minCoeff();
              if (o->stability && s.usable) {
                const StabilityReport st = check_stability(energy, dofs, x);
                std::printf("stability (%s): %s\n", st.method.c_str(), st.message.c_str());
                result["stability"] = {{"method", st.method}, {"eigenvalues", st.eigenvalues},
                                       {"saddle", st.saddle}, {"message", st.message}};
              }
              write_text_file(dir + "result.json", result.dump(2) + "\n");
              std::printf("wrote %srest.obj, %sdrape.obj, %sdrape.vtk, %sresult.json\n", dir.c_str(), dir.c_str(),
                          dir.c_str(), dir.c_str());
              return s.converged() ? kExitSuccess : kExitFailed;  // an unconverged drape is not an answer
            }

            TimeIntegratorOptions to;
            to.scheme = integrator_scheme_from_string(o->integrator);
            to.time_step = o->dt;
            to.rayleigh_mass = o->rayleigh_alpha;
            to.rayleigh_stiffness = o->rayleigh_beta;
            to.newton = so;
            TimeIntegrator integrator(energy, dofs, lumped_masses(rest, material.areal_density),
                                      as_dof_vector(rest.V), Eigen::VectorXd::Zero(3 * rest.num_vertices()), to);
            const FrameWriter writer(dir + "frames", rest.F, true, true);
            writer.write(0, integrator.positions(), integrator.velocities());
            std::printf("dynamic release: %d vertices, %s, dt = %g s, %d frames x %d steps\n"
                        "  step    time [s]    potential [J]     kinetic [J]   newton-it       |g|   status\n",
                        rest.num_vertices(), o->integrator.c_str(), o->dt, o->frames, o->steps_per_frame);
            std::vector<nlohmann::json> steps;
            bool ok = true;
            for (int frame = 1; frame <= o->frames && ok; ++frame) {
              for (int k = 0; k < o->steps_per_frame; ++k) {
                const SolverSummary s = integrator.step();
                const double ep = integrator.potential_energy(), ek = integrator.kinetic_energy();
                std::printf("%6d  %10.4f  %+.8e  %.8e  %10d  %.2e  %s\n", integrator.num_steps(), integrator.time(),
                            ep, ek, s.iterations, s.final_gradient_norm, to_string(s.status).c_str());
                steps.push_back({{"step", integrator.num_steps()}, {"time_s", integrator.time()},
                                 {"potential_J", ep}, {"kinetic_J", ek}, {"iterations", s.iterations},
                                 {"status", to_string(s.status)}});
                if (!s.usable) {
                  ok = false;
                  break;
                }
              }
              writer.write(frame, integrator.positions(), integrator.velocities());
            }
            result["dynamic"] = {{"integrator", o->integrator}, {"dt_s", o->dt}, {"frames", o->frames},
                                 {"steps", steps}};
            write_text_file(dir + "result.json", result.dump(2) + "\n");
            std::printf("wrote %sframes/frame_0000.{obj,vtk} ... frame_%04d, %sresult.json\n", dir.c_str(),
                        o->frames, dir.c_str());
            return ok ? 0 : 1;
          }};
}

}  // namespace bendlab::app
