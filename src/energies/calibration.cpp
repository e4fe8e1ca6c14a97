#include <bendlab/mesh/face_areas.hpp>
#include <bendlab/energies/calibration.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>

#include <Eigen/Geometry>

#include <bendlab/common/error.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/topology.hpp>

namespace bendlab {

Positions roll_onto_cylinder(const Positions& flat, double radius, double bend_direction) {
  if (!(radius > 0.0) || !std::isfinite(radius))
    throw ParameterError(detail::concat("roll_onto_cylinder: radius = ", radius, " must be finite and > 0 (m)"));
  const Eigen::RowVector3d centroid = flat.colwise().mean();
  const Eigen::RowVector3d d(std::cos(bend_direction), std::sin(bend_direction), 0.0);
  const Eigen::RowVector3d axis(-d[1], d[0], 0.0);
  const Eigen::RowVector3d up(0.0, 0.0, 1.0);
  Positions rolled(flat.rows(), 3);
  for (int i = 0; i < flat.rows(); ++i) {
    const Eigen::RowVector3d p = flat.row(i) - centroid;
    const double s = p.dot(d);
    const double t = p.dot(axis);
    rolled.row(i) = centroid + t * axis + radius * std::sin(s / radius) * d + radius * (1.0 - std::cos(s / radius)) * up;
  }
  return rolled;
}

namespace {
// −Σ_k f(x(t_k+½))·(x(t_k+1) − x(t_k)) over `steps` equal steps of t ∈ [0, 1] along the path x(t).
template <class Path>
double path_work(const ModelInfo& model, const TriangleMesh& flat, const Material& material, int steps,
                 const Path& path) {
  if (!model.is_force_model())
    throw ParameterError(detail::concat("model ", model.id, " has an energy: its work along a path is the energy "
                                        "difference; this measurement is for force models"));
  BENDLAB_REQUIRE(steps >= 1, "steps = ", steps, " must be >= 1");
  const MeshTopology topology = build_topology(flat.F, flat.num_vertices());
  const Objective objective = make_objective(ModelContext{flat, topology, material}, {model.id});
  double work = 0.0;
  Eigen::VectorXd f;
  Eigen::VectorXd previous = path(0.0);
  for (int k = 0; k < steps; ++k) {
    const Eigen::VectorXd next = path(static_cast<double>(k + 1) / steps);
    objective.forces(path((k + 0.5) / steps), f);
    work -= f.dot(next - previous);
    previous = next;
  }
  return work;
}
}  // namespace

double cylinder_rolling_work(const ModelInfo& model, const TriangleMesh& flat, const Material& material,
                             double radius, double bend_direction, int steps) {
  return path_work(model, flat, material, steps, [&](double t) {
    return t == 0.0 ? as_dof_vector(flat.V) : as_dof_vector(roll_onto_cylinder(flat.V, radius / t, bend_direction));
  });
}

double straight_path_work(const ModelInfo& model, const TriangleMesh& flat, const Material& material,
                          double radius, double bend_direction, int steps) {
  const Eigen::VectorXd x0 = as_dof_vector(flat.V);
  const Eigen::VectorXd x1 = as_dof_vector(roll_onto_cylinder(flat.V, radius, bend_direction));
  return path_work(model, flat, material, steps, [&](double t) { return Eigen::VectorXd((1.0 - t) * x0 + t * x1); });
}

Positions small_deflection_cylinder(const Positions& flat, double radius, double bend_direction) {
  if (!(radius > 0.0) || !std::isfinite(radius))
    throw ParameterError(detail::concat("small_deflection_cylinder: radius = ", radius, " must be finite and > 0 (m)"));
  const Eigen::RowVector3d centroid = flat.colwise().mean();
  const Eigen::RowVector3d d(std::cos(bend_direction), std::sin(bend_direction), 0.0);
  Positions bent = flat;
  for (int i = 0; i < flat.rows(); ++i) {
    const double s = (flat.row(i) - centroid).dot(d);
    bent(i, 2) += s * s / (2.0 * radius);
  }
  return bent;
}

Positions calibration_cylinder(const ModelInfo& model, const Positions& flat, double radius, double bend_direction) {
  return model.small_deflection ? small_deflection_cylinder(flat, radius, bend_direction)
                                          : roll_onto_cylinder(flat, radius, bend_direction);
}

CylinderCalibration cylinder_calibration(const ModelInfo& model, const TriangleMesh& flat,
                                         const Material& material, double radius, double bend_direction,
                                         const QuadGrid* grid, const ScalarUnknownSolver& solve_scalars) {
  const double area = face_areas(flat).sum();
  CylinderCalibration c;
  if (model.is_force_model()) {
    // 64 midpoint steps: the quadrature error is ~3e-6 relative (second order: 64 and 128 steps differ by
    // ≤ 8e-6 on the tested sheets, tests/energies/bending/bridson_force.cpp), below the table's 4 digits.
    c.energy = cylinder_rolling_work(model, flat, material, radius, bend_direction, 64);
  } else if (model.edge_unknowns) {
    if (!solve_scalars)
      throw ParameterError(detail::concat("model ", model.id, " has edge directors: its energy on the rolled sheet "
                                          "needs them solved for; pass a ScalarUnknownSolver "
                                          "(solvers/edge_unknowns.hpp)"));
    const MeshTopology topology = build_topology(flat.F, flat.num_vertices());
    const Objective objective = make_objective(ModelContext{flat, topology, material, grid}, {model.id});
    Eigen::VectorXd x = objective.layout().with_zero_scalars(
        as_dof_vector(calibration_cylinder(model, flat.V, radius, bend_direction)));
    solve_scalars(objective, x);
    c.energy = objective.value(x);
  } else {
    const MeshTopology topology = build_topology(flat.F, flat.num_vertices());
    const std::unique_ptr<TermBase> term = model.make(ModelContext{flat, topology, material, grid});
    c.energy = term->value(as_dof_vector(calibration_cylinder(model, flat.V, radius, bend_direction)));
  }
  c.kirchhoff_energy = 0.5 * material.bending_stiffness() / (radius * radius) * area;
  c.ratio = c.energy / c.kirchhoff_energy;
  return c;
}

TriangleMesh calibration_sheet(const std::string& pattern, int n) {
  if (pattern == "equilateral") return make_equilateral_sheet(1.0, 1.0, 1.0 / n);
  return make_rectangle(1.0, 1.0, n, n, pattern_from_string(pattern), 0.25, /*seed=*/7);
}

std::optional<QuadGrid> calibration_grid(const std::string& pattern, int n) {
  if (pattern == "equilateral") return std::nullopt;
  return quad_grid_view(n, n);
}

std::string cylinder_calibration_table(const ModelInfo& model, const Material& material,
                                       const std::vector<int>& resolutions, const ScalarUnknownSolver& solve_scalars) {
  BENDLAB_REQUIRE(resolutions.size() >= 2 && resolutions.back() == 2 * resolutions[resolutions.size() - 2],
                  "the last two resolutions must double for the extrapolation");
  constexpr double kRadius = 0.5;
  std::string out = "| pattern | bend direction |";
  for (int n : resolutions) out += " n = " + std::to_string(n) + " |";
  out += " extrapolated |\n|---|---|";
  for (std::size_t i = 0; i <= resolutions.size(); ++i) out += "---|";
  out += "\n";
  char cell[64];
  // (row label, pattern): grid models see only the grid, so their rows are the two kinds of grid.
  const std::vector<std::pair<std::string, std::string>> rows =
      model.needs_quad_grid ? std::vector<std::pair<std::string, std::string>>{{"quad grid", "regular"},
                                                                                {"jittered grid", "jittered"}}
                             : std::vector<std::pair<std::string, std::string>>{
                                   {"regular", "regular"},         {"alternating", "alternating"},
                                   {"criss-cross", "criss-cross"}, {"jittered", "jittered"},
                                   {"equilateral", "equilateral"}};
  for (const auto& [label, pattern] : rows)
    for (int degrees : {0, 45, 90}) {
      out += "| " + label + " | " + std::to_string(degrees) + "° |";
      std::vector<double> ratios;
      for (int n : resolutions) {
        const std::optional<QuadGrid> grid = calibration_grid(pattern, n);
        ratios.push_back(cylinder_calibration(model, calibration_sheet(pattern, n), material, kRadius,
                                              degrees * std::numbers::pi / 180.0, grid ? &*grid : nullptr,
                                              solve_scalars)
                             .ratio);
        std::snprintf(cell, sizeof cell, " %.4f |", ratios.back());
        out += cell;
      }
      std::snprintf(cell, sizeof cell, " **%.3f** |\n", 2.0 * ratios.back() - ratios[ratios.size() - 2]);
      out += cell;
    }
  return out;
}

}  // namespace bendlab
