#pragma once
/// \file
/// A scene: everything one run needs — the sheet, its material, the energy terms it names (and only those), the
/// supports, the dead loads, the start state, the solve (static) or the integration (dynamic), and what to write.
/// Read from JSON by read_scene (scene_parser.hpp); every field, its unit and its default is in docs/scenes.md.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <bendlab/energies/core/material.hpp>
#include <bendlab/energies/external/obstacle_barrier.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/unstructured.hpp>
#include <bendlab/solvers/clamp_motion.hpp>
#include <bendlab/solvers/solver_options.hpp>
#include <bendlab/solvers/time_integrator.hpp>

namespace bendlab {

/// The rest mesh: a generator with its parameters, or an OBJ file.
struct MeshSpec {
  enum class Kind { Disk, Annulus, Rectangle, Equilateral, UnstructuredRectangle, UnstructuredDisk, Obj };
  Kind kind = Kind::Disk;
  double radius = 0.15;        ///< disk, annulus, unstructured-disk: the outer radius, m
  double inner_radius = 0.08;  ///< annulus: m
  int rings = 15;              ///< disk: rings of vertices (ring k at radius k·radius/rings); annulus: radial cells
  int segments = 6;            ///< disk: vertices on the innermost ring (6: near-equilateral); annulus: on every ring
  /// disk, annulus: rings crowded towards the circle of this radius (m) by `grade_disk_radially`; 0: uniform rings
  double grading_radius = 0.0;
  double grading_exponent = 1.0;  ///< disk, annulus: the grading's exponent p >= 1 (1: uniform)
  double width = 0.5, height = 0.5;  ///< rectangle, equilateral, unstructured-rectangle: m
  int nx = 20, ny = 20;              ///< rectangle: cells
  TriangulationPattern pattern = TriangulationPattern::Regular;  ///< rectangle
  double edge_length = 0.025;        ///< equilateral, unstructured-*: the target edge length (h0), m
  unsigned seed = 1;                 ///< unstructured-*: the random seed of the interior points
  std::optional<RadialSizing> sizing;  ///< unstructured-disk: refinement towards a circle (`RadialSizing`)
  std::string path;                  ///< obj: file (relative paths are relative to the scene file)
};

/// One energy term: a model id of the registry and the material it reads (the scene's, with this term's
/// overrides applied).
struct EnergySpec {
  std::string model;
  Material material;
};

/// Supports. Every listed vertex keeps its start position (all three coordinates).
struct ConstraintSpec {
  std::vector<int> pins;  ///< vertex indices
  struct Disk {
    Eigen::Vector2d center{0.0, 0.0};  ///< m, in the rest xy-plane
    double radius = 0.0;               ///< m: vertices with rest |xy − center| ≤ radius (+1e-9 m) are held
  };
  std::vector<Disk> clamp_disks;
  struct Box {
    Eigen::Vector3d min, max;  ///< m: vertices whose rest position lies in the box (±1e-9 m) are held
    /// A prescribed rigid motion of the held vertices (static solves): over the load steps k = 1..K the clamp
    /// turns by (k/K)·angle about its axis through the pivot and moves by (k/K)·translation
    /// (solvers/clamp_motion.hpp, linear_clamp_motion).
    std::optional<ClampMotion> motion;
  };
  std::vector<Box> clamp_boxes;
  /// Supports by region (docs/scenes.md, "constraints"): what each holds is physics, not a count of rows.
  struct Support {
    enum class Type {
      Clamp,   ///< position and tangent plane held
      Simple,  ///< position held, free to rotate (moment free)
    };
    enum class Region { Boundary, Circle, Box, Vertices };
    Type type = Type::Clamp;
    Region region = Region::Boundary;
    /// Region::Boundary: the boundary loop — kOuterLoop (farthest from the mesh's centroid), kInnerLoop (the
    /// other one of exactly two loops) or an index into MeshTopology::boundary_loops.
    int loop = kOuterLoop;
    Disk circle;                ///< Region::Circle
    Eigen::Vector3d min, max;   ///< Region::Box, m
    std::vector<int> vertices;  ///< Region::Vertices
    static constexpr int kOuterLoop = -1, kInnerLoop = -2;
  };
  std::vector<Support> supports;
};

/// Dead loads: f, constant in x, ramped together by the load factor of load stepping.
struct LoadSpec {
  std::optional<Eigen::Vector3d> gravity;  ///< acceleration g in m/s² on the lumped masses ρ_A Ā/3
  struct Point {
    int vertex;
    Eigen::Vector3d force;  ///< N
  };
  std::vector<Point> point_loads;
  /// Pressure p in Pa on the rest surface, along the rest vertex normals (area-weighted): a dead load, right
  /// for small deflections (plates), not a follower pressure.
  double pressure = 0.0;
};

/// A rigid obstacle as a smooth contact barrier (energies/external/obstacle_barrier.hpp): the sheet's vertices
/// stay outside it, and no solver step passes through it (Newton's step bound).
struct ObstacleSpec {
  Obstacle obstacle;
  ObstacleBarrierOptions barrier;  ///< d̂, the stiffness scaling (|g| from loads.gravity when given)
};

/// The state the solve starts from: the rest state (or given positions), plus an optional small random out-of-plane perturbation of
/// the free vertices that breaks the mesh's symmetry (a perfectly symmetric start can stay on a symmetric
/// saddle: a Cusick drape from an exactly flat, exactly axisymmetric state has no reason to choose its folds).
struct InitialStateSpec {
  /// An OBJ file with the start positions (same vertex count and order as the mesh; its faces are ignored) —
  /// e.g. a previous run's final.obj, to continue from it. Empty: the rest positions.
  std::string positions_obj;
  /// Start from another mesh's solution of the same rest surface (nested iteration: a refined mesh continues a
  /// coarser one's drape, so both are the same equilibrium): `transfer_rest_obj` is that mesh at rest (e.g. its
  /// run's rest.obj), `transfer_positions_obj` its deformed positions (final.obj). Each vertex starts at its rest
  /// position plus the other mesh's displacement at the closest point of its rest surface (`transfer_deformation`,
  /// allowed up to one longest edge of the other mesh away); held vertices stay at rest. Both empty:
  /// unused; not together with positions_obj.
  std::string transfer_rest_obj;
  std::string transfer_positions_obj;
  double perturbation = 0.0;  ///< m: amplitude of the out-of-plane perturbation of the free vertices
  /// 0: z += perturbation·u, u uniform in [−1, 1] per free vertex (seeded). n ≥ 1: z += perturbation·cos(n·φ),
  /// φ = atan2(y, x) of the vertex's start position about the z axis — seeds an n-fold drape (n Cusick nodes),
  /// to follow one equilibrium branch under mesh refinement instead of whichever one a random start falls into.
  int perturbation_mode = 0;
  unsigned seed = 1;  ///< the random generator's seed (perturbation_mode 0 only)
  /// Nested iteration (static solves): the scene is first solved on each of these meshes in turn, coarsest first
  /// — the first from the start above, with the scene's load steps; each next one, and finally the scene's own
  /// mesh, from the previous drape transferred (as `transfer_*`) with the whole load at once. Each is the scene's
  /// `mesh` object with the members of one `initial_state.nested` entry replaced (e.g. {"rings": 8}). The
  /// levels' results are written to nested/level<k>/ of the output and summarised in result.json, with a
  /// Richardson extrapolation of the Cusick drape coefficient when there are three or more meshes. Empty: none.
  std::vector<MeshSpec> nested_meshes;
};

struct StaticSpec {
  SolverOptions solver;
  int load_steps = 1;      ///< the dead loads are applied in this many equal increments (load stepping)
  bool stability = true;   ///< report the smallest Hessian eigenvalues of the result (saddle check)
};

struct DynamicSpec {
  TimeIntegratorOptions integrator;
  int frames = 50;
  int steps_per_frame = 1;
};

/// Scene-specific measurements of the result.
struct CusickSpec {
  Eigen::Vector2d center{0.0, 0.0};  ///< m
  double support_radius = 0.09;      ///< m (the 18 cm support disks of BS 5058)
};

struct OutputSpec {
  bool obj = true;
  bool vtk = true;
  bool frames = true;  ///< dynamic runs: frames/frame_NNNN.{obj,vtk}
  std::optional<CusickSpec> cusick;
};

struct Scene {
  std::string name;
  std::string description;
  MeshSpec mesh;
  Material material;
  std::vector<EnergySpec> energies;
  ConstraintSpec constraints;
  LoadSpec loads;
  std::vector<ObstacleSpec> obstacles;
  InitialStateSpec initial_state;
  std::optional<StaticSpec> static_solve;  ///< exactly one of static_solve and dynamics is set
  std::optional<DynamicSpec> dynamics;
  OutputSpec outputs;
};

}  // namespace bendlab
