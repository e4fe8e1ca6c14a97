#pragma once
/// \file
/// The 12 quartic box-spline basis functions of a regular Loop-subdivision patch (Stam, "Evaluation of Loop
/// subdivision surfaces", SIGGRAPH 98 course notes; Cirak, Ortiz & Schröder, IJNME 47 (2000), App. A.1), with
/// their first and second parametric derivatives.
///
/// A regular patch is a triangle whose three corners have valence 6. Its parameters are (v, w), u = 1 − v − w,
/// with corners (0, 0), (1, 0), (0, 1). Control vertex I sits at lattice position P00 + αI (P10 − P00) +
/// βI (P01 − P00) (kLoopPatchLattice): the patch's three corners are I = 3, 6, 7 (0-based) at (0,0), (1,0), (0,1),
/// and the other nine are their neighbours. The surface is r(v, w) = Σ_I N_I(v, w) x_I.

#include <array>

#include <Eigen/Core>

namespace bendlab {

/// Lattice coordinates (α, β) of the 12 control vertices of a regular patch, in basis order (0-based; the
/// papers' N1 … N12).
inline constexpr std::array<std::array<int, 2>, 12> kLoopPatchLattice = {
    {{0, -1}, {-1, 0}, {1, -1}, {0, 0}, {-1, 1}, {2, -1}, {1, 0}, {0, 1}, {-1, 2}, {2, 0}, {1, 1}, {0, 2}}};

/// Values and parametric derivatives of the 12 basis functions at one point (dimensionless).
struct LoopBasis {
  Eigen::Matrix<double, 12, 1> value;   ///< N_I
  Eigen::Matrix<double, 12, 2> first;   ///< ∂N_I/∂v, ∂N_I/∂w
  Eigen::Matrix<double, 12, 3> second;  ///< ∂²N_I/∂v², ∂²N_I/∂v∂w, ∂²N_I/∂w²
};

/// The regular-patch basis at (v, w); meaningful for v, w ≥ 0, v + w ≤ 1 (the polynomials are evaluated
/// anywhere). Derivatives are exact (forward-mode AD through the polynomials).
LoopBasis loop_box_spline_basis(double v, double w);

}  // namespace bendlab
