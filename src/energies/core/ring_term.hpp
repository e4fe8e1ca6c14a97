#pragma once
/// \file
/// One-ring energies: an energy of a vertex and its ordered neighbours (the curvature-operator models MDSB03,
/// EKS03, Tau95), whose stencil size — the valence — varies from vertex to vertex, evaluated by the fixed-stencil
/// machinery of term.hpp.
///
/// A ring energy `E` is a type with
///   - `struct Params` (per-term constants, SI units) and `struct Rest` (per-ring constants from the rest state);
///   - `static Rest make_rest(const OneRing<double>& rest_ring, const Params&)`, which throws bendlab::Error for an
///     unusable rest ring (RingTerm adds the vertex to the message);
///   - `template <class T> static T energy(const OneRing<T>& ring, const Rest&, const Params&)`, the energy in J
///     of one ring (mesh/curvature.hpp: positions in m, neighbours counter-clockwise, `closed` false for a
///     boundary fan), written by the rules of scalar.hpp with the one-ring kernels of curvature.hpp.
/// Both receive the ring **relative to its centre** (centre = 0, neighbour k at x_{j_k} − x_i): a ring energy is
/// translation invariant by construction, and it is differentiated through the 3n edge vectors only.
///
/// How the varying valence meets the fixed stencils: `RingTerm<E>` sorts the rings into valence buckets
/// (kRingBuckets: up to 4, 6, 8 and 12 neighbours) and holds one `Term<RingElement<E, N>>` per bucket. A ring of
/// valence n ≤ N in bucket N is padded with N − n copies of its centre index, whose edge vectors are 0 and unused
/// (their derivatives are exactly 0), so each bucket has 3N reduced variables (12, 18, 24, 36). Four buckets keep
/// the compile time of a model to four instantiations of the derivative code, while below valence 9 no ring pays
/// more than two padded slots (valence 2 pays two, 3, 5 and 7 one); the 9–12 bucket covers the rare high
/// valences. Its Hessian scalar SecondOrder<36> (second_order.hpp) is 5624 bytes, so the vector of 36 seeded
/// variables is 202 464 bytes, above Eigen's 131 072-byte compile-time limit on fixed-size objects: the TUs that
/// instantiate a RingTerm raise EIGEN_STACK_ALLOCATION_LIMIT (src/energies/CMakeLists.txt; without it umbrella.cpp
/// fails at Eigen's static assertion). The stack itself is large enough: g++ -fstack-usage gives the largest
/// Hessian frame in umbrella.cpp 473 KB, well inside the 8 MiB of the main and OpenMP threads (docs/design.md).
/// Valence 2 (a corner fan of one face) … 12 are supported; any other valence is refused with a MeshError
/// naming the vertex — never a silent wrong answer.
/// The buckets are evaluated one after another, each with the colour-ordered parallel loop of Term, so results
/// do not depend on the thread count.

#include <algorithm>
#include <array>
#include <concepts>
#include <memory>
#include <span>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/core/term.hpp>
#include <bendlab/energies/core/variables.hpp>
#include <bendlab/mesh/curvature.hpp>
#include <bendlab/mesh/topology.hpp>

namespace bendlab {

template <class E>
concept RingEnergy = requires(const OneRing<double>& ring, const typename E::Rest& rest,
                              const typename E::Params& params) {
  { E::make_rest(ring, params) } -> std::same_as<typename E::Rest>;
  { E::template energy<double>(ring, rest, params) } -> std::same_as<double>;
};

/// The largest neighbour count of each valence bucket, increasing; the last is the largest valence supported.
inline constexpr std::array<int, 4> kRingBuckets = {4, 6, 8, 12};
inline constexpr int kMinRingValence = 2;
inline constexpr int kMaxRingValence = kRingBuckets.back();

/// The index into kRingBuckets of the smallest bucket that holds `valence` neighbours, or −1 when the valence is
/// outside [kMinRingValence, kMaxRingValence].
constexpr int ring_bucket(int valence) {
  if (valence < kMinRingValence) return -1;
  for (int b = 0; b < static_cast<int>(kRingBuckets.size()); ++b)
    if (valence <= kRingBuckets[b]) return b;
  return -1;
}

/// Throws bendlab::Error when a face of the rest ring is degenerate: area ≤ 1e-10 × (its longest edge)², below
/// which its cotangents and normal lose all digits (the criterion of bending/hinge_rest.hpp).
void require_nondegenerate_ring(const OneRing<double>& ring);

/// The fixed-stencil element energy of one ring of at most N neighbours: stencil (x_i, x_{j_0}, …, x_{j_{N−1}}),
/// differentiated through the 3N edge vectors x_{j_k} − x_i. Built only by RingTerm, which computes the rests.
template <RingEnergy E, int N>
struct RingElement {
  using Variables = EdgeVectorsFromFirst<N + 1>;
  using Params = typename E::Params;
  struct Rest {
    typename E::Rest ring;  ///< the ring energy's own rest data
    int valence = 0;        ///< n ≤ N real neighbours; slots n … N−1 are padding
    bool closed = true;     ///< interior vertex (closed ring) or boundary fan
  };

  /// Not used: a ring's valence and closedness are not in its padded stencil, so RingTerm builds the rests from
  /// the mesh topology. Present for the ElementEnergy concept; throws PreconditionError if called.
  static Rest make_rest(const Eigen::Matrix<double, 3 * (N + 1), 1>&, const Params&) {
    throw PreconditionError("RingElement rests are built by RingTerm from the mesh topology");
  }

  template <class T>
  static T energy(const Eigen::Matrix<T, 3 * N, 1>& y, const Rest& rest, const Params& params) {
    std::array<Vec3<T>, N> neighbours;
    for (int k = 0; k < rest.valence; ++k) neighbours[k] = y.template segment<3>(3 * k);
    const OneRing<T> ring{Vec3<T>(lift<T>(0.0), lift<T>(0.0), lift<T>(0.0)),
                          std::span<const Vec3<T>>(neighbours.data(), static_cast<std::size_t>(rest.valence)),
                          rest.closed};
    return E::template energy<T>(ring, rest.ring, params);
  }
};

/// The ring of vertex v in the DOF vector x (3·#V, m), relative to x_v, as `OneRing<double>` over `storage`
/// (resized; keep it alive while the ring is used). Ordering and closedness from the topology.
OneRing<double> relative_ring(const MeshTopology& topology, const Eigen::VectorXd& x, int v,
                              std::vector<Eigen::Vector3d>& storage);

/// A ring energy E over the one-rings of a list of vertices.
template <RingEnergy E>
class RingTerm final : public TermBase {
 public:
  using Params = typename E::Params;

  /// Builds the term over the rings of `vertices` (indices into `topology`, whose one_rings give the neighbours
  /// and is_boundary_vertex the closedness) with rest state `rest_positions` (3·#V, m) and `params`. Throws
  /// MeshError naming the vertex when its valence is outside [kMinRingValence, kMaxRingValence] or
  /// `E::make_rest` rejects its rest ring.
  RingTerm(std::string name, const MeshTopology& topology, const std::vector<int>& vertices,
           const Eigen::VectorXd& rest_positions, Params params)
      : name_(std::move(name)), num_rings_(static_cast<int>(vertices.size())) {
    const int num_vertices = static_cast<int>(rest_positions.size() / 3);
    if (static_cast<int>(topology.one_rings.size()) != num_vertices)
      throw MeshError(detail::concat(name_, ": topology has ", topology.one_rings.size(), " vertices, the rest ",
                                     "state ", num_vertices));
    // Rings per bucket, in the order of `vertices`.
    std::array<std::vector<int>, kRingBuckets.size()> members;
    int widest = 0;
    for (int r = 0; r < num_rings_; ++r) {
      const int v = vertices[r];
      if (v < 0 || v >= num_vertices)
        throw MeshError(detail::concat(name_, ": ring ", r, " has centre vertex ", v, ", valid indices are 0..",
                                       num_vertices - 1));
      const int valence = static_cast<int>(topology.one_rings[v].size());
      const int b = ring_bucket(valence);
      if (b < 0)
        throw MeshError(detail::concat(name_, ": vertex ", v, " has valence ", valence, "; one-ring models support ",
                                       kMinRingValence, " to ", kMaxRingValence, " neighbours (remesh, or split the ",
                                       "high-valence vertex)"));
      members[b].push_back(r);
      widest = std::max(widest, kRingBuckets[b]);
    }
    stencil_size_ = 1 + widest;
    build_buckets(topology, vertices, rest_positions, params, members, std::make_index_sequence<kRingBuckets.size()>{});
    // The padded union of all stencils, for the Hessian pattern and the Objective's index check.
    padded_.assign(static_cast<std::size_t>(num_rings_) * stencil_size_, 0);
    for (int r = 0; r < num_rings_; ++r) {
      const int v = vertices[r];
      int* s = &padded_[static_cast<std::size_t>(r) * stencil_size_];
      s[0] = v;
      const std::vector<int>& ring = topology.one_rings[v];
      for (int k = 1; k < stencil_size_; ++k) s[k] = k <= static_cast<int>(ring.size()) ? ring[k - 1] : v;
    }
    params_ = std::move(params);
  }

  const std::string& name() const override { return name_; }
  const Params& params() const { return params_; }
  int num_elements() const { return num_rings_; }

  ElementList elements() const override {
    return ElementList{padded_.empty() ? nullptr : padded_.data(), num_rings_, stencil_size_};
  }

  Eigen::VectorXd element_values(const Eigen::VectorXd& x) const override {
    Eigen::VectorXd values(num_rings_);
    for_each_bucket([&](const auto& term, const std::vector<int>& rings) {
      const Eigen::VectorXd v = term.element_values(x);
      for (std::size_t k = 0; k < rings.size(); ++k) values[rings[k]] = v[static_cast<int>(k)];
    });
    return values;
  }

  double value(const Eigen::VectorXd& x) const override {
    double sum = 0.0;
    for_each_bucket([&](const auto& term, const std::vector<int>&) { sum += term.value(x); });
    return sum;
  }

  double add_gradient(const Eigen::VectorXd& x, Eigen::VectorXd& g) const override {
    double sum = 0.0;
    for_each_bucket([&](const auto& term, const std::vector<int>&) { sum += term.add_gradient(x, g); });
    return sum;
  }

  double add_hessian(const Eigen::VectorXd& x, Eigen::VectorXd& g, Eigen::SparseMatrix<double>& h,
                     const HessianOptions& options) const override {
    double sum = 0.0;
    for_each_bucket([&](const auto& term, const std::vector<int>&) { sum += term.add_hessian(x, g, h, options); });
    return sum;
  }

  void bind(const HessianPattern& pattern) override {
    std::apply([&](auto&... bucket) { (bucket.term->bind(pattern), ...); }, buckets_);
  }

 private:
  template <std::size_t B>
  struct Bucket {
    static constexpr int kN = kRingBuckets[B];
    std::unique_ptr<Term<RingElement<E, kN>>> term;
    std::vector<int> rings;  // ring indices (positions in the constructor's `vertices`) of the bucket's elements
  };

  template <std::size_t... B>
  static auto make_bucket_tuple(std::index_sequence<B...>) -> std::tuple<Bucket<B>...>;
  using Buckets = decltype(make_bucket_tuple(std::make_index_sequence<kRingBuckets.size()>{}));

  template <std::size_t... B>
  void build_buckets(const MeshTopology& topology, const std::vector<int>& vertices,
                     const Eigen::VectorXd& rest_positions, const Params& params,
                     const std::array<std::vector<int>, kRingBuckets.size()>& members, std::index_sequence<B...>) {
    (build_bucket<B>(topology, vertices, rest_positions, params, members[B]), ...);
  }

  template <std::size_t B>
  void build_bucket(const MeshTopology& topology, const std::vector<int>& vertices,
                    const Eigen::VectorXd& rest_positions, const Params& params, const std::vector<int>& rings) {
    constexpr int kN = Bucket<B>::kN;
    using Element = RingElement<E, kN>;
    using Stencil = typename Term<Element>::Stencil;
    std::vector<Stencil> stencils;
    std::vector<typename Element::Rest> rests;
    stencils.reserve(rings.size());
    rests.reserve(rings.size());
    std::vector<Eigen::Vector3d> storage;
    for (int r : rings) {
      const int v = vertices[r];
      const std::vector<int>& ring = topology.one_rings[v];
      Stencil s;
      s[0] = v;
      for (int k = 1; k <= kN; ++k) s[k] = k <= static_cast<int>(ring.size()) ? ring[k - 1] : v;
      stencils.push_back(s);
      const OneRing<double> rest_ring = relative_ring(topology, rest_positions, v, storage);
      try {
        rests.push_back({E::make_rest(rest_ring, params), rest_ring.valence(), rest_ring.closed});
      } catch (const Error& error) {
        throw MeshError(detail::concat(name_, ": the one-ring of vertex ", v, " (valence ", rest_ring.valence(),
                                       rest_ring.closed ? "" : ", boundary fan", "): ", error.what()));
      }
    }
    auto& bucket = std::get<B>(buckets_);
    bucket.term = std::make_unique<Term<Element>>(
        detail::concat(name_, " (rings of valence <= ", kN, ", element vertices: centre first)"), std::move(stencils),
        std::move(rests), static_cast<int>(rest_positions.size() / 3), params);
    bucket.rings = rings;
  }

  // Calls f(term, rings) for every non-empty bucket, in bucket order.
  template <class F>
  void for_each_bucket(F&& f) const {
    std::apply([&](const auto&... bucket) { ((bucket.rings.empty() ? void() : f(*bucket.term, bucket.rings)), ...); },
               buckets_);
  }

  std::string name_;
  int num_rings_ = 0;
  int stencil_size_ = 1;
  Params params_{};
  Buckets buckets_;
  std::vector<int> padded_;  // num_rings_ × stencil_size_ vertex indices, centre first, padded with the centre
};

/// The vertices that carry a ring in a one-ring model: every vertex of the mesh that is in a face (valence ≥ 2),
/// interior and boundary, in index order.
std::vector<int> ring_vertices(const MeshTopology& topology);

}  // namespace bendlab
