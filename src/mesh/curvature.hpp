#pragma once
/// \file
/// Discrete differential-geometry operators of triangle meshes, after Meyer, Desbrun, Schröder & Barr,
/// "Discrete differential-geometry operators for triangulated 2-manifolds" (VisMath 2002; Springer 2003), and the
/// umbrella operator of Taubin, "A signal processing approach to fair surface design" (SIGGRAPH 95).
///
/// Two layers:
///  - **One-ring kernels**, templated on the scalar (double, ceres::Jet<double, N>, SecondOrder<N>), so that bending
///    energies (MDSB03, EKS03, Tau95) evaluate them under AD on the positions of one vertex and its neighbours.
///    They follow the scalar rules of common/scalar.hpp (unqualified math, floating literals, no Eigen reductions).
///  - **Mesh-level functions** in double (curvature.cpp): the sparse cotangent Laplacian, lumped areas, angle
///    defects, and all per-vertex curvatures at once (`compute_curvature`), built on the same kernels so that the
///    two layers agree to the last bit.
///
/// Conventions, used everywhere below (docs/curvature.md has the derivations and the measured convergence):
///  - Lengths in metres: mean and principal curvatures in 1/m, Gaussian curvature in 1/m², areas in m², angles in
///    radians.
///  - Cotangent Laplacian in the **stiffness** (positive semidefinite) form:
///        (L x)_i = ½ Σ_j (cot α_ij + cot β_ij)(x_i − x_j),
///    α_ij, β_ij the angles opposite edge ij in its two faces (one face on a boundary edge). Note the sign: libigl's
///    cotmatrix is −L (negative semidefinite).
///  - Mean curvature normal K_i = (L x)_i / A_M,i = 2 H_i n_i (the "1/(2A) Σ (cot α + cot β)(x_i − x_j)" of
///    MDSB03), with the mixed Voronoi area A_M,i.
///  - Signed mean curvature H = ½ K·n̂, n̂ the unit area-weighted vertex normal, which follows the face orientation.
///    With outward normals a sphere of radius R has H = +1/R (K points outward), a cylinder H = +1/(2R).
///    The projection (rather than ½|K| with a sign) keeps H smooth under AD at flat vertices, where |K| is not.
///  - Gaussian curvature by the angle defect, K_G = (2π − Σθ)/A_M, at interior vertices.
///  - Principal curvatures κ1,2 = H ± √max(H² − K_G, 0), κ1 ≥ κ2; principal directions from a least-squares fit of
///    the curvature tensor to the normal curvatures of the ring's edges (MDSB03 §5, with the trace fixed to 2H).
///  - Boundary vertices: the one-ring is an open fan. The kernels still evaluate their sums over the fan's faces
///    (so that areas add up and energies can be written on sheets), but these sums are not curvature estimates:
///    the cotangent sum picks up the boundary's conormal and the angle sum the boundary's turning. The mesh-level
///    results therefore flag boundary vertices (VertexCurvature::interior = false) and store 0 for their H, K_G,
///    κ1, κ2 and directions; their angle defect is the turning angle π − Σθ, so that the defects of any mesh sum
///    to 2πχ (discrete Gauss–Bonnet with geodesic curvature).
///
/// Preconditions of the kernels: no degenerate (zero-area) face in the ring — cotangents divide by |u × v|. The
/// mesh-level functions check this and throw MeshError naming the face; the kernels, which run inside energies,
/// do not (a NaN there is reported by the energy core, naming the element).

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <bendlab/common/geometry.hpp>
#include <bendlab/mesh/topology.hpp>
#include <bendlab/mesh/triangle_mesh.hpp>
#include <numbers>
#include <span>
#include <tuple>
#include <utility>
#include <vector>

namespace bendlab {

// ---------------------------------------------------------------------------------------------------------------
// One-ring kernels (templated on the scalar)
// ---------------------------------------------------------------------------------------------------------------

/// The positions of a vertex x_i and of its one-ring neighbours x_j, ordered counter-clockwise about the normal
/// (the order of MeshTopology::one_rings). Face k of the ring is (x_i, x_{j_k}, x_{j_{k+1}}), counter-clockwise:
/// k = 0..n−1 cyclically when `closed` (an interior vertex, n neighbours, n faces), k = 0..n−2 for an open fan (a
/// boundary vertex, n neighbours, n−1 faces, the first and last neighbours on the boundary).
/// The struct only views the neighbours' storage (a std::span); keep that storage alive while it is used.
template <class T>
struct OneRing {
  Vec3<T> center;                       ///< x_i, metres
  std::span<const Vec3<T>> neighbours;  ///< x_j, metres, counter-clockwise
  bool closed = true;                   ///< true for an interior vertex, false for a boundary fan

  int valence() const { return static_cast<int>(neighbours.size()); }
  int num_faces() const { return closed ? valence() : valence() - 1; }
  /// The two neighbours of face k, 0 <= k < num_faces().
  const Vec3<T>& first(int k) const { return neighbours[static_cast<std::size_t>(k)]; }
  const Vec3<T>& second(int k) const { return neighbours[static_cast<std::size_t>((k + 1) % valence())]; }
};

namespace detail {

template <class T>
Vec3<T> zero3() {
  return Vec3<T>(lift<T>(0.0), lift<T>(0.0), lift<T>(0.0));
}

/// s·v, componentwise: Eigen's scalar product is not defined for a Jet vector times a double, and this keeps
/// every scalar combination (T·Vec3<T>, double·Vec3<T>) on the operators of scalar.hpp.
template <class S, class T>
Vec3<T> scaled(const S& s, const Vec3<T>& v) {
  return Vec3<T>(s * v[0], s * v[1], s * v[2]);
}

/// The unsigned angle between u and v, in [0, π]. atan2 rather than acos: acos loses half the digits near 0 and
/// π and has an infinite derivative there.
template <class T>
T corner_angle(const Vec3<T>& u, const Vec3<T>& v) {
  return atan2(norm(cross(u, v)), dot(u, v));
}

/// The per-face quantities every kernel is built from, for the corner i of face (x_i, a, b).
template <class T>
struct CornerTerms {
  T cot_a;  ///< cotangent of the angle at a (opposite edge i–b)
  T cot_b;  ///< cotangent of the angle at b (opposite edge i–a)
  T area;   ///< area of the face, m²
  /// The mixed-area share of corner i (MDSB03 §3.3): the Voronoi part (1/8)(|x_i − a|² cot_b + |x_i − b|² cot_a)
  /// for a non-obtuse face, area/2 if the angle at i is obtuse, area/4 if another angle is. The switch is taken
  /// on the plain values (it is not smooth in x; energies should use rest areas).
  T mixed_area;
};

template <class T>
CornerTerms<T> corner_terms(const Vec3<T>& xi, const Vec3<T>& a, const Vec3<T>& b) {
  const Vec3<T> ia = a - xi, ib = b - xi, ab = b - a;
  const Vec3<T> ai = xi - a, bi = xi - b, ba = a - b;
  const T twice_area = norm(cross(ia, ib));
  CornerTerms<T> t;
  t.cot_a = dot(ai, ab) / twice_area;
  t.cot_b = dot(bi, ba) / twice_area;
  t.area = 0.5 * twice_area;
  // The sign of a dot product says whether its angle is obtuse (> π/2); a right angle counts as non-obtuse, where
  // the Voronoi formula and the obtuse rule agree anyway (the circumcentre lies on the opposite edge).
  if (value_of(dot(ia, ib)) < 0.0) {
    t.mixed_area = 0.5 * t.area;
  } else if (value_of(dot(ai, ab)) < 0.0 || value_of(dot(bi, ba)) < 0.0) {
    t.mixed_area = 0.25 * t.area;
  } else {
    t.mixed_area = 0.125 * (squared_norm(ia) * t.cot_b + squared_norm(ib) * t.cot_a);
  }
  return t;
}

}  // namespace detail

/// (L x)_i = ½ Σ_j (cot α_ij + cot β_ij)(x_i − x_j), summed face by face over the ring (a boundary edge of a fan
/// has one cotangent). Stiffness sign: for a convex vertex with outward normals it points outward. Metres.
/// It is also the gradient of the ring's area with respect to x_i (∂A/∂x_i = (L x)_i for the full ring).
template <class T>
Vec3<T> cotangent_laplacian_ring(const OneRing<T>& ring) {
  Vec3<T> sum = detail::zero3<T>();
  for (int k = 0; k < ring.num_faces(); ++k) {
    const Vec3<T>& a = ring.first(k);
    const Vec3<T>& b = ring.second(k);
    const detail::CornerTerms<T> t = detail::corner_terms(ring.center, a, b);
    // Edge i–a is opposite the angle at b, edge i–b opposite the angle at a.
    sum += detail::scaled(0.5 * t.cot_b, Vec3<T>(ring.center - a));
    sum += detail::scaled(0.5 * t.cot_a, Vec3<T>(ring.center - b));
  }
  return sum;
}

/// Mixed Voronoi area A_M,i of the vertex (MDSB03 §3.3, obtuse-triangle rule, see detail::CornerTerms), m².
/// Over all vertices of a mesh, the mixed areas sum to the total area (each face is split exactly).
template <class T>
T mixed_area_ring(const OneRing<T>& ring) {
  T area = lift<T>(0.0);
  for (int k = 0; k < ring.num_faces(); ++k)
    area += detail::corner_terms(ring.center, ring.first(k), ring.second(k)).mixed_area;
  return area;
}

/// Barycentric (lumped-mass) area: one third of the area of every face of the ring, m².
template <class T>
T barycentric_area_ring(const OneRing<T>& ring) {
  T area = lift<T>(0.0);
  for (int k = 0; k < ring.num_faces(); ++k)
    area += triangle_area<T>(ring.first(k) - ring.center, ring.second(k) - ring.center);
  return area / 3.0;
}

/// Σ θ_k, the sum of the face angles at x_i, radians.
template <class T>
T angle_sum_ring(const OneRing<T>& ring) {
  T sum = lift<T>(0.0);
  for (int k = 0; k < ring.num_faces(); ++k)
    sum += detail::corner_angle<T>(ring.first(k) - ring.center, ring.second(k) - ring.center);
  return sum;
}

/// The angle defect, radians: 2π − Σθ for a closed ring (the integrated Gaussian curvature ∫K dA over the vertex's
/// area), π − Σθ for an open fan (the turning angle of the boundary polygon within the surface: the discrete
/// geodesic curvature ∫k_g ds, plus the Gaussian curvature of the half-ring — the two cannot be separated from one
/// fan). With these, the defects of any mesh sum to 2πχ.
template <class T>
T angle_defect_ring(const OneRing<T>& ring) {
  constexpr double kPi = std::numbers::pi;
  return (ring.closed ? 2.0 * kPi : kPi) - angle_sum_ring(ring);
}

/// Σ_k (x_{j_k} − x_i) × (x_{j_{k+1}} − x_i): the area-weighted vertex normal, of length 2·(ring area) for a flat
/// ring, m². Normalise it with `unit_normal_ring`.
template <class T>
Vec3<T> area_weighted_normal_ring(const OneRing<T>& ring) {
  Vec3<T> sum = detail::zero3<T>();
  for (int k = 0; k < ring.num_faces(); ++k) sum += cross<T>(ring.first(k) - ring.center, ring.second(k) - ring.center);
  return sum;
}

/// The unit area-weighted vertex normal n̂ (dimensionless).
template <class T>
Vec3<T> unit_normal_ring(const OneRing<T>& ring) {
  const Vec3<T> n = area_weighted_normal_ring(ring);
  return detail::scaled(1.0 / norm(n), n);
}

/// Mean curvature normal K_i = (L x)_i / area = 2 H n, 1/m. `area` is the vertex area to divide by: the mixed
/// area (MDSB03), the barycentric area (EKS03), or a rest area; a T or a double (a rest constant).
template <class T, class A>
Vec3<T> mean_curvature_normal_ring(const OneRing<T>& ring, const A& area) {
  const Vec3<T> lx = cotangent_laplacian_ring(ring);
  return Vec3<T>(lx[0] / area, lx[1] / area, lx[2] / area);
}

/// Signed mean curvature H = ½ K·n̂, 1/m (+1/R on a sphere with outward normals). Interior vertices only: on a
/// fan, K carries the boundary's conormal.
template <class T, class A>
T mean_curvature_ring(const OneRing<T>& ring, const A& area) {
  return 0.5 * dot(mean_curvature_normal_ring(ring, area), unit_normal_ring(ring));
}

/// Gaussian curvature by the angle defect, (2π − Σθ)/area, 1/m². Interior vertices only.
template <class T, class A>
T gaussian_curvature_ring(const OneRing<T>& ring, const A& area) {
  return angle_defect_ring(ring) / area;
}

/// Taubin's umbrella operator with uniform weights, U_i = (1/n) Σ_j (x_j − x_i), metres. Note the sign: U points
/// *inward* on a convex surface (it is −(1/n) times the graph-Laplacian "stiffness" form), and its magnitude
/// ~ h²·H depends on the edge length h, so it is a curvature only up to a mesh-dependent factor.
template <class T>
Vec3<T> umbrella_ring(const OneRing<T>& ring) {
  Vec3<T> sum = detail::zero3<T>();
  for (int j = 0; j < ring.valence(); ++j) sum += ring.neighbours[static_cast<std::size_t>(j)] - ring.center;
  return detail::scaled(1.0 / static_cast<double>(ring.valence()), sum);
}

/// Every curvature of one interior vertex, as computed by `ring_curvature`.
template <class T>
struct RingCurvature {
  T mixed_area;                   ///< A_M, m²
  Vec3<T> mean_curvature_normal;  ///< K = (L x)_i / A_M = 2 H n, 1/m
  Vec3<T> normal;                 ///< n̂, unit area-weighted vertex normal
  T mean;                         ///< H = ½ K·n̂, 1/m
  T gaussian;                     ///< K_G = (2π − Σθ)/A_M, 1/m²
  T k1, k2;                       ///< H ± √max(H² − K_G, 0), 1/m, k1 >= k2
  Vec3<T> direction1,
      direction2;  ///< unit principal directions of k1 and k2, tangent to n̂; direction2 = n̂ × direction1
};

/// Principal directions of a ring with unit normal n and mean curvature H (MDSB03 §5, simplified): each edge
/// x_i → x_j gives a normal curvature estimate κ_j = 2 (x_i − x_j)·n / |x_i − x_j|² (the curvature of the circle
/// through x_i and x_j tangent to the plane ⟂ n; +1/R on a sphere with outward n) along its tangent-plane
/// direction d_j at angle φ_j. The curvature tensor B with trace 2H, d^T B d = H + p cos 2φ + q sin 2φ, is fitted
/// by weighted least squares Σ w_j (H + p cos 2φ_j + q sin 2φ_j − κ_j)² (w_j: the area of the ring faces on
/// edge ij). Its larger eigenvalue's eigenvector is at angle ψ = ½ atan2(q, p). Returns (direction1, direction2).
/// At an umbilic (p = q = 0, e.g. any vertex of a sphere) the directions are arbitrary: direction1 is then the
/// first edge's tangent direction, and not differentiable.
template <class T>
std::pair<Vec3<T>, Vec3<T>> principal_directions_ring(const OneRing<T>& ring, const Vec3<T>& n, const T& mean) {
  // Tangent frame (t1, t2, n), t1 along the first edge's projection.
  const Vec3<T> e0 = ring.first(0) - ring.center;
  const Vec3<T> e0_tangent = e0 - detail::scaled(dot(e0, n), n);
  const Vec3<T> t1 = detail::scaled(1.0 / norm(e0_tangent), e0_tangent);
  const Vec3<T> t2 = cross(n, t1);

  // Per-edge weight: the areas of the (one or two) ring faces on edge ij, face j (between neighbours j, j+1)
  // and face j−1. Recomputed per edge rather than stored, so that the kernel does not allocate.
  const int valence = ring.valence();
  const auto face_area = [&](int k) {
    return triangle_area<T>(ring.first(k) - ring.center, ring.second(k) - ring.center);
  };
  T scc = lift<T>(0.0), scs = lift<T>(0.0), sss = lift<T>(0.0), scr = lift<T>(0.0), ssr = lift<T>(0.0);
  for (int j = 0; j < valence; ++j) {
    const Vec3<T> e = ring.neighbours[static_cast<std::size_t>(j)] - ring.center;
    const T kappa = -2.0 * dot(e, n) / squared_norm(e);
    const T d1 = dot(e, t1), d2 = dot(e, t2);
    const T r2 = d1 * d1 + d2 * d2;
    const T c = (d1 * d1 - d2 * d2) / r2;  // cos 2φ, without trigonometric calls
    const T s = 2.0 * d1 * d2 / r2;        // sin 2φ
    T w = lift<T>(0.0);
    if (j < ring.num_faces()) w += face_area(j);
    if (ring.closed || j > 0) w += face_area((j + valence - 1) % valence);
    const T residual = kappa - mean;
    scc += w * c * c;
    scs += w * c * s;
    sss += w * s * s;
    scr += w * c * residual;
    ssr += w * s * residual;
  }
  const T det = scc * sss - scs * scs;
  // Ill-posed only if all edge directions coincide modulo π (impossible for a valence >= 3 closed ring of
  // non-degenerate faces); then, as at an umbilic, keep t1.
  const double scale = value_of(scc + sss);
  T p = lift<T>(0.0), q = lift<T>(0.0);
  if (value_of(det) > 1e-12 * scale * scale) {
    p = (sss * scr - scs * ssr) / det;
    q = (scc * ssr - scs * scr) / det;
  }
  if (value_of(p) == 0.0 && value_of(q) == 0.0) return {t1, t2};  // atan2(0, 0) has no derivative
  const T psi = 0.5 * atan2(q, p);
  const Vec3<T> d1 = detail::scaled(cos(psi), t1) + detail::scaled(sin(psi), t2);
  return {d1, cross(n, d1)};
}

/// All curvatures of an interior vertex (ring.closed), with the mixed area as vertex area. On an open fan the
/// numbers are the fan sums described in the file comment, not curvatures.
template <class T>
RingCurvature<T> ring_curvature(const OneRing<T>& ring) {
  RingCurvature<T> c;
  c.mixed_area = mixed_area_ring(ring);
  c.mean_curvature_normal = mean_curvature_normal_ring(ring, c.mixed_area);
  c.normal = unit_normal_ring(ring);
  c.mean = 0.5 * dot(c.mean_curvature_normal, c.normal);
  c.gaussian = gaussian_curvature_ring(ring, c.mixed_area);
  // max(H² − K, 0) on the values: the discriminant can dip below zero by discretisation error near umbilics.
  // At (or below) zero, k1 = k2 = H; sqrt is not differentiable there, so the branch avoids sqrt(0).
  const T discriminant = c.mean * c.mean - c.gaussian;
  if (value_of(discriminant) > 0.0) {
    const T root = sqrt(discriminant);
    c.k1 = c.mean + root;
    c.k2 = c.mean - root;
  } else {
    c.k1 = c.mean;
    c.k2 = c.mean;
  }
  std::tie(c.direction1, c.direction2) = principal_directions_ring(ring, c.normal, c.mean);
  return c;
}

// ---------------------------------------------------------------------------------------------------------------
// Mesh-level operators (double)
// ---------------------------------------------------------------------------------------------------------------
//
// Every function below checks the mesh first: finite coordinates, face indices in range, and no degenerate face
// (|(x1 − x0) × (x2 − x0)| <= kZeroAreaTolerance·ℓ², the criterion of validate.hpp); otherwise it throws MeshError
// naming the face (or vertex). The functions that take a MeshTopology require it to be built from mesh.F with
// #V vertices (PreconditionError otherwise).

/// The cotangent Laplacian in stiffness form, #V by #V, symmetric positive semidefinite:
///   L_ij = −½ (cot α_ij + cot β_ij) for each edge ij (one cotangent on a boundary edge), L_ii = −Σ_{j≠i} L_ij,
/// so (L X)_i = ½ Σ_j (cot α_ij + cot β_ij)(x_i − x_j) for X = mesh.V, and L·1 = 0. Dimensionless.
/// (libigl's cotmatrix is −L.) Weights are negative across edges with an obtuse opposite-angle sum
/// (α + β > π), so L is an M-matrix only on Delaunay meshes.
Eigen::SparseMatrix<double> cotangent_laplacian(const TriangleMesh& mesh);

/// Mixed Voronoi areas A_M (MDSB03 §3.3, obtuse-triangle rule), #V values in m²; 0 at unreferenced vertices.
/// They sum to the total mesh area (to round-off) on any mesh.
Eigen::VectorXd mixed_voronoi_areas(const TriangleMesh& mesh);

/// Barycentric areas (a third of each incident face), #V values in m².
Eigen::VectorXd barycentric_areas(const TriangleMesh& mesh);

/// Angle defects, #V values in radians: 2π − Σθ at interior vertices, π − Σθ at boundary vertices (the turning
/// angle, see `angle_defect_ring`), 0 at unreferenced vertices. Their sum is 2πχ on every mesh (χ = V − E + F,
/// unreferenced vertices not counted).
Eigen::VectorXd angle_defects(const TriangleMesh& mesh, const MeshTopology& topology);

/// Unit area-weighted vertex normals, #V by 3 (zero rows at unreferenced vertices).
Positions vertex_normals(const TriangleMesh& mesh, const MeshTopology& topology);

/// Taubin's uniform umbrella operator U_i = (1/n_i) Σ_j (x_j − x_i) over the one-ring, #V by 3, metres (zero rows at
/// unreferenced vertices). At boundary vertices the same average over the fan's neighbours (not a curvature).
Positions umbrella_operator(const TriangleMesh& mesh, const MeshTopology& topology);

/// Per-vertex curvatures of a mesh (see the file comment for the conventions). All vectors have #V entries,
/// all matrices #V rows.
struct VertexCurvature {
  /// True at interior vertices (closed one-ring), where the values below are estimates. False at boundary and
  /// unreferenced vertices, where mean, gaussian, k1, k2, mean_curvature_normal and the directions are 0.
  std::vector<bool> interior;
  Eigen::VectorXd mean;              ///< H = ½ K·n̂, 1/m
  Eigen::VectorXd gaussian;          ///< K_G = (2π − Σθ)/A_M, 1/m²
  Eigen::VectorXd k1, k2;            ///< principal curvatures H ± √max(H² − K_G, 0), 1/m, k1 >= k2
  Eigen::VectorXd mixed_area;        ///< A_M, m² (also at boundary vertices; 0 at unreferenced ones)
  Eigen::VectorXd angle_defect;      ///< radians, as `angle_defects` (also at boundary vertices)
  Positions mean_curvature_normal;   ///< K = (L x)_i / A_M = 2 H n, 1/m
  Positions normal;                  ///< unit area-weighted vertex normals (also at boundary vertices)
  Positions direction1, direction2;  ///< unit principal directions of k1, k2 (arbitrary at umbilics)
};

/// All per-vertex curvatures, each vertex by `ring_curvature<double>` on its one-ring. O(#V · valence).
/// \param mesh      V (#V by 3, metres), F (#F by 3)
/// \param topology  build_topology(mesh.F, #V)
VertexCurvature compute_curvature(const TriangleMesh& mesh, const MeshTopology& topology);

/// Summary statistics of a curvature field, for reports (`bendlab curvature`).
struct CurvatureSummary {
  int num_vertices = 0;      ///< #V
  int num_interior = 0;      ///< vertices with a closed one-ring (the statistics below are over these)
  int num_boundary = 0;      ///< boundary vertices
  int num_unreferenced = 0;  ///< vertices in no face
  int num_boundary_loops = 0;
  int euler_characteristic = 0;  ///< χ = V − E + F over referenced vertices
  struct Stats {
    double min = 0.0, max = 0.0, mean = 0.0, rms = 0.0;  ///< unweighted over interior vertices
    double area_weighted_mean = 0.0;                     ///< Σ A_M f / Σ A_M over interior vertices
  };
  Stats mean_curvature;                ///< H, 1/m
  Stats gaussian_curvature;            ///< K_G, 1/m²
  double total_area = 0.0;             ///< Σ A_M over all vertices = mesh area, m²
  double integrated_gaussian = 0.0;    ///< Σ_interior (2π − Σθ) = ∫K dA over the interior vertices' areas, rad
  double boundary_turning = 0.0;       ///< Σ_boundary (π − Σθ), rad
  double gauss_bonnet_residual = 0.0;  ///< integrated_gaussian + boundary_turning − 2πχ, rad (round-off)
};

/// Summarises `curvature` (from compute_curvature on the same mesh and topology).
CurvatureSummary summarize_curvature(const VertexCurvature& curvature, const TriangleMesh& mesh,
                                     const MeshTopology& topology);

}  // namespace bendlab
