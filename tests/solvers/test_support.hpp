#pragma once
// Shared helpers of the solver tests: small sheet problems built from the model registry.

#include <memory>
#include <vector>

#include <bendlab/energies/core/objective.hpp>
#include <bendlab/energies/registry.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/topology.hpp>

namespace bendlab::test {

/// A sheet with its topology and two objectives over the same vertices: `internal` (the named membrane and
/// bending models) and `external` (gravity, linear in x, from the material's areal density).
struct SheetProblem {
  TriangleMesh mesh;
  MeshTopology topology;
  Material material;
  std::unique_ptr<Objective> internal, external, total;

  SheetProblem(TriangleMesh m, const Material& mat, const std::vector<std::string>& models = {"stvk", "GH+03"})
      : mesh(std::move(m)), topology(build_topology(mesh.F, mesh.num_vertices())), material(mat) {
    const ModelContext context{mesh, topology, material};
    internal = std::make_unique<Objective>(mesh.num_vertices());
    external = std::make_unique<Objective>(mesh.num_vertices());
    total = std::make_unique<Objective>(mesh.num_vertices());
    for (const std::string& id : models) {
      internal->add_term(find_model(id).make(context));
      total->add_term(find_model(id).make(context));
    }
    external->add_term(find_model("gravity").make(context));
    total->add_term(find_model("gravity").make(context));
  }
  Eigen::VectorXd rest() const { return as_dof_vector(mesh.V); }
};

/// Index of the vertex nearest to p.
inline int nearest_vertex(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  int best = 0;
  for (int v = 1; v < mesh.num_vertices(); ++v)
    if ((mesh.V.row(v).transpose() - p).norm() < (mesh.V.row(best).transpose() - p).norm()) best = v;
  return best;
}

}  // namespace bendlab::test
