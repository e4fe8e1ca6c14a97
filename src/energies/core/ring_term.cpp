#include <bendlab/energies/core/ring_term.hpp>

#include <algorithm>

namespace bendlab {

void require_nondegenerate_ring(const OneRing<double>& ring) {
  for (int k = 0; k < ring.num_faces(); ++k) {
    const Eigen::Vector3d a = ring.first(k) - ring.center, b = ring.second(k) - ring.center;
    const double area = 0.5 * a.cross(b).norm();
    const double longest = std::max({a.squaredNorm(), b.squaredNorm(), (b - a).squaredNorm()});
    if (!(area > 1e-10 * longest))
      throw Error(detail::concat("rest face ", k, " of the ring (between neighbours ", k, " and ",
                                 (k + 1) % ring.valence(), ") is degenerate (area ", area,
                                 " m^2 <= 1e-10 x longest edge^2)"));
  }
}

OneRing<double> relative_ring(const MeshTopology& topology, const Eigen::VectorXd& x, int v,
                              std::vector<Eigen::Vector3d>& storage) {
  const std::vector<int>& ring = topology.one_rings[v];
  const Eigen::Vector3d centre = x.segment<3>(3 * v);
  storage.resize(ring.size());
  for (std::size_t k = 0; k < ring.size(); ++k) storage[k] = x.segment<3>(3 * ring[k]) - centre;
  return OneRing<double>{Eigen::Vector3d::Zero(), std::span<const Eigen::Vector3d>(storage.data(), storage.size()),
                         !topology.is_boundary_vertex[v]};
}

std::vector<int> ring_vertices(const MeshTopology& topology) {
  std::vector<int> vertices;
  for (int v = 0; v < static_cast<int>(topology.one_rings.size()); ++v)
    if (topology.one_rings[v].size() >= 2) vertices.push_back(v);
  return vertices;
}

}  // namespace bendlab
