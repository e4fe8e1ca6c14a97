#pragma once
// Shared fixture of the mid-edge shell tests (KL-midedge, the director shells): one face with its three
// neighbouring apexes, folded isometrically about each edge.

#include <Eigen/Geometry>

#include <bendlab/energies/bending/kl_midedge.hpp>

namespace bendlab::test {

/// The patch size, m.
inline constexpr double kMidedgePatch = 0.01;

/// The face q0 = (0,0,0), q1 = (ℓ,0,0), q2 = (0.3ℓ,0.9ℓ,0) and, across edge k, the point reflection of q_k through
/// the edge midpoint moved by 0.1ℓ along the edge (so no neighbour is congruent to the face), turned about the edge
/// by fold[k]: θ_k = fold[k] (an isometric fold). 18 position DOFs (q0, q1, q2, p0, p1, p2).
inline Eigen::VectorXd midedge_patch(const Eigen::Vector3d& fold) {
  constexpr double l = kMidedgePatch;
  const Eigen::Vector3d q[3] = {{0, 0, 0}, {l, 0, 0}, {0.3 * l, 0.9 * l, 0}};
  Eigen::VectorXd x(18);
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d a = q[(k + 1) % 3], b = q[(k + 2) % 3];
    const Eigen::Vector3d t = (b - a).normalized();
    const Eigen::Vector3d p = a + b - q[k] + 0.1 * l * t;
    x.segment<3>(3 * k) = q[k];
    x.segment<3>(9 + 3 * k) = a + Eigen::AngleAxisd(fold[k], t) * (p - a);
  }
  return x;
}

/// The default material's D with Poisson ratio ν.
inline KLMidedge::Params midedge_params(double nu = 0.3) {
  Material m;
  m.poisson_ratio = nu;
  return KLMidedge::Params::from(m);
}

}  // namespace bendlab::test
