#pragma once
/// \file
/// A hard case of the solver layer: the ratio of membrane to bending stiffness. Thin cloth resists stretching
/// 10⁶–10⁸ times more than bending (at the scale of the sheet), which makes the Hessian badly conditioned and the
/// energy landscape stiff; a static solve must still converge. This harness measures it for every bending model.
///
/// The problem: a square sheet of side L = 0.2 m (8 × 8 cells, regular pattern, its quad grid for the grid models),
/// clamped along its y = 0 edge (the first two rows of vertices, which fixes the slope for the hinge models),
/// sagging under gravity (ρ_A = 0.2 kg/m²); membrane `stvk` with E h = 1000 N/m, ν = 0.3, and the bending
/// model with D = E h L² / S for the stiffness ratio S. Newton (hybrid PSD strategy, default tolerances) from the
/// flat sheet. Units: SI.

#include <string>
#include <vector>

#include <bendlab/energies/registry.hpp>
#include <bendlab/solvers/solver_summary.hpp>

namespace bendlab {

/// One solve of the stiffness-ratio case.
struct StiffnessRun {
  std::string model;             ///< bending model id
  double ratio = 0.0;            ///< S = E h L² / D, dimensionless
  SolverSummary summary;         ///< the Newton solve from the flat sheet
  double tip_sag = 0.0;          ///< −z of the free edge's middle vertex at the solution, m
  double condition_number = 0.0; ///< λ_max/λ_min of the free-DOF Hessian at the solution; +inf if λ_min ≤ 0
};

/// Solves the stiffness-ratio case for the bending model `bending` (ModelKind::Bending; ParameterError otherwise)
/// at ratio S > 0.
StiffnessRun run_stiffness_case(const ModelInfo& bending, double ratio);

/// The ratios of the hard case, 10² … 10⁸ (thin cloth at the 0.2 m scale is ~10⁷).
std::vector<double> stiffness_ratios();

/// Every bending model of the registry at every ratio of `ratios`, as a Markdown table: one row per model, one
/// column per ratio, each cell "iterations it, κ = condition number" or the status when it did not converge.
std::string stiffness_sweep_table(const std::vector<double>& ratios);

}  // namespace bendlab
