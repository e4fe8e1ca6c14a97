#pragma once
/// \file
/// Loop-subdivision Kirchhoff–Love thin shell (Cirak, Ortiz & Schröder, "Subdivision surfaces: a new paradigm for
/// thin-shell finite-element analysis", IJNME 47 (2000) 2039–2072; Loop, MSc thesis, Utah 1987; Stam, SIGGRAPH 98
/// course notes) — model id `COS00`.
///
/// \f[ W = \sum_{f}\sum_{q} w_q\,|\bar a_1\times\bar a_2|\,\Big[\tfrac12\,\tfrac{Eh}{1-\nu^2}\,Q(\alpha)
///        + \tfrac12\,D\,Q(\beta)\Big],\quad \alpha_{\alpha\beta} = \tfrac12(a_{\alpha\beta}-\bar a_{\alpha\beta}),\quad
///        \beta_{\alpha\beta} = b_{\alpha\beta}-\bar b_{\alpha\beta} \f]
/// with a_αβ, b_αβ the first and second fundamental forms (geometry.hpp, fundamental_forms) of the limit surface
/// r = Σ_I N_I x_I at the quadrature point, barred on the rest control net (curved rest shapes are automatic),
/// and Q the plane-stress form of plane_stress_invariant.hpp. In the linear limit the bending part is the Kirchhoff
/// density (D/2)[(κ1+κ2)² − 2(1−ν)κ1κ2] (membrane: the StVK plane-stress membrane). W in J; E in Pa, h in m,
/// D = Eh³/(12(1−ν²)) in N·m (or the material's override), ν dimensionless.
/// Sign convention: the force on the vertices is −∇W.
///
/// Stencil: the mesh vertices of the face's control net (union of its corners' one-rings: 12 for a regular face,
/// N + 6 with one corner of valence N; loop_patch.hpp), sorted by index, in size buckets 12, 18, 30 (padded with
/// zero-weight copies of the first vertex), so that a term is three fixed-stencil Terms. Reduced variables: the 15
/// surface derivatives (a1, a2, r,11, r,12, r,22) at the quadrature point, y = J q with the per-element constant
/// J = W ⊗ I₃ (W the 5 derivative rows of the limit weights): the Hessian's second-order scalar runs over these
/// 15 variables whatever the stencil size, and H = Jᵀ ∇²ψ J.
/// Quadrature: one element per (face, quadrature point); one point at the centroid, weight ½ (COS00's choice), or
/// the degree-2 three-point rule at (1/6,1/6), (2/3,1/6), (1/6,2/3), weights 1/6.
/// Boundaries (loop_patch.hpp): point-reflected ghost vertices, eliminated. Simply supported: fix the boundary
/// vertices (the reflection makes the limit surface pass through them); clamped: also fix the first interior row;
/// free: nothing fixed.
/// Weaknesses: membrane locking on coarse meshes in bending-dominated curved problems; the reflected ghosts
/// reproduce affine but not quadratic fields, an O(h²) control-point error in a strip of width O(h) along the
/// boundary (energy error O(h) in bending across the boundary); a clamp fixes one row more than the clamped
/// edge; cost: a stencil of 12–30 vertices per element.

#include <array>
#include <memory>
#include <tuple>
#include <vector>

#include <Eigen/Core>

#include <bendlab/common/error.hpp>
#include <bendlab/common/geometry.hpp>
#include <bendlab/energies/core/model.hpp>
#include <bendlab/energies/core/term.hpp>
#include <bendlab/energies/shell/plane_stress_invariant.hpp>

namespace bendlab {

/// Quadrature rule per face of a COS00 term.
enum class ShellQuadrature { OnePoint, ThreePoint };

/// Material constants of the shell (SI).
struct SubdivisionShellParams {
  double membrane_stiffness = 0.0;  ///< Eh/(1−ν²), N/m (0: bending only)
  double bending_stiffness = 0.0;   ///< D, N·m (0: membrane only)
  double poisson_ratio = 0.0;       ///< ν
  static SubdivisionShellParams from(const Material& m) {
    return {m.youngs_modulus * m.thickness / (1.0 - m.poisson_ratio * m.poisson_ratio), m.bending_stiffness(),
            m.poisson_ratio};
  }
};

/// Rest data of one quadrature point (independent of the stencil size).
struct ShellPointRest {
  double area_weight = 0.0;                 ///< w_q |ā1 × ā2|, m²
  Eigen::Matrix2d metric_inverse;           ///< Ā⁻¹, 1/m²
  std::array<double, 3> metric{};           ///< ā11, ā12, ā22, m²
  std::array<double, 3> curvature{};        ///< b̄11, b̄12, b̄22, m
};

/// The shell energy density at one point from the surface derivatives y = (a1, a2, r,11, r,12, r,22) (15, m).
template <class T>
T shell_point_energy(const Eigen::Matrix<T, 15, 1>& y, const ShellPointRest& rest, const SubdivisionShellParams& p) {
  const FundamentalForms<T> f = fundamental_forms<T>(y.template segment<3>(0), y.template segment<3>(3),
                                                     y.template segment<3>(6), y.template segment<3>(9),
                                                     y.template segment<3>(12));
  const T membrane = plane_stress_invariant<T>(rest.metric_inverse, 0.5 * (f.a11 - rest.metric[0]),
                                               0.5 * (f.a12 - rest.metric[1]), 0.5 * (f.a22 - rest.metric[2]),
                                               p.poisson_ratio);
  const T bending = plane_stress_invariant<T>(rest.metric_inverse, f.b11 - rest.curvature[0],
                                              f.b12 - rest.curvature[1], f.b22 - rest.curvature[2], p.poisson_ratio);
  return (0.5 * rest.area_weight) * (p.membrane_stiffness * membrane + p.bending_stiffness * bending);
}

/// Reduced variables of a COS00 element: the 5 surface derivatives (15 numbers) as y = (W ⊗ I₃) q with the
/// element's constant weights W (Rest::weights, 5 × N).
template <int N>
struct LoopSurfaceDerivatives {
  static constexpr int kNumVertices = N;
  static constexpr int kNumVariables = 15;
  static constexpr bool kIsIdentity = false;

  template <class Rest>
  static Eigen::Matrix<double, 15, 3 * N> jacobian(const Rest& rest) {
    Eigen::Matrix<double, 15, 3 * N> j = Eigen::Matrix<double, 15, 3 * N>::Zero();
    for (int r = 0; r < 5; ++r)
      for (int k = 0; k < N; ++k)
        for (int c = 0; c < 3; ++c) j(3 * r + c, 3 * k + c) = rest.weights(r, k);
    return j;
  }
};

/// One quadrature point of a COS00 face with a stencil of at most N vertices. Built only by
/// SubdivisionShellTerm, which computes the rests from the mesh.
template <int N>
struct SubdivisionShellElement {
  using Variables = LoopSurfaceDerivatives<N>;
  using Params = SubdivisionShellParams;
  struct Rest {
    ShellPointRest point;
    Eigen::Matrix<double, 5, N> weights;  ///< rows r_v, r_w, r_vv, r_vw, r_ww; zero in padded columns
  };

  /// Not used (the weights come from the mesh topology); present for the ElementEnergy concept. Throws.
  static Rest make_rest(const Eigen::Matrix<double, 3 * N, 1>&, const Params&) {
    throw PreconditionError("SubdivisionShellElement rests are built by SubdivisionShellTerm from the mesh");
  }

  template <class T>
  static T energy(const Eigen::Matrix<T, 15, 1>& y, const Rest& rest, const Params& p) {
    return shell_point_energy<T>(y, rest.point, p);
  }
};

/// Stencil-size buckets of a COS00 term; the last is the largest supported stencil.
inline constexpr std::array<int, 3> kShellBuckets = {12, 18, 30};

/// The COS00 energy of a mesh: one element per face and quadrature point, in kShellBuckets.
class SubdivisionShellTerm final : public TermBase {
 public:
  /// Builds the term on the rest mesh `rest` (its positions are the rest control net, m) with topology
  /// `topology`. Throws MeshError naming the face when its control net is unsupported (loop_patch.hpp) or its
  /// rest limit surface is degenerate (|ā1 × ā2| ≤ 1e-12 × |ā1||ā2|), and ParameterError for negative stiffnesses
  /// or ν outside (−1, 0.5).
  SubdivisionShellTerm(const TriangleMesh& rest, const MeshTopology& topology, SubdivisionShellParams params,
                       ShellQuadrature quadrature = ShellQuadrature::OnePoint, std::string name = "COS00");

  const std::string& name() const override { return name_; }
  int num_elements() const { return num_elements_; }
  ElementList elements() const override {
    return ElementList{padded_.empty() ? nullptr : padded_.data(), num_elements_, stencil_size_};
  }
  Eigen::VectorXd element_values(const Eigen::VectorXd& x) const override;
  double value(const Eigen::VectorXd& x) const override;
  double add_gradient(const Eigen::VectorXd& x, Eigen::VectorXd& g) const override;
  double add_hessian(const Eigen::VectorXd& x, Eigen::VectorXd& g, Eigen::SparseMatrix<double>& h,
                     const HessianOptions& options) const override;
  void bind(const HessianPattern& pattern) override;

 private:
  template <int N>
  struct Bucket {
    std::unique_ptr<Term<SubdivisionShellElement<N>>> term;
    std::vector<int> elements;  // element indices of the bucket's elements
  };
  using Buckets = std::tuple<Bucket<kShellBuckets[0]>, Bucket<kShellBuckets[1]>, Bucket<kShellBuckets[2]>>;

  // Calls f(term, elements) for every non-empty bucket, in bucket order.
  template <class F>
  void for_each_bucket(F&& f) const {
    std::apply([&](const auto&... b) { ((b.elements.empty() ? void() : f(*b.term, b.elements)), ...); }, buckets_);
  }

  std::string name_;
  int num_elements_ = 0;
  int stencil_size_ = 1;
  Buckets buckets_;
  std::vector<int> padded_;  // num_elements_ × stencil_size_ vertex indices
};

extern template class Term<SubdivisionShellElement<12>>;
extern template class Term<SubdivisionShellElement<18>>;
extern template class Term<SubdivisionShellElement<30>>;

/// The full shell, membrane and bending, one-point quadrature, on the context's rest mesh and material (a term
/// named "COS00 shell"): what a shell problem solved with COS00 alone needs.
std::unique_ptr<TermBase> make_subdivision_shell_term(const ModelContext& context);

/// The registry's two halves of the same shell, so that a scene names what it models like every other pair of
/// models: `COS00` is the bending energy only (combine it with any membrane: `stvk`, `neohookean` or
/// `COS00-membrane`), `COS00-membrane` the membrane energy on the limit surface only. Together they equal
/// make_subdivision_shell_term (each evaluates the patch, so the pair costs twice the full term).
std::unique_ptr<TermBase> make_subdivision_bending_term(const ModelContext& context);
std::unique_ptr<TermBase> make_subdivision_membrane_term(const ModelContext& context);

}  // namespace bendlab
