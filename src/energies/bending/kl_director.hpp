#pragma once
/// \file
/// Kirchhoff–Love thin-shell bending with mid-edge directors as unknowns — model ids `KL-director-tan` and
/// `KL-director-sin` (bending only; pair with the `stvk` membrane).
///
/// As KL-midedge (kl_midedge.hpp), the second fundamental form of face f = (q0, q1, q2) is built from one number
/// per edge, c_i, but the mid-edge normal of edge i is no longer fixed to the bisector of the two face normals:
/// it is rotated about the edge by an unknown angle φ_e (rad), one per mesh edge, solved for together with the
/// positions (the scalar unknowns of the DofLayout, dof_layout.hpp):
/// \f[ c_i = 2 h_i\, f\!\left(\tfrac{\theta_i}{2} + \sigma_i \varphi_{e(i)}\right), \qquad
///     \mathrm{II} = \begin{pmatrix} c_0 + c_1 & c_0 \\ c_0 & c_0 + c_2 \end{pmatrix}, \qquad
///     W_f = \tfrac12\,\delta^\mathsf{T} K_f\, \delta,\quad \delta = c - \bar c, \f]
/// f = tan (Chen, Sastry, van Rees & Vouga 2018, libshell's "MidedgeAngleTan") or sin (Weischedel 2012, without
/// shear), θ_i the signed dihedral angle of edge i (0 on a boundary edge), h_i the current height of q_i above
/// edge i, σ_i = ±1 the orientation of edge i in face f relative to the mesh edge (+1 when the face runs the edge
/// from its lower to its higher vertex index, MeshTopology::edges), so that the two faces of an edge see the
/// director with opposite signs. K_f is KL-midedge's constant face stiffness (midedge_bending_stiffness: the StVK
/// bending density Ā (D/2)[ν (tr M)² + (1−ν) tr M²] of M = Ī⁻¹(II − ĪI), or an orthotropic law), c̄ the rest
/// coefficients with rest directors φ̄ = 0 (the bisector), so the rest state has zero energy.
///
/// Why: with the directors fixed at the bisector (KL-midedge) II is exact only on translation-invariant
/// lattices; with φ minimised, the energy of a rolled cylinder converges to Kirchhoff's at O(h²) on irregular
/// meshes as well (measured in tests/energies/bending/kl_director.cpp and docs/models.md).
///
/// Supports (docs/models.md): a free or simply supported boundary edge measures its director from the face's
/// own normal and leaves it free (minimising over it is the natural condition M_nn = 0: moment free); a clamped
/// boundary edge measures it from the clamp's fixed normal n̄ (the rest face normal) and holds it at 0, with the
/// positions of the boundary vertices held — the mid-edge normal is then n̄: position and tangent plane held,
/// with one row of vertices.
///
/// Stencil: 6 vertices (q0, q1, q2, p0, p1, p2; p_i the apex across edge i, or q_i for a boundary edge) and the
/// 3 edge directors (φ of the edges opposite q0, q1, q2). The energy is written in the three coefficients c_i
/// (MidedgeDirectorCoefficients: their derivatives through the closed-form hinge angle) over the 15 edge vectors
/// from q0 and the 3 directors. Units: positions m, directors rad, D in N·m, W in J.
/// Weaknesses: tan diverges at θ_i/2 ± φ = ±π/2 (an intended barrier against a full fold; sin has none and
/// aliases beyond it); undefined for a degenerate current face; a director model has one unknown more per edge
/// than KL-midedge (≈ 1.5 per vertex) and must solve for it: the `energy` command minimises the directors at
/// the given positions (kl_director_minimise.hpp).

#include <array>

#include <bendlab/common/geometry.hpp>
#include <bendlab/energies/bending/kl_midedge.hpp>
#include <bendlab/energies/core/model.hpp>
#include <bendlab/energies/core/primitives.hpp>
#include <bendlab/energies/core/variables.hpp>

namespace bendlab {

/// The function f of c_i = 2 h_i f(θ_i/2 + σ_i φ_i).
enum class DirectorForm { Tan, Sin };

/// What lies across edge i of a director face.
enum class DirectorEdge : unsigned char {
  Interior,  ///< a neighbour face: the director is measured from the bisector of the two face normals
  Free,      ///< nothing (a free or simply supported boundary edge): measured from this face's normal
  Clamped,   ///< a clamp: measured from the clamp's fixed normal n̄ (the rest normal), director held at 0
};

/// f(ψ): tan or sin.
template <DirectorForm Form, class T>
T director_function(const T& psi) {
  using std::sin;
  using std::tan;
  if constexpr (Form == DirectorForm::Tan) {
    return tan(psi);
  } else {
    return sin(psi);
  }
}

/// c of the edge x0 → x1 of the face (x0, x1, apex), with `neighbour` the apex across it (Interior only),
/// director φ, orientation σ and the clamp normal n̄ (Clamped only), in m — the definition of the mid-edge
/// coefficient, templated on the scalar.
template <DirectorForm Form, class T>
T director_coefficient(const Vec3<T>& x0, const Vec3<T>& x1, const Vec3<T>& apex, const Vec3<T>& neighbour,
                       const T& phi, double sign, DirectorEdge kind, const Eigen::Vector3d& clamp_normal) {
  const Vec3<T> e = x1 - x0;
  const Vec3<T> a = apex - x0;
  const Vec3<T> n = cross(e, a);  // the face normal times 2·area
  const T length = norm(e);
  const T height = norm(n) / length;
  // The angle about the edge from the face normal to the reference of the director: the bisector of the two
  // face normals (θ/2, hinge_angle's sign), the face normal itself, or the clamp's normal n̄.
  T reference = lift<T>(0.0);
  if (kind == DirectorEdge::Interior) reference = 0.5 * hinge_angle<T>(e, a, neighbour - x0);
  if (kind == DirectorEdge::Clamped) {
    const Vec3<T> fixed(lift<T>(clamp_normal.x()), lift<T>(clamp_normal.y()), lift<T>(clamp_normal.z()));
    reference = atan2(dot(cross(n, fixed), e) / length, dot(n, fixed));
  }
  return 2.0 * height * director_function<Form, T>(reference + sign * phi);
}

/// Per-face constants the coefficients need (a base of KLDirector::Rest).
struct DirectorFaceGeometry {
  std::array<double, 3> sign;                   ///< σ_i = ±1
  std::array<DirectorEdge, 3> edge;             ///< what lies across edge i
  std::array<Eigen::Vector3d, 3> clamp_normal;  ///< n̄ of a clamped edge (unit), unused otherwise
};

/// The three mid-edge coefficients y = (c0, c1, c2) (m) of a director face as reduced variables (primitives.hpp)
/// over z = (q1 − q0, q2 − q0, p0 − q0, p1 − q0, p2 − q0, φ0, φ1, φ2). Each c_i depends on 10 of the 18: the
/// edge vectors (e, a, b) of its hinge from the edge's first vertex and its director. Derivatives of c_i by the
/// chain rule through (h_i, θ_i, φ_i): θ's closed form (HingeAngle), the height h = |e × a|/|e| and a clamp's
/// angle by the second-order scalar over (e, a) (6 variables), then f, f′, f″ in closed form; measured against
/// AD of `from_base` in the tests. PSD: with `project_psd` the curvature terms Σ ∂ψ/∂c_i ∇²c_i are dropped,
/// leaving the Gauss–Newton matrix Jᵀ∇²ψJ, PSD for a PSD ∇²ψ = K (exact at rest, where ∂ψ/∂c = 0).
template <DirectorForm Form>
struct MidedgeDirectorCoefficients : PrimitiveOver<EdgeVectorsAndScalars<6, 3>, 3> {
  static constexpr int kLocal = 10;  ///< (e, a, b, φ) of one edge
  using LocalVector = Eigen::Matrix<double, kLocal, 1>;
  using LocalMatrix = Eigen::Matrix<double, kLocal, kLocal>;

  template <class T, class Rest>
  static Eigen::Matrix<T, 3, 1> from_base(const Eigen::Matrix<T, 18, 1>& z, const Rest& rest) {
    const T zero = lift<T>(0.0);
    const Vec3<T> q[3] = {Vec3<T>(zero, zero, zero), z.template segment<3>(0), z.template segment<3>(3)};
    Eigen::Matrix<T, 3, 1> c;
    for (int i = 0; i < 3; ++i)
      c[i] = director_coefficient<Form, T>(q[(i + 1) % 3], q[(i + 2) % 3], q[i], z.template segment<3>(6 + 3 * i),
                                           z[15 + i], rest.sign[i], rest.edge[i], rest.clamp_normal[i]);
    return c;
  }

  struct Linearization {
    Eigen::Vector3d y;                     ///< c_i, m
    std::array<LocalVector, 3> gradient;   ///< ∂c_i/∂(e, a, b, φ)
    std::array<LocalMatrix, 3> hessian;    ///< ∂²c_i/∂(e, a, b, φ)² (second-order linearizations only)
    Eigen::Matrix<double, 3, 18> jacobian; ///< ∂c/∂z, the local gradients mapped into the base once
  };

  template <class Rest>
  static Linearization linearize(const BaseVector& z, const Rest& rest, bool second_order);

  static Eigen::Matrix<double, 3, 18> jacobian_in_base(const Linearization& lin);
  static BaseVector gradient_in_base(const Linearization& lin, const Eigen::Vector3d& gy);
  static BaseMatrix hessian_in_base(const Linearization& lin, const Eigen::Vector3d& gy, const Eigen::Matrix3d& hy,
                                    bool project_psd);

  /// The base index of local coordinate k of edge i, with its sign, as up to two (index, ±1) terms: local
  /// coordinates are differences of stencil points, one of which may be q0 (the origin of z, no term).
  struct LocalTerm {
    int index[2];
    double weight[2];
    int count;
  };
  static const std::array<std::array<LocalTerm, kLocal>, 3>& local_map();
};

template <DirectorForm Form>
struct KLDirector {
  using Variables = MidedgeDirectorCoefficients<Form>;
  using Params = KLMidedge::Params;
  using Edge = DirectorEdge;

  struct Rest : DirectorFaceGeometry {
    Eigen::Matrix3d stiffness;               ///< K (J/m²)
    std::array<double, 3> rest_coefficient;  ///< c̄_i, m
  };

  /// The rest of a face whose three edges all have neighbours, directors running with the face (the
  /// ElementEnergy concept; rest directors must be 0).
  static Rest make_rest(const Eigen::Matrix<double, 21, 1>& x, const Params& p) {
    return make_rest(x.head<18>(), p, {Edge::Interior, Edge::Interior, Edge::Interior}, {1.0, 1.0, 1.0});
  }

  /// The rest of a face with edges `edge` (the apex slots in x of non-interior edges are ignored) and edge
  /// orientations `sign`. Throws bendlab::Error for a degenerate rest face or neighbour face.
  static Rest make_rest(const Eigen::Matrix<double, 18, 1>& x, const Params& p, std::array<Edge, 3> edge,
                        std::array<double, 3> sign);

  /// ψ(c) = ½ δᵀ K δ, δ = c − c̄ (J): the face energy in its three mid-edge coefficients.
  template <class T>
  static T energy(const Eigen::Matrix<T, 3, 1>& c, const Rest& rest, const Params&) {
    T delta[3];
    for (int i = 0; i < 3; ++i) delta[i] = c[i] - rest.rest_coefficient[i];
    T w = lift<T>(0.0);
    for (int i = 0; i < 3; ++i) {
      T row = lift<T>(0.0);
      for (int j = 0; j < 3; ++j) row = row + rest.stiffness(i, j) * delta[j];
      w = w + delta[i] * row;
    }
    return 0.5 * w;
  }
};

using KLDirectorTan = KLDirector<DirectorForm::Tan>;
using KLDirectorSin = KLDirector<DirectorForm::Sin>;
extern template struct KLDirector<DirectorForm::Tan>;
extern template struct KLDirector<DirectorForm::Sin>;
extern template struct MidedgeDirectorCoefficients<DirectorForm::Tan>;
extern template struct MidedgeDirectorCoefficients<DirectorForm::Sin>;
extern template class Term<KLDirectorTan>;
extern template class Term<KLDirectorSin>;

/// The director term over all faces of the context's rest mesh, with one director per mesh edge (scalar k of the
/// layout is edge k of context.topology): isotropic from the material, or `params` (e.g. orthotropic). The
/// boundary edges in context.clamped_edges are Clamped (their directors must be held at 0 by the caller's
/// DofMap), the other boundary edges Free. Throws MeshError for a clamped edge that is not a boundary edge.
std::unique_ptr<TermBase> make_kl_director_term(const ModelContext& context, DirectorForm form);
std::unique_ptr<TermBase> make_kl_director_term_with(const ModelContext& context, DirectorForm form,
                                                     const KLMidedge::Params& params);

/// The layout of a mesh with one director per edge: V vertices, #E scalars.
DofLayout director_layout(const TriangleMesh& mesh, const MeshTopology& topology);

}  // namespace bendlab
