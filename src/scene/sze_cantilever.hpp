#pragma once
/// \file
/// Sze, Liu & Lo (FEAD 40, 2004) cantilever strip under an end shear force, geometrically nonlinear: L = 10,
/// b = 1, h = 0.1, E = 1.2e6, ν = 0, total end force P up to P_max = 4, a dead load along z spread over the tip as a
/// uniform line load. The `stvk` membrane plus a bending model of the registry, load stepping
/// (solvers/continuation.hpp). The clamp holds two rows of vertices (x = −L/nx and x = 0), as in the plate problems
/// of shell_course.hpp. Reference at P_max (Sze et al. 2004, ABAQUS S4R; ../shared/BENCHMARKS.md): tip −u = 3.286,
/// w = 6.698.

#include <string>
#include <vector>

namespace bendlab {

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

}  // namespace bendlab
