#pragma once
/// \file
/// Scene → the objects a solve needs: the rest mesh, the objective holding exactly the energy terms the scene
/// names ("model only what a scene needs"), the supports as a DofMap, the dead loads as one vector, the start.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <bendlab/energies/core/objective.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/topology.hpp>
#include <bendlab/scene/scene.hpp>
#include <bendlab/solvers/dof_map.hpp>

namespace bendlab {

struct BuiltScene {
  TriangleMesh rest;
  MeshTopology topology;
  std::optional<QuadGrid> grid;        ///< the rectangle generator's quad grid (grid models need it)
  Objective objective{0};              ///< the named energy terms, in scene order
  std::vector<int> fixed_vertices;     ///< sorted, unique
  /// Boundary edges held by a clamp support (sorted; their directors are held when the objective has them).
  std::vector<int> clamped_edges;
  /// The clamp boxes that move (constraints.clamp_boxes[k].motion): their vertices and rest positions.
  struct MovingClamp {
    ClampMotion motion;
    std::vector<int> vertices;
    Eigen::MatrixXd rest_positions;  ///< #vertices by 3, m
  };
  std::vector<MovingClamp> moving_clamps;
  DofMap dofs;
  /// The vectors below have objective.num_dofs() entries: positions, then the edge directors (dof_layout.hpp).
  Eigen::VectorXd load;                ///< dead loads f (N per DOF): E_total = E(x) − fᵀx; 0 on directors
  Eigen::VectorXd masses;              ///< lumped masses per DOF (kg), ρ_A Ā/3 per vertex; 0 on directors
  Eigen::VectorXd start;               ///< x0: rest positions plus the initial perturbation (m), directors (rad)
  double build_seconds = 0.0;
};

/// The Cusick specimen of `mesh` (its `radius`, its `grading`) meshed instead as the polar-lattice annulus of
/// docs/scenes.md ("Drape convergence"): `cells` radial cells of the `annulus` generator from the support edge
/// (radius `support_radius`, m) to the rim, one more inside the edge for the clamp's second row, `segments`
/// vertices per ring. Sets kind, inner_radius, rings and segments. Throws ParameterError unless
/// 0 < support_radius < radius, cells >= 1 and segments >= 3.
void mesh_specimen_as_annulus(MeshSpec& mesh, double support_radius, int cells, int segments);

/// The rest mesh of a MeshSpec (validated; MeshError/FileError with the reason).
TriangleMesh make_scene_mesh(const MeshSpec& spec, std::optional<QuadGrid>* grid = nullptr);

/// Builds everything; throws ParameterError naming the scene field when the scene does not fit its mesh (a pin
/// index out of range, a clamp region that holds no vertex, a grid model on a mesh without a quad grid).
std::unique_ptr<BuiltScene> build_scene(const Scene& scene);

}  // namespace bendlab
