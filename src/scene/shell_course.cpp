#include <bendlab/scene/shell_course.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/core/objective.hpp>
#include <bendlab/energies/registry.hpp>
#include <bendlab/energies/shell/loop_patch.hpp>
#include <bendlab/mesh/curvature.hpp>
#include <bendlab/mesh/shell_generators.hpp>
#include <bendlab/mesh/topology.hpp>
#include <bendlab/mesh/unstructured.hpp>
#include <bendlab/solvers/energy_function.hpp>
#include <bendlab/solvers/static_solver.hpp>

namespace bendlab {

namespace {

constexpr double kPi = std::numbers::pi;

// The vertex nearest to p (the generators put a vertex exactly there in every problem below).
int nearest_vertex(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  int best = 0;
  for (int v = 1; v < mesh.num_vertices(); ++v)
    if ((mesh.V.row(v).transpose() - p).squaredNorm() < (mesh.V.row(best).transpose() - p).squaredNorm()) best = v;
  return best;
}

// Fixes component c of every vertex for which `where` holds.
template <class Predicate>
void fix_where(const TriangleMesh& mesh, int c, Predicate where, std::vector<int>& fixed) {
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (where(mesh.V.row(v).transpose())) fixed.push_back(3 * v + c);
}

// Lumped nodal forces of a uniform load per unit rest area (N/m², as a vector).
Eigen::VectorXd uniform_load(const TriangleMesh& mesh, const Eigen::Vector3d& per_area) {
  const Eigen::VectorXd areas = barycentric_areas(mesh);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * mesh.num_vertices());
  for (int v = 0; v < mesh.num_vertices(); ++v) f.segment<3>(3 * v) = areas[v] * per_area;
  return f;
}

void require_even(const char* problem, int n) {
  if (n < 2 || n % 2 != 0)
    throw ParameterError(detail::concat(problem, ": n = ", n, " must be even and >= 2 (a vertex must sit at the "
                                        "measured point)"));
}

// The structured pattern of a regular or jittered course mesh.
TriangulationPattern grid_pattern(CourseMesh mesh) {
  return mesh == CourseMesh::Jittered ? TriangulationPattern::Jittered : TriangulationPattern::Regular;
}

// Puts vertex v exactly at p (a generator placed it there up to the round-off of its map onto the surface, or,
// jittered, moved it).
void put_vertex_at(TriangleMesh& mesh, int v, const Eigen::Vector3d& p) { mesh.V.row(v) = p.transpose(); }

// The square [origin, origin + side]² in n × n cells of a grid pattern, or unstructured with edges side/n and a
// vertex at its centre.
TriangleMesh square_mesh(double origin, double side, int n, CourseMesh mesh) {
  TriangleMesh square;
  if (mesh == CourseMesh::Unstructured)
    square = make_unstructured_rectangle(side, side, side / n, 1, {Eigen::Vector2d(0.5 * side, 0.5 * side)});
  else
    square = make_rectangle(side, side, n, n, grid_pattern(mesh));
  square.V.col(0).array() += origin;
  square.V.col(1).array() += origin;
  return square;
}

// Every boundary edge of the mesh (a plate clamped all round).
std::vector<int> all_boundary_edges(const TriangleMesh& mesh) {
  return build_topology(mesh.F, mesh.num_vertices()).boundary_edges;
}

// The edge length of the unstructured roof: about the regular cell's √(area) (cells of the 2n × 2n roof), rounded
// so that a side of length `even_side` (the free edge) has an even number of equal segments — a vertex at its
// midpoint.
double roof_edge_length(double arc, double even_side, int n) {
  const double cell = std::sqrt((arc / (2 * n)) * (even_side / (2 * n)));
  const long half_segments = std::max(1L, std::lround(even_side / (2.0 * cell)));
  return even_side / (2.0 * static_cast<double>(half_segments));
}

// A bending model that cannot express the problem's clamp of boundary edges (ModelInfo::boundary_clamp) is
// refused by name: holding its positions alone would solve a simple support under the clamp's name.
void require_boundary_clamp(const ShellProblem& problem, const std::vector<std::string>& model_ids) {
  if (problem.clamped_edges.empty()) return;
  for (const std::string& id : model_ids) {
    const ModelInfo& model = find_model(id);
    if (model.kind == ModelKind::Bending && !model.boundary_clamp)
      throw ParameterError(detail::concat(
          problem.name, ": the clamp of ", problem.clamped_edges.size(), " boundary edges holds their tangent plane, ",
          "which needs a bending model that clamps a boundary edge itself (KL-director-tan, KL-director-sin); ", id,
          " holds only the positions there, a simple support. Use PlateSupport::ClampTwoRows (plate_clamp_for)"));
  }
}

// Sᵀf (ShellSolveOptions::limit_surface): every force of a vertex with a free loaded component moved to that
// vertex's limit point, i.e. spread over its control vertices with the limit weights (loop_vertex_limit_position:
// Loop's limit mask, exact at every valence, as the unstructured meshes need).
Eigen::VectorXd load_on_limit_surface(const TriangleMesh& mesh, const MeshTopology& topology,
                                      const Eigen::VectorXd& load, const std::vector<int>& fixed_dofs) {
  std::vector<char> fixed(load.size(), 0);
  for (int d : fixed_dofs) fixed[d] = 1;
  Eigen::VectorXd out = load;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const Eigen::Vector3d f = load.segment<3>(3 * v);
    bool works = false;
    for (int c = 0; c < 3; ++c) works = works || (f[c] != 0.0 && !fixed[3 * v + c]);
    if (!works) continue;
    const LimitPositionWeights w = loop_vertex_limit_position(mesh, topology, v);
    out.segment<3>(3 * v) -= f;
    for (std::size_t k = 0; k < w.vertices.size(); ++k) out.segment<3>(3 * w.vertices[k]) += w.weights[k] * f;
  }
  return out;
}

}  // namespace

std::string to_string(CourseMesh mesh) {
  switch (mesh) {
    case CourseMesh::Regular: return "regular";
    case CourseMesh::Jittered: return "jittered";
    case CourseMesh::Unstructured: return "unstructured";
  }
  return "?";
}

CourseMesh course_mesh_from_string(const std::string& name) {
  for (CourseMesh mesh : {CourseMesh::Regular, CourseMesh::Jittered, CourseMesh::Unstructured})
    if (to_string(mesh) == name) return mesh;
  throw ParameterError(detail::concat("course mesh \"", name, "\" is unknown; valid: \"regular\", \"jittered\", "
                                      "\"unstructured\""));
}

PlateSupport plate_clamp_for(const std::string& model_id) {
  return find_model(model_id).boundary_clamp ? PlateSupport::ClampEdges : PlateSupport::ClampTwoRows;
}

ShellProblem square_plate_problem(PlateSupport support, int n, CourseMesh mesh) {
  require_even("square_plate_problem", n);
  const bool clamped = support != PlateSupport::Simple;
  ShellProblem p;
  p.name = clamped ? "plate-clamped" : "plate-simply-supported";
  p.pattern = to_string(mesh);
  p.resolution = n;
  p.material.youngs_modulus = 1e6;
  p.material.poisson_ratio = 0.3;
  p.material.thickness = 0.01;
  const double a = 1.0, q = 1.0, h = a / n;
  // Two rows: one extra row of cells all round, held with the boundary row.
  p.mesh = support == PlateSupport::ClampTwoRows ? square_mesh(-h, a + 2.0 * h, n + 2, mesh)
                                                 : square_mesh(0.0, a, n, mesh);
  const double tol = 1e-9 * a;
  const auto held = [&](const Eigen::Vector3d& x) {
    return x[0] < tol || x[1] < tol || x[0] > a - tol || x[1] > a - tol;
  };
  for (int c = 0; c < 3; ++c) fix_where(p.mesh, c, held, p.fixed_dofs);
  if (support == PlateSupport::ClampEdges) p.clamped_edges = all_boundary_edges(p.mesh);
  p.load = uniform_load(p.mesh, Eigen::Vector3d(0.0, 0.0, -q));
  p.measured_vertex = nearest_vertex(p.mesh, Eigen::Vector3d(0.5 * a, 0.5 * a, 0.0));
  if (mesh == CourseMesh::Unstructured)  // the fixed point, up to the round-off of the shift by −h
    put_vertex_at(p.mesh, p.measured_vertex, Eigen::Vector3d(0.5 * a, 0.5 * a, 0.0));
  p.measured_direction = Eigen::Vector3d(0.0, 0.0, -1.0);
  const double alpha = clamped ? 0.001265319 : 0.0040624;
  p.reference = alpha * q * std::pow(a, 4) / p.material.bending_stiffness();
  p.source = clamped ? "Timoshenko & Woinowsky-Krieger; alpha = 0.001265319 (Taylor & Govindjee 2004)"
                     : "Timoshenko & Woinowsky-Krieger, Navier series alpha = 0.0040624";
  return p;
}

ShellProblem scordelis_lo_problem(int n, CourseMesh mesh) {
  require_even("scordelis_lo_problem", n);
  ShellProblem p;
  p.name = "scordelis-lo";
  p.pattern = to_string(mesh);
  p.resolution = n;
  p.material.youngs_modulus = 4.32e8;
  p.material.poisson_ratio = 0.0;
  p.material.thickness = 0.25;
  const double radius = 25.0, length = 50.0, half_angle = 40.0 * kPi / 180.0;
  const double arc = 2.0 * half_angle * radius;
  p.mesh = mesh == CourseMesh::Unstructured
               ? make_unstructured_cylindrical_panel(radius, length, half_angle, roof_edge_length(arc, length, n))
               : make_cylindrical_panel(radius, length, half_angle, 2 * n, 2 * n, grid_pattern(mesh));
  const Eigen::Vector3d free_edge_midpoint(radius * std::sin(half_angle), 0.0, radius * std::cos(half_angle));
  p.measured_vertex = nearest_vertex(p.mesh, free_edge_midpoint);
  const double tol = 1e-9 * length;
  const auto end = [&](const Eigen::Vector3d& x) { return std::abs(std::abs(x[1]) - 0.5 * length) < tol; };
  fix_where(p.mesh, 0, end, p.fixed_dofs);
  fix_where(p.mesh, 2, end, p.fixed_dofs);
  if (mesh == CourseMesh::Regular)
    fix_where(p.mesh, 1, [&](const Eigen::Vector3d& x) { return std::abs(x[1]) < tol; }, p.fixed_dofs);
  else  // no vertex row on the mid-span section: the axial gauge alone, statically determinate
    p.fixed_dofs.push_back(3 * p.measured_vertex + 1);
  p.load = uniform_load(p.mesh, Eigen::Vector3d(0.0, 0.0, -90.0));
  p.measured_direction = Eigen::Vector3d(0.0, 0.0, -1.0);
  p.reference = 0.3006;
  p.source = "Kirchhoff-Love converged value (Kiendl's thesis, sec. 6.2.1); 0.3024 with shear (MacNeal-Harder)";
  return p;
}

ShellProblem pinched_cylinder_problem(int n, CourseMesh mesh) {
  require_even("pinched_cylinder_problem", n);
  ShellProblem p;
  p.name = "pinched-cylinder";
  p.pattern = to_string(mesh);
  p.resolution = n;
  p.material.youngs_modulus = 3e6;
  p.material.poisson_ratio = 0.3;
  p.material.thickness = 3.0;
  const double radius = 300.0, length = 600.0;
  const int around = 4 * n, along = 2 * n;
  const Eigen::Vector3d load_a(radius, 0.0, 0.5 * length), load_b(-radius, 0.0, 0.5 * length);
  int a = 0, b = 0;
  if (mesh == CourseMesh::Unstructured) {
    const double cell = std::sqrt((2.0 * kPi * radius / around) * (length / along));
    p.mesh = make_unstructured_cylinder(radius, length, cell, -0.5 * kPi,
                                        {Eigen::Vector2d(0.0, 0.5 * length), Eigen::Vector2d(kPi, 0.5 * length)});
    a = nearest_vertex(p.mesh, load_a);  // the fixed points, up to the round-off of cos and sin
    b = nearest_vertex(p.mesh, load_b);
  } else {
    p.mesh = mesh == CourseMesh::Jittered ? make_jittered_cylinder(radius, length, around, along)
                                          : make_cylinder(radius, length, around, along);
    // Angle 0 and π on the middle ring (vertex j·around + i, make_cylinder).
    a = n * around;
    b = n * around + 2 * n;
  }
  put_vertex_at(p.mesh, a, load_a);  // the loaded vertices exactly at the load points
  put_vertex_at(p.mesh, b, load_b);
  const double tol = 1e-9 * length;
  const auto end = [&](const Eigen::Vector3d& x) { return x[2] < tol || x[2] > length - tol; };
  fix_where(p.mesh, 0, end, p.fixed_dofs);
  fix_where(p.mesh, 1, end, p.fixed_dofs);
  // The diaphragms leave the axial translation free: u_z = 0 at one loaded point removes it. (Fixing u_z at both,
  // as the mid-length symmetry plane of the regular mesh would allow, adds a reaction on an irregular mesh.)
  p.fixed_dofs.push_back(3 * a + 2);
  p.load = Eigen::VectorXd::Zero(3 * p.mesh.num_vertices());
  p.load[3 * a] = -1.0;  // radial, inward
  p.load[3 * b] = 1.0;
  p.point_loads = true;
  p.measured_vertex = a;
  p.measured_partner = b;
  p.measured_direction = Eigen::Vector3d(-1.0, 0.0, 0.0);
  p.reference = 1.8248e-5;
  p.source = "164.24 P/(E t), Belytschko et al. 1985 / MacNeal & Harder 1985";
  return p;
}

ShellProblem pinched_hemisphere_problem(int n, CourseMesh mesh) {
  if (n < 1) throw ParameterError(detail::concat("pinched_hemisphere_problem: n = ", n, " must be >= 1"));
  if (mesh == CourseMesh::Unstructured && n % 2 != 0)
    throw ParameterError(detail::concat("pinched_hemisphere_problem: n = ", n, " must be even on the unstructured ",
                                        "mesh (4n equator vertices from azimuth 45°: vertices at 0°, 90°, 180°, ",
                                        "270°)"));
  ShellProblem p;
  p.name = "pinched-hemisphere";
  p.pattern = to_string(mesh);
  p.resolution = n;
  p.material.youngs_modulus = 6.825e7;
  p.material.poisson_ratio = 0.3;
  p.material.thickness = 0.04;
  const double radius = 10.0, hole = 18.0 * kPi / 180.0;
  const int around = 4 * n;
  const Eigen::Vector3d on_east(radius, 0.0, 0.0), on_north(0.0, radius, 0.0);
  const Eigen::Vector3d rim_on_east(radius * std::sin(hole), 0.0, radius * std::cos(hole));
  const Eigen::Vector3d rim_on_north(0.0, radius * std::sin(hole), radius * std::cos(hole));
  int east = 0, north = 0, west = 0, south = 0, rim_east = 0, rim_north = 0;
  if (mesh == CourseMesh::Unstructured) {
    p.mesh = make_unstructured_spherical_band(radius, hole, around, 0.25 * kPi);
    east = nearest_vertex(p.mesh, on_east);  // boundary vertices at these azimuths (the header says why)
    north = nearest_vertex(p.mesh, on_north);
    west = nearest_vertex(p.mesh, -on_east);
    south = nearest_vertex(p.mesh, -on_north);
    rim_east = nearest_vertex(p.mesh, rim_on_east);
    rim_north = nearest_vertex(p.mesh, rim_on_north);
  } else {
    p.mesh = mesh == CourseMesh::Jittered ? make_jittered_spherical_band(radius, hole, around, n)
                                          : make_spherical_band(radius, hole, around, n);
    // Equator ring 0: azimuth 0°, 90°, 180°, 270° are vertices 0, n, 2n, 3n; rim ring n: vertex n·around + i.
    east = 0, north = n, west = 2 * n, south = 3 * n;
    rim_east = n * around, rim_north = n * around + n;
  }
  // The loaded vertices exactly on the axes (the jitter moves them; the unstructured band has them up to the
  // round-off of cos and sin).
  put_vertex_at(p.mesh, east, on_east);
  put_vertex_at(p.mesh, north, on_north);
  put_vertex_at(p.mesh, west, -on_east);
  put_vertex_at(p.mesh, south, -on_north);
  p.load = Eigen::VectorXd::Zero(3 * p.mesh.num_vertices());
  p.load[3 * east] = 2.0;
  p.load[3 * west] = -2.0;
  p.load[3 * north + 1] = -2.0;
  p.load[3 * south + 1] = 2.0;
  p.point_loads = true;
  // Gauge: u_y = 0 at the east and west load points and on the rim at azimuth 0 (the xz symmetry plane), u_x = 0 at
  // the north load point and on the rim at 90° (the yz plane), u_z = 0 at the east point (vertical translation).
  p.fixed_dofs = {3 * east + 1, 3 * west + 1, 3 * rim_east + 1, 3 * north, 3 * rim_north, 3 * east + 2};
  p.measured_vertex = east;
  p.measured_partner = west;
  p.measured_direction = Eigen::Vector3d(1.0, 0.0, 0.0);
  p.reference = 0.094;
  p.source = "MacNeal & Harder 1985 (0.094 closed hemisphere; 0.093-0.0924 also used: about 2 %)";
  return p;
}

ShellSolveOptions shell_solve_options_for(const std::string& model_id) {
  ShellSolveOptions options;
  if (model_id == "COS00") {
    options.membrane = "COS00-membrane";
    options.limit_surface = true;
  }
  return options;
}

ShellResult solve_shell_problem(const ShellProblem& problem, const std::string& model_id, double load_factor) {
  ShellSolveOptions options;
  options.load_factor = load_factor;
  return solve_shell_problem(problem, model_id, options);
}

ShellResult solve_shell_problem(const ShellProblem& problem, const std::string& model_id,
                                const ShellSolveOptions& options) {
  ShellResult r;
  r.model = model_id;
  const MeshTopology topology = build_topology(problem.mesh.F, problem.mesh.num_vertices());
  Objective objective(problem.mesh.num_vertices());
  Eigen::VectorXd load = problem.load;
  try {
    require_boundary_clamp(problem, {options.membrane, model_id});
    const ModelContext context{problem.mesh, topology, problem.material, nullptr, &problem.clamped_edges};
    objective = make_objective(context, {options.membrane, model_id});
    if (options.limit_surface && problem.point_loads)
      load = load_on_limit_surface(problem.mesh, topology, load, problem.fixed_dofs);
  } catch (const ParameterError& e) {
    r.skipped = e.what();
    return r;
  } catch (const MeshError& e) {
    r.skipped = e.what();
    return r;
  }
  // A director model's unknowns follow the positions (dof_layout.hpp): no load on them, at rest 0, free but on
  // the clamped edges, where the clamp holds them at rest (kl_director.hpp).
  const DofLayout& layout = objective.layout();
  load = layout.with_zero_scalars(load);
  const ObjectiveFunction base(objective);
  const LoadScaledFunction loaded(base, load, options.load_factor);
  std::vector<int> held = problem.fixed_dofs;
  if (layout.num_scalars > 0)
    for (int e : problem.clamped_edges) held.push_back(layout.num_position_dofs() + e);
  const DofMap dofs(objective.num_dofs(), held);
  const Eigen::VectorXd rest = layout.with_zero_scalars(as_dof_vector(problem.mesh.V));
  Eigen::VectorXd x = rest;
  const SolverSummary summary = solve_static(loaded, dofs, x);
  r.converged = summary.status == SolverStatus::Converged;
  r.num_free_dofs = dofs.num_free();
  const Eigen::VectorXd u = (x - rest) / options.load_factor;
  const auto displacement = [&](int v) -> Eigen::Vector3d {
    if (!options.limit_surface) return u.segment<3>(3 * v);
    const LimitPositionWeights w = loop_vertex_limit_position(problem.mesh, topology, v);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < w.vertices.size(); ++k) sum += w.weights[k] * u.segment<3>(3 * w.vertices[k]);
    return sum;
  };
  const Eigen::Vector3d measured = problem.measured_partner < 0
                                       ? displacement(problem.measured_vertex)
                                       : 0.5 * (displacement(problem.measured_vertex) -
                                                displacement(problem.measured_partner));
  r.value = measured.dot(problem.measured_direction);
  r.normalised = r.value / problem.reference;
  return r;
}

}  // namespace bendlab
