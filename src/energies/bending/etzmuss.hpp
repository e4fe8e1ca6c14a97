#pragma once
/// \file
/// FEM (cotangent) Laplacian projected onto the vertex normals, after Etzmuß, Keckeisen & Straßer, "A fast finite
/// element solution for cloth modelling", Pacific Graphics 2003 — model id `EKS03`. **A reconstruction**
/// (the paper text was not available; docs/models.md says what was and was not verified).
///
/// \f[ E = \frac{k}{2} \sum_i \bar A_i\,\big(S_i - \bar S_i\big)^2, \qquad
///     S_i = \frac{\hat n_i \cdot (\bar L x)_i}{\bar A_i}, \quad
///     (\bar L x)_i = \tfrac12 \sum_j (\cot\bar\alpha_{ij} + \cot\bar\beta_{ij})(x_i - x_j) \f]
/// L̄ the linear-FEM stiffness matrix of the Laplace–Beltrami operator, assembled once from the *rest* cotangents
/// (so (L̄x)_i is linear in x, as in a linear FEM), Ā_i the lumped (barycentric) rest mass of the vertex (a third of
/// its faces' areas), n̂_i the *current* unit area-weighted vertex normal: the projection onto it is what makes the
/// linear operator rotation invariant and keeps in-plane motion from costing bending energy. S_i (1/m) is the
/// signed curvature sum κ1 + κ2 where L̄ is exact, S̄_i its rest value (non-flat rest shapes are supported).
/// E in J; k in J (N·m).
/// Calibration: k = D, as MDSB03: on translation-invariant lattices (equilateral, regular right-triangle) the FEM
/// Laplacian of a quadratic height field is exact per vertex and the barycentric area is the area per vertex, so
/// the interior density is (D/2)S² in every bending direction (ν_eff = 1: no Gaussian term).
/// Differences from MDSB03: rest cotangents (the operator does not change with the deformation: cheaper, and no
/// division by current face areas, so a collapsed current face is harmless) and barycentric instead of mixed areas.
/// Stencil: vertex one-ring (core/ring_term.hpp), differentiated through the ring's edge vectors. Boundary vertices:
/// the same formula on the open fan (its rest weights from its one face per boundary edge, its barycentric area);
/// the conormal part of L̄x is removed by the projection on n̂ to first order, as for MDSB03.
/// Weaknesses: ν_eff = 1; rest cotangents are only right while the mesh deforms nearly isometrically (under strong
/// in-plane shear L̄x is no longer the curvature of the current surface); triangulation dependent on irregular
/// meshes; negative weights on non-Delaunay rest meshes.

#include <array>

#include <bendlab/energies/core/model.hpp>
#include <bendlab/energies/core/ring_term.hpp>
#include <bendlab/mesh/curvature.hpp>

namespace bendlab {

struct Etzmuss {
  struct Params {
    double k = 0.0;  ///< J; D calibrates the translation-invariant lattices
    static Params from(const Material& m) { return {m.bending_stiffness()}; }
  };

  struct Rest {
    std::array<double, kMaxRingValence> weights{};  ///< ½(cot ᾱ_ij + cot β̄_ij) per neighbour j, dimensionless
    double area = 0.0;                              ///< Ā, barycentric rest area, m²
    double rest_curvature = 0.0;                    ///< S̄, 1/m
  };

  static Rest make_rest(const OneRing<double>& ring, const Params&);

  /// S = n̂·(L̄x)_i / Ā of a ring, with the rest weights and area of `rest`, 1/m.
  template <class T>
  static T curvature(const OneRing<T>& ring, const Rest& rest) {
    Vec3<T> lx = detail::zero3<T>();
    for (int j = 0; j < ring.valence(); ++j)
      lx += detail::scaled(rest.weights[static_cast<std::size_t>(j)],
                           Vec3<T>(ring.center - ring.neighbours[static_cast<std::size_t>(j)]));
    return dot(lx, unit_normal_ring(ring)) / rest.area;
  }

  template <class T>
  static T energy(const OneRing<T>& ring, const Rest& rest, const Params& p) {
    return (0.5 * p.k * rest.area) * square(curvature(ring, rest) - rest.rest_curvature);
  }
};

extern template class RingTerm<Etzmuss>;

/// The `EKS03` term over every vertex ring (interior and boundary) of the context's mesh.
std::unique_ptr<TermBase> make_etzmuss_term(const ModelContext& context);

}  // namespace bendlab
