#include <filesystem>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include <bendlab/mesh/face_areas.hpp>
#include <bendlab/common/error.hpp>
#include <bendlab/energies/calibration.hpp>
#include <bendlab/energies/core/objective.hpp>
#include <bendlab/energies/registry.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/obj_io.hpp>
#include <bendlab/mesh/topology.hpp>
#include <bendlab/mesh/vtk_writer.hpp>

#include <bendlab/scene/output_directory.hpp>

#include "commands.hpp"

namespace bendlab::app {

namespace {
struct RollOptions {
  std::string out = "out";
  std::string pattern = "equilateral";
  int n = 32;
  double radius = 0.5;
  std::string model = "GH+03";
  MaterialOptions material;
};

// Per-face energy density (J/m²) of a term: each element's energy shared equally among the faces it touches
// (a hinge: its two faces; a triangle: itself), divided by the face's rest area.
Eigen::VectorXd face_energy_density(const TermBase& term, const Eigen::VectorXd& x, const TriangleMesh& rest,
                                    const MeshTopology& topology) {
  const Eigen::VectorXd e = term.element_values(x);
  Eigen::VectorXd density = Eigen::VectorXd::Zero(rest.num_faces());
  const ElementList list = term.elements();
  if (list.stencil_size == 4) {
    for (int k = 0; k < list.num_elements; ++k) {
      density[topology.hinges[k].f0] += 0.5 * e[k];
      density[topology.hinges[k].f1] += 0.5 * e[k];
    }
  } else {
    density = e;
  }
  return density.cwiseQuotient(face_areas(rest));
}
}  // namespace

Command add_roll_demo_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "roll", "roll a flat 1 m x 1 m sheet onto a cylinder, compare the bending model's energy with the Kirchhoff "
              "value (D/2)(1/R^2)*Area, and write the meshes (OBJ) and per-face energy densities (VTK)");
  auto o = std::make_shared<RollOptions>();
  command->add_option("--out", o->out, "output directory")->capture_default_str();
  command->add_option("--pattern", o->pattern, "regular, alternating, criss-cross, jittered or equilateral")
      ->capture_default_str();
  command->add_option("--n", o->n, "cells per side (equilateral: edge length 1/n m)")->capture_default_str();
  command->add_option("--radius", o->radius, "cylinder radius R in m")->capture_default_str();
  command->add_option("--model", o->model, "bending model id")->capture_default_str();
  o->material.add_to(*command);
  return {command, [o] {
            if (o->n < 2 || o->n > 1024) throw ParameterError(detail::concat("roll: --n ", o->n, " outside [2, 1024]"));
            const ModelInfo& bending = find_model(o->model);
            const Material material = o->material.resolve();
            const TriangleMesh rest = calibration_sheet(o->pattern, o->n);
            const MeshTopology topology = build_topology(rest.F, rest.num_vertices());
            const ModelContext context{rest, topology, material};
            Objective objective(rest.num_vertices());
            objective.add_term(bending.make(context));
            objective.add_term(find_model("stvk").make(context));
            const CylinderCalibration c = cylinder_calibration(bending, rest, material, o->radius, 0.0);
            const TriangleMesh rolled{roll_onto_cylinder(rest.V, o->radius, 0.0), rest.F};
            const Eigen::VectorXd x = as_dof_vector(rolled.V);
            Eigen::VectorXd g;
            objective.gradient(x, g);

            create_output_directory(o->out);
            const std::string dir = o->out + "/";
            write_obj(dir + "rest.obj", rest);
            write_obj(dir + "rolled.obj", rolled);
            VtkFields fields;
            fields.face_scalars.emplace_back("bending_energy_density_J_per_m2",
                                             face_energy_density(*objective.terms()[0], x, rest, topology));
            fields.face_scalars.emplace_back("membrane_energy_density_J_per_m2",
                                             face_energy_density(*objective.terms()[1], x, rest, topology));
            fields.vertex_vectors.emplace_back("force_N", -as_positions(g));
            write_vtk(dir + "rolled.vtk", rolled, fields);
            const std::vector<double> terms = objective.term_values(x);
            const nlohmann::json result{{"model", bending.id},
                                        {"pattern", o->pattern},
                                        {"n", o->n},
                                        {"radius_m", o->radius},
                                        {"bending_stiffness_N_m", material.bending_stiffness()},
                                        {"bending_energy_J", c.energy},
                                        {"kirchhoff_energy_J", c.kirchhoff_energy},
                                        {"ratio", c.ratio},
                                        {"membrane_energy_J", terms[1]},
                                        {"max_force_N", g.cwiseAbs().maxCoeff()}};
            write_text_file(dir + "result.json", result.dump(2) + "\n");
            std::printf("rolled %s sheet (n = %d, %d vertices) onto R = %g m with %s:\n"
                        "  bending energy %.6e J, Kirchhoff (D/2)(1/R^2)A = %.6e J, ratio %.4f\n"
                        "  membrane energy %.3e J (edges across the bend are chords, shorter than their arcs: strain O((l/R)^2))\n"
                        "  wrote %srest.obj, %srolled.obj, %srolled.vtk, %sresult.json\n",
                        o->pattern.c_str(), o->n, rest.num_vertices(), o->radius, bending.id.c_str(), c.energy,
                        c.kirchhoff_energy, c.ratio, terms[1], dir.c_str(), dir.c_str(), dir.c_str(), dir.c_str());
            return 0;
          }};
}

}  // namespace bendlab::app
