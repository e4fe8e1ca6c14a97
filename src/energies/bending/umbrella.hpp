#pragma once
/// \file
/// Umbrella-operator (uniform graph Laplacian) bending energy after Taubin, "A signal processing approach to fair
/// surface design", SIGGRAPH 95 — model id `Tau95`, the discretisation-dependent baseline of the curvature-operator
/// models.
///
/// \f[ E = \frac{k}{2} \sum_i \big(U_i\cdot\hat n_i - \bar u_i\big)^2, \qquad
///     U_i = \frac{1}{n_i}\sum_{j \in N(i)} (x_j - x_i) \f]
/// U_i the uniform umbrella vector of vertex i (mesh/curvature.hpp, umbrella_ring; m), n̂_i its unit area-weighted
/// vertex normal, ū_i = Ū_i·n̄_i the rest value (m; 0 for a flat rest sheet). E in J, k in J/m².
/// Only the normal component enters: it is what bending changes (on a uniform lattice bent isometrically, U is
/// normal), it makes the energy invariant under rigid motions for any rest shape, and it does not charge the
/// in-plane drift of U that tangential (membrane) distortion causes. The vector form |U − Ū|² of a flat rest
/// sheet is not rotation invariant at boundary vertices, where Ū ≠ 0.
/// Calibration: U has units of length, ~ℓ²S/4 on the equilateral lattice of edge ℓ (S = κ1 + κ2), so k depends on
/// the resolution: k = 8√3 D/ℓ̄² with ℓ̄ the mean rest edge length of the mesh (exact on the equilateral lattice,
/// asserted by tests/energies/bending/umbrella.cpp). On other lattices the constant is off (right triangles: U =
/// (a²/3)(S + H_xy)n̂, twist-dependent) — measured per pattern in docs/models.md.
/// Stencil: vertex one-ring (core/ring_term.hpp), differentiated through the ring's edge vectors. Boundary
/// vertices: the same formula on the open fan (U is then the mean of the fan's neighbours, which has an in-plane
/// part that the projection removes; a corner fan of one face has U·n̂ ≡ 0).
/// Weaknesses: resolution and lattice dependent (no area weighting: k must be re-derived when the mesh changes);
/// anisotropic on right-triangle meshes; U·n̂ is not a curvature on irregular meshes (tangential offsets of the
/// neighbours leak into it); ν_eff = 1 on the equilateral lattice (density (D/2)S², no Gaussian term).

#include <bendlab/energies/core/model.hpp>
#include <bendlab/energies/core/ring_term.hpp>
#include <bendlab/mesh/curvature.hpp>

namespace bendlab {

struct Umbrella {
  struct Params {
    double k = 0.0;  ///< J/m²; 8√3 D/ℓ̄² calibrates the equilateral lattice of edge ℓ̄
    /// k = 8√3 D/ℓ̄² for a mesh of mean rest edge length ℓ̄ (m).
    static Params from(const Material& m, double mean_edge_length);
  };

  struct Rest {
    double rest_normal_umbrella = 0.0;  ///< ū = Ū·n̄, m
  };

  static Rest make_rest(const OneRing<double>& ring, const Params&);

  /// The measure u = U·n̂ of a ring, m (negative on a convex vertex with outward normal: U points inward).
  template <class T>
  static T normal_umbrella(const OneRing<T>& ring) {
    return dot(umbrella_ring(ring), unit_normal_ring(ring));
  }

  template <class T>
  static T energy(const OneRing<T>& ring, const Rest& rest, const Params& p) {
    return (0.5 * p.k) * square(normal_umbrella(ring) - rest.rest_normal_umbrella);
  }
};

extern template class RingTerm<Umbrella>;

/// The `Tau95` term over every vertex ring (interior and boundary) of the context's mesh.
std::unique_ptr<TermBase> make_umbrella_term(const ModelContext& context);

}  // namespace bendlab
