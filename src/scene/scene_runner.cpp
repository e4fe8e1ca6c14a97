#include <bendlab/scene/scene_runner.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <ostream>

#include <Eigen/SparseCore>

#include <bendlab/common/error.hpp>
#include <bendlab/common/richardson.hpp>
#include <bendlab/mesh/curvature.hpp>
#include <bendlab/mesh/face_areas.hpp>
#include <bendlab/mesh/obj_io.hpp>
#include <bendlab/mesh/vtk_writer.hpp>
#include <bendlab/energies/external/obstacle.hpp>
#include <bendlab/energies/registry.hpp>
#include <bendlab/energies/shell/loop_patch.hpp>
#include <bendlab/scene/drape_metrics.hpp>
#include <bendlab/scene/output_directory.hpp>
#include <bendlab/scene/scene_builder.hpp>
#include <bendlab/solvers/clamp_motion.hpp>
#include <bendlab/solvers/continuation.hpp>
#include <bendlab/solvers/frame_writer.hpp>
#include <bendlab/solvers/stability.hpp>
#include <bendlab/solvers/static_solver.hpp>

namespace bendlab {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Thrown from the solver's per-iteration callback when a stop was requested; Newton has then already written
// its last accepted iterate into x.
struct Interrupted {};

std::string format(const char* fmt, double a, double b = 0, double c = 0, double d = 0, double e = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, c, d, e);
  return buf;
}


// What each term is and costs: elements, and the wall time of one value, gradient and Hessian evaluation of the
// term alone at x (the Hessian into the objective's pattern).
nlohmann::json term_costs(const Objective& objective, const Eigen::VectorXd& x) {
  Eigen::VectorXd g;
  Eigen::SparseMatrix<double> h;
  objective.hessian(x, g, h, HessianOptions{});  // binds every term to the pattern
  nlohmann::json out = nlohmann::json::array();
  for (const auto& term : objective.terms()) {
    g.setZero();
    auto t = Clock::now();
    const double e = term->value(x);
    const double value_s = seconds_since(t);
    t = Clock::now();
    term->add_gradient(x, g);
    const double gradient_s = seconds_since(t);
    std::fill(h.valuePtr(), h.valuePtr() + h.nonZeros(), 0.0);
    t = Clock::now();
    term->add_hessian(x, g, h, HessianOptions{true});
    const double hessian_s = seconds_since(t);
    const int n = term->elements().num_elements;
    out.push_back({{"term", term->name()},
                   {"elements", n},
                   {"stencil_vertices", term->elements().stencil_size},
                   {"energy_J", e},
                   {"value_s", value_s},
                   {"gradient_s", gradient_s},
                   {"projected_hessian_s", hessian_s},
                   {"projected_hessian_us_per_element", n ? 1e6 * hessian_s / n : 0.0}});
  }
  return out;
}

// Per-vertex energy density of one term, J/m²: each element's energy shared equally by its stencil's vertices
// (not its scalar unknowns), over the vertex's barycentric rest area.
Eigen::VectorXd energy_density(const TermBase& term, const Eigen::VectorXd& x, const Eigen::VectorXd& vertex_area) {
  const Eigen::VectorXd values = term.element_values(x);
  const ElementList list = term.elements();
  const int num_vertices = static_cast<int>(vertex_area.size());
  Eigen::VectorXd density = Eigen::VectorXd::Zero(num_vertices);
  for (int e = 0; e < list.num_elements; ++e) {
    const int* node = list.element(e);
    const int vertices = static_cast<int>(std::count_if(node, node + list.stencil_size,
                                                         [&](int n) { return n < num_vertices; }));
    for (int i = 0; i < list.stencil_size; ++i)
      if (node[i] < num_vertices) density[node[i]] += values[e] / vertices;
  }
  for (int v = 0; v < density.size(); ++v) density[v] = vertex_area[v] > 0.0 ? density[v] / vertex_area[v] : 0.0;
  return density;
}

// The surface the vertex positions describe: the positions themselves, or — when the scene's unknowns are a
// subdivision control net (a model with ModelInfo::control_net) — the net's limit surface, each vertex at its
// Loop limit position (loop_vertex_limit_position). The limit weights depend on the connectivity only, so they
// are found once per run, as one sparse matrix.
class OutputSurface {
 public:
  OutputSurface(const Scene& scene, const BuiltScene& b) {
    if (std::ranges::none_of(scene.energies, [](const EnergySpec& e) { return find_model(e.model).control_net; }))
      return;
    std::vector<Eigen::Triplet<double>> weights;
    for (int v = 0; v < b.rest.num_vertices(); ++v) {
      const LimitPositionWeights w = loop_vertex_limit_position(b.rest, b.topology, v);
      for (std::size_t k = 0; k < w.vertices.size(); ++k) weights.emplace_back(v, w.vertices[k], w.weights[k]);
    }
    limit_.emplace(b.rest.num_vertices(), b.rest.num_vertices());
    limit_->setFromTriplets(weights.begin(), weights.end());
  }
  bool is_control_net() const { return limit_.has_value(); }
  Positions operator()(const Positions& net) const { return limit_ ? Positions(*limit_ * net) : net; }

 private:
  std::optional<Eigen::SparseMatrix<double>> limit_;
};

// final.obj and final.vtk of the state x, whose surface (OutputSurface) is `surface` over the rest surface
// `rest_surface`; a control net's run writes its limit surface as the result, the net beside it.
void write_state(const std::string& dir, const BuiltScene& b, const Scene& scene, const OutputSurface& output,
                 const Positions& rest_surface, const Positions& surface, const Eigen::VectorXd& x,
                 const Eigen::VectorXd& residual) {
  const int num_vertices = b.rest.num_vertices();
  const TriangleMesh mesh{surface, b.rest.F};
  if (scene.outputs.obj) write_obj(dir + "final.obj", mesh);
  if (scene.outputs.obj && output.is_control_net())
    write_obj(dir + "final_control_net.obj", {as_positions(x, num_vertices), b.rest.F});
  if (!scene.outputs.vtk) return;
  VtkFields fields;
  const Eigen::VectorXd area = barycentric_areas(b.rest);
  for (const auto& term : b.objective.terms())
    fields.vertex_scalars.emplace_back("energy_density_" + term->name() + "_J_per_m2", energy_density(*term, x, area));
  const VertexCurvature k = compute_curvature(mesh, b.topology);
  fields.vertex_scalars.emplace_back("mean_curvature_1_per_m", k.mean);
  fields.vertex_scalars.emplace_back("gaussian_curvature_1_per_m2", k.gaussian);
  Eigen::VectorXd fixed = Eigen::VectorXd::Zero(b.rest.num_vertices());
  for (int v : b.fixed_vertices) fixed[v] = 1.0;
  fields.vertex_scalars.emplace_back("fixed", fixed);
  fields.vertex_vectors.emplace_back("displacement_m", mesh.V - rest_surface);
  fields.vertex_vectors.emplace_back("residual_force_N", as_positions(residual, num_vertices));
  const DofLayout& layout = b.objective.layout();
  if (layout.num_scalars > 0) {
    // The edge directors φ (rad) of each face's edges opposite its corners 0, 1, 2 (kl_director.hpp).
    Positions directors(b.rest.num_faces(), 3);
    for (int f = 0; f < b.rest.num_faces(); ++f)
      for (int k = 0; k < 3; ++k) directors(f, k) = x[layout.num_position_dofs() + b.topology.face_edges[f][k]];
    fields.face_vectors.emplace_back("edge_directors_rad", directors);
  }
  write_vtk(dir + "final.vtk", mesh, fields);
}

// The Cusick metrics of the surface `mesh` (final positions) over the rest surface `rest` (same connectivity);
// the faces on the support disk are those whose rest vertices `held` (the unknowns at rest: for a control net,
// the net, which the supports hold) lie on it.
nlohmann::json cusick_metrics(const CusickSpec& c, const TriangleMesh& rest, const Positions& held,
                              const MeshTopology& topology, const TriangleMesh& mesh) {
  const Eigen::VectorXd areas = face_areas(rest);
  double disk_area = 0.0;
  for (int f = 0; f < rest.num_faces(); ++f) {
    bool inside = true;
    for (int i = 0; i < 3; ++i)
      inside = inside && (held.row(rest.F(f, i)).head<2>().transpose() - c.center).norm() <= c.support_radius + 1e-9;
    if (inside) disk_area += areas[f];
  }
  const double specimen_area = projected_area(rest), shadow_area = projected_area(mesh);
  if (topology.boundary_loops.empty()) throw ParameterError("outputs.cusick: the mesh has no boundary (rim)");
  const auto& loops = topology.boundary_loops;
  const std::vector<int>& rim = loops[outer_boundary_loop(rest.V, loops, c.center)];
  const Eigen::VectorXd profile = rim_radius_profile(mesh.V, rim, c.center);
  return {{"drape_coefficient", drape_coefficient(shadow_area, disk_area, specimen_area)},
          {"nodes", count_nodes(profile)},
          {"shadow_area_m2", shadow_area},
          {"disk_area_m2", disk_area},
          {"specimen_area_m2", specimen_area},
          {"rim_radius_min_m", profile.minCoeff()},
          {"rim_radius_max_m", profile.maxCoeff()},
          {"lowest_z_m", mesh.V.col(2).minCoeff()},
          {"definition", "DC = (A_shadow - A_disk)/(A_specimen - A_disk), BS 5058 / ISO 9073-9; nodes = maxima of "
                         "the rim radius r(phi) after 10 deg smoothing with prominence >= max(1 mm, 0.1 range)"}};
}

// The scene's geometry and loads checked before anything is solved, so that a scene that cannot give a meaningful
// result fails at once with the field to change — not after the solve (a Cusick support larger than the specimen
// gave DC = -2.9e6) or in a file writer (an obstacle through the start state gave a VTK error).
void check_before_solve(const Scene& scene, const BuiltScene& b) {
  if (!b.masses.allFinite())
    throw ParameterError(detail::concat("material.areal_density: ", scene.material.areal_density,
                                        " kg/m^2 times the rest vertex areas overflows (the masses are not finite)"));
  if (!b.load.allFinite())
    throw ParameterError(detail::concat("loads: the total dead load |f| = ", b.load.stableNorm(),
                                        " N overflows; reduce point_loads, pressure or gravity (x areal_density)"));
  if (scene.outputs.cusick) {
    const CusickSpec& c = *scene.outputs.cusick;
    if (b.topology.boundary_loops.empty())
      throw ParameterError("outputs.cusick: the mesh has no boundary (rim); the Cusick metrics need a specimen with "
                           "an outer edge");
    double reach = 0.0;
    for (int v = 0; v < b.rest.num_vertices(); ++v)
      reach = std::max(reach, (b.rest.V.row(v).head<2>().transpose() - c.center).norm());
    if (!(c.support_radius < reach))
      throw ParameterError(detail::concat("outputs.cusick.support_radius: ", c.support_radius,
                                          " m is not inside the specimen, whose rest vertices reach ", reach,
                                          " m from outputs.cusick.center (", c.center.x(), ", ", c.center.y(),
                                          "); the support disk must be smaller than the specimen"));
  }
  for (std::size_t k = 0; k < scene.obstacles.size(); ++k)
    for (int v = 0; v < b.rest.num_vertices(); ++v) {
      const Vec3<double> p = b.start.segment<3>(3 * v);
      const double d = signed_distance<double>(scene.obstacles[k].obstacle, p);
      if (!(d > 0.0))
        throw ParameterError(detail::concat(
            "obstacles[", k, "]: initial state infeasible: start vertex ", v, " at (", p.x(), ", ", p.y(), ", ",
            p.z(), ") m is ", d < 0.0 ? "inside" : "on", " the obstacle (signed distance ", d,
            " m); move the obstacle, or the start (mesh, initial_state), so that the sheet starts outside it"));
    }
}

// The mean rest edge length (m), each edge of the topology once.
double mean_edge_length(const TriangleMesh& rest, const MeshTopology& topology) {
  double sum = 0.0;
  for (const auto& e : topology.edges) sum += (rest.V.row(e[0]) - rest.V.row(e[1])).norm();
  return topology.edges.empty() ? 0.0 : sum / topology.edges.size();
}
}  // namespace

nlohmann::json to_json(const SolverSummary& s) {
  return {{"backend", s.backend},
          {"status", to_string(s.status)},
          {"message", s.message},
          {"usable", s.usable},
          {"iterations", s.iterations},
          {"function_evaluations", s.function_evaluations},
          {"gradient_evaluations", s.gradient_evaluations},
          {"hessian_evaluations", s.hessian_evaluations},
          {"obstacle_crossings", s.obstacle_crossings},
          {"initial_energy_J", s.initial_energy},
          {"final_energy_J", s.final_energy},
          {"initial_gradient_norm_J_per_m", s.initial_gradient_norm},
          {"final_gradient_norm_J_per_m", s.final_gradient_norm},
          {"seconds", s.seconds},
          {"linear_solver_seconds", s.linear_solver_seconds}};
}

std::atomic<bool>& scene_stop_requested() {
  static std::atomic<bool> flag{false};
  return flag;
}

namespace {
// The run itself, writing into `dir` (the temporary directory of run_scene's OutputDirectory), result.json last.
nlohmann::json run_into(const Scene& scene, const std::string& dir, std::ostream& log, Clock::time_point t0) {
  if (scene_stop_requested()) {  // stopped while the scene was read: nothing to write but why
    const nlohmann::json result{{"scene", scene.name}, {"status", "interrupted"}, {"usable", false},
                                {"message", "stopped before the scene was built"}, {"seconds", seconds_since(t0)}};
    write_text_file(dir + "result.json", result.dump(2) + "\n");
    return result;
  }
  const std::unique_ptr<BuiltScene> built = build_scene(scene);
  const BuiltScene& b = *built;
  check_before_solve(scene, b);
  // The rest surface (a control net's limit surface, the net beside it: rest.obj and final.obj are one pair).
  const OutputSurface output(scene, b);
  const Positions rest_surface = output(b.rest.V);
  if (scene.outputs.obj) write_obj(dir + "rest.obj", {rest_surface, b.rest.F});
  if (scene.outputs.obj && output.is_control_net()) write_obj(dir + "rest_control_net.obj", b.rest);

  // E h/D·ℓ² (ℓ the mean rest edge): the dimensionless stiffness ratio that makes cloth stiff:
  // membrane over bending stiffness has units 1/m², and the mesh's edge length makes it a pure number.
  const double edge = mean_edge_length(b.rest, b.topology);
  nlohmann::json result{{"scene", scene.name},
                        {"vertices", b.rest.num_vertices()},
                        {"faces", b.rest.num_faces()},
                        {"fixed_vertices", b.fixed_vertices.size()},
                        {"edge_directors", b.objective.layout().num_scalars},
                        {"clamped_boundary_edges", b.clamped_edges.size()},
                        {"free_dofs", b.dofs.num_free()},
                        {"mean_edge_length_m", edge},
                        {"stretch_bend_ratio",
                         scene.material.youngs_modulus * scene.material.thickness /
                             scene.material.bending_stiffness() * edge * edge},
                        {"build_seconds", b.build_seconds}};
  log << "scene '" << scene.name << "': " << b.rest.num_vertices() << " vertices, " << b.rest.num_faces()
      << " faces, " << b.fixed_vertices.size() << " held, ";
  if (b.objective.layout().num_scalars > 0)
    log << b.objective.layout().num_scalars << " edge directors (" << b.clamped_edges.size() << " clamped), ";
  log << b.dofs.num_free() << " free DOFs\n";
  for (const auto& term : b.objective.terms()) {
    const ElementList list = term->elements();
    const int vertices = list.num_elements == 0 ? 0
                             : static_cast<int>(std::count_if(list.element(0), list.element(0) + list.stencil_size,
                                                              [&](int n) { return n < b.rest.num_vertices(); }));
    log << "  term " << term->name() << ": " << list.num_elements << " elements of " << vertices << " vertices";
    if (vertices < list.stencil_size) log << " + " << list.stencil_size - vertices << " edge directors";
    log << "\n";
  }
  log << format("  dead loads: |f| = %.4g N; Eh/D * l^2 = %.3g (l = %.4g m, the mean edge)\n", b.load.stableNorm(),
                result["stretch_bend_ratio"].get<double>(), edge);

  const ObjectiveFunction internal(b.objective);
  const LoadScaledFunction total(internal, b.load, 1.0);
  Eigen::VectorXd x = b.start;
  std::string status, message;
  bool usable = true;
  // The flag is not cleared here: a stop requested while the scene was read or built must stop the run.
  auto check_stop = [](const IterationRecord&) {
    if (scene_stop_requested()) throw Interrupted{};
  };

  if (scene_stop_requested()) {  // stopped during the build: the start state is the last good one
    status = "interrupted";
    message = "stopped after the scene was built, before the solve";
    usable = false;
  } else if (scene.static_solve) {
    const StaticSpec& st = *scene.static_solve;
    SolverOptions so = st.solver;
    so.log = &log;
    so.callback = check_stop;
    log << "static solve (" << to_string(so.backend) << "), " << st.load_steps << " load step(s)\n";
    // With stepping (prescribed motion, load steps) the last good state is the last completed step's, which an
    // interrupt inside a step returns to.
    Eigen::VectorXd last_good = x;
    bool stepping = false;
    try {
      if (!b.moving_clamps.empty()) {
        // Prescribed motion: step k moves the clamps to t = k/K and applies the dead loads with factor t.
        stepping = true;
        nlohmann::json steps = nlohmann::json::array();
        so.log = nullptr;  // one line per step
        usable = true;
        status = to_string(SolverStatus::Converged);
        for (int k = 1; k <= st.load_steps && usable; ++k) {
          const double t = static_cast<double>(k) / st.load_steps;
          for (const auto& c : b.moving_clamps) apply_clamp_motion(c.motion, c.vertices, c.rest_positions, t, x);
          const LoadScaledFunction step_energy(internal, b.load, t);
          const SolverSummary s = solve_static(step_energy, b.dofs, x, so);
          log << format("  motion step %3.0f: t = %.4f, %3.0f Newton iterations, ", k, t, s.iterations)
              << to_string(s.status) << "\n";
          steps.push_back({{"t", t}, {"iterations", s.iterations}, {"status", to_string(s.status)}});
          if (s.status == SolverStatus::Converged) {
            last_good = x;
          } else {
            usable = false;
            status = to_string(s.status);
            message = detail::concat("motion step ", k, " of ", st.load_steps, ": ", s.message);
            x = last_good;
          }
        }
        result["motion_steps"] = steps;
      } else if (st.load_steps == 1) {
        const SolverSummary s = solve_static(total, b.dofs, x, so);
        log << s.report();
        result["solver"] = to_json(s);
        status = to_string(s.status);
        message = s.message;
        usable = s.usable;
      } else {
        stepping = true;
        nlohmann::json steps = nlohmann::json::array();
        so.log = nullptr;  // one line per load step instead
        const auto points = load_stepping(internal, b.load, b.dofs, x, 1.0, st.load_steps, so,
                                          [&](const EquilibriumPoint& p) {
                                            if (p.converged) last_good = p.x;
                                            log << format("  load step: lambda = %.4f, %3.0f Newton iterations, ",
                                                          p.load_factor, p.iterations)
                                                << to_string(p.status) << "\n";
                                            steps.push_back({{"load_factor", p.load_factor},
                                                             {"iterations", p.iterations},
                                                             {"status", to_string(p.status)}});
                                          });
        result["load_steps"] = steps;
        usable = !points.empty() && points.back().converged;
        status = points.empty() ? "no-load-steps" : to_string(points.back().status);
        message = detail::concat(points.size(), " of ", st.load_steps, " load steps; the last: ", status);
        // The totals over the steps, under the keys of a single solve's summary, so that a reader of
        // result.json (the study, scripts) finds the cost of the solve in one place either way.
        int iterations = 0;
        double seconds = 0.0, linear_solver_seconds = 0.0;
        for (const EquilibriumPoint& p : points)
          iterations += p.iterations, seconds += p.seconds, linear_solver_seconds += p.linear_solver_seconds;
        result["solver"] = {{"backend", to_string(so.backend)},
                            {"status", status},
                            {"message", detail::concat(points.size(), " of ", st.load_steps, " load steps; the last: ",
                                                       status)},
                            {"usable", usable},
                            {"iterations", iterations},
                            {"seconds", seconds},
                            {"linear_solver_seconds", linear_solver_seconds}};
        if (!usable) x = last_good;
      }
    } catch (const Interrupted&) {
      status = "interrupted";
      message = stepping ? "stopped by a signal; the state is the last completed step's"
                         : "stopped by a signal; the state is the last accepted iterate";
      usable = false;
      if (stepping) x = last_good;
    }
    // Only a usable state is worth a stability check (an unusable one is the start, or a failed step's).
    if (usable && st.stability) {
      const StabilityReport r = check_stability(total, b.dofs, x);
      log << "stability (" << r.method << "): " << r.message << "\n";
      result["stability"] = {{"method", r.method}, {"eigenvalues_J_per_m2", r.eigenvalues}, {"saddle", r.saddle},
                             {"message", r.message}};
    }
  } else {
    const DynamicSpec& dy = *scene.dynamics;
    if (!(scene.material.areal_density > 0.0))
      throw ParameterError("integrator: dynamics needs material.areal_density > 0 (the masses)");
    TimeIntegratorOptions to = dy.integrator;
    to.newton.callback = check_stop;
    TimeIntegrator integrator(total, b.dofs, b.masses, x, Eigen::VectorXd::Zero(x.size()), to);
    std::unique_ptr<FrameWriter> writer;
    if (scene.outputs.frames)
      writer = std::make_unique<FrameWriter>(dir + "frames", b.rest.F, scene.outputs.obj, scene.outputs.vtk);
    // Frames hold the positions and velocities of the vertices (the directors are written with the final state).
    const int position_dofs = b.objective.layout().num_position_dofs();
    const auto write_frame = [&](int index) {
      writer->write(index, integrator.positions().head(position_dofs), integrator.velocities().head(position_dofs));
    };
    if (writer) write_frame(0);
    log << "dynamics (" << to_string(to.scheme) << ", dt = " << to.time_step << " s): " << dy.frames << " frames x "
        << dy.steps_per_frame << " steps\n"
        << "  frame     time [s]   potential [J]     kinetic [J]  newton-it  elapsed [s]  ETA [s]\n";
    nlohmann::json frames = nlohmann::json::array();
    const auto t_dyn = Clock::now();
    status = to_string(SolverStatus::Converged);
    int unconverged_steps = 0;
    std::string first_unconverged, first_unconverged_message;
    bool interrupted = false;
    for (int frame = 1; frame <= dy.frames && usable; ++frame) {
      int iterations = 0;
      for (int k = 0; k < dy.steps_per_frame && usable; ++k) {
        SolverSummary s;
        try {
          // Checked here as well as in Newton's callback: the explicit scheme runs no Newton.
          if (scene_stop_requested()) throw Interrupted{};
          s = integrator.step();
        } catch (const Interrupted&) {
          status = "interrupted", usable = false, interrupted = true;
          message = detail::concat("stopped by a signal at t = ", integrator.time(), " s; the state is the last "
                                   "completed step's");
          break;
        }
        iterations += s.iterations;
        if (!s.usable) {
          status = to_string(s.status), usable = false;
          message = detail::concat("step ", integrator.num_steps() + 1, " (t = ", integrator.time(), " s): ",
                                   s.message);
        } else if (!s.converged() && unconverged_steps++ == 0) {
          first_unconverged = to_string(s.status);
          first_unconverged_message = detail::concat("step ", integrator.num_steps(), ": ", s.message);
        }
      }
      if (interrupted && iterations == 0) break;  // nothing new since the last frame written
      x = integrator.positions();
      if (writer) write_frame(frame);
      const double elapsed = seconds_since(t_dyn);
      const double eta = elapsed / frame * (dy.frames - frame);
      log << format("  %5.0f  %11.5f  %+.8e  %.8e", frame, integrator.time(), integrator.potential_energy(),
                    integrator.kinetic_energy())
          << format("  %9.0f  %11.2f  %7.1f\n", iterations, elapsed, eta);
      frames.push_back({{"frame", frame}, {"time_s", integrator.time()},
                        {"potential_J", integrator.potential_energy()},
                        {"kinetic_J", integrator.kinetic_energy()}, {"newton_iterations", iterations}});
    }
    result["frames"] = frames;
    // A step whose Newton solve stopped unconverged still advances (to its last good iterate): the run goes on,
    // but its status says it did not converge, so the exit code does not pass it as a converged answer.
    result["unconverged_steps"] = unconverged_steps;
    if (usable && unconverged_steps > 0) {
      status = first_unconverged;
      message = detail::concat(unconverged_steps, " time step(s) did not converge; the first, ",
                               first_unconverged_message);
    }
  }

  // The outputs of the final (or last good) state.
  Eigen::VectorXd g;
  total.gradient(x, g);
  for (int d : b.dofs.fixed_dofs()) g[d] = 0.0;  // reactions at supports are not residual forces
  const Positions surface = output(as_positions(x, b.rest.num_vertices()));
  write_state(dir, b, scene, output, rest_surface, surface, x, -g);
  const std::vector<double> values = b.objective.term_values(x);
  nlohmann::json energies;
  for (std::size_t k = 0; k < values.size(); ++k) {
    std::string key = b.objective.terms()[k]->name();
    if (energies.contains(key)) key += detail::concat("#", k);  // two obstacles of one kind
    energies[key] = values[k];
  }
  energies["dead_loads"] = -b.load.dot(x);
  result["energies_J"] = energies;
  result["residual_force_norm_N"] = g.norm();
  result["terms"] = term_costs(b.objective, x);
  if (scene.outputs.cusick)  // of the surface: a control net's limit surface (OutputSurface)
    result["cusick"] =
        cusick_metrics(*scene.outputs.cusick, {rest_surface, b.rest.F}, b.rest.V, b.topology, {surface, b.rest.F});
  result["status"] = status;
  if (!message.empty()) result["message"] = message;
  result["usable"] = usable;
  result["seconds"] = seconds_since(t0);
  write_text_file(dir + "result.json", result.dump(2) + "\n");
  return result;
}

// What result.json says of one level of nested iteration.
nlohmann::json level_summary(const nlohmann::json& r, const std::string& directory) {
  nlohmann::json s{{"directory", directory},
                   {"vertices", r.at("vertices")},
                   {"mean_edge_length_m", r.at("mean_edge_length_m")},
                   {"status", r.at("status")},
                   {"seconds", r.at("seconds")}};
  if (r.contains("solver")) s["newton_iterations"] = r["solver"].value("iterations", 0);
  if (r.contains("cusick")) s["drape_coefficient"] = r["cusick"]["drape_coefficient"], s["nodes"] = r["cusick"]["nodes"];
  return s;
}

// The Cusick drape coefficient of the three finest meshes, extrapolated (h: each mesh's mean rest edge).
nlohmann::json extrapolated_drape_coefficient(const nlohmann::json& levels) {
  const std::size_t n = levels.size();
  const auto h = [&](std::size_t k) { return levels[k]["mean_edge_length_m"].get<double>(); };
  const auto f = [&](std::size_t k) { return levels[k]["drape_coefficient"].get<double>(); };
  const std::optional<RichardsonFit> fit = richardson_fit(h(n - 3), f(n - 3), h(n - 2), f(n - 2), h(n - 1), f(n - 1));
  if (!fit)
    return {{"note", "the last two changes of DC differ in sign or the sizes do not fall: no order can be fitted"}};
  // An observed order far from the discretisation's (2 for the shells here, 1 where a boundary layer is
  // under-resolved) means the meshes are not yet in the asymptotic range, and the fit's band would mislead.
  if (fit->order < 0.5 || fit->order > 4.0)
    return {{"note", detail::concat("observed order ", fit->order, " outside [0.5, 4]: the meshes are not in the "
                                    "asymptotic range, no extrapolation")}};
  return {{"drape_coefficient", fit->value},
          {"order", fit->order},
          {"grid_convergence_index", fit->gci},
          {"definition", "Richardson extrapolation f(h) = f_inf + C h^p through the three finest meshes (h: mean "
                         "rest edge), p observed; the index is Roache's 1.25 |f3 - f2| / ((h2/h3)^p - 1), the error "
                         "band of the finest mesh's DC"}};
}

// Nested iteration (InitialStateSpec::nested_meshes): each level solved in nested/level<k>/ from the previous
// one's drape, then the scene's own mesh in `dir`, whose result.json gains the levels and, for a Cusick output
// over three or more meshes, the extrapolated drape coefficient. A level that does not converge ends the run
// with its status: its drape is no start for the next mesh.
nlohmann::json run_nested(const Scene& scene, const std::string& dir, std::ostream& log, Clock::time_point t0) {
  const std::vector<MeshSpec>& meshes = scene.initial_state.nested_meshes;
  nlohmann::json levels = nlohmann::json::array();
  std::string previous;
  for (std::size_t k = 0; k <= meshes.size(); ++k) {
    const bool last = k == meshes.size();
    Scene level = scene;
    level.initial_state.nested_meshes.clear();
    std::string level_dir = dir;
    if (!last) {
      level.mesh = meshes[k];
      level.outputs.obj = true;  // the next level starts from its rest.obj and final.obj
      level.outputs.vtk = false;
      level_dir = detail::concat(dir, "nested/level", k, "/");
      std::filesystem::create_directories(level_dir);
    }
    if (k > 0) {
      level.initial_state = InitialStateSpec{};
      level.initial_state.transfer_rest_obj = previous + "rest.obj";
      level.initial_state.transfer_positions_obj = previous + "final.obj";
      level.static_solve->load_steps = 1;  // the transferred drape carries the whole load
    }
    log << "nested iteration, mesh " << k + 1 << " of " << meshes.size() + 1
        << (last ? " (the scene's)" : "") << (k > 0 ? ", from the previous drape with the whole load" : "") << "\n";
    nlohmann::json r = run_into(level, level_dir, log, t0);
    const bool converged = r.at("status") == to_string(SolverStatus::Converged);
    levels.push_back(level_summary(r, last ? "." : detail::concat("nested/level", k)));
    if (last || !converged) {
      r["nested"] = levels;
      if (!converged && !last)
        r["message"] = detail::concat("nested level ", k, " (", level_dir, ") ended ", r.at("status").get<std::string>(),
                                      ": ", r.value("message", ""), "; the scene's mesh was not solved");
      if (last && scene.outputs.cusick && levels.size() >= 3) {
        r["cusick"]["extrapolated"] = extrapolated_drape_coefficient(levels);
        if (r["cusick"]["extrapolated"].contains("drape_coefficient"))
          log << format("Cusick DC over the meshes, extrapolated: %.4f +- %.4f (observed order %.2f)\n",
                        r["cusick"]["extrapolated"]["drape_coefficient"].get<double>(),
                        r["cusick"]["extrapolated"]["grid_convergence_index"].get<double>(),
                        r["cusick"]["extrapolated"]["order"].get<double>());
      }
      write_text_file(dir + "result.json", r.dump(2) + "\n");
      return r;
    }
    previous = level_dir;
  }
  return {};  // not reached: the last level returns
}

}  // namespace

nlohmann::json run_scene(const Scene& scene, const std::string& out_directory, std::ostream& log) {
  const auto t0 = Clock::now();
  OutputDirectory out(out_directory);
  nlohmann::json result;
  try {
    result = scene.initial_state.nested_meshes.empty() ? run_into(scene, out.path(), log, t0)
                                                        : run_nested(scene, out.path(), log, t0);
  } catch (const std::exception& e) {
    // The run's own files so far, and why it stopped, go to DIR.failed/; DIR keeps the previous result.
    try {
      const nlohmann::json failed{{"scene", scene.name}, {"status", "error"}, {"usable", false},
                                  {"message", e.what()}, {"seconds", seconds_since(t0)}};
      write_text_file(out.path() + "result.json", failed.dump(2) + "\n");
      log << "run failed; its files so far are in '" << out.keep(".failed") << "'\n";
    } catch (const std::exception&) {  // the original error is the one to report
    }
    throw;
  }
  const std::string& status = result["status"].get_ref<const std::string&>();
  result["output_directory"] = status == to_string(SolverStatus::Converged) ? out.commit()
                               : status == "interrupted"                    ? out.keep(".interrupted")
                                                                            : out.keep(".failed");
  return result;
}

}  // namespace bendlab
