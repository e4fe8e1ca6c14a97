#pragma once
/// \file
/// Moving a deformed state from one mesh of a surface to another mesh of the same rest surface — the start of a
/// nested-iteration refinement study, where each finer mesh starts from the coarser mesh's converged solution
/// and therefore follows the same equilibrium branch (a fresh perturbed start may fall into another one).

#include <Eigen/Core>

#include <bendlab/mesh/triangle_mesh.hpp>

namespace bendlab {

/// The closest point of triangle (a, b, c) to p, as barycentric coordinates (wa, wb, wc), each in [0, 1] and
/// summing to 1 (the point is wa·a + wb·b + wc·c). A degenerate triangle (collinear or coincident corners) is
/// handled: its closest point lies on an edge or at a corner.
Eigen::Vector3d closest_point_barycentric(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& c);

/// The deformation of `from_rest` (its positions in `from_deformed`, same vertex order) carried to the rest
/// positions `to_rest` of another mesh: row i is to_rest(i) + Σ_k w_k·u(F(t, k)), where u = from_deformed −
/// from_rest is the source mesh's displacement, t the triangle of `from_rest` closest to to_rest(i) and w the
/// barycentric coordinates of the closest point in it. The displacement (not the position) is interpolated so
/// that a vertex that is off the source surface — a finer disk's rim outside a coarser one's inscribed polygon —
/// keeps its own rest position where the source does not move (a clamp stays exactly at rest). On the source
/// surface the map is the piecewise-linear interpolant of the deformation: it reproduces any affine deformation
/// to round-off, and the source's positions wherever a target vertex coincides with a source vertex.
///
/// Inputs: from_rest (#V×3 m, #F×3), from_deformed (#V×3 m), to_rest (#V'×3 m); `max_distance` (m, ≥ 0): the
/// largest distance allowed between a row of to_rest and the surface of from_rest. A vertex farther away means
/// the two meshes do not discretise the same rest surface, and the call throws ParameterError naming the vertex
/// and its distance. Cost O(#V'·#F) (a brute-force search with bounding-box rejection).
Positions transfer_deformation(const TriangleMesh& from_rest, const Positions& from_deformed, const Positions& to_rest,
                               double max_distance);

}  // namespace bendlab
