#pragma once
/// \file
/// Mean-curvature-normal bending energy with the cotangent operator and mixed Voronoi areas (Meyer, Desbrun,
/// Schröder & Barr, "Discrete differential-geometry operators for triangulated 2-manifolds", VisMath 2002 /
/// Springer 2003, §3–4) — model id `MDSB03`.
///
/// \f[ E = \frac{k}{2} \sum_i \bar A_{M,i}\,\big(S_i - \bar S_i\big)^2, \qquad
///     S_i = \hat n_i \cdot K_i, \quad K_i = \frac{1}{2\bar A_{M,i}} \sum_j (\cot\alpha_{ij} + \cot\beta_{ij})(x_i - x_j) \f]
/// K_i the mean curvature normal (2H n; mesh/curvature.hpp, mean_curvature_normal_ring) with the *current*
/// cotangents and the *rest* mixed area Ā_M,i (obtuse-triangle rule; the switch is not smooth in x, so it is frozen
/// at the rest state), n̂_i the unit area-weighted normal, S_i = κ1 + κ2 the signed curvature sum (1/m), S̄_i its
/// rest value: non-flat rest shapes are supported, and the energy is rigid-motion invariant for any rest shape
/// (the signed form; the vector form |K − K̄|² is not, for curved rest).
/// E in J; k in J (N·m).
/// Calibration: k = D. Where K is exact the density is (k/2)S², the Kirchhoff density (D/2)[S² − 2(1−ν)K_G] with
/// ν_eff = 1: on a cylinder (K_G = 0) exact for any ν; on a sphere it misses the Gaussian term (docs/models.md).
/// K is exact for quadratic surfaces on translation-invariant lattices (equilateral, regular right-triangle), so
/// the interior density is exact there in every bending direction; elsewhere it has an O(1) bias.
/// Stencil: vertex one-ring (core/ring_term.hpp), differentiated through the ring's edge vectors. Boundary
/// vertices: the same formula on the open fan with its mixed area (the fan's share of the sheet); the cotangent
/// sum then carries the boundary conormal, which is in the tangent plane for a flat sheet and is removed by the
/// projection on n̂ to first order, so boundary vertices see roughly the curvature across the boundary (measured:
/// docs/models.md). A corner fan of one face has S ≡ 0 (its cotangent sum lies in the face plane).
/// Weaknesses: ν_eff = 1 (no Gaussian-curvature term); triangulation dependent on non-translation-invariant and
/// irregular meshes (a bias that does not vanish under refinement); negative cotangent weights on non-Delaunay
/// meshes; undefined for a degenerate current face (cotangents divide by its area).

#include <bendlab/energies/core/model.hpp>
#include <bendlab/energies/core/ring_term.hpp>
#include <bendlab/mesh/curvature.hpp>

namespace bendlab {

struct MeanCurvature {
  struct Params {
    double k = 0.0;  ///< J; D calibrates the translation-invariant lattices
    static Params from(const Material& m) { return {m.bending_stiffness()}; }
  };

  struct Rest {
    double area = 0.0;            ///< Ā_M, rest mixed Voronoi area, m²
    double rest_curvature = 0.0;  ///< S̄ = n̄·K̄, 1/m
  };

  static Rest make_rest(const OneRing<double>& ring, const Params&);

  /// S = n̂·K = 2H of a ring with K divided by the vertex area `area` (m²), 1/m.
  template <class T>
  static T curvature(const OneRing<T>& ring, double area) {
    return 2.0 * mean_curvature_ring(ring, area);
  }

  template <class T>
  static T energy(const OneRing<T>& ring, const Rest& rest, const Params& p) {
    return (0.5 * p.k * rest.area) * square(curvature(ring, rest.area) - rest.rest_curvature);
  }
};

extern template class RingTerm<MeanCurvature>;

/// The `MDSB03` term over every vertex ring (interior and boundary) of the context's mesh.
std::unique_ptr<TermBase> make_mean_curvature_term(const ModelContext& context);

}  // namespace bendlab
