#pragma once
/// \file
/// Where a point of a Loop-subdivision limit surface comes from: for a point (v, w) of a mesh face, the control
/// vertices it depends on and the constant weights that give the limit position and its first and second
/// parametric derivatives as linear combinations of them (Loop 1987; Cirak, Ortiz & Schröder, IJNME 47, 2000).
///
/// **Parametrisation.** Face f = (F(f,0), F(f,1), F(f,2)) has its corners at (v, w) = (0,0), (1,0), (0,1).
///
/// **Irregular vertices (valence ≠ 6): local subdivision.** The face's control net (every face incident to one of
/// its corners) is Loop-subdivided, the weights of each new vertex tracked as a linear combination of the original
/// control vertices, until the point lies in a child triangle whose three corners have valence 6; that child is a
/// regular patch (loop_basis.hpp), evaluated at the rescaled point, with each derivative order scaled by the
/// child's size factor (±2 per level). Chosen over Stam's eigen-decomposition because it needs no per-valence
/// eigen-structure tables, handles faces with two or three irregular corners (the centroid lies in the central
/// child, whose corners are edge points of valence 6, after one step whatever the corner valences) and is exact
/// at every point except an irregular vertex itself, where no quadrature point lies. Cost: rest time only.
///
/// **Boundaries: point-reflected ghost vertices, eliminated.** A corner of f on the mesh boundary has an open
/// fan. It is closed by a ghost vertex across each of its two boundary edges, g = x_p + x_q − x_a (the point
/// reflection of the edge's apex a through the edge midpoint; the rule of Cirak et al. 2000 and of libMesh's
/// subdivision ghosts), plus one ghost face joining the two ghosts at the corner. Ghosts are not DOFs: their
/// weights are those linear combinations, so the stencil holds mesh vertices only. The reflection reproduces
/// affine fields, so flat and rigidly moved sheets stay exact; a boundary vertex of valence 4 (a straight edge
/// of a structured mesh) gets valence 6, corners 4 or 5 (then irregular, by local subdivision).

#include <vector>

#include <Eigen/Core>

#include <bendlab/mesh/topology.hpp>
#include <bendlab/mesh/triangle_mesh.hpp>

namespace bendlab {

/// The limit-surface weights of one point of a face.
struct LimitPointWeights {
  /// Mesh vertex indices of the control stencil, increasing.
  std::vector<int> vertices;
  /// 6 × vertices.size(): rows r, r_v, r_w, r_vv, r_vw, r_ww; r(v,w) = Σ_k weights(0,k) x_{vertices[k]} (m),
  /// derivatives per unit parameter. Rows 1–5 sum to zero (exactly reproduced constants).
  Eigen::Matrix<double, 6, Eigen::Dynamic> weights;
  /// Subdivision steps taken before the point lay in a regular patch (0 for a regular face).
  int subdivision_levels = 0;
};

/// The limit-surface weights at parameter (v, w) of face `face` of `mesh` (topology `topology` of the same mesh).
/// Throws MeshError naming the face when (v, w) is outside the triangle, when a corner has valence > 12 (or a
/// boundary corner is not a simple fan), when (v, w) is an irregular corner itself (no patch contains it and its
/// parametric derivatives are singular: its position is loop_vertex_limit_position's), or when the point is so
/// close to an irregular vertex that 12 subdivision steps do not separate it.
LimitPointWeights loop_limit_point(const TriangleMesh& mesh, const MeshTopology& topology, int face, double v,
                                   double w);

/// The limit position of a mesh vertex as weights on the mesh vertices (ascending `vertices`, one row `weights`):
/// Loop's limit mask x∞ = (1 − nχ) x + χ Σ ring, χ = 1/(n + 3/(8β)), β the vertex rule's weight (subdivide), over
/// the vertex's closed fan — the ring of an interior vertex, or of a boundary vertex closed by the ghosts of
/// loop_limit_point (valence = ring + 2). Exact at every valence (the left eigenvector of the subdivision matrix
/// for eigenvalue 1); at valence 6 it is loop_limit_point at the corner, (6x + Σ ring)/12. Throws what
/// loop_limit_point throws for the vertex's fan (valence > 12, not a simple fan).
struct LimitPositionWeights {
  std::vector<int> vertices;
  Eigen::RowVectorXd weights;  ///< sums to 1
};
LimitPositionWeights loop_vertex_limit_position(const TriangleMesh& mesh, const MeshTopology& topology, int vertex);

}  // namespace bendlab
