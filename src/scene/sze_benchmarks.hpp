#pragma once
/// \file
/// Geometrically nonlinear shell benchmarks of Sze, Liu & Lo (FEAD 40, 2004), as load paths: the cantilever strip
/// under an end shear force and the slit annular plate under a line force.
///
/// Cantilever strip under an end shear force, geometrically nonlinear: L = 10,
/// b = 1, h = 0.1, E = 1.2e6, ν = 0, total end force P up to P_max = 4, a dead load along z spread over the tip as a
/// uniform line load. The `stvk` membrane plus a bending model of the registry, load stepping
/// (solvers/continuation.hpp); for COS00 the membrane is COS00-membrane (shell_solve_options_for), the
/// displacements those of the control vertices. The clamp holds two rows of vertices (x = −L/nx and x = 0), as in
/// the plate problems of shell_course.hpp. Reference at P_max (Sze et al. 2004, ABAQUS S4R):
/// tip −u = 3.286, w = 6.698; the whole tabulated path: sze_cantilever_reference.

#include <string>
#include <vector>

namespace bendlab {

/// A point of a tabulated reference load path of Sze, Liu & Lo (2004).
struct SzeReferencePoint {
  double load_fraction;  ///< P / P_max
  double first;          ///< cantilever: tip −u; slit plate: W_A
  double second;         ///< cantilever: tip w; slit plate: W_B
};

/// The tabulated cantilever path (P/P_max = 0, 0.05, ..., 1; −u, w at the tip; P_max = 4): Sze, Liu & Lo, FEAD 40
/// (2004) 1551–1569, table of the cantilever under end shear force (ABAQUS S4R, 16 × 1 mesh), as transcribed in
/// MBDyn's test data tests/plates/sze2004/sze31/sze31_ref.dat (github.com/zanoni-mbdyn/MBDyn); its P_max row is
/// tip −u = 3.286, w = 6.698.
const std::vector<SzeReferencePoint>& sze_cantilever_reference();

/// The tabulated slit annular plate path (P/P_max = 0 ... 1 in 23 rows; W_A, W_B; P_max = 0.8 per unit length):
/// Sze, Liu & Lo (2004), table of the slit annular plate under a line force (ABAQUS S4R, 10 × 80 mesh), as
/// transcribed in MBDyn's tests/plates/sze2004/sze33/sze33_ref.dat; its P_max row is 13.891, 17.528.
const std::vector<SzeReferencePoint>& sze_slit_annulus_reference();

/// The reference at an intermediate load fraction, linear between the tabulated rows (the rows are 0.025–0.05 apart
/// and the curves smooth, so this is for comparing a computed path whose steps fall between the rows). Throws
/// ParameterError outside [0, 1].
SzeReferencePoint interpolate_reference(const std::vector<SzeReferencePoint>& table, double load_fraction);

/// One point of the tip's load path.
struct TipPoint {
  double load = 0.0;     ///< P, total end force
  double minus_u = 0.0;  ///< axial shortening −u of the tip (mean over the tip vertices)
  double w = 0.0;        ///< deflection w of the tip (mean over the tip vertices)
  bool converged = false;
};

/// The load path of the cantilever with `nx` cells along the strip (max(2, nx/8) across, nx >= 4) in `steps`
/// equal load steps, starting with the unloaded point. Throws ParameterError for an unknown model or nx < 4.
std::vector<TipPoint> sze_cantilever_path(const std::string& model_id, int nx, int steps = 20);

/// One point of the slit annular plate's load path.
struct SlitPlatePoint {
  double load = 0.0;  ///< line force per unit length on the loaded slit edge
  double w_a = 0.0;   ///< vertical displacement of the loaded edge at the inner radius (point A)
  double w_b = 0.0;   ///< vertical displacement of the loaded edge at the outer radius (point B)
  bool converged = false;
};

/// Sze, Liu & Lo (2004) slit annular plate under a line force: R_i = 6, R_o = 10, h = 0.03, E = 21e6, ν = 0; one
/// side of the radial slit clamped (two held rows of vertices), the other loaded by a vertical line force up to
/// 0.8 per unit length (a dead load, trapezoidal nodal shares). `n_radial` cells across the width, `n_around` cells
/// around; `steps` equal load steps. Reference at P_max (Sze et al. 2004, ABAQUS S4R): W_A = 13.891,
/// W_B = 17.528. Throws ParameterError for n_radial < 2 or n_around < 8.
std::vector<SlitPlatePoint> sze_slit_annulus_path(const std::string& model_id, int n_radial, int n_around,
                                                  int steps = 40);

}  // namespace bendlab
