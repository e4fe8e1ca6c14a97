// COS00, the Loop-subdivision thin shell (src/energies/shell/): limit-surface weights on meshes with regular,
// irregular and boundary faces, derivatives, invariance, the rolled-cylinder calibration and the clamped plate.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/SparseCholesky>
#include <catch2/catch.hpp>

#include <bendlab/energies/calibration.hpp>
#include <bendlab/energies/core/objective.hpp>
#include <bendlab/energies/model_check.hpp>
#include <bendlab/energies/registry.hpp>
#include <bendlab/energies/shell/loop_patch.hpp>
#include <bendlab/energies/shell/subdivision_shell.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/topology.hpp>

#include "test_support.hpp"

using namespace bendlab;

namespace {

// The limit point's six rows applied to positions x (3·#V): r, r_v, r_w, r_vv, r_vw, r_ww as a 3 × 6 matrix.
Eigen::Matrix<double, 3, 6> evaluate(const LimitPointWeights& lw, const Eigen::VectorXd& x) {
  Eigen::Matrix<double, 3, 6> d = Eigen::Matrix<double, 3, 6>::Zero();
  for (std::size_t k = 0; k < lw.vertices.size(); ++k)
    for (int r = 0; r < 6; ++r) d.col(r) += lw.weights(r, static_cast<int>(k)) * x.segment<3>(3 * lw.vertices[k]);
  return d;
}

// Meshes with every kind of face: regular (valence 6), irregular interior corners (4, 5, 7, 8), boundary corners.
std::vector<TriangleMesh> test_meshes() {
  return {make_rectangle(1.0, 1.0, 5, 5), make_rectangle(1.0, 1.0, 4, 4, TriangulationPattern::Alternating),
          make_disk(1.0, 3, 5), make_icosphere(1.0, 1)};
}

}  // namespace

TEST_CASE("COS00 limit weights: regular faces take 12 vertices, irregular ones local subdivision", "[energies][shell]") {
  const TriangleMesh sheet = make_rectangle(1.0, 1.0, 5, 5);
  const MeshTopology t = build_topology(sheet.F, sheet.num_vertices());
  int regular = 0;
  for (int f = 0; f < sheet.num_faces(); ++f) {
    bool interior = true;
    for (int k = 0; k < 3; ++k) interior = interior && !t.is_boundary_vertex[sheet.F(f, k)];
    const LimitPointWeights lw = loop_limit_point(sheet, t, f, 1.0 / 3.0, 1.0 / 3.0);
    if (interior) {
      CHECK(lw.vertices.size() == 12);
      CHECK(lw.subdivision_levels == 0);
      ++regular;
    }
  }
  CHECK(regular == 2 * 3 * 3);
  // The icosphere's faces at a valence-5 vertex need one subdivision step at the centroid, two at the three-point
  // rule's node next to the irregular corner (the corner child's centroid), and none next to a regular corner.
  const TriangleMesh sphere = make_icosphere(1.0, 1);
  const MeshTopology ts = build_topology(sphere.F, sphere.num_vertices());
  for (int f = 0; f < sphere.num_faces(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const bool irregular = ts.one_rings[sphere.F(f, k)].size() != 6;
      const double v = k == 1 ? 2.0 / 3.0 : 1.0 / 6.0, w = k == 2 ? 2.0 / 3.0 : 1.0 / 6.0;
      const LimitPointWeights lw = loop_limit_point(sphere, ts, f, v, w);
      const bool any_irregular = std::any_of(&sphere.F(f, 0), &sphere.F(f, 0) + 3,
                                             [&](int c) { return ts.one_rings[c].size() != 6; });
      INFO("face " << f << ", corner " << k);
      CHECK(lw.subdivision_levels == (irregular ? 2 : any_irregular ? 1 : 0));
      CHECK(lw.vertices.size() == (any_irregular ? 11u : 12u));  // N + 6 with N = 5
    }
  }
  CHECK_THROWS_AS(loop_limit_point(sheet, t, 0, 0.8, 0.8), MeshError);
  CHECK_THROWS_AS(loop_limit_point(sheet, t, sheet.num_faces(), 0.2, 0.2), MeshError);
}

namespace {

// The limit of a vertex under repeated Loop subdivision of its closed one-ring alone (independently of the library:
// the vertex rule (1 − nβ)x + βΣx_i and the edge rule 3/8(x + x_i) + 1/8(x_{i−1} + x_{i+1}) map the ring onto
// itself; its differences shrink geometrically, so 200 steps reach round-off).
Eigen::Vector3d limit_by_subdivision(Eigen::Vector3d x, std::vector<Eigen::Vector3d> ring) {
  const int n = static_cast<int>(ring.size());
  const double beta = (5.0 / 8.0 - std::pow(3.0 / 8.0 + 0.25 * std::cos(2.0 * std::numbers::pi / n), 2)) / n;
  for (int step = 0; step < 200; ++step) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& r : ring) sum += r;
    std::vector<Eigen::Vector3d> next(n);
    for (int i = 0; i < n; ++i)
      next[i] = 0.375 * (x + ring[i]) + 0.125 * (ring[(i + n - 1) % n] + ring[(i + 1) % n]);
    x = (1.0 - n * beta) * x + beta * sum;
    ring = next;
  }
  return x;
}

Eigen::Vector3d apply(const LimitPositionWeights& lw, const TriangleMesh& mesh) {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < lw.vertices.size(); ++k)
    x += lw.weights[static_cast<int>(k)] * mesh.V.row(lw.vertices[k]).transpose();
  return x;
}

}  // namespace

TEST_CASE("COS00 vertex limit positions: Loop's limit mask at every valence, boundary ghosts included",
          "[energies][shell]") {
  // Valence 6 (interior, and straight boundary edges closed by two ghosts): the same as the regular patch at the
  // corner, to round-off.
  TriangleMesh sheet = make_rectangle(1.0, 1.0, 5, 5);
  for (int v = 0; v < sheet.num_vertices(); ++v)
    sheet.V(v, 2) = sheet.V(v, 0) * sheet.V(v, 0) + 0.3 * sheet.V(v, 1) + sheet.V(v, 0) * sheet.V(v, 1);
  const MeshTopology t = build_topology(sheet.F, sheet.num_vertices());
  int regular = 0;
  for (int v = 0; v < sheet.num_vertices(); ++v) {
    const LimitPositionWeights lw = loop_vertex_limit_position(sheet, t, v);
    CHECK(lw.weights.sum() == Approx(1.0).epsilon(1e-14));
    const int valence = static_cast<int>(t.one_rings[v].size()) + (t.is_boundary_vertex[v] ? 2 : 0);
    if (valence != 6) continue;
    const int f = t.vertex_faces[v].front();
    const int corner = sheet.F(f, 0) == v ? 0 : sheet.F(f, 1) == v ? 1 : 2;
    const LimitPointWeights patch = loop_limit_point(sheet, t, f, corner == 1 ? 1.0 : 0.0, corner == 2 ? 1.0 : 0.0);
    const Eigen::Vector3d from_patch = evaluate(patch, as_dof_vector(sheet.V)).col(0);
    CHECK((apply(lw, sheet) - from_patch).norm() < 1e-14);
    ++regular;
  }
  CHECK(regular == 36 - 4);  // all but the corners: 3 + 2 ghosts on the diagonal's two, 2 + 2 on the others
  // The corner (0, 0) of the regular pattern: ring (1,0), (1,1), (0,1) and the ghosts across its two boundary edges,
  // x00 + x01 − x11 and x00 + x10 − x11 (the header's point reflection): valence 5.
  const auto node = [&](int i, int j) { return Eigen::Vector3d(sheet.V.row(j * 6 + i).transpose()); };
  const Eigen::Vector3d x00 = node(0, 0), x10 = node(1, 0), x11 = node(1, 1), x01 = node(0, 1);
  const Eigen::Vector3d corner_limit = limit_by_subdivision(x00, {x10, x11, x01, x00 + x01 - x11, x00 + x10 - x11});
  CHECK((apply(loop_vertex_limit_position(sheet, t, 0), sheet) - corner_limit).norm() < 1e-13);
  // An interior vertex of valence 5 (the icosphere's): the mask is the limit of subdivision.
  const TriangleMesh sphere = make_icosphere(1.0, 1);
  const MeshTopology ts = build_topology(sphere.F, sphere.num_vertices());
  int irregular = 0;
  for (int v = 0; v < sphere.num_vertices(); ++v) {
    if (ts.one_rings[v].size() == 6) continue;
    std::vector<Eigen::Vector3d> ring;
    for (int r : ts.one_rings[v]) ring.push_back(sphere.V.row(r).transpose());
    const Eigen::Vector3d expected = limit_by_subdivision(sphere.V.row(v).transpose(), ring);
    CHECK((apply(loop_vertex_limit_position(sphere, ts, v), sphere) - expected).norm() < 1e-13);
    ++irregular;
  }
  CHECK(irregular == 12);
  // The corner point of a face at an irregular vertex is refused at once (it used to subdivide 12 levels, 4× the
  // net per level, out of memory), pointing to the mask.
  const int f = ts.vertex_faces[0].front();
  const int k = sphere.F(f, 0) == 0 ? 0 : sphere.F(f, 1) == 0 ? 1 : 2;
  REQUIRE(ts.one_rings[0].size() == 5);
  CHECK_THROWS_WITH(loop_limit_point(sphere, ts, f, k == 1 ? 1.0 : 0.0, k == 2 ? 1.0 : 0.0),
                    Catch::Contains("loop_vertex_limit_position"));
}

TEST_CASE("COS00 limit weights: constants and affine fields reproduced, C1 across every edge", "[energies][shell]") {
  std::mt19937 rng(11);
  for (const TriangleMesh& mesh : test_meshes()) {
    const MeshTopology t = build_topology(mesh.F, mesh.num_vertices());
    // A random affine image of the mesh is its own limit surface's affine image: r_vv = r_vw = r_ww = 0 for a flat
    // net, and the weights of r sum to 1 (round-off of ~30 weights of order 1 through ≤ 2 subdivision levels).
    const Eigen::VectorXd x = test::perturbed(as_dof_vector(mesh.V), 0.05, rng);
    for (int f = 0; f < mesh.num_faces(); ++f) {
      const LimitPointWeights lw = loop_limit_point(mesh, t, f, 0.25, 0.4);
      CHECK(lw.weights.row(0).sum() == Approx(1.0).margin(1e-13));
      for (int r = 1; r < 6; ++r) CHECK(std::abs(lw.weights.row(r).sum()) <= 1e-12);
    }
    // C1 (and C0) across each interior edge: the same point evaluated from both faces has the same position and
    // the same tangent plane — through the regular, the subdivided and the ghost-extended patches alike.
    for (const Hinge& h : t.hinges)
      for (double s : {0.3, 0.5}) {
        // Edge v0 → v1 in f0; the point v0 + s (v1 − v0), in each face's own (v, w).
        const auto param = [&](int f, int from, int to, double fraction) {
          const int a = mesh.F(f, 0), b = mesh.F(f, 1);
          Eigen::Vector2d p[3] = {{0, 0}, {1, 0}, {0, 1}};
          const auto corner = [&](int x) { return x == a ? 0 : x == b ? 1 : 2; };
          return Eigen::Vector2d((1 - fraction) * p[corner(from)] + fraction * p[corner(to)]);
        };
        const Eigen::Vector2d p0 = param(h.f0, h.v0, h.v1, s), p1 = param(h.f1, h.v0, h.v1, s);
        const Eigen::Matrix<double, 3, 6> d0 = evaluate(loop_limit_point(mesh, t, h.f0, p0[0], p0[1]), x);
        const Eigen::Matrix<double, 3, 6> d1 = evaluate(loop_limit_point(mesh, t, h.f1, p1[0], p1[1]), x);
        const Eigen::Vector3d n0 = d0.col(1).cross(d0.col(2)).normalized();
        const Eigen::Vector3d n1 = d1.col(1).cross(d1.col(2)).normalized();
        INFO("edge " << h.v0 << "-" << h.v1 << ", s = " << s);
        CHECK((d0.col(0) - d1.col(0)).norm() <= 1e-12);
        CHECK((n0 - n1).norm() <= 1e-10);  // a normal from two O(1) tangents: round-off relative to 1
      }
  }
}

TEST_CASE("COS00 limit weights: second derivatives exact for a quadratic height field", "[energies][shell]") {
  // On a regular lattice the interior patches reproduce quadratics up to a constant, so r,αβ·ẑ equals the exact
  // second derivative of the height along the patch parameters (here both are computed from the grid map).
  const TriangleMesh sheet = make_rectangle(1.0, 1.0, 6, 6);
  const MeshTopology t = build_topology(sheet.F, sheet.num_vertices());
  const double a = 1.3, b = -0.4, c = 0.7;  // z = ½(a x² + 2b xy + c y²)
  Positions p = sheet.V;
  for (int i = 0; i < p.rows(); ++i) p(i, 2) = 0.5 * (a * p(i, 0) * p(i, 0) + 2 * b * p(i, 0) * p(i, 1) + c * p(i, 1) * p(i, 1));
  const Eigen::VectorXd x = as_dof_vector(p);
  const Eigen::Matrix2d hessian = (Eigen::Matrix2d() << a, b, b, c).finished();
  for (int f = 0; f < sheet.num_faces(); ++f) {
    if (std::any_of(&sheet.F(f, 0), &sheet.F(f, 0) + 3, [&](int v) { return t.is_boundary_vertex[v]; })) continue;
    const Eigen::Matrix<double, 3, 6> d = evaluate(loop_limit_point(sheet, t, f, 0.2, 0.3), x);
    Eigen::Matrix<double, 2, 2> e;  // ∂(x, y)/∂(v, w): the face's edge vectors
    e.col(0) = (sheet.V.row(sheet.F(f, 1)) - sheet.V.row(sheet.F(f, 0))).head<2>().transpose();
    e.col(1) = (sheet.V.row(sheet.F(f, 2)) - sheet.V.row(sheet.F(f, 0))).head<2>().transpose();
    const Eigen::Matrix2d exact = e.transpose() * hessian * e;
    CHECK(d(2, 3) == Approx(exact(0, 0)).margin(1e-13));
    CHECK(d(2, 4) == Approx(exact(0, 1)).margin(1e-13));
    CHECK(d(2, 5) == Approx(exact(1, 1)).margin(1e-13));
    CHECK(d.block<2, 3>(0, 3).norm() <= 1e-13);  // x, y are affine
  }
}

TEST_CASE("COS00: zero energy at rest, Taylor tests, rigid-motion invariance", "[energies][shell]") {
  std::mt19937 rng(4);
  for (unsigned seed : {1u, 2u, 3u}) {
    const DerivativeCheckReport r = check_model_derivatives(find_model("COS00"), derivative_check_sheet(), Material{}, seed);
    INFO("check sheet, seed " << seed << "\n" << r.log());
    CHECK(r.passed);
  }
  for (const TriangleMesh& mesh : test_meshes()) {
    TriangleMesh rest = mesh;
    rest.V *= 0.05;  // 5 cm: cloth scale, with the default material
    const MeshTopology topology = build_topology(rest.F, rest.num_vertices());
    Objective objective(rest.num_vertices());
    objective.add_term(find_model("COS00").make(ModelContext{rest, topology, Material{}}));
    const Eigen::VectorXd x0 = as_dof_vector(rest.V);
    Eigen::VectorXd g;
    CHECK(objective.gradient(x0, g) == 0.0);  // the strains are computed by the same operations as their rest values
    CHECK(g.cwiseAbs().maxCoeff() == 0.0);
    const Eigen::VectorXd x = test::perturbed(x0, 2e-3, rng);
    test::require_derivatives_pass(objective, x);
    test::require_rigid_motion_invariance(objective, x, rng);
  }
}

TEST_CASE("COS00: bad input is refused with a message", "[energies][shell]") {
  const TriangleMesh sheet = make_rectangle(1.0, 1.0, 3, 3);
  const MeshTopology t = build_topology(sheet.F, sheet.num_vertices());
  CHECK_THROWS_AS(SubdivisionShellTerm(sheet, t, {1.0, 1.0, 0.7}), ParameterError);
  CHECK_THROWS_AS(SubdivisionShellTerm(sheet, t, {-1.0, 1.0, 0.3}), ParameterError);
  TriangleMesh collapsed = sheet;
  collapsed.V.col(1).setZero();  // every face degenerate
  CHECK_THROWS_AS(SubdivisionShellTerm(collapsed, t, {1.0, 1.0, 0.3}), MeshError);
}

TEST_CASE("COS00 three-point quadrature: Taylor tests and rigid-motion invariance", "[energies][shell]") {
  // Three elements per face, at nodes that need up to two subdivision levels next to an irregular corner.
  std::mt19937 rng(8);
  for (const TriangleMesh& mesh : {make_icosphere(0.05, 1), make_disk(0.05, 2, 5)}) {
    const MeshTopology topology = build_topology(mesh.F, mesh.num_vertices());
    Objective objective(mesh.num_vertices());
    objective.add_term(std::make_unique<SubdivisionShellTerm>(mesh, topology, SubdivisionShellParams::from(Material{}),
                                                              ShellQuadrature::ThreePoint));
    CHECK(objective.value(as_dof_vector(mesh.V)) == 0.0);
    const Eigen::VectorXd x = test::perturbed(as_dof_vector(mesh.V), 2e-3, rng);
    test::require_derivatives_pass(objective, x);
    test::require_rigid_motion_invariance(objective, x, rng);
  }
}
