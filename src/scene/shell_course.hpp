#pragma once
/// \file
/// The linear shell obstacle course: square Kirchhoff plates (Timoshenko & Woinowsky-Krieger), the Scordelis–Lo
/// roof, the pinched cylinder with rigid diaphragms and the pinched hemisphere with an 18° hole (Belytschko et al.,
/// CMAME 51, 1985; MacNeal & Harder, FEAD 1, 1985), each as a mesh, fixed DOFs, a load and one measured
/// displacement with its published reference value and where that value comes from (`source`). A problem is solved with
/// the `stvk` membrane plus any bending model of the registry, by Newton at a small load factor (the linear response).
/// All problems are full models (no symmetry planes): every model of the registry that can represent free edges
/// and a curved rest state runs on them unchanged. Each problem comes on three meshes (CourseMesh): the regular
/// grid, the jittered grid and an unstructured Delaunay mesh.

#include <string>
#include <vector>

#include <Eigen/Core>

#include <bendlab/energies/core/material.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/triangle_mesh.hpp>

namespace bendlab {

/// The meshes of the course, each with its vertices at the loaded, measured and held points (the problems say how).
enum class CourseMesh {
  Regular,       ///< make_rectangle's Regular pattern (rolled onto the shells: make_cylindrical_panel, make_cylinder,
                 ///< make_spherical_band)
  Jittered,      ///< the same connectivity with the nodes moved (make_rectangle's Jittered pattern, 0.25 of a cell on
                 ///< the plates and the roof; make_jittered_cylinder and make_jittered_spherical_band, 0.15), seed 1
  Unstructured,  ///< a Delaunay mesh of the parameter domain (make_unstructured_rectangle and its shell variants,
                 ///< shell_generators.hpp), seed 1: interior valences 4–9, no grid lines
};

/// "regular", "jittered", "unstructured".
std::string to_string(CourseMesh mesh);

/// The inverse of to_string(CourseMesh); throws ParameterError listing the valid names for any other string.
CourseMesh course_mesh_from_string(const std::string& name);

/// How the square plate is held along its four edges.
enum class PlateSupport {
  Simple,        ///< the boundary vertices' positions held, rotations free (directors free): simply supported
  ClampTwoRows,  ///< the position-only clamp: the plate enlarged by a cell all round and every vertex outside the
                 ///< open plate held, so the first cell row beyond the edge is fixed flat (dof_map.hpp)
  ClampEdges,    ///< the director shells' clamp (ModelInfo::boundary_clamp): the boundary vertices held and every
                 ///< boundary edge clamped (ShellProblem::clamped_edges: directors held at rest, the tangent plane
                 ///< held with one row of vertices)
};

/// The clamp a bending model expresses: ClampEdges for a model with ModelInfo::boundary_clamp (the director shells),
/// ClampTwoRows for every other. Throws ParameterError for an unknown id.
PlateSupport plate_clamp_for(const std::string& model_id);

/// One problem of the course at one resolution.
struct ShellProblem {
  std::string name;          ///< e.g. "scordelis-lo"
  std::string pattern;       ///< the mesh, to_string(CourseMesh): "regular", "jittered", "unstructured"
  int resolution = 0;        ///< the mesh parameter n (cells along a side of the reference quarter/eighth)
  TriangleMesh mesh;         ///< rest state (curved for the shells)
  Material material;         ///< E, ν, h (SI or the benchmark's consistent units)
  std::vector<int> fixed_dofs;  ///< supports and gauge conditions (DOF indices 3v + c)
  /// Boundary edges (indices into build_topology(mesh.F, #V).edges) whose tangent plane the support holds, with
  /// their end vertices in fixed_dofs (PlateSupport::ClampEdges). Only a bending model with
  /// ModelInfo::boundary_clamp expresses that (its directors there are held at rest); solve_shell_problem skips any
  /// other with the reason, naming it, rather than solving a simple support in its place.
  std::vector<int> clamped_edges;
  Eigen::VectorXd load;      ///< nodal force vector (3·#V) of the full load
  /// true: `load` holds point forces at vertices (the pinched shells); false: a distributed load lumped to the
  /// vertices (barycentric areas), which ShellSolveOptions::limit_surface leaves as it is.
  bool point_loads = false;
  int measured_vertex = -1;  ///< where the displacement is measured
  /// −1, or the vertex of the opposite load: then the value is ½ (u_measured − u_partner)·direction, half the
  /// change of their distance, which no rigid motion changes (the gauge DOFs of an irregular mesh then do not
  /// enter the value) and which is u_measured·direction when the mesh is symmetric.
  int measured_partner = -1;
  Eigen::Vector3d measured_direction = Eigen::Vector3d::Zero();  ///< unit vector: the measured component
  double reference = 0.0;    ///< the published value of that displacement component
  std::string source;        ///< where the reference comes from
};

/// Simply supported or clamped (`support`) square plate of side a = 1 under a uniform load q = 1 (E = 1e6, ν = 0.3,
/// h = 0.01); n × n cells (n even), or for the Unstructured mesh edges of a/n with a vertex put at the centre
/// (make_unstructured_rectangle's fixed point). Simple and ClampEdges mesh [0, a]² and hold its boundary vertices
/// (ClampEdges also clamps every boundary edge). ClampTwoRows meshes [−a/n, a + a/n]² and holds every vertex
/// outside the open plate (0, a)²: on the regular mesh the outer two rows, so the plate's edge is the second row;
/// on the jittered and unstructured meshes the boundary and whichever vertices of the first row fall outside — a
/// ragged edge within a cell of the plate's. Measured: centre deflection. Reference w = α q a⁴/D, α = 0.0040624
/// (simply supported, Navier series) or 0.001265319 (clamped, Taylor & Govindjee 2004).
ShellProblem square_plate_problem(PlateSupport support, int n, CourseMesh mesh = CourseMesh::Regular);

/// Scordelis–Lo roof, full model: R = 25, L = 50, half-angle 40°, t = 0.25, E = 4.32e8, ν = 0, self-weight 90
/// per unit area; ends on rigid diaphragms (u_x = u_z = 0 at y = ±L/2), u_y = 0 on the mid-span section
/// on the regular mesh (symmetry; removes the axial rigid motion) — the jittered and unstructured meshes have no
/// vertex row there, and hold u_y at the measured vertex alone: that removes the axial rigid motion and carries no
/// reaction (the load has no axial component). n × n cells on the quarter, so 2n × 2n on the roof; Unstructured:
/// make_unstructured_cylindrical_panel with edges of about the regular cell's √(area), rounded so that each free
/// edge has 2m equal segments (m = round(L/(2·√(area)))), i.e. a vertex exactly at its midpoint. Measured: the
/// vertical displacement at the midpoint of a free edge, reference 0.3006 (Kirchhoff–Love converged value).
ShellProblem scordelis_lo_problem(int n, CourseMesh mesh = CourseMesh::Regular);

/// Pinched cylinder with rigid end diaphragms, full model: R = 300, L = 600, t = 3, E = 3e6, ν = 0.3; two
/// opposite radial point loads P = 1 at mid-length; ends u_x = u_y = 0 (axis z; the axial displacement free),
/// u_z = 0 at one loaded point (removes the axial rigid motion). n × n cells on the eighth, so 4n around × 2n
/// along (make_cylinder; Jittered: make_jittered_cylinder with jitter 0.15, the loaded vertices put back exactly;
/// Unstructured: make_unstructured_cylinder with edges of the regular cell's √(area) = √((2πR/4n)(L/2n)), its
/// seam at angle −π/2, a quarter turn from both loads, and the two load points as fixed points — vertices exactly
/// there; the rims are its boundary loops). Measured: the radial displacement under the loads (mean of the two,
/// measured_partner), reference 1.8248e-5.
ShellProblem pinched_cylinder_problem(int n, CourseMesh mesh = CourseMesh::Regular);

/// Pinched hemisphere with an 18° hole, full model: R = 10, t = 0.04, E = 6.825e7, ν = 0.3; four radial point
/// loads of 2 on the equator at azimuths 0°, 90°, 180°, 270°, outward at 0° and 180°, inward at 90° and 270°
/// (MacNeal & Harder's full-model convention); equator and hole free; six gauge DOFs that are zero by the
/// problem's symmetry planes remove the rigid motions (a statically determinate support: the loads are
/// self-equilibrated, so it carries no reaction). n × n cells on the quarter, so 4n around × n along the meridian
/// (make_spherical_band; Jittered: make_jittered_spherical_band with jitter 0.15, the four loaded vertices put back
/// exactly; Unstructured, n even: make_unstructured_spherical_band with 4n vertices on the equator and on the rim,
/// as the regular band, its seam at azimuth 45°, so that azimuths 0°, 90°, 180°, 270° are vertices of the equator
/// (the loads) and of the rim (the gauge)). Measured: the radial displacement at the outward loads (half the
/// change of the distance between them, measured_partner), reference 0.094.
ShellProblem pinched_hemisphere_problem(int n, CourseMesh mesh = CourseMesh::Regular);

/// The result of one problem with one bending model.
struct ShellResult {
  std::string model;
  int num_free_dofs = 0;
  double value = 0.0;       ///< the measured displacement component (linear response to the full load)
  double normalised = 0.0;  ///< value / reference
  bool converged = false;   ///< the Newton solve reached its tolerance
  std::string skipped;      ///< non-empty: the model could not be built for this problem, and why
};

/// How a problem is solved.
struct ShellSolveOptions {
  /// The membrane model paired with the bending model (a registry id of kind Membrane).
  std::string membrane = "stvk";
  /// false: loads act on, and the displacement is measured at, the mesh vertices. true (for a control-net model
  /// such as COS00, whose surface is the Loop limit surface, not the mesh): the measured displacement is that of
  /// the vertex's limit point, S u with S the limit-position weights (loop_patch.hpp), and point loads
  /// (ShellProblem::point_loads) act at their vertex's limit point, i.e. are distributed as Sᵀf — the
  /// work-conjugate pair. A lumped distributed load stays at the control vertices: spreading it with Sᵀ would
  /// push part of the first row's load onto held boundary vertices, an O(h) loss (measured on the simply
  /// supported plate: 0.942 … 0.990 at n = 4 … 32, from below); the consistent load ∫ N_I q dA, which has no
  /// such loss, is not implemented.
  bool limit_surface = false;
  /// Newton solves at this fraction of the load (small, so the response is linear); the displacement is scaled
  /// back by 1/load_factor.
  double load_factor = 1e-4;
};

/// The options of the complete Cirak et al. (2000) subdivision shell for a COS00 model id (COS00-membrane,
/// limit_surface): the membrane and the loads on the same limit surface as the bending. The defaults otherwise.
ShellSolveOptions shell_solve_options_for(const std::string& model_id);

/// Solves `problem` with the membrane `options.membrane` and the bending model `model_id`: Newton from the rest
/// state at `options.load_factor`. A director shell's directors are unknowns (no load on them, rest 0), free except
/// on the problem's clamped edges, where they are held at rest. A model whose factory rejects the mesh
/// (ParameterError or MeshError), or a bending model that cannot clamp boundary edges on a problem with
/// clamped_edges, is reported as skipped with the reason.
ShellResult solve_shell_problem(const ShellProblem& problem, const std::string& model_id,
                                const ShellSolveOptions& options);

/// The same with the default options (`stvk` membrane, loads and measurement at the vertices) at `load_factor`.
ShellResult solve_shell_problem(const ShellProblem& problem, const std::string& model_id, double load_factor = 1e-4);

}  // namespace bendlab
