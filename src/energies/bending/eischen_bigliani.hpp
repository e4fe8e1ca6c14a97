#pragma once
/// \file
/// Eischen & Bigliani linear-beam particle model (J. W. Eischen, R. Bigliani, "Continuum versus particle
/// representations", in D. H. House, D. E. Breen (eds.), *Cloth Modeling and Animation*, A K Peters 2000) —
/// model id `EB00`.
///
/// \f[ U = \tfrac12\, EI\, \frac{(\varphi - \bar\varphi)^2}{\bar\ell}, \qquad EI = D\, w \f]
/// per node and thread: the beam law M = EI κ with κ = φ/ℓ̄, integrated over the node's length ℓ̄ = ½(|ā| + |b̄|):
/// U = ½ EI κ² ℓ̄. φ the turning angle of consecutive grid edges (geometry.hpp, turning_angle_squared), w the rest
/// width of the strip the thread carries (thread_rest.hpp), so EI (N·m²) is the strip's flexural rigidity;
/// D in N·m, U in J.
/// Calibration: EI = D·w. On a square grid of spacing a bent about a grid axis, φ = a/R and U = ½ D a²/R² per
/// interior node (docs/design.md, "Lattice identities", (Q)) — the EWS96 energy on square cells, but correct for
/// non-square cells and for the half strips of boundary threads. The curvature normalisation κ = φ/ℓ̄ is an assumption
/// (not checked against the chapter); the chapter's own discretisation is not verified.
/// Stencil: grid thread triple (x−, x0, x+) (grid_thread_triples); 6 edge-vector variables.
/// Rest: as EWS96 (straight exactly; rest-curved with a kink through straight).
/// Weaknesses: as BHW94 (ν = 0, no twist stiffness, half as stiff at 45°); undefined at a full fold-back.

#include <bendlab/common/geometry.hpp>
#include <bendlab/energies/bending/thread_rest.hpp>
#include <bendlab/energies/core/model.hpp>
#include <bendlab/energies/core/variables.hpp>

namespace bendlab {

struct EischenBiglianiBending {
  using Variables = EdgeVectorsFromFirst<3>;

  struct Params {
    double bending_stiffness;  ///< D, N·m (EI = D·w)
    static Params from(const Material& m) { return {m.bending_stiffness()}; }
  };

  struct Rest {
    double mean_length;  ///< ℓ̄, m
    double strip_width;  ///< w, m (ℓ̄ without a grid: square cells)
    double rest_angle;   ///< φ̄, rad
  };

  static Rest make_rest(const Eigen::Matrix<double, 9, 1>& x, const Params&);

  /// y = (x0 − x−, x+ − x−).
  template <class T>
  static T energy(const Eigen::Matrix<T, 6, 1>& y, const Rest& rest, const Params& p) {
    const Vec3<T> a = y.template segment<3>(0);
    const Vec3<T> b = y.template segment<3>(3) - a;
    return (0.5 * p.bending_stiffness * rest.strip_width / rest.mean_length) *
           unsigned_deviation_squared(turning_angle_squared(a, b), rest.rest_angle);
  }
};

extern template class Term<EischenBiglianiBending>;

/// The `EB00` term over every thread triple of the context's quad grid; ParameterError without a grid.
std::unique_ptr<TermBase> make_eischen_bigliani_term(const ModelContext& context);

}  // namespace bendlab
