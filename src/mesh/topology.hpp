#pragma once
/// \file
/// Connectivity of a triangle mesh, built once per mesh: unique edges, edge→face incidence, hinges, boundary
/// edges and loops, ordered vertex one-rings.

#include <array>
#include <vector>

#include <bendlab/mesh/triangle_mesh.hpp>

namespace bendlab {

/// An interior edge with its two incident triangles, in the one orientation every hinge model uses
/// (docs/design.md, "The hinge and its angle"):
///
///            v2
///           /  \    .
///         v0 —— v1        face f0 = (v0, v1, v2)  (as it appears, cyclically, in F)
///           \  /    .      face f1 = (v1, v0, v3)  (as it appears, cyclically, in F)
///            v3
///
/// so the shared edge runs v0 → v1 in f0 and v1 → v0 in f1; v2 and v3 are the apexes opposite the edge.
struct Hinge {
  int v0, v1, v2, v3;  ///< vertex indices: edge (v0, v1), apex of f0, apex of f1
  int f0, f1;          ///< the two faces
  int edge;            ///< index into MeshTopology::edges
};

/// Connectivity of a (validated) manifold triangle mesh.
struct MeshTopology {
  /// #E unique undirected edges, as (i, j) with i < j, sorted lexicographically.
  std::vector<std::array<int, 2>> edges;
  /// For each edge, its incident faces (f_a, f_b); f_b = −1 on a boundary edge. f_a is the face in which the
  /// edge runs i → j when there is one such face (otherwise the single incident face).
  std::vector<std::array<int, 2>> edge_faces;
  /// For each face, its three edges: face_edges[f][k] is the edge opposite corner k (between corners k+1, k+2).
  std::vector<std::array<int, 3>> face_edges;
  /// One hinge per interior edge, in edge order.
  std::vector<Hinge> hinges;
  /// Indices (into `edges`) of the edges with a single incident face.
  std::vector<int> boundary_edges;
  /// Each boundary loop as a vertex cycle, in the direction the boundary edges run in their faces
  /// (the interior lies to the left for counter-clockwise faces).
  std::vector<std::vector<int>> boundary_loops;
  /// For each vertex, its neighbours ordered counter-clockwise about the vertex normal. For a boundary vertex the
  /// ring is a fan that starts and ends on the boundary (first and last neighbour are boundary neighbours).
  std::vector<std::vector<int>> one_rings;
  /// For each vertex, whether it lies on the boundary.
  std::vector<bool> is_boundary_vertex;
  /// For each vertex, its incident faces in the same counter-clockwise order as `one_rings`
  /// (face k lies between one_rings[v][k] and one_rings[v][k+1], cyclically for interior vertices).
  std::vector<std::vector<int>> vertex_faces;
};

/// Builds the topology of F over `num_vertices` vertices.
/// Precondition: the mesh passed `validate_mesh` (manifold, consistently oriented); otherwise throws MeshError.
MeshTopology build_topology(const Faces& F, int num_vertices);

}  // namespace bendlab
