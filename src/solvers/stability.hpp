#pragma once
/// \file
/// Is an equilibrium a minimum? The smallest eigenvalues of the exact (unprojected) Hessian on the free DOFs:
/// a negative one means a saddle — a drape that is not a drape.

#include <string>
#include <vector>

#include <Eigen/Core>

#include <bendlab/solvers/dof_map.hpp>
#include <bendlab/solvers/energy_function.hpp>

namespace bendlab {

struct StabilityOptions {
  /// How many of the smallest eigenvalues to report. Default 4.
  int num_eigenvalues = 4;
  /// Problems with at most this many free DOFs use a dense eigen-decomposition (exact, all eigenvalues);
  /// larger ones decide minimum or saddle by a Cholesky factorization of H + saddle_tolerance·s·I (it exists
  /// exactly when no eigenvalue lies below −saddle_tolerance·s; s = mean |diag H_ff|), then find the eigenvalues
  /// closest to σ = −shift·s — the ones near zero, where instabilities appear — by Spectra's shift-invert Lanczos.
  /// Default 2000.
  int dense_limit = 2000;
  /// σ = −shift·s, slightly below zero so that H − σI is nonsingular even at a neutral (zero) mode, and close
  /// enough to zero that the smallest eigenvalues, mapped to 1/(λ − σ), stand apart: a drape's softest modes lie
  /// far below 1e-6·s (2e-9·s on the 8-cell director drape of docs/scenes.md), and about σ = −1e-6·s they crowd
  /// within a fraction of a percent of 1/|σ|, where Lanczos converges slowly or not at all. Default 1e-10.
  double shift = 1e-10;
  /// A saddle when λ_min < −saddle_tolerance·s: zero modes (rigid motions, free flat sheets) are ≈ round-off
  /// times s and must not count. Default 1e-8.
  double saddle_tolerance = 1e-8;
  /// Also return the eigenvectors (StabilityReport::modes): the unstable modes of a saddle, e.g. to perturb a
  /// state along them. Default false.
  bool eigenvectors = false;
  void validate() const;
};

struct StabilityReport {
  /// The smallest found, ascending, J/m² (director models: the Hessian mixes J/m², J/(m·rad) and J/rad² blocks;
  /// the minimum-or-saddle decision is unit-free — a congruence does not change the signs, Sylvester's law).
  std::vector<double> eigenvalues;
  /// With StabilityOptions::eigenvectors: column i the unit eigenvector (free DOFs, dofs.extend() gives the full
  /// vector) of eigenvalues[i]; otherwise empty.
  Eigen::MatrixXd modes;
  double diagonal_scale = 0.0;      ///< s = mean |diag H_ff|, J/m²
  bool saddle = false;              ///< λ_min < −saddle_tolerance·s
  /// The check decided: minimum or saddle (dense: the eigenvalues; large problems: a Cholesky factorization of
  /// H + saddle_tolerance·s·I). At a minimum the eigenvalues may still be missing, when Lanczos could not
  /// separate modes within round-off of zero (the message says so); a saddle whose eigenvalues were not found is
  /// not a success (its modes are what a caller wants).
  bool success = false;
  std::string method;               ///< "dense" or "spectra-shift-invert"
  std::string message;
};

/// The smallest eigenvalues of ∇²E(x) restricted to the free DOFs (element projection off).
StabilityReport check_stability(const EnergyFunction& energy, const DofMap& dofs, const Eigen::VectorXd& x,
                                const StabilityOptions& options = {});

}  // namespace bendlab
