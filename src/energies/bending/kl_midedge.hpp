#pragma once
/// \file
/// Kirchhoff–Love thin-shell bending with a discrete second fundamental form from mid-edge normals — model id
/// `KL-midedge` (bending only; pair it with the `stvk` membrane, which is the same StVK law on the same first
/// fundamental form, see below).
///
/// Per face f = (q0, q1, q2), edge i opposite q_i, with the neighbouring face's apex p_i across edge i:
/// \f[ c_i = 2 h_i \sin(\theta_i/2), \qquad
///     \mathrm{II} = \begin{pmatrix} c_0 + c_1 & c_0 \\ c_0 & c_0 + c_2 \end{pmatrix}, \qquad
///     M = \bar{\mathrm I}^{-1}(\mathrm{II} - \overline{\mathrm{II}}), \f]
/// \f[ W_f = \bar A_f\,\frac{D}{2}\big[\nu\,(\operatorname{tr} M)^2 + (1-\nu)\operatorname{tr}(M^2)\big], \f]
/// θ_i the signed dihedral angle of edge i (geometry.hpp, hinge_angle), h_i the current height of q_i above edge i,
/// Ī = [a_α·a_β] the rest first fundamental form in the basis a1 = q1 − q0, a2 = q2 − q0, Ā_f = ½√det Ī, II̅ the
/// same II of the rest positions (curved rest states are supported). D = E h³/(12(1−ν²)) (N·m), ν (–), W in J.
/// This is libshell's "MidedgeAngleSin" form without director DOFs (Weischedel 2012; the mid-edge normal is the
/// bisector of the two face normals), with the StVK bending density (h³/12)Ψ(M), Ψ = ½λ(tr M)² + μ tr M²,
/// rewritten in D and ν (h³λ/12 = Dν, h³μ/6 = D(1−ν)) so that a measured D can replace E h³/12.
/// For M = diag(κ1, κ2) the density is (D/2)[(κ1+κ2)² − 2(1−ν)κ1κ2]: the Gaussian term is included.
///
/// Because II is linear in c and the metric in Ψ is the rest one, W_f = ½ δᵀ K δ with δ = c − c̄ and a constant
/// 3×3 K per face (Rest::stiffness).
///
/// Boundary edges: a boundary edge has no neighbour, and so no c_i; the director of a boundary edge is left free
/// and minimised out — W_f = min over the free c_i — which is the Schur complement of K on the interior edges.
/// ∂W/∂c_i = 0 is M_nn = 0 for that edge's in-plane normal n: the natural condition of a free or simply
/// supported edge (moment-free). An isolated face has zero bending energy. Clamps are not represented by the
/// model: hold two rows of vertices (dof_map.hpp), which fixes the boundary faces.
///
/// Stencil: 6 vertices (q0, q1, q2, p0, p1, p2); for a boundary edge i the slot p_i holds q_i (unused).
/// Differentiated through the 15 edge vectors from q0. Sign convention: the force is −∇W.
/// Citations: Grinspun, Gingold, Reisman & Zorin, "Computing discrete shape operators on general meshes",
/// Eurographics 2006 (mid-edge shape operator); Weischedel, "A discrete geometric view on shear-deformable shell
/// models", PhD thesis, Göttingen 2012 (sin form); Chen, Sastry, van Rees & Vouga, "Physical simulation of environmentally
/// induced thin shell deformation", SIGGRAPH 2018 (II from mid-edge normals with the StVK shell energy).
/// Weaknesses: exact (for quadratic height fields) only on translation-invariant lattices — on irregular meshes
/// the neighbouring heights differ and II carries an O(1) error (measured in docs/models.md); c_i jumps at a full
/// fold (θ_i = ±π, the atan2 branch), where the two faces lie on top of each other; undefined for a degenerate
/// current face; no clamp (see above). Orthotropic option: Params::orthotropic (OrthotropicBending).

#include <array>
#include <optional>

#include <bendlab/common/geometry.hpp>
#include <bendlab/energies/core/model.hpp>
#include <bendlab/energies/core/variables.hpp>

namespace bendlab {

/// Orthotropic bending (woven fabrics: warp and weft differ): stiffnesses in N·m in the material frame e1 = warp,
/// e2 = n × e1 of each rest face, with the density ½[D11 κ11² + 2 D12 κ11κ22 + D22 κ22² + 4 D66 κ12²] of the
/// curvature tensor κ = Dm⁻ᵀ II Dm⁻¹ in that frame (Dm the rest edge vectors a1, a2 in it). The isotropic plate is
/// D11 = D22 = D, D12 = νD, D66 = (1−ν)D/2 (`isotropic`), which gives the formula of KLMidedge exactly.
struct OrthotropicBending {
  double d11, d22, d12, d66;                        ///< N·m
  Eigen::Vector3d warp = Eigen::Vector3d::UnitX();  ///< warp direction, projected onto each rest face
  static OrthotropicBending isotropic(double d, double nu) { return {d, d, nu * d, 0.5 * (1.0 - nu) * d}; }
};

struct KLMidedge {
  using Variables = EdgeVectorsFromFirst<6>;

  struct Params {
    double bending_stiffness;  ///< D, N·m
    double poisson_ratio;      ///< ν, –
    /// When set, replaces D and ν by an orthotropic law (the energy is then ½δᵀKδ with that law's K).
    std::optional<OrthotropicBending> orthotropic;
    static Params from(const Material& m) { return {m.bending_stiffness(), m.poisson_ratio, std::nullopt}; }
  };

  struct Rest {
    Eigen::Matrix3d stiffness;               ///< K (J/m²), zero rows and columns on free (boundary) edges
    std::array<double, 3> rest_coefficient;  ///< c̄_i, m
    std::array<bool, 3> free_edge;           ///< edge i has no neighbour (its director is minimised out)
  };

  /// The rest of a face whose three edges all have neighbours (the ElementEnergy concept).
  static Rest make_rest(const Eigen::Matrix<double, 18, 1>& x, const Params& p) {
    return make_rest(x, p, {false, false, false});
  }

  /// The rest of a face with the boundary edges `free_edge` (their slots in x are ignored). Throws bendlab::Error
  /// for a degenerate rest face or neighbour face.
  static Rest make_rest(const Eigen::Matrix<double, 18, 1>& x, const Params& p, std::array<bool, 3> free_edge);

  /// c_i = 2 h_i sin(θ_i/2) of the edge x0 → x1 of the face (x0, x1, apex), with `neighbour` the apex of the face
  /// across it (m).
  template <class T>
  static T midedge_coefficient(const Vec3<T>& x0, const Vec3<T>& x1, const Vec3<T>& apex, const Vec3<T>& neighbour) {
    const Vec3<T> e = x1 - x0;
    const Vec3<T> a = apex - x0;
    const T height = norm(cross(e, a)) / norm(e);  // of the apex above the edge
    return 2.0 * height * sin(0.5 * hinge_angle<T>(e, a, neighbour - x0));
  }

  /// y = (q1, q2, p0, p1, p2) − q0.
  template <class T>
  static T energy(const Eigen::Matrix<T, 15, 1>& y, const Rest& rest, const Params&) {
    const T zero = lift<T>(0.0);
    const Vec3<T> q[3] = {Vec3<T>(zero, zero, zero), y.template segment<3>(0), y.template segment<3>(3)};
    T delta[3];
    for (int i = 0; i < 3; ++i) {
      if (rest.free_edge[i]) {
        delta[i] = zero;  // minimised out in K
        continue;
      }
      const Vec3<T> neighbour = y.template segment<3>(6 + 3 * i);
      delta[i] = midedge_coefficient<T>(q[(i + 1) % 3], q[(i + 2) % 3], q[i], neighbour) - rest.rest_coefficient[i];
    }
    T w = zero;
    for (int i = 0; i < 3; ++i) {
      T row = zero;
      for (int j = 0; j < 3; ++j) row = row + rest.stiffness(i, j) * delta[j];
      w = w + delta[i] * row;
    }
    return 0.5 * w;
  }
};

extern template class Term<KLMidedge>;

/// Throws bendlab::Error for a degenerate rest face of edge vectors a1, a2 (m): area ≤ 1e-10 × its longest edge²,
/// below which Ī⁻¹ of every mid-edge model has entries ~1/(ε-scale height).
void require_nondegenerate_rest_face(const Eigen::Vector3d& a1, const Eigen::Vector3d& a2);

/// K (J/m²) of a rest face with edge vectors a1 = q1 − q0, a2 = q2 − q0 (m): the bending energy of the face is
/// ½ δᵀ K δ in the mid-edge coefficients δ = c − c̄ (m), for every mid-edge model (KL-midedge, the director
/// shells of kl_director.hpp). Isotropic (D, ν) or orthotropic (Params::orthotropic); throws bendlab::Error when
/// the warp direction is normal to the face. Precondition: a non-degenerate face.
Eigen::Matrix3d midedge_bending_stiffness(const Eigen::Vector3d& a1, const Eigen::Vector3d& a2,
                                          const KLMidedge::Params& params);

/// One stencil per face: (q0, q1, q2, p0, p1, p2), p_i the apex across the edge opposite q_i, or q_i when that
/// edge is on the boundary (`free_edge` then says so). Throws MeshError for a non-manifold or inconsistently
/// oriented neighbour.
struct MidedgeStencils {
  std::vector<std::array<int, 6>> stencils;
  std::vector<std::array<bool, 3>> free_edge;
};
MidedgeStencils midedge_stencils(const TriangleMesh& mesh, const MeshTopology& topology);

/// The `KL-midedge` term over all faces of the context's rest mesh, isotropic (D, ν from the material).
std::unique_ptr<TermBase> make_kl_midedge_term(const ModelContext& context);

/// The same term with the parameters `params` (e.g. an orthotropic law). Throws MeshError naming the face when the
/// warp direction is normal to a rest face.
std::unique_ptr<TermBase> make_kl_midedge_term_with(const ModelContext& context, const KLMidedge::Params& params);

}  // namespace bendlab
