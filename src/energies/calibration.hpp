#pragma once
/// \file
/// Calibration of bending models on the rolled cylinder: a flat sheet rolled isometrically onto a cylinder of
/// radius R has Kirchhoff energy (D/2)(1/R²)·Area (docs/design.md, "Calibration and conventions"); the ratio of a
/// model's energy to it says how well the model's constants are calibrated on that triangulation and bending
/// direction.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <bendlab/energies/core/material.hpp>
#include <bendlab/energies/registry.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/triangle_mesh.hpp>

namespace bendlab {

/// Rolls a flat sheet (all z = 0) isometrically onto a cylinder of radius R (m) that curves the sheet along the
/// in-plane direction d = (cos ψ, sin ψ, 0), ψ = `bend_direction` in radians (the cylinder axis is d rotated by
/// +90° in the plane). Distances along d are kept as arc lengths about the sheet's centroid; the sheet bends
/// towards +z. Returns the rolled positions (#V by 3).
Positions roll_onto_cylinder(const Positions& flat, double radius, double bend_direction);

/// The small-deflection cylinder: w = s²/(2R) along +z with s = (x − centroid)·d, d = (cos ψ, sin ψ, 0), and no
/// in-plane motion. Its curvature is exactly 1/R along d in the linear plate theory, whose energy
/// (D/2)(1/R²)·Area is the reference for a small-deflection model; the isometric roll above has w_ss = cos(s/R)/R
/// in that theory, which is not the cylinder it describes.
Positions small_deflection_cylinder(const Positions& flat, double radius, double bend_direction);

/// What the calibration bends the flat sheet into for this model: roll_onto_cylinder, or for a
/// small-deflection model (ModelInfo::small_deflection) small_deflection_cylinder (same R and ψ).
Positions calibration_cylinder(const ModelInfo& model, const Positions& flat, double radius, double bend_direction);

/// One measurement of the cylinder calibration.
struct CylinderCalibration {
  double energy = 0.0;            ///< the model's energy on the rolled sheet, J
  double kirchhoff_energy = 0.0;  ///< (D/2)(1/R²)·(rest area), J
  double ratio = 0.0;             ///< energy / kirchhoff_energy
};

/// How a harness of this layer completes a state given by positions with the scalar unknowns (edge directors)
/// that belong to it: it minimises `objective` over them with the positions of x held, in place. The solvers
/// layer provides one (solvers/edge_unknowns.hpp, minimise_scalar_unknowns); this layer cannot solve.
using ScalarUnknownSolver = std::function<void(const Objective& objective, Eigen::VectorXd& x)>;

/// The bending model `model` on the flat mesh `flat`, rolled onto radius R along direction ψ
/// (calibration_cylinder: the small-deflection cylinder for a small-deflection model). `grid` is the
/// mesh's quad grid, which the grid (thread) models need (null: none; those models then throw ParameterError).
/// A force model (no energy) is calibrated by its work instead: `energy` is cylinder_rolling_work with 64 steps.
/// A model with edge unknowns (the director shells) is evaluated with its directors minimised by
/// `solve_scalars` (all free, boundary ones included); without one it throws ParameterError.
CylinderCalibration cylinder_calibration(const ModelInfo& model, const TriangleMesh& flat,
                                         const Material& material, double radius, double bend_direction,
                                         const QuadGrid* grid = nullptr, const ScalarUnknownSolver& solve_scalars = {});

/// The work W = −∫ f·dx done against a force model's forces f (N) while the flat sheet is rolled isometrically
/// from flat (curvature 0) to radius R along ψ through the cylinders of curvature t/R, t ∈ [0, 1], by the
/// midpoint rule with `steps` equal steps in t (error O(steps⁻²)). In J. Throws ParameterError for an energy model.
double cylinder_rolling_work(const ModelInfo& model, const TriangleMesh& flat, const Material& material,
                             double radius, double bend_direction, int steps);

/// The same work along the straight path x(t) = (1 − t) x_flat + t x_rolled (not isometric: chords shorten and
/// the current-geometry weights change), to show that the force is not conservative. In J.
double straight_path_work(const ModelInfo& model, const TriangleMesh& flat, const Material& material,
                          double radius, double bend_direction, int steps);

/// A flat unit square (1 m × 1 m) sheet of the named pattern ("regular", "alternating", "criss-cross",
/// "jittered", "equilateral") at resolution n: n×n cells, or equilateral edge length 1/n.
TriangleMesh calibration_sheet(const std::string& pattern, int n);

/// The quad grid of `calibration_sheet(pattern, n)`: quad_grid_view(n, n) for the rectangle patterns, none for
/// "equilateral".
std::optional<QuadGrid> calibration_grid(const std::string& pattern, int n);

/// The calibration table of a bending model as Markdown: for each pattern and bending direction
/// (0°, 45°, 90° from the x axis), the ratio at each resolution in `resolutions` on the unit square rolled onto
/// R = 0.5 m, and its Richardson extrapolation to zero mesh size. The boundary strip, where hinges are missing,
/// makes the ratio converge at first order in the mesh size, so the extrapolation assumes order 1:
/// r∞ ≈ 2 r(2n) − r(n) from the last two resolutions (which must double).
/// Rows: for hinge (and other mesh) models every pattern above; for grid models (ModelInfo::needs_quad_grid) the
/// triangulation is irrelevant, so the rows are "quad grid" (the regular rectangle's grid) and "jittered grid".
std::string cylinder_calibration_table(const ModelInfo& model, const Material& material,
                                       const std::vector<int>& resolutions,
                                       const ScalarUnknownSolver& solve_scalars = {});

}  // namespace bendlab
