#pragma once
/// \file
/// The geometry problems of the study evaluate a bending energy on a prescribed deformed state (no solve): this
/// measures that energy and what it costs — building the model's term on the rest mesh and one Hessian
/// assembly at the deformed state, the work of one Newton iteration.

#include <bendlab/energies/core/material.hpp>
#include <bendlab/energies/registry.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/triangle_mesh.hpp>
#include <bendlab/study/study_problem.hpp>

namespace bendlab {

struct BendingEvaluation {
  double energy = 0.0;           ///< the model's energy at the deformed state, J
  double build_seconds = 0.0;    ///< wall time to build the term (rest-state precomputation), s
  double hessian_seconds = 0.0;  ///< wall time of one energy + gradient + Hessian assembly, s
  int dofs = 0;                  ///< 3·#V
};

/// The bending model `model` on the rest mesh `rest` (its quad grid `grid` for grid models, else null),
/// evaluated at `deformed` (#V by 3, m).
BendingEvaluation evaluate_bending(const ModelInfo& model, const TriangleMesh& rest, const QuadGrid* grid,
                                   const Material& material, const Positions& deformed);

/// The study run of an evaluation-only problem: DOFs and times from `e` (seconds = build + one assembly), the
/// energy ratio `ratio` to the Kirchhoff value as the quantity, reference 1, error |ratio − 1|.
StudyRun energy_ratio_run(const ModelInfo& model, const std::string& pattern, int resolution,
                          const BendingEvaluation& e, double ratio);

}  // namespace bendlab
