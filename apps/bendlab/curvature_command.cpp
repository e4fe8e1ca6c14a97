#include <bendlab/mesh/curvature.hpp>
#include <bendlab/mesh/obj_io.hpp>
#include <bendlab/mesh/topology.hpp>
#include <bendlab/mesh/vtk_writer.hpp>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "commands.hpp"

namespace bendlab::app {

namespace {
struct CurvatureOptions {
  std::string mesh, vtk;
  bool json = false;
};

nlohmann::json stats_json(const CurvatureSummary::Stats& s, bool defined) {
  if (!defined) return nullptr;
  return {
      {"min", s.min}, {"max", s.max}, {"mean", s.mean}, {"rms", s.rms}, {"area_weighted_mean", s.area_weighted_mean}};
}

void print_stats(const char* name, const char* unit, const CurvatureSummary::Stats& s) {
  std::printf("%s (%s): min %.10g, max %.10g, mean %.10g, rms %.10g, area-weighted mean %.10g\n", name, unit, s.min,
              s.max, s.mean, s.rms, s.area_weighted_mean);
}
}  // namespace

Command add_curvature_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "curvature",
      "per-vertex discrete curvatures of a mesh (Meyer et al. 2003: cotangent mean curvature normal over mixed "
      "Voronoi areas, Gaussian curvature by angle defect): mean curvature H and principal curvatures k1 >= k2 in "
      "1/m, Gaussian curvature K in 1/m^2 (coordinates read as metres), and summary statistics. H > 0 where the "
      "surface curves away from its normals (a sphere with outward normals: H = +1/R). Boundary vertices get no "
      "curvature estimate (written as 0, flagged by the `interior` field); Gauss-Bonnet includes their turning "
      "angles. See docs/curvature.md");
  auto o = std::make_shared<CurvatureOptions>();
  command->add_option("MESH", o->mesh, "triangle mesh (OBJ, metres)")->required()->check(CLI::ExistingFile);
  command->add_option("--vtk", o->vtk,
                      "write the mesh with point fields mean_curvature, k1, k2 (1/m), gaussian_curvature (1/m^2), "
                      "mixed_area (m^2), angle_defect (rad), interior (1/0) and vectors mean_curvature_normal "
                      "(2Hn, 1/m), normal, direction1, direction2 to this legacy VTK file");
  command->add_flag("--json", o->json, "print the summary as JSON");
  return {command, [o] {
            const TriangleMesh mesh = read_obj(o->mesh);
            const MeshTopology topology = build_topology(mesh.F, mesh.num_vertices());
            const VertexCurvature c = compute_curvature(mesh, topology);
            const CurvatureSummary s = summarize_curvature(c, mesh, topology);
            if (!o->vtk.empty()) {
              Eigen::VectorXd interior(mesh.num_vertices());
              for (int v = 0; v < mesh.num_vertices(); ++v)
                interior[v] = c.interior[static_cast<std::size_t>(v)] ? 1.0 : 0.0;
              VtkFields fields;
              fields.vertex_scalars = {
                  {"mean_curvature", c.mean},   {"gaussian_curvature", c.gaussian}, {"k1", c.k1},          {"k2", c.k2},
                  {"mixed_area", c.mixed_area}, {"angle_defect", c.angle_defect},   {"interior", interior}};
              fields.vertex_vectors = {{"mean_curvature_normal", c.mean_curvature_normal},
                                       {"normal", c.normal},
                                       {"direction1", c.direction1},
                                       {"direction2", c.direction2}};
              write_vtk(o->vtk, mesh, fields);
            }
            const double two_pi_chi = 2.0 * std::numbers::pi * s.euler_characteristic;
            const bool defined = s.num_interior > 0;
            if (o->json) {
              nlohmann::json out{{"mesh", o->mesh},
                                 {"vertices", s.num_vertices},
                                 {"faces", mesh.num_faces()},
                                 {"interior_vertices", s.num_interior},
                                 {"boundary_vertices", s.num_boundary},
                                 {"unreferenced_vertices", s.num_unreferenced},
                                 {"boundary_loops", s.num_boundary_loops},
                                 {"euler_characteristic", s.euler_characteristic},
                                 {"mean_curvature_per_m", stats_json(s.mean_curvature, defined)},
                                 {"gaussian_curvature_per_m2", stats_json(s.gaussian_curvature, defined)},
                                 {"total_area_m2", s.total_area},
                                 {"integrated_gaussian_curvature_rad", s.integrated_gaussian},
                                 {"boundary_turning_rad", s.boundary_turning},
                                 {"two_pi_chi_rad", two_pi_chi},
                                 {"gauss_bonnet_residual_rad", s.gauss_bonnet_residual}};
              if (!o->vtk.empty()) out["vtk"] = o->vtk;
              std::cout << out.dump(2) << "\n";
            } else {
              std::printf(
                  "%s: %d vertices (%d interior, %d boundary, %d unreferenced), %d faces, %d boundary loops, "
                  "chi = %d, area %.10g m^2\n",
                  o->mesh.c_str(), s.num_vertices, s.num_interior, s.num_boundary, s.num_unreferenced, mesh.num_faces(),
                  s.num_boundary_loops, s.euler_characteristic, s.total_area);
              if (defined) {
                print_stats("mean curvature H", "1/m", s.mean_curvature);
                print_stats("Gaussian curvature K", "1/m^2", s.gaussian_curvature);
              } else {
                std::printf("no interior vertices: no curvature estimates\n");
              }
              std::printf(
                  "Gauss-Bonnet: integral of K dA over interior vertices %.12g rad + boundary turning %.12g rad "
                  "= %.12g; 2*pi*chi = %.12g (residual %.3g)\n",
                  s.integrated_gaussian, s.boundary_turning, s.integrated_gaussian + s.boundary_turning, two_pi_chi,
                  s.gauss_bonnet_residual);
              if (!o->vtk.empty()) std::printf("wrote %s\n", o->vtk.c_str());
            }
            return 0;
          }};
}

}  // namespace bendlab::app
