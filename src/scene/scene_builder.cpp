#include <bendlab/scene/scene_builder.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/calibration.hpp>
#include <bendlab/energies/registry.hpp>
#include <bendlab/mesh/deformation_transfer.hpp>
#include <bendlab/mesh/face_areas.hpp>
#include <bendlab/mesh/obj_io.hpp>
#include <bendlab/mesh/validate.hpp>
#include <bendlab/scene/drape_metrics.hpp>
#include <bendlab/solvers/edge_unknowns.hpp>
#include <bendlab/solvers/time_integrator.hpp>

namespace bendlab {

namespace {
// Rest positions inside a support region are compared with this slack (m), so that a ring of vertices exactly on
// the region's edge (the disk generator puts one at radius k·R/rings) is held whatever the round-off.
constexpr double kRegionSlack = 1e-9;

// The vertices whose rest xy-position lies within `radius` (+ the slack) of `center`, in index order.
std::vector<int> vertices_in_disk(const TriangleMesh& rest, const Eigen::Vector2d& center, double radius) {
  std::vector<int> inside;
  for (int v = 0; v < rest.num_vertices(); ++v)
    if ((rest.V.row(v).head<2>().transpose() - center).norm() <= radius + kRegionSlack) inside.push_back(v);
  return inside;
}

// The vertices whose rest position lies in the box [min, max] (± the slack), in index order.
std::vector<int> vertices_in_box(const TriangleMesh& rest, const Eigen::Vector3d& min, const Eigen::Vector3d& max) {
  std::vector<int> inside;
  for (int v = 0; v < rest.num_vertices(); ++v) {
    const Eigen::Vector3d x = rest.V.row(v).transpose();
    if ((x.array() >= min.array() - kRegionSlack).all() && (x.array() <= max.array() + kRegionSlack).all())
      inside.push_back(v);
  }
  return inside;
}

std::vector<int> fixed_vertices(const ConstraintSpec& c, const TriangleMesh& rest,
                                std::vector<BuiltScene::MovingClamp>& moving) {
  std::vector<int> fixed;
  for (std::size_t k = 0; k < c.pins.size(); ++k) {
    if (c.pins[k] >= rest.num_vertices())
      throw ParameterError(detail::concat("constraints.pins[", k, "]: vertex ", c.pins[k], " outside [0, ",
                                          rest.num_vertices(), ") of the mesh"));
    fixed.push_back(c.pins[k]);
  }
  for (std::size_t k = 0; k < c.clamp_disks.size(); ++k) {
    const auto& d = c.clamp_disks[k];
    const std::vector<int> inside = vertices_in_disk(rest, d.center, d.radius);
    fixed.insert(fixed.end(), inside.begin(), inside.end());
    if (inside.empty())
      throw ParameterError(detail::concat("constraints.clamp_disks[", k, "]: no rest vertex within ", d.radius,
                                          " m of (", d.center.x(), ", ", d.center.y(), ")"));
  }
  for (std::size_t k = 0; k < c.clamp_boxes.size(); ++k) {
    const auto& b = c.clamp_boxes[k];
    const std::vector<int> held = vertices_in_box(rest, b.min, b.max);
    fixed.insert(fixed.end(), held.begin(), held.end());
    if (held.empty())
      throw ParameterError(detail::concat("constraints.clamp_boxes[", k, "]: no rest vertex in the box"));
    if (b.motion) moving.push_back({*b.motion, held, clamp_rest_positions(held, as_dof_vector(rest.V))});
  }
  std::sort(fixed.begin(), fixed.end());
  fixed.erase(std::unique(fixed.begin(), fixed.end()), fixed.end());
  return fixed;
}

// constraints.supports[k]: the vertices of the region (sorted, unique); throws ParameterError naming the field
// when the region holds none or names a loop the mesh does not have.
std::vector<int> support_vertices(const ConstraintSpec::Support& u, std::size_t k, const TriangleMesh& rest,
                                  const MeshTopology& topology) {
  using Support = ConstraintSpec::Support;
  const std::string field = detail::concat("constraints.supports[", k, "]");
  std::vector<int> held;
  switch (u.region) {
    case Support::Region::Boundary: {
      const auto& loops = topology.boundary_loops;
      if (loops.empty()) throw ParameterError(field + ".boundary: the mesh has no boundary");
      int loop = u.loop;
      if (loop == Support::kOuterLoop || loop == Support::kInnerLoop) {
        const Eigen::Vector2d centroid = rest.V.colwise().mean().head<2>().transpose();
        const int outer = outer_boundary_loop(rest.V, loops, centroid);
        if (loop == Support::kInnerLoop && loops.size() != 2)
          throw ParameterError(detail::concat(field, ".boundary: \"inner\" needs exactly two boundary loops, the "
                                              "mesh has ", loops.size(), "; give the loop's index (0..",
                                              loops.size() - 1, ")"));
        loop = loop == Support::kOuterLoop ? outer : 1 - outer;
      }
      if (loop >= static_cast<int>(loops.size()))
        throw ParameterError(detail::concat(field, ".boundary: loop ", loop, " but the mesh has ", loops.size(),
                                            " boundary loop(s), 0..", loops.size() - 1));
      held = loops[loop];
      break;
    }
    case Support::Region::Circle: held = vertices_in_disk(rest, u.circle.center, u.circle.radius); break;
    case Support::Region::Box: held = vertices_in_box(rest, u.min, u.max); break;
    case Support::Region::Vertices:
      for (std::size_t i = 0; i < u.vertices.size(); ++i)
        if (u.vertices[i] >= rest.num_vertices())
          throw ParameterError(detail::concat(field, ".vertices[", i, "]: vertex ", u.vertices[i], " outside [0, ",
                                              rest.num_vertices(), ") of the mesh"));
      held = u.vertices;
      break;
  }
  if (held.empty()) throw ParameterError(field + ": the region holds no rest vertex");
  std::sort(held.begin(), held.end());
  held.erase(std::unique(held.begin(), held.end()), held.end());
  return held;
}

// The supports: their vertices join `fixed`; a clamp's boundary edges (both ends held by it) join `clamped_edges`.
// A clamp on a boundary loop needs every bending model to hold the tangent plane on the boundary edge itself
// (ModelInfo::boundary_clamp); a model that cannot is refused by name rather than silently simply supported.
void apply_supports(const Scene& scene, const TriangleMesh& rest, const MeshTopology& topology,
                    std::vector<int>& fixed, std::vector<int>& clamped_edges) {
  const auto& supports = scene.constraints.supports;
  for (std::size_t k = 0; k < supports.size(); ++k) {
    const ConstraintSpec::Support& u = supports[k];
    const std::vector<int> held = support_vertices(u, k, rest, topology);
    fixed.insert(fixed.end(), held.begin(), held.end());
    if (u.type != ConstraintSpec::Support::Type::Clamp) continue;
    for (int e : topology.boundary_edges)
      if (std::binary_search(held.begin(), held.end(), topology.edges[e][0]) &&
          std::binary_search(held.begin(), held.end(), topology.edges[e][1]))
        clamped_edges.push_back(e);
    if (u.region != ConstraintSpec::Support::Region::Boundary) continue;
    for (std::size_t m = 0; m < scene.energies.size(); ++m) {
      const ModelInfo& model = find_model(scene.energies[m].model);
      if (model.kind == ModelKind::Bending && !model.boundary_clamp)
        throw ParameterError(detail::concat(
            "constraints.supports[", k, "]: a clamp on a boundary loop needs a bending model that holds the tangent "
            "plane on the boundary edge (KL-director-tan, KL-director-sin); energies[", m, "] ", model.id,
            " holds only the positions there, which is a simple support. Use \"type\": \"simple\", or clamp a "
            "circle or box that covers two rows of vertices (docs/models.md, Supports)"));
    }
  }
  std::sort(fixed.begin(), fixed.end());
  fixed.erase(std::unique(fixed.begin(), fixed.end()), fixed.end());
  std::sort(clamped_edges.begin(), clamped_edges.end());
  clamped_edges.erase(std::unique(clamped_edges.begin(), clamped_edges.end()), clamped_edges.end());
}

Eigen::VectorXd dead_load(const LoadSpec& l, const TriangleMesh& rest, const Eigen::VectorXd& masses) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * rest.num_vertices());
  if (l.gravity)
    for (int v = 0; v < rest.num_vertices(); ++v) f.segment<3>(3 * v) += masses[3 * v] * *l.gravity;
  for (std::size_t k = 0; k < l.point_loads.size(); ++k) {
    const auto& p = l.point_loads[k];
    if (p.vertex >= rest.num_vertices())
      throw ParameterError(detail::concat("loads.point_loads[", k, "].vertex: ", p.vertex, " outside [0, ",
                                          rest.num_vertices(), ")"));
    f.segment<3>(3 * p.vertex) += p.force;
  }
  if (l.pressure != 0.0)
    for (int t = 0; t < rest.num_faces(); ++t) {
      const Eigen::Vector3d a = rest.V.row(rest.F(t, 0)), b = rest.V.row(rest.F(t, 1)), c = rest.V.row(rest.F(t, 2));
      // ½ (b − a) × (c − a) is the area-weighted normal; each vertex carries a third of the face's force.
      const Eigen::Vector3d share = l.pressure * (b - a).cross(c - a) / 6.0;
      for (int i = 0; i < 3; ++i) f.segment<3>(3 * rest.F(t, i)) += share;
    }
  return f;
}

// initial_state.transfer: the other mesh's deformation at this mesh's rest positions. The rest surfaces may
// differ by a mesh's own discretisation (a finer disk's rim lies outside the coarser one's inscribed polygon, by
// its sagitta), so a vertex may be up to one longest edge of the other mesh away from it.
Positions transferred_start(const InitialStateSpec& init, const TriangleMesh& rest) {
  const TriangleMesh from_rest = read_obj(init.transfer_rest_obj);
  const TriangleMesh from_final = read_obj(init.transfer_positions_obj);
  if (from_final.num_vertices() != from_rest.num_vertices())
    throw ParameterError(detail::concat("initial_state.transfer: positions_obj '", init.transfer_positions_obj, "' has ",
                                        from_final.num_vertices(), " vertices, rest_obj '", init.transfer_rest_obj,
                                        "' ", from_rest.num_vertices(), "; they must be one mesh (rest and deformed)"));
  double longest_edge = 0.0;
  for (int t = 0; t < from_rest.num_faces(); ++t)
    for (int k = 0; k < 3; ++k)
      longest_edge = std::max(longest_edge, (from_rest.V.row(from_rest.F(t, k)) -
                                             from_rest.V.row(from_rest.F(t, (k + 1) % 3))).norm());
  try {
    return transfer_deformation(from_rest, from_final.V, rest.V, longest_edge);
  } catch (const ParameterError& e) {
    throw ParameterError(detail::concat("initial_state.transfer: ", e.what()));
  }
}
}  // namespace

void mesh_specimen_as_annulus(MeshSpec& mesh, double support_radius, int cells, int segments) {
  if (!(support_radius > 0.0 && support_radius < mesh.radius) || cells < 1 || segments < 3)
    throw ParameterError(detail::concat("mesh_specimen_as_annulus: needs 0 < support_radius < radius (got ",
                                        support_radius, " and ", mesh.radius, " m), cells >= 1 (got ", cells,
                                        "), segments >= 3 (got ", segments, ")"));
  mesh.kind = MeshSpec::Kind::Annulus;
  mesh.inner_radius = support_radius - (mesh.radius - support_radius) / cells;
  mesh.rings = cells + 1;
  mesh.segments = segments;
}

TriangleMesh make_scene_mesh(const MeshSpec& s, std::optional<QuadGrid>* grid) {
  TriangleMesh mesh;
  switch (s.kind) {
    case MeshSpec::Kind::Disk:
    case MeshSpec::Kind::Annulus:
      mesh = s.kind == MeshSpec::Kind::Disk ? make_disk(s.radius, s.rings, s.segments)
                                            : make_annulus(s.inner_radius, s.radius, s.rings, s.segments);
      if (s.grading_radius > 0.0) mesh = grade_disk_radially(mesh, s.grading_radius, s.grading_exponent);
      break;
    case MeshSpec::Kind::Rectangle:
      mesh = make_rectangle(s.width, s.height, s.nx, s.ny, s.pattern);
      if (grid) *grid = quad_grid_view(s.nx, s.ny);
      break;
    case MeshSpec::Kind::Equilateral: mesh = make_equilateral_sheet(s.width, s.height, s.edge_length); break;
    case MeshSpec::Kind::UnstructuredRectangle:
      mesh = make_unstructured_rectangle(s.width, s.height, s.edge_length, s.seed);
      break;
    case MeshSpec::Kind::UnstructuredDisk:
      mesh = make_unstructured_disk(s.radius, s.edge_length, s.seed, s.sizing);
      break;
    case MeshSpec::Kind::Obj: mesh = read_obj(s.path); break;
  }
  validate_mesh(mesh);
  return mesh;
}

std::unique_ptr<BuiltScene> build_scene(const Scene& scene) {
  const auto t0 = std::chrono::steady_clock::now();
  auto b = std::make_unique<BuiltScene>();
  b->rest = make_scene_mesh(scene.mesh, &b->grid);
  b->topology = build_topology(b->rest.F, b->rest.num_vertices());
  b->fixed_vertices = fixed_vertices(scene.constraints, b->rest, b->moving_clamps);
  apply_supports(scene, b->rest, b->topology, b->fixed_vertices, b->clamped_edges);
  std::vector<std::string> ids;
  for (const EnergySpec& e : scene.energies) ids.push_back(e.model);
  const DofLayout layout = objective_layout(ModelContext{b->rest, b->topology, scene.material}, ids);
  b->objective = Objective(layout);
  for (std::size_t k = 0; k < scene.energies.size(); ++k) {
    const EnergySpec& e = scene.energies[k];
    const ModelInfo& model = find_model(e.model);
    if (model.needs_quad_grid && !b->grid)
      throw ParameterError(detail::concat("energies[", k, "].model: ", e.model,
                                          " is a quad-grid model; use mesh.generator \"rectangle\""));
    const ModelContext context{b->rest, b->topology, e.material, b->grid ? &*b->grid : nullptr, &b->clamped_edges};
    if (model.is_force_model())  // no energy: static scenes refuse it, dynamic ones add its forces
      b->objective.add_force_term(model.make_force(context));
    else
      b->objective.add_term(model.make(context));
  }
  for (std::size_t k = 0; k < scene.obstacles.size(); ++k) {
    try {
      b->objective.add_term(make_obstacle_term(scene.obstacles[k].obstacle, b->rest, scene.material,
                                               scene.obstacles[k].barrier));
    } catch (const ParameterError& e) {
      throw ParameterError(detail::concat("obstacles[", k, "]: ", e.what()));
    }
  }
  // Held: the supports' vertices and, for the director shells, the directors of clamped boundary edges (at their
  // rest value 0: kl_director.hpp).
  std::vector<int> held_dofs = vertex_dofs(b->fixed_vertices);
  if (layout.num_scalars > 0)
    for (int e : b->clamped_edges) held_dofs.push_back(layout.num_position_dofs() + e);
  b->dofs = DofMap(layout.num_dofs(), held_dofs);
  // Directors carry no inertia (mass 0) and no dead load: quasi-static unknowns of every step's potential.
  b->masses = layout.with_zero_scalars(scene.material.areal_density * lumped_masses(b->rest, 1.0));
  b->load = layout.with_zero_scalars(dead_load(scene.loads, b->rest, b->masses.head(layout.num_position_dofs())));
  b->start = layout.with_zero_scalars(as_dof_vector(b->rest.V));
  if (!scene.initial_state.positions_obj.empty()) {
    const TriangleMesh start = read_obj(scene.initial_state.positions_obj);
    if (start.num_vertices() != b->rest.num_vertices())
      throw ParameterError(detail::concat("initial_state.positions_obj: '", scene.initial_state.positions_obj, "' has ",
                                          start.num_vertices(), " vertices, the mesh ", b->rest.num_vertices()));
    b->start.head(layout.num_position_dofs()) = as_dof_vector(start.V);
  }
  if (!scene.initial_state.transfer_rest_obj.empty()) {
    b->start.head(layout.num_position_dofs()) = as_dof_vector(transferred_start(scene.initial_state, b->rest));
    // Held vertices stay where the constraints put them (at rest): the other mesh's support edge is a polygon
    // inscribed in this one's, so a held vertex just outside it would otherwise take up a little of the free
    // fabric's displacement and hold the sheet there.
    for (int v : b->fixed_vertices) b->start.segment<3>(3 * v) = b->rest.V.row(v).transpose();
  }
  if (scene.initial_state.perturbation > 0.0) {
    const InitialStateSpec& init = scene.initial_state;
    std::mt19937 rng(init.seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int v = 0; v < b->rest.num_vertices(); ++v) {
      if (b->dofs.is_fixed(3 * v + 2)) continue;
      // Mode n ≥ 1 is deterministic (no seed): the same n-fold start on every mesh, so a refinement study
      // follows one drape; mode 0 draws the random numbers in vertex order, as before.
      const double shape = init.perturbation_mode == 0
                               ? u(rng)
                               : std::cos(init.perturbation_mode * std::atan2(b->start[3 * v + 1], b->start[3 * v]));
      b->start[3 * v + 2] += init.perturbation * shape;
    }
  }
  // A start given by positions alone (an OBJ, a transfer, a perturbation) carries no directors: they are the
  // minimisers at those positions, with the clamped ones held (edge_unknowns.hpp).
  if (layout.num_scalars > 0 && (b->start.head(layout.num_position_dofs()) - as_dof_vector(b->rest.V)).any()) {
    const SolverSummary s = minimise_scalar_unknowns(b->objective, b->start, b->clamped_edges);
    if (!s.usable)
      throw NumericalError(detail::concat("initial_state: the edge directors at the start positions could not be "
                                          "solved for (", to_string(s.status), ": ", s.message, ")"));
  }
  b->build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return b;
}

}  // namespace bendlab
