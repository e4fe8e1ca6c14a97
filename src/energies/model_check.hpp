#pragma once
/// \file
/// The derivative check of a catalogue model on a mesh: what `bendlab check-derivatives` runs.

#include <bendlab/energies/core/derivative_check.hpp>
#include <bendlab/energies/registry.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/triangle_mesh.hpp>

namespace bendlab {

/// A small generic test sheet: a 4×3 jittered rectangle of 4 cm × 3 cm (1 cm cells) in the z = 0 plane.
TriangleMesh derivative_check_sheet();

/// The quad grid of derivative_check_sheet() (quad_grid_view(4, 3)), for the grid (thread) models.
QuadGrid derivative_check_grid();

/// A generic deformed state of `rest` for derivative checks: rest (when flat in a z = const plane) rolled onto a cylinder of radius 10× the sheet's
/// RMS size (so every hinge bends), plus independent uniform perturbations of ±20 % of the mean edge length on
/// every coordinate (so no state is special), from `seed`. Returns a 3·#V DOF vector.
Eigen::VectorXd derivative_check_state(const TriangleMesh& rest, unsigned seed);

/// Builds the model's term on `rest` (with its quad grid `grid`, or none) with `material` and runs
/// check_derivatives at derivative_check_state, with any scalar unknowns (edge directors) drawn uniformly from
/// [−0.2, 0.2] rad. Grid models throw ParameterError when `grid` is null.
DerivativeCheckReport check_model_derivatives(const ModelInfo& model, const TriangleMesh& rest,
                                              const Material& material, unsigned seed,
                                              const QuadGrid* grid = nullptr);

}  // namespace bendlab
