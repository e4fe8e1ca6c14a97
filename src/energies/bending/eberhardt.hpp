#pragma once
/// \file
/// Eberhardt, Weber & Straßer thread bending (B. Eberhardt, A. Weber, W. Straßer, "A fast, flexible,
/// particle-system model for cloth draping", IEEE Computer Graphics and Applications 16(5), 1996) — model id
/// `EWS96`, its linear equivalent.
///
/// \f[ U = \tfrac12\, c\, (\varphi - \bar\varphi)^2, \qquad c = D \f]
/// per node and thread: φ ∈ [0, π) the turning angle between consecutive grid edges a = x0 − x−, b = x+ − x0
/// (geometry.hpp, turning_angle_squared: the exact angle, smooth at the straight state), φ̄ its rest value, c in J
/// (a constant per node: the paper's energy is a function of the angle alone), U in J.
/// Calibration: c = D. On a square grid of spacing a bent about a grid axis a node turns by φ = a/R, so
/// U = ½ D a²/R² = (D/(2R²))·a² per cell. Because c does not see the cell size, grids with
/// non-square cells are miscalibrated by the aspect ratio (EB00 is the geometric version), and boundary threads
/// count as full strips.
/// The paper's energy is a piecewise-polynomial fit to Kawabata data with κ := φ/ℓ̄, and has hysteresis; neither
/// is implemented or verified — only this linear law.
/// Stencil: grid thread triple (x−, x0, x+) (grid_thread_triples); 6 edge-vector variables.
/// Rest: straight threads (φ̄ = 0) exactly; rest-curved threads use the unsigned |φ| − φ̄, with a kink where the
/// thread passes through straight (a signed angle would need a reference axis the stencil lacks).
/// Weaknesses: as BHW94 (ν = 0, no twist stiffness, half as stiff at 45°); φ² is undefined at a full fold-back.

#include <bendlab/common/geometry.hpp>
#include <bendlab/energies/bending/thread_rest.hpp>
#include <bendlab/energies/core/model.hpp>
#include <bendlab/energies/core/variables.hpp>

namespace bendlab {

struct EberhardtBending {
  using Variables = EdgeVectorsFromFirst<3>;

  struct Params {
    double c;  ///< J per node; D calibrates the square grid
    static Params from(const Material& m) { return {m.bending_stiffness()}; }
  };

  struct Rest {
    double rest_angle;  ///< φ̄, rad (0 for a straight rest thread)
  };

  static Rest make_rest(const Eigen::Matrix<double, 9, 1>& x, const Params&);

  /// y = (x0 − x−, x+ − x−).
  template <class T>
  static T energy(const Eigen::Matrix<T, 6, 1>& y, const Rest& rest, const Params& p) {
    const Vec3<T> a = y.template segment<3>(0);
    const Vec3<T> b = y.template segment<3>(3) - a;
    return (0.5 * p.c) * unsigned_deviation_squared(turning_angle_squared(a, b), rest.rest_angle);
  }
};

extern template class Term<EberhardtBending>;

/// The `EWS96` term over every thread triple of the context's quad grid; ParameterError without a grid.
std::unique_ptr<TermBase> make_eberhardt_term(const ModelContext& context);

}  // namespace bendlab
