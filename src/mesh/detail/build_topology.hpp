#pragma once
/// \file
/// Internal: the one pass over the faces that both builds a MeshTopology and finds the topological problems
/// (bad index, repeated vertex, non-manifold edge or vertex, inconsistent orientation), so that
/// `build_topology` and `find_mesh_problem` cannot disagree about what a valid mesh is.

#include <optional>

#include <bendlab/mesh/topology.hpp>
#include <bendlab/mesh/validate.hpp>

namespace bendlab::detail {

/// Builds the topology of F into `out` (overwritten), or returns the first problem found (then `out` is left
/// in an unspecified state). Problem kinds: IndexOutOfRange, RepeatedVertex, NonManifoldEdge,
/// InconsistentOrientation, NonManifoldVertex.
std::optional<MeshProblem> build_topology_or_problem(const Faces& F, int num_vertices, MeshTopology& out);

}  // namespace bendlab::detail
