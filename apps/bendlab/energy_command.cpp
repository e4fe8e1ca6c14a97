#include <algorithm>
#include <iostream>

#include <nlohmann/json.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/core/objective.hpp>
#include <bendlab/energies/registry.hpp>
#include <bendlab/mesh/obj_io.hpp>
#include <bendlab/mesh/quad_grid_detection.hpp>
#include <bendlab/mesh/topology.hpp>
#include <bendlab/solvers/edge_unknowns.hpp>

#include "commands.hpp"

namespace bendlab::app {

namespace {
struct EnergyOptions {
  std::string model, rest, mesh;
  MaterialOptions material;
  bool json = false;
};
}  // namespace

Command add_energy_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "energy", "energy (J) and gradient norm (J/m) of one model on a deformed mesh, relative to a rest mesh");
  auto o = std::make_shared<EnergyOptions>();
  command->add_option("--model", o->model, "model id (see `bendlab models`)")->required();
  command->add_option("--rest", o->rest, "rest-state mesh (OBJ, metres)")->required()->check(CLI::ExistingFile);
  command->add_option("--mesh", o->mesh, "deformed mesh (OBJ, same connectivity)")->required()->check(CLI::ExistingFile);
  o->material.add_to(*command);
  command->add_flag("--json", o->json, "print JSON");
  return {command, [o] {
            const ModelInfo& model = find_model(o->model);
            const Material material = o->material.resolve();
            const TriangleMesh rest = read_obj(o->rest);
            const TriangleMesh deformed = read_obj(o->mesh);
            if (deformed.num_vertices() != rest.num_vertices() || deformed.F != rest.F)
              throw MeshError(detail::concat("--mesh ", o->mesh, " (", deformed.num_vertices(), " vertices, ",
                                             deformed.num_faces(), " faces) does not have the connectivity of --rest ",
                                             o->rest, " (", rest.num_vertices(), " vertices, ", rest.num_faces(),
                                             " faces): the same faces in the same order are required"));
            const MeshTopology topology = build_topology(rest.F, rest.num_vertices());
            // The grid (thread) models need the rest mesh's quad grid: recognised from make_rectangle's layout.
            const std::optional<QuadGrid> grid = find_quad_grid(rest);
            const Objective objective =
                make_objective(ModelContext{rest, topology, material, grid ? &*grid : nullptr}, {model.id});
            if (model.is_force_model()) {
              // No energy exists: report the forces instead of a number that would look like one.
              Eigen::VectorXd f;
              objective.forces(as_dof_vector(deformed.V), f);
              double max_vertex = 0.0;
              for (int v = 0; v < rest.num_vertices(); ++v) max_vertex = std::max(max_vertex, f.segment<3>(3 * v).norm());
              if (o->json) {
                std::cout << nlohmann::json{{"model", model.id}, {"energy_J", nullptr}, {"force_model", true},
                                            {"force_norm_N", f.norm()}, {"max_vertex_force_N", max_vertex},
                                            {"vertices", rest.num_vertices()}, {"faces", rest.num_faces()}}
                                 .dump(2)
                          << "\n";
              } else {
                std::cout.precision(10);
                std::cout << "model " << model.id << " is a force model and has no energy: |force| " << f.norm()
                          << " N, largest vertex force " << max_vertex << " N (" << rest.num_vertices()
                          << " vertices, " << rest.num_faces() << " faces)\n";
              }
              return 0;
            }
            // An OBJ carries positions only: a director model's energy is the minimum over its edge directors at
            // those positions (all free), and the gradient is that of the positions.
            const DofLayout& layout = objective.layout();
            Eigen::VectorXd x = layout.with_zero_scalars(as_dof_vector(deformed.V));
            std::string directors;
            if (layout.num_scalars > 0) {
              const SolverSummary s = minimise_scalar_unknowns(objective, x);
              if (!s.converged())
                throw NumericalError(detail::concat("energy: the ", layout.num_scalars, " edge directors of ",
                                                    model.id, " at the given positions did not converge (",
                                                    to_string(s.status), ": ", s.message, ")"));
              directors = detail::concat(layout.num_scalars, " edge directors minimised at the given positions (",
                                         s.iterations, " Newton iterations)");
            }
            Eigen::VectorXd g;
            const double energy = objective.gradient(x, g);
            const double gradient_norm = layout.positions(g).norm();
            if (o->json) {
              nlohmann::json out{{"model", model.id}, {"energy_J", energy}, {"gradient_norm_J_per_m", gradient_norm},
                                 {"vertices", rest.num_vertices()}, {"faces", rest.num_faces()}};
              if (layout.num_scalars > 0) out["edge_directors"] = directors;
              std::cout << out.dump(2) << "\n";
            } else {
              std::cout.precision(10);
              std::cout << "model " << model.id << ": energy " << energy << " J, |gradient| " << gradient_norm
                        << " J/m (" << rest.num_vertices() << " vertices, " << rest.num_faces() << " faces)\n";
              if (layout.num_scalars > 0) std::cout << directors << "\n";
            }
            return 0;
          }};
}

}  // namespace bendlab::app
