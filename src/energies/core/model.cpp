#include <bendlab/energies/core/model.hpp>

namespace bendlab {

std::vector<std::array<int, 4>> hinge_stencils(const MeshTopology& topology) {
  std::vector<std::array<int, 4>> stencils;
  stencils.reserve(topology.hinges.size());
  for (const Hinge& h : topology.hinges) stencils.push_back({h.v0, h.v1, h.v2, h.v3});
  return stencils;
}

std::vector<std::array<int, 3>> face_stencils(const TriangleMesh& mesh) {
  std::vector<std::array<int, 3>> stencils(mesh.num_faces());
  for (int f = 0; f < mesh.num_faces(); ++f) stencils[f] = {mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2)};
  return stencils;
}

}  // namespace bendlab
