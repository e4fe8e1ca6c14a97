#pragma once
/// \file
/// What a model factory receives, and the stencil lists shared by models of the same stencil kind.

#include <array>
#include <memory>
#include <vector>

#include <bendlab/energies/core/material.hpp>
#include <bendlab/energies/core/term.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/topology.hpp>
#include <bendlab/mesh/triangle_mesh.hpp>

namespace bendlab {

/// Everything a model needs to build its term: the rest mesh (its positions are the rest state), its topology,
/// the material and, for the grid (thread) models only, the structured quad-grid view of the mesh.
struct ModelContext {
  const TriangleMesh& rest;
  const MeshTopology& topology;
  const Material& material;
  /// The quad grid of a rectangle mesh (mesh/generators.hpp, quad_grid_view); null when the mesh has none.
  /// Grid models throw ParameterError when it is null.
  const QuadGrid* grid = nullptr;
  /// Boundary edges (indices into topology.edges) held by a clamp: position and tangent plane. Only the models
  /// that can express a clamp on a boundary edge read it (ModelInfo::boundary_clamp, registry.hpp: the director
  /// shells); null or empty when no boundary edge is clamped.
  const std::vector<int>* clamped_edges = nullptr;
};

/// One stencil per interior edge: (v0, v1, v2, v3) as in Hinge (edge v0–v1, apexes v2, v3).
std::vector<std::array<int, 4>> hinge_stencils(const MeshTopology& topology);

/// One stencil per face: its three vertices in face order.
std::vector<std::array<int, 3>> face_stencils(const TriangleMesh& mesh);

}  // namespace bendlab
