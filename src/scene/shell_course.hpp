#pragma once
/// \file
/// The linear shell obstacle course: square Kirchhoff plates (Timoshenko & Woinowsky-Krieger), the Scordelis–Lo
/// roof, the pinched cylinder with rigid diaphragms and the pinched hemisphere with an 18° hole (Belytschko et al.,
/// CMAME 51, 1985; MacNeal & Harder, FEAD 1, 1985), each as a mesh, fixed DOFs, a load and one measured
/// displacement with its published reference value (../shared/BENCHMARKS.md). A problem is solved with the
/// `stvk` membrane plus any bending model of the registry, by Newton at a small load factor (the linear response).
/// All problems are full models (no symmetry planes): every model of the registry that can represent free edges
/// and a curved rest state runs on them unchanged.

#include <string>
#include <vector>

#include <Eigen/Core>

#include <bendlab/energies/core/material.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/triangle_mesh.hpp>

namespace bendlab {

/// One problem of the course at one resolution.
struct ShellProblem {
  std::string name;          ///< e.g. "scordelis-lo"
  std::string pattern;       ///< triangulation pattern of the mesh ("regular", "jittered", ...)
  int resolution = 0;        ///< the mesh parameter n (cells along a side of the reference quarter/eighth)
  TriangleMesh mesh;         ///< rest state (curved for the shells)
  Material material;         ///< E, ν, h (SI or the benchmark's consistent units)
  std::vector<int> fixed_dofs;  ///< supports and gauge conditions (DOF indices 3v + c)
  Eigen::VectorXd load;      ///< nodal force vector (3·#V) of the full load
  int measured_vertex = -1;  ///< where the displacement is measured
  Eigen::Vector3d measured_direction = Eigen::Vector3d::Zero();  ///< unit vector: the measured component
  double reference = 0.0;    ///< the published value of that displacement component
  std::string source;        ///< where the reference comes from
};

/// Simply supported (boundary vertices pinned, rotations free) or clamped square plate of side a = 1 under a
/// uniform load q = 1 (E = 1e6, ν = 0.3, h = 0.01); n × n cells (n even) of `pattern`. Clamped holds two rows of
/// vertices (dof_map.hpp): the mesh covers [−a/n, a + a/n]² and its outer two rows are pinned, so the plate's
/// edge is the second row and the first cell row beyond it is fixed flat. Measured: centre deflection.
/// Reference w = α q a⁴/D, α = 0.0040624 (SS, Navier series) or 0.001265319 (clamped, Taylor & Govindjee 2004).
ShellProblem square_plate_problem(bool clamped, int n, TriangulationPattern pattern = TriangulationPattern::Regular);

/// Scordelis–Lo roof, full model: R = 25, L = 50, half-angle 40°, t = 0.25, E = 4.32e8, ν = 0, self-weight 90
/// per unit area; ends on rigid diaphragms (u_x = u_z = 0 at y = ±L/2), u_y = 0 on the mid-span section
/// (symmetry; removes the axial rigid motion). n × n cells on the quarter, so 2n × 2n on the roof. Measured: the
/// vertical displacement at the midpoint of a free edge, reference 0.3006 (Kirchhoff–Love converged value).
ShellProblem scordelis_lo_problem(int n, TriangulationPattern pattern = TriangulationPattern::Regular);

/// Pinched cylinder with rigid end diaphragms, full model: R = 300, L = 600, t = 3, E = 3e6, ν = 0.3; two
/// opposite radial point loads P = 1 at mid-length; ends u_x = u_y = 0 (axis z), u_z = 0 at the loaded points
/// (symmetry; removes the axial rigid motion). n × n cells on the eighth, so 4n around × 2n along. Regular
/// pattern only (make_cylinder). Measured: the radial displacement under a load, reference 1.8248e-5.
ShellProblem pinched_cylinder_problem(int n);

/// Pinched hemisphere with an 18° hole, full model: R = 10, t = 0.04, E = 6.825e7, ν = 0.3; four radial point
/// loads of 2 on the equator at azimuths 0°, 90°, 180°, 270°, outward at 0° and 180°, inward at 90° and 270°
/// (MacNeal & Harder's full-model convention); equator and hole free; six gauge DOFs that are zero by the
/// problem's symmetry planes remove the rigid motions. n × n cells on the quarter, so 4n around × n along the
/// meridian. Measured: the radial displacement at the outward load, reference 0.094.
ShellProblem pinched_hemisphere_problem(int n);

/// The result of one problem with one bending model.
struct ShellResult {
  std::string model;
  int num_free_dofs = 0;
  double value = 0.0;       ///< the measured displacement component (linear response to the full load)
  double normalised = 0.0;  ///< value / reference
  bool converged = false;   ///< the Newton solve reached its tolerance
  std::string skipped;      ///< non-empty: the model could not be built for this problem, and why
};

/// Solves `problem` with the `stvk` membrane and the bending model `model_id`: Newton from the rest state at the
/// load factor `load_factor` (small, so the response is linear), the displacement scaled back by 1/load_factor.
/// A model whose factory rejects the mesh (ParameterError or MeshError) is reported as skipped with the reason.
ShellResult solve_shell_problem(const ShellProblem& problem, const std::string& model_id, double load_factor = 1e-4);

}  // namespace bendlab
