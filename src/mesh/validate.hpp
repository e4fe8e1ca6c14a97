#pragma once
/// \file
/// Checks that a triangle mesh is something every other part of bendlab can work on: finite coordinates, indices
/// in range, non-degenerate faces, no duplicate faces, a consistently oriented 2-manifold (with or without
/// boundary).

#include <optional>
#include <string>
#include <vector>

#include <bendlab/mesh/triangle_mesh.hpp>

namespace bendlab {

/// A face is degenerate ("zero area") when |(x1 − x0) × (x2 − x0)| ≤ kZeroAreaTolerance · ℓ², with ℓ its longest
/// edge. The left side over ℓ² is the face's height above its longest edge divided by that edge: a dimensionless
/// shape measure, not an area in m², so the same mesh passes or fails whether it is given in metres or in
/// micrometres (it is evaluated on rescaled edges, so coordinates near 1e±300 do not overflow).
inline constexpr double kZeroAreaTolerance = 1e-14;

/// What `find_mesh_problem` can find, in the order it looks for them.
enum class MeshProblemKind {
  EmptyMesh,                ///< no vertices or no faces
  NonFiniteCoordinate,      ///< a NaN or ±Inf coordinate
  IndexOutOfRange,          ///< a face refers to a vertex index outside [0, #V)
  RepeatedVertex,           ///< a face uses one vertex twice (degenerate by index)
  ZeroAreaFace,             ///< a face with (numerically) zero area, see kZeroAreaTolerance
  DuplicateFace,            ///< two faces on the same set of three vertices (either orientation)
  NonManifoldEdge,          ///< an edge with more than two incident faces
  InconsistentOrientation,  ///< two faces traverse their shared edge in the same direction
  NonManifoldVertex,        ///< the faces around a vertex form more than one fan
};

/// The name of a problem kind, e.g. "non-manifold edge".
std::string to_string(MeshProblemKind kind);

/// The first problem found in a mesh.
struct MeshProblem {
  MeshProblemKind kind;
  /// A complete sentence: the offending face(s) / vertex by index, what is wrong, and what would be valid.
  std::string message;
  /// The faces involved, by index into F (empty for EmptyMesh and NonFiniteCoordinate).
  std::vector<int> faces;
  /// The vertex involved, or −1 when the problem is not about one vertex.
  int vertex = -1;
};

/// Looks for the first problem of `mesh`, checking the kinds in the order of MeshProblemKind (so that, e.g., an
/// index out of range is reported before the topology checks that would trip over it); within one kind, the
/// lowest-numbered element is reported. O(#F log #F).
///
/// Unreferenced vertices (referenced by no face) are *allowed*: OBJ exporters often leave them, and they are
/// harmless for topology. They carry no elastic energy, so a static solve must pin them (or the caller remove
/// them); `MeshTopology` gives them an empty one-ring.
///
/// \param mesh  positions V (#V by 3, metres) and faces F (#F by 3)
/// \return the problem, or std::nullopt when the mesh is valid
std::optional<MeshProblem> find_mesh_problem(const TriangleMesh& mesh);

/// Throws MeshError with the message of `find_mesh_problem(mesh)` if the mesh has a problem; returns otherwise.
/// \param mesh  positions V (#V by 3, metres) and faces F (#F by 3)
void validate_mesh(const TriangleMesh& mesh);

}  // namespace bendlab
