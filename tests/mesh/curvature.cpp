#include <bendlab/common/error.hpp>
#include <bendlab/mesh/curvature.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/topology.hpp>
#include <bendlab/mesh/validate.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include "test_support.hpp"

using namespace bendlab;
using Catch::Matchers::Contains;

namespace {

constexpr double kPi = std::numbers::pi;

// ---------------------------------------------------------------------------------------------------------------
// Test surfaces with known curvature, regular and irregular ("jittered": every vertex moved tangentially by a
// random fraction of the local spacing, then put back exactly on the surface; same connectivity, but the stencils
// lose their central symmetry).
// ---------------------------------------------------------------------------------------------------------------

// Uniform in [−1, 1) from mt19937 by hand, so that a seed gives the same mesh with every standard library.
struct Jitter {
  std::mt19937 rng;
  explicit Jitter(unsigned seed) : rng(seed) {}
  double operator()() { return 2.0 * (static_cast<double>(rng()) / 4294967296.0) - 1.0; }
};

struct Exact {
  double mean, gaussian, k1, k2;
};

struct TestSurface {
  std::string name;
  TriangleMesh mesh;
  std::vector<Exact> exact;  // per vertex
  double h;                  // mean edge length, m
};

double mean_edge_length(const TriangleMesh& m) {
  const MeshTopology t = build_topology(m.F, m.num_vertices());
  double sum = 0.0;
  for (const auto& [a, b] : t.edges) sum += (m.V.row(a) - m.V.row(b)).norm();
  return sum / static_cast<double>(t.edges.size());
}

// Sphere of radius R (outward normals): H = 1/R, K = 1/R² everywhere.
TestSurface sphere(double R, int subdivisions, double jitter, unsigned seed = 7) {
  TestSurface s{"sphere", make_icosphere(R, subdivisions), {}, 0.0};
  s.h = mean_edge_length(s.mesh);
  if (jitter > 0.0) {
    Jitter rand(seed);
    for (int v = 0; v < s.mesh.num_vertices(); ++v) {
      const Eigen::Vector3d x = s.mesh.V.row(v);
      const Eigen::Vector3d n = x.normalized();
      const Eigen::Vector3d t1 = n.unitOrthogonal(), t2 = n.cross(t1);
      const double a = rand(), b = rand();
      s.mesh.V.row(v) = (R * (x + jitter * s.h * (a * t1 + b * t2)).normalized()).transpose();
    }
  }
  s.exact.assign(static_cast<std::size_t>(s.mesh.num_vertices()), Exact{1.0 / R, 1.0 / (R * R), 1.0 / R, 1.0 / R});
  return s;
}

// Torus ((R + r cos v) cos u, (R + r cos v) sin u, r sin v), outward normals. Principal curvatures: 1/r along the
// tube (v), cos v/(R + r cos v) along the major circle (u); H = (R + 2r cos v)/(2r(R + r cos v)),
// K = cos v/(r(R + r cos v)). Jitter moves (u, v) by up to jitter·(grid step), which keeps the vertex on the torus.
TestSurface torus(double R, double r, int n_major, int n_minor, double jitter, unsigned seed = 11) {
  TestSurface s{"torus", make_torus(R, r, n_major, n_minor), {}, 0.0};
  s.h = mean_edge_length(s.mesh);
  Jitter rand(seed);
  for (int i = 0; i < n_major; ++i)
    for (int j = 0; j < n_minor; ++j) {
      double u = 2.0 * kPi * i / n_major, v = 2.0 * kPi * j / n_minor;
      if (jitter > 0.0) {
        u += jitter * (2.0 * kPi / n_major) * rand();
        v += jitter * (2.0 * kPi / n_minor) * rand();
      }
      const double rho = R + r * std::cos(v);
      s.mesh.V.row(i * n_minor + j) << rho * std::cos(u), rho * std::sin(u), r * std::sin(v);
      const double ku = std::cos(v) / rho, kv = 1.0 / r;
      s.exact.push_back({0.5 * (ku + kv), ku * kv, std::max(ku, kv), std::min(ku, kv)});
    }
  return s;
}

// Open cylinder of radius R, length L about z: H = 1/(2R), K = 0, κ1 = 1/R (around), κ2 = 0 (along). Jitter
// moves interior rings' vertices in angle and height; the boundary rings stay put.
TestSurface cylinder(double R, double L, int n_around, int n_along, double jitter, unsigned seed = 13) {
  TestSurface s{"cylinder", make_cylinder(R, L, n_around, n_along), {}, 0.0};
  s.h = mean_edge_length(s.mesh);
  if (jitter > 0.0) {
    Jitter rand(seed);
    for (int j = 1; j < n_along; ++j)
      for (int i = 0; i < n_around; ++i) {
        const double theta = 2.0 * kPi * i / n_around + jitter * (2.0 * kPi / n_around) * rand();
        const double z = L * j / n_along + jitter * (L / n_along) * rand();
        s.mesh.V.row(j * n_around + i) << R * std::cos(theta), R * std::sin(theta), z;
      }
  }
  s.exact.assign(static_cast<std::size_t>(s.mesh.num_vertices()), Exact{0.5 / R, 0.0, 1.0 / R, 0.0});
  return s;
}

// Errors of one curvature computation against the exact values, over interior vertices.
struct Errors {
  double h;
  int vertices;
  double mean_max;       // max |H − H*| / max |H*|
  double gauss_max;      // max |K − K*| / max |K*|   (K* ≠ 0)
  double mean_weighted;  // |Σ A_M H − Σ A_M H*| / Σ A_M |H*|: an area-weighted (integrated) error
};

Errors measure(const TestSurface& s) {
  const MeshTopology topology = build_topology(s.mesh.F, s.mesh.num_vertices());
  const VertexCurvature c = compute_curvature(s.mesh, topology);
  double mean_scale = 0.0, gauss_scale = 0.0;
  for (const Exact& e : s.exact) {
    mean_scale = std::max(mean_scale, std::abs(e.mean));
    gauss_scale = std::max(gauss_scale, std::abs(e.gaussian));
  }
  Errors err{s.h, s.mesh.num_vertices(), 0.0, 0.0, 0.0};
  double signed_sum = 0.0, abs_sum = 0.0;
  for (int v = 0; v < s.mesh.num_vertices(); ++v) {
    if (!c.interior[static_cast<std::size_t>(v)]) continue;
    const Exact& e = s.exact[static_cast<std::size_t>(v)];
    err.mean_max = std::max(err.mean_max, std::abs(c.mean[v] - e.mean) / mean_scale);
    if (gauss_scale > 0.0) err.gauss_max = std::max(err.gauss_max, std::abs(c.gaussian[v] - e.gaussian) / gauss_scale);
    signed_sum += c.mixed_area[v] * (c.mean[v] - e.mean);
    abs_sum += c.mixed_area[v] * std::abs(e.mean);
  }
  err.mean_weighted = std::abs(signed_sum) / abs_sum;
  return err;
}

// Weak (distributional) errors: the discrete curvatures integrated against a smooth test function φ,
//   |Σ_i A_M,i H_i φ(x_i) − ∫ H φ dA| / ∫ |H φ| dA   and   |Σ_i (2π − Σθ)_i φ(x_i) − ∫ K φ dA| / ∫ |K φ| dA,
// the sense in which the cotangent operator converges on general meshes (Hildebrandt, Polthier & Wardetzky 2006;
// Wardetzky 2008).
struct WeakErrors {
  double mean, gauss;
};

double test_function(const Eigen::Vector3d& x) { return std::exp(0.5 * x[0] - 0.3 * x[1] + 0.7 * x[2]); }

// ∫ f dA over the torus by the trapezoidal rule in (u, v), spectrally accurate for smooth periodic integrands.
double torus_integral(double R, double r, const std::function<double(double, double, const Eigen::Vector3d&)>& f) {
  const int n = 400;
  double sum = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double u = 2.0 * kPi * i / n, v = 2.0 * kPi * j / n, rho = R + r * std::cos(v);
      sum += f(u, v, Eigen::Vector3d(rho * std::cos(u), rho * std::sin(u), r * std::sin(v))) * r * rho;
    }
  return sum * (2.0 * kPi / n) * (2.0 * kPi / n);
}

WeakErrors weak_errors_torus(const TestSurface& s, double R, double r) {
  const MeshTopology topology = build_topology(s.mesh.F, s.mesh.num_vertices());
  const VertexCurvature c = compute_curvature(s.mesh, topology);
  double hsum = 0.0, ksum = 0.0;
  for (int v = 0; v < s.mesh.num_vertices(); ++v) {
    const double phi = test_function(s.mesh.V.row(v).transpose());
    hsum += c.mixed_area[v] * c.mean[v] * phi;
    ksum += c.angle_defect[v] * phi;
  }
  const auto H = [&](double, double v) { return (R + 2.0 * r * std::cos(v)) / (2.0 * r * (R + r * std::cos(v))); };
  const auto K = [&](double, double v) { return std::cos(v) / (r * (R + r * std::cos(v))); };
  const double h_ref =
      torus_integral(R, r, [&](double u, double v, const Eigen::Vector3d& x) { return H(u, v) * test_function(x); });
  const double h_abs = torus_integral(
      R, r, [&](double u, double v, const Eigen::Vector3d& x) { return std::abs(H(u, v) * test_function(x)); });
  const double k_ref =
      torus_integral(R, r, [&](double u, double v, const Eigen::Vector3d& x) { return K(u, v) * test_function(x); });
  const double k_abs = torus_integral(
      R, r, [&](double u, double v, const Eigen::Vector3d& x) { return std::abs(K(u, v) * test_function(x)); });
  return {std::abs(hsum - h_ref) / h_abs, std::abs(ksum - k_ref) / k_abs};
}

// Observed order of convergence between two levels: log(e0/e1)/log(h0/h1).
double order(double e0, double e1, double h0, double h1) { return std::log(e0 / e1) / std::log(h0 / h1); }

// The one-ring of vertex v as positions of scalar type T (for the AD tests).
template <class T>
std::vector<Vec3<T>> ring_positions(const TriangleMesh& m, const MeshTopology& t, int v) {
  std::vector<Vec3<T>> out;
  for (int j : t.one_rings[static_cast<std::size_t>(v)]) {
    const Eigen::Vector3d x = m.V.row(j);
    out.emplace_back(lift<T>(x[0]), lift<T>(x[1]), lift<T>(x[2]));
  }
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------------
// Convergence tables for docs/curvature.md (hidden; run with `test_mesh "[.curvature-table]" -s` from tests/).
// ---------------------------------------------------------------------------------------------------------------
TEST_CASE("curvature convergence tables (prints the tables of docs/curvature.md)", "[.curvature-table]") {
  const auto row = [](const char* label, const Errors& e, const Errors* previous) {
    std::printf(
        "| %-22s | %6d | %.4e | %.3e | %s | %.3e | %s | %.3e | %s |\n", label, e.vertices, e.h, e.mean_max,
        previous ? std::to_string(order(previous->mean_max, e.mean_max, previous->h, e.h)).substr(0, 5).c_str()
                 : "  -  ",
        e.gauss_max,
        previous && e.gauss_max > 0
            ? std::to_string(order(previous->gauss_max, e.gauss_max, previous->h, e.h)).substr(0, 5).c_str()
            : "  -  ",
        e.mean_weighted,
        previous
            ? std::to_string(order(previous->mean_weighted, e.mean_weighted, previous->h, e.h)).substr(0, 5).c_str()
            : "  -  ");
  };
  std::printf(
      "| mesh | #V | h (m) | max rel. err H | order | max rel. err K | order | area-weighted err H | order |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (double jitter : {0.0, 0.25}) {
    Errors prev{};
    for (int s = 1; s <= 6; ++s) {
      const Errors e = measure(sphere(1.0, s, jitter));
      row((std::string("icosphere s=") + std::to_string(s) + (jitter > 0 ? " jit" : "")).c_str(), e,
          s > 1 ? &prev : nullptr);
      prev = e;
    }
    for (int n = 8; n <= 128; n *= 2) {
      const Errors e = measure(torus(1.0, 0.4, 5 * n / 2, n, jitter));
      row((std::string("torus ") + std::to_string(5 * n / 2) + "x" + std::to_string(n) + (jitter > 0 ? " jit" : ""))
              .c_str(),
          e, n > 8 ? &prev : nullptr);
      prev = e;
    }
    for (int n = 16; n <= 256; n *= 2) {
      const Errors e = measure(cylinder(1.0, 2.0, n, n / 3, jitter));
      row((std::string("cylinder ") + std::to_string(n) + "x" + std::to_string(n / 3) + (jitter > 0 ? " jit" : ""))
              .c_str(),
          e, n > 16 ? &prev : nullptr);
      prev = e;
    }
  }
  std::printf("\nweak errors on the torus (R = 1, r = 0.4), phi = exp(0.5x - 0.3y + 0.7z)\n");
  std::printf("| mesh | h (m) | weak err H | order | weak err K | order |\n|---|---|---|---|---|---|\n");
  for (double jitter : {0.0, 0.25}) {
    WeakErrors prev{};
    double prev_h = 0.0;
    for (int n = 8; n <= 128; n *= 2) {
      const TestSurface s = torus(1.0, 0.4, 5 * n / 2, n, jitter);
      const WeakErrors w = weak_errors_torus(s, 1.0, 0.4);
      std::printf("| torus %dx%d%s | %.4e | %.3e | %s | %.3e | %s |\n", 5 * n / 2, n, jitter > 0 ? " jit" : "", s.h,
                  w.mean, n > 8 ? std::to_string(order(prev.mean, w.mean, prev_h, s.h)).substr(0, 5).c_str() : "  -  ",
                  w.gauss,
                  n > 8 ? std::to_string(order(prev.gauss, w.gauss, prev_h, s.h)).substr(0, 5).c_str() : "  -  ");
      prev = w;
      prev_h = s.h;
    }
  }
}

namespace {

// Least-squares slope of log e against log h over all levels: the observed order of convergence. A fit over
// several levels is steadier than the order between two neighbouring levels (jittered meshes are noisy).
double fitted_order(const std::vector<double>& h, const std::vector<double>& e) {
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  const double n = static_cast<double>(h.size());
  for (std::size_t k = 0; k < h.size(); ++k) {
    const double x = std::log(h[k]), y = std::log(e[k]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// A mesh whose faces include obtuse ones: a jittered rectangle with strong jitter (checked below), lifted onto a
// smooth bump so that it is not flat.
TriangleMesh obtuse_mesh() {
  TriangleMesh m = make_rectangle(2.0, 1.0, 12, 6, TriangulationPattern::Jittered, 0.4, 5);
  for (int v = 0; v < m.num_vertices(); ++v) m.V(v, 2) = 0.2 * std::sin(m.V(v, 0)) * std::cos(2.0 * m.V(v, 1));
  return m;
}

int count_obtuse_faces(const TriangleMesh& m) {
  int count = 0;
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d p = m.V.row(m.F(f, k)), a = m.V.row(m.F(f, (k + 1) % 3)), b = m.V.row(m.F(f, (k + 2) % 3));
      if ((a - p).dot(b - p) < 0.0) ++count;
    }
  return count;
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------------
// Properties that hold exactly (to round-off) on every mesh
// ---------------------------------------------------------------------------------------------------------------

TEST_CASE(
    "cotangent_laplacian is symmetric, annihilates constants, is positive semidefinite and matches the ring kernel",
    "[mesh][curvature]") {
  const std::vector<std::pair<std::string, TriangleMesh>> meshes = {
      {"icosphere", make_icosphere(1.0, 3)},
      {"jittered torus", torus(1.0, 0.4, 30, 12, 0.25).mesh},
      {"jittered cylinder (boundary)", cylinder(0.5, 1.0, 16, 5, 0.25).mesh},
      {"obtuse bump (boundary)", obtuse_mesh()}};
  for (const auto& [name, m] : meshes) {
    INFO(name);
    const Eigen::SparseMatrix<double> L = cotangent_laplacian(m);
    REQUIRE(L.rows() == m.num_vertices());
    REQUIRE(L.cols() == m.num_vertices());
    // The same weight is inserted at (i, j) and (j, i): symmetric to the bit.
    const Eigen::SparseMatrix<double> Lt = L.transpose();
    CHECK((L - Lt).norm() == 0.0);
    // Row sums: the diagonal is the sum of the same weights, summed in another order: round-off only.
    const Eigen::VectorXd row_sums = L * Eigen::VectorXd::Ones(m.num_vertices());
    const double diagonal_scale = L.diagonal().cwiseAbs().maxCoeff();
    CHECK(row_sums.cwiseAbs().maxCoeff() <= 1e-13 * diagonal_scale);
    // PSD: L is a sum of per-face P1 stiffness matrices, each PSD for a non-degenerate face (even an obtuse
    // one, whose negative cotangent makes an off-diagonal entry positive).
    Jitter rand(3);
    for (int trial = 0; trial < 10; ++trial) {
      Eigen::VectorXd x(m.num_vertices());
      for (int v = 0; v < m.num_vertices(); ++v) x[v] = rand();
      CHECK(x.dot(L * x) >= -1e-13 * diagonal_scale * x.squaredNorm());
    }
    // L·V equals the ring kernel at every vertex (same cotangents, summed in another order).
    const MeshTopology t = build_topology(m.F, m.num_vertices());
    const Positions LV = L * m.V;
    for (int v = 0; v < m.num_vertices(); ++v) {
      const std::vector<Eigen::Vector3d> ring = ring_positions<double>(m, t, v);
      const Eigen::Vector3d expected = cotangent_laplacian_ring(
          OneRing<double>{m.V.row(v).transpose(), ring, !t.is_boundary_vertex[static_cast<std::size_t>(v)]});
      CHECK((LV.row(v).transpose() - expected).norm() <= 1e-13 * diagonal_scale * m.V.cwiseAbs().maxCoeff());
    }
  }
  // Linear precision: on a flat mesh, (L x)_i = 0 at interior vertices for any triangulation (the P1 Laplacian
  // of a linear function), here a jittered flat rectangle.
  const TriangleMesh flat = make_rectangle(2.0, 1.0, 10, 5, TriangulationPattern::Jittered, 0.3, 2);
  const MeshTopology t = build_topology(flat.F, flat.num_vertices());
  const Positions LV = cotangent_laplacian(flat) * flat.V;
  for (int v = 0; v < flat.num_vertices(); ++v)
    if (!t.is_boundary_vertex[static_cast<std::size_t>(v)]) CHECK(LV.row(v).norm() <= 1e-13);
}

TEST_CASE("mixed Voronoi areas are positive and sum to the mesh area on any mesh, obtuse faces included",
          "[mesh][curvature]") {
  const TriangleMesh bump = obtuse_mesh();
  REQUIRE(count_obtuse_faces(bump) >= 10);  // the obtuse-triangle rule is really exercised
  const std::vector<std::pair<std::string, TriangleMesh>> meshes = {
      {"icosphere", make_icosphere(2.0, 3)},
      {"jittered sphere", sphere(1.0, 3, 0.3).mesh},
      {"jittered torus", torus(1.0, 0.4, 30, 12, 0.3).mesh},
      {"obtuse bump", bump},
      {"criss-cross", make_rectangle(1.0, 1.0, 4, 4, TriangulationPattern::CrissCross)}};
  for (const auto& [name, m] : meshes) {
    INFO(name);
    const double area = test::total_area(m);
    const Eigen::VectorXd mixed = mixed_voronoi_areas(m);
    const Eigen::VectorXd bary = barycentric_areas(m);
    CHECK(mixed.minCoeff() > 0.0);
    // Each face's three shares add up to its area exactly in exact arithmetic: round-off of #F sums.
    CHECK(std::abs(mixed.sum() - area) <= 1e-13 * area);
    CHECK(std::abs(bary.sum() - area) <= 1e-13 * area);
    // The mesh-level areas are the ring kernel's.
    const MeshTopology t = build_topology(m.F, m.num_vertices());
    const VertexCurvature c = compute_curvature(m, t);
    CHECK((c.mixed_area - mixed).cwiseAbs().maxCoeff() <= 1e-15 * area);
  }

  // One triangle with an obtuse angle at vertex 0: A/2 there, A/4 at the others (MDSB03 §3.3).
  TriangleMesh obtuse;
  obtuse.V.resize(3, 3);
  obtuse.V << 0.0, 0.0, 0.0, 1.0, -0.2, 0.0, -1.0, -0.3, 0.0;
  obtuse.F.resize(1, 3);
  obtuse.F << 0, 1, 2;
  const double a = test::total_area(obtuse);
  const Eigen::VectorXd m = mixed_voronoi_areas(obtuse);
  CHECK(m[0] == Approx(a / 2.0).epsilon(1e-15));
  CHECK(m[1] == Approx(a / 4.0).epsilon(1e-15));
  CHECK(m[2] == Approx(a / 4.0).epsilon(1e-15));
  // An equilateral triangle: the Voronoi regions are thirds.
  obtuse.V << 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.5, std::sqrt(3.0) / 2.0, 0.0;
  const Eigen::VectorXd e = mixed_voronoi_areas(obtuse);
  for (int v = 0; v < 3; ++v) CHECK(e[v] == Approx(std::sqrt(3.0) / 12.0).epsilon(1e-14));
}

TEST_CASE("Gauss-Bonnet: the angle defects sum to 2 pi chi to round-off", "[mesh][curvature]") {
  // Each defect is 2π (or π) minus ~6 angles, each within an ulp or two: the sum's error grows like #V·1e-16
  // (measured: 9.9e-12 at #V = 40962, i.e. 2.4e-16·#V, on the jittered icosphere). Asserted at 1e-14·#V.
  const auto check = [](const std::string& name, const TriangleMesh& m, int chi) {
    INFO(name);
    const MeshTopology t = build_topology(m.F, m.num_vertices());
    REQUIRE(test::euler_characteristic(m) == chi);
    const Eigen::VectorXd defects = angle_defects(m, t);
    CHECK(std::abs(defects.sum() - 2.0 * kPi * chi) <= 1e-14 * m.num_vertices());
    const CurvatureSummary s = summarize_curvature(compute_curvature(m, t), m, t);
    CHECK(s.euler_characteristic == chi);
    CHECK(std::abs(s.gauss_bonnet_residual) <= 1e-14 * m.num_vertices());
  };
  for (int sdiv = 0; sdiv <= 6; ++sdiv) {
    check("icosphere " + std::to_string(sdiv), make_icosphere(1.0, sdiv), 2);
    check("jittered icosphere " + std::to_string(sdiv), sphere(1.0, sdiv, 0.3).mesh, 2);
  }
  for (int n = 8; n <= 64; n *= 2) {
    check("torus", torus(1.0, 0.4, 5 * n / 2, n, 0.0).mesh, 0);
    check("jittered torus", torus(1.0, 0.4, 5 * n / 2, n, 0.3).mesh, 0);
  }
  // With boundary, the boundary vertices' turning angles π − Σθ complete the sum.
  check("jittered cylinder", cylinder(1.0, 2.0, 32, 10, 0.3).mesh, 0);
  check("disk", make_disk(1.0, 6), 1);
  check("obtuse bump", obtuse_mesh(), 1);
}

TEST_CASE("the umbrella operator vanishes at interior vertices of flat regular grids and is h^2-scaled elsewhere",
          "[mesh][curvature]") {
  for (const TriangulationPattern pattern :
       {TriangulationPattern::Regular, TriangulationPattern::Alternating, TriangulationPattern::CrissCross}) {
    INFO(to_string(pattern));
    const TriangleMesh m = make_rectangle(2.0, 1.0, 8, 4, pattern);
    const MeshTopology t = build_topology(m.F, m.num_vertices());
    const Positions U = umbrella_operator(m, t);
    for (int v = 0; v < m.num_vertices(); ++v)
      if (!t.is_boundary_vertex[static_cast<std::size_t>(v)]) CHECK(U.row(v).norm() <= 1e-15);
  }
  const TriangleMesh sheet = make_equilateral_sheet(2.0, 1.0, 0.1);
  const MeshTopology ts = build_topology(sheet.F, sheet.num_vertices());
  const Positions Us = umbrella_operator(sheet, ts);
  for (int v = 0; v < sheet.num_vertices(); ++v)
    if (!ts.is_boundary_vertex[static_cast<std::size_t>(v)]) CHECK(Us.row(v).norm() <= 1e-15);

  // On a sphere it points inward with U·n ≈ −(mean ℓ²)·H/2 (the average normal curvature of the ring's edges is
  // H): measured within 1.5 % on icospheres s = 2..5 (the ratio is in [0.9857, 1.0000]). Not a curvature by
  // itself: its size depends on the edge length, which is why Tau95 energies need a resolution-dependent k.
  const TriangleMesh s = make_icosphere(1.0, 4);
  const MeshTopology t = build_topology(s.F, s.num_vertices());
  const Positions U = umbrella_operator(s, t);
  const VertexCurvature c = compute_curvature(s, t);
  for (int v = 0; v < s.num_vertices(); ++v) {
    double l2 = 0.0;
    const auto& ring = t.one_rings[static_cast<std::size_t>(v)];
    for (int j : ring) l2 += (s.V.row(j) - s.V.row(v)).squaredNorm() / static_cast<double>(ring.size());
    CHECK(U.row(v).dot(c.normal.row(v)) / (-0.5 * l2 * c.mean[v]) == Approx(1.0).margin(0.02));
  }
}

// ---------------------------------------------------------------------------------------------------------------
// Convergence (measured first; the numbers are in the comments and in docs/curvature.md)
// ---------------------------------------------------------------------------------------------------------------
//
// What the literature says: the cotangent mean curvature normal converges pointwise,
// O(h²), on meshes whose stencils are (close to) centrally symmetric valence-6 stencils — smooth images of a
// regular lattice (Xu, "Convergence of discrete Laplace–Beltrami operators over surfaces", Comput. Math. Appl.
// 2004; also the mesh generators' regular tori and icospheres). On general meshes it does not converge pointwise
// or in L² but only weakly, integrated against smooth test functions (Hildebrandt, Polthier & Wardetzky, "On the
// convergence of metric and geometric properties of polyhedral surfaces", Geom. Dedicata 2006; Wardetzky,
// "Convergence of the cotangent formula: an overview", 2008). The angle defect behaves the same way: pointwise
// O(h²) on valence-6 symmetric meshes (Xu, CAGD 2006), no pointwise convergence in general (Borrelli, Cazals &
// Morvan, CAGD 2003), while Gauss–Bonnet makes its integral exact.
// Orders are asserted within ±0.3 of the order measured (and expected) where the theory predicts one.

TEST_CASE("sphere: pointwise O(h^2) on icospheres, only integrated convergence on jittered ones", "[mesh][curvature]") {
  // Measured (R = 1, max relative error over vertices, s = 3..6, h = 0.151 .. 0.0189):
  //   regular  H: 2.88e-5, 7.21e-6, 1.80e-6, 4.51e-7 (order 2.00)   K: 5.50e-3, 1.41e-3, 3.55e-4, 8.90e-5 (1.98)
  //   jittered H: 0.207, 0.299, 0.348, 0.447 (grows)                 K: 0.214, 0.301, 0.349, 0.447 (grows)
  //   jittered, area-weighted mean of H: 1.80e-4, 3.79e-5, 1.00e-5, 2.46e-6 (order 2.06)
  std::vector<double> h, eh, ek, hj, ewj, ehj;
  for (int sdiv = 3; sdiv <= 6; ++sdiv) {
    const Errors regular = measure(sphere(1.0, sdiv, 0.0));
    const Errors jittered = measure(sphere(1.0, sdiv, 0.25));
    h.push_back(regular.h);
    eh.push_back(regular.mean_max);
    ek.push_back(regular.gauss_max);
    hj.push_back(jittered.h);
    ewj.push_back(jittered.mean_weighted);
    ehj.push_back(jittered.mean_max);
  }
  CHECK(fitted_order(h, eh) == Approx(2.0).margin(0.3));
  CHECK(fitted_order(h, ek) == Approx(2.0).margin(0.3));
  CHECK(eh.back() < 1e-6);
  CHECK(ek.back() < 2e-4);
  CHECK(fitted_order(hj, ewj) == Approx(2.0).margin(0.3));
  CHECK(ewj.back() < 5e-6);
  // The known weakness, pinned: no pointwise convergence on irregular stencils (if this starts failing because
  // the error drops, something changed the operator — or the jitter stopped being irregular).
  CHECK(ehj.back() > 0.2);
  CHECK(ehj.back() > 0.5 * ehj.front());
}

TEST_CASE(
    "torus: H, K, principal curvatures and directions converge pointwise on the regular mesh, weakly on a "
    "jittered one",
    "[mesh][curvature]") {
  // R = 1, r = 0.4, n_major × n_minor = 40×16 .. 320×128 (h = 0.179 .. 0.0224); relative to max |H*| = 2.5/m and
  // max |K*| = 1/(r(R − r)) = 4.17/m² (inner equator). Measured, regular mesh:
  //   max err H: 1.09e-2, 2.79e-3, 7.02e-4, 1.76e-4 (order 1.99);  K: 1.48e-2, 3.77e-3, 9.46e-4, 2.37e-4 (1.99)
  //   k1: 8.6e-3 .. 1.37e-4, k2: 1.15e-2 .. 1.85e-4 (order 2.0); direction1 vs ∂/∂v: 1 − |cos| 3.9e-4 .. 1.1e-7
  //   (angle error O(h²)).
  // Jittered (0.25 of the grid step): max err H 0.50 .. 0.77 and K 0.41 .. 0.70 (no convergence; 1 − |cos| of
  // the directions up to 0.28), while the weak errors against φ = exp(0.5x − 0.3y + 0.7z) converge:
  //   H: 9.37e-3, 2.41e-3, 6.02e-4, 1.51e-4 (order 1.99);  K: 4.97e-4, 1.29e-4, 2.67e-5, 6.77e-6 (2.07).
  // (The theory guarantees O(h) for the weak error; O(h²) is what these meshes, whose vertices lie on the surface,
  // show.)
  std::vector<double> h, eh, ek, ek1, ek2, edir, hj, wh, wk, ehj;
  for (int n = 16; n <= 128; n *= 2) {
    const TestSurface s = torus(1.0, 0.4, 5 * n / 2, n, 0.0);
    const MeshTopology t = build_topology(s.mesh.F, s.mesh.num_vertices());
    const VertexCurvature c = compute_curvature(s.mesh, t);
    double max_h = 0.0, max_k = 0.0, max_k1 = 0.0, max_k2 = 0.0, max_dir = 0.0;
    for (int i = 0; i < 5 * n / 2; ++i)
      for (int j = 0; j < n; ++j) {
        const int vtx = i * n + j;
        const double u = 2.0 * kPi * i / (5 * n / 2), v = 2.0 * kPi * j / n;
        const Exact& e = s.exact[static_cast<std::size_t>(vtx)];
        REQUIRE(c.interior[static_cast<std::size_t>(vtx)]);
        max_h = std::max(max_h, std::abs(c.mean[vtx] - e.mean) / 2.5);
        max_k = std::max(max_k, std::abs(c.gaussian[vtx] - e.gaussian) / (1.0 / (0.4 * 0.6)));
        max_k1 = std::max(max_k1, std::abs(c.k1[vtx] - e.k1) / 2.5);
        max_k2 = std::max(max_k2, std::abs(c.k2[vtx] - e.k2) / 2.5);
        // κ1 = 1/r > cos v/(R + r cos v) everywhere, so direction1 is the tube direction ∂/∂v.
        const Eigen::Vector3d ev(-std::sin(v) * std::cos(u), -std::sin(v) * std::sin(u), std::cos(v));
        max_dir = std::max(max_dir, 1.0 - std::abs(ev.dot(c.direction1.row(vtx))));
        CHECK(std::abs(c.direction1.row(vtx).dot(c.direction2.row(vtx))) <= 1e-14);
        CHECK(std::abs(c.direction2.row(vtx).dot(c.normal.row(vtx))) <= 1e-14);
      }
    h.push_back(s.h);
    eh.push_back(max_h);
    ek.push_back(max_k);
    ek1.push_back(max_k1);
    ek2.push_back(max_k2);
    edir.push_back(max_dir);

    const TestSurface sj = torus(1.0, 0.4, 5 * n / 2, n, 0.25);
    REQUIRE_FALSE(find_mesh_problem(sj.mesh).has_value());
    const WeakErrors w = weak_errors_torus(sj, 1.0, 0.4);
    hj.push_back(sj.h);
    wh.push_back(w.mean);
    wk.push_back(w.gauss);
    ehj.push_back(measure(sj).mean_max);
  }
  CHECK(fitted_order(h, eh) == Approx(2.0).margin(0.3));
  CHECK(fitted_order(h, ek) == Approx(2.0).margin(0.3));
  CHECK(fitted_order(h, ek1) == Approx(2.0).margin(0.3));
  CHECK(fitted_order(h, ek2) == Approx(2.0).margin(0.3));
  CHECK(fitted_order(h, edir) == Approx(4.0).margin(0.6));  // 1 − cos(δ) ≈ δ²/2 with δ = O(h²)
  CHECK(eh.back() < 2.5e-4);
  CHECK(ek.back() < 3.5e-4);
  CHECK(fitted_order(hj, wh) == Approx(2.0).margin(0.3));
  CHECK(fitted_order(hj, wk) == Approx(2.0).margin(0.3));
  CHECK(wh.back() < 2e-4);
  CHECK(wk.back() < 1e-5);
  CHECK(ehj.back() > 0.3);  // pointwise: no convergence on the jittered torus (the known weakness)
}

TEST_CASE(
    "cylinder: exact on the regular (inscribed prism) mesh at interior vertices, area-weighted convergence on "
    "a jittered one",
    "[mesh][curvature]") {
  // The regular cylinder mesh is a prism of planar rectangles split by diagonals: its angle defects vanish and,
  // because the diagonals' opposite angles are right angles (zero cotangent), (L x)_i = (dz·w/R) n over a mixed
  // area w·dz — H = 1/(2R) exactly. Measured: relative error <= 2.7e-13 (round-off growing with n).
  // Jittered interior rings: max err of H 0.18 .. 0.94 (no pointwise convergence); area-weighted error of H over
  // interior vertices 2.5e-3, 1.9e-3, 5.5e-4, 3.1e-4, 1.5e-4 for n_around = 16 .. 256 (order ≈ 1, noisy: the
  // fixed boundary rings and their neighbours make the sum's cancellation one-sided).
  const double R = 0.5, L = 1.0;
  for (int n = 16; n <= 64; n *= 2) {
    const TestSurface s = cylinder(R, L, n, n / 3, 0.0);
    const MeshTopology t = build_topology(s.mesh.F, s.mesh.num_vertices());
    const VertexCurvature c = compute_curvature(s.mesh, t);
    int interior = 0;
    for (int v = 0; v < s.mesh.num_vertices(); ++v) {
      const bool boundary = t.is_boundary_vertex[static_cast<std::size_t>(v)];
      CHECK(c.interior[static_cast<std::size_t>(v)] == !boundary);
      if (boundary) {
        // Flagged, and zero (not NaN, not a boundary-contaminated value).
        CHECK(c.mean[v] == 0.0);
        CHECK(c.gaussian[v] == 0.0);
        CHECK(c.mixed_area[v] > 0.0);
        continue;
      }
      ++interior;
      CHECK(c.mean[v] == Approx(0.5 / R).epsilon(1e-12));
      CHECK(std::abs(c.gaussian[v]) <= 1e-12 / (R * R));
      CHECK(c.k1[v] == Approx(1.0 / R).epsilon(1e-6));  // √(H² − K) amplifies K's round-off
      CHECK(std::abs(c.k2[v]) <= 1e-6 / R);
      const Eigen::Vector3d x = s.mesh.V.row(v);
      const Eigen::Vector3d around(-x[1] / R, x[0] / R, 0.0);
      const double angle = std::acos(std::min(1.0, std::abs(around.dot(c.direction1.row(v)))));
      // The direction fit is not exact here: the diagonals' normal curvatures are not those of one quadratic form
      // at the chord directions, and the single diagonal direction breaks the mirror symmetry, so the fitted
      // tensor turns by an angle O(h²). Measured: 9.70e-3, 2.41e-3, 6.02e-4 rad for n = 16, 32, 64, i.e.
      // 0.0625·(2π/n)²; asserted at 0.07·(2π/n)².
      CHECK(angle <= 0.07 * square(2.0 * kPi / n));
      CHECK(std::abs(c.direction2.row(v).dot(c.direction1.row(v))) <= 1e-14);
    }
    CHECK(interior == n * (n / 3 - 1));
  }
  std::vector<double> weighted;
  for (int n = 16; n <= 256; n *= 2) weighted.push_back(measure(cylinder(1.0, 2.0, n, n / 3, 0.25)).mean_weighted);
  CHECK(weighted.front() < 3e-3);
  CHECK(weighted.back() < 2e-4);
  CHECK(weighted.back() < weighted.front() / 10.0);
}

TEST_CASE("curvatures scale as 1/length and 1/length^2, and signs follow the orientation", "[mesh][curvature]") {
  const TriangleMesh unit = torus(1.0, 0.4, 30, 12, 0.2).mesh;
  const MeshTopology t = build_topology(unit.F, unit.num_vertices());
  const VertexCurvature c = compute_curvature(unit, t);
  for (const double scale : {1e-6, 1e-3, 1e3, 1e6}) {
    INFO("scale " << scale);
    TriangleMesh scaled = unit;
    scaled.V *= scale;
    const VertexCurvature cs = compute_curvature(scaled, t);
    CHECK((cs.mean * scale - c.mean).cwiseAbs().maxCoeff() <= 1e-12 * c.mean.cwiseAbs().maxCoeff());
    CHECK((cs.gaussian * scale * scale - c.gaussian).cwiseAbs().maxCoeff() <= 1e-12 * c.gaussian.cwiseAbs().maxCoeff());
    CHECK((cs.mixed_area / (scale * scale) - c.mixed_area).cwiseAbs().maxCoeff() <= 1e-12 * c.mixed_area.maxCoeff());
  }
  // Reversing every face flips the normals: H changes sign, K (intrinsic) does not, and neither does |K_vector|.
  TriangleMesh flipped = unit;
  flipped.F.col(1).swap(flipped.F.col(2));
  const MeshTopology tf = build_topology(flipped.F, flipped.num_vertices());
  const VertexCurvature cf = compute_curvature(flipped, tf);
  CHECK((cf.mean + c.mean).cwiseAbs().maxCoeff() <= 1e-12);
  CHECK((cf.gaussian - c.gaussian).cwiseAbs().maxCoeff() <= 1e-12);
  CHECK((cf.mean_curvature_normal - c.mean_curvature_normal).cwiseAbs().maxCoeff() <= 1e-12);
  // Sphere with outward normals: H = +1/R, K points outward.
  const TriangleMesh s = make_icosphere(2.0, 3);
  const MeshTopology ts = build_topology(s.F, s.num_vertices());
  const VertexCurvature c2 = compute_curvature(s, ts);
  for (int v = 0; v < s.num_vertices(); ++v) {
    CHECK(c2.mean[v] == Approx(0.5).epsilon(1e-3));
    CHECK(c2.mean_curvature_normal.row(v).dot(s.V.row(v)) > 0.0);
  }
}

TEST_CASE("summarize_curvature counts and integrates", "[mesh][curvature]") {
  const TestSurface cyl = cylinder(1.0, 2.0, 32, 10, 0.0);
  const MeshTopology t = build_topology(cyl.mesh.F, cyl.mesh.num_vertices());
  const CurvatureSummary s = summarize_curvature(compute_curvature(cyl.mesh, t), cyl.mesh, t);
  CHECK(s.num_vertices == 32 * 11);
  CHECK(s.num_boundary == 64);
  CHECK(s.num_interior == 32 * 9);
  CHECK(s.num_unreferenced == 0);
  CHECK(s.num_boundary_loops == 2);
  CHECK(s.euler_characteristic == 0);
  CHECK(s.mean_curvature.min == Approx(0.5).epsilon(1e-12));
  CHECK(s.mean_curvature.max == Approx(0.5).epsilon(1e-12));
  CHECK(s.mean_curvature.rms == Approx(0.5).epsilon(1e-12));
  CHECK(s.mean_curvature.area_weighted_mean == Approx(0.5).epsilon(1e-12));
  CHECK(std::abs(s.integrated_gaussian) <= 1e-12);
  CHECK(s.total_area == Approx(test::total_area(cyl.mesh)).epsilon(1e-13));
  CHECK(std::abs(s.gauss_bonnet_residual) <= 1e-12);
}

// ---------------------------------------------------------------------------------------------------------------
// AD: the ring kernels compile for Jets and nested Jets, and agree with double
// ---------------------------------------------------------------------------------------------------------------

namespace {
using Jet3 = ceres::Jet<double, 3>;
using Nested3 = ceres::Jet<Jet3, 3>;

// A ring whose centre carries derivative seeds (d/dx_i), neighbours constant.
template <class T>
struct SeededRing {
  std::vector<Vec3<T>> neighbours;
  OneRing<T> ring;
};

template <class T>
SeededRing<T> seeded_ring(const TriangleMesh& m, const MeshTopology& t, int v) {
  SeededRing<T> s;
  s.neighbours = ring_positions<T>(m, t, v);
  Vec3<T> center;
  for (int c = 0; c < 3; ++c) {
    if constexpr (std::is_same_v<T, double>)
      center[c] = m.V(v, c);
    else if constexpr (std::is_same_v<T, Jet3>)
      center[c] = Jet3(m.V(v, c), c);
    else
      center[c] = Nested3(Jet3(m.V(v, c), c), c);  // outer and inner seeds: .v[k].v[l] = ∂²/∂x_k∂x_l
  }
  s.ring = OneRing<T>{center, s.neighbours, !t.is_boundary_vertex[static_cast<std::size_t>(v)]};
  return s;
}
}  // namespace

TEST_CASE("ring kernels under Jet and nested Jet: same values as double, derivatives consistent", "[mesh][curvature]") {
  const TestSurface tor = torus(1.0, 0.4, 30, 12, 0.25);
  const TestSurface cyl = cylinder(1.0, 2.0, 16, 5, 0.25);
  const MeshTopology tt = build_topology(tor.mesh.F, tor.mesh.num_vertices());
  const MeshTopology tc = build_topology(cyl.mesh.F, cyl.mesh.num_vertices());
  struct Case {
    const TriangleMesh* mesh;
    const MeshTopology* topology;
    int vertex;
  };
  const std::vector<Case> cases = {{&tor.mesh, &tt, 17}, {&tor.mesh, &tt, 200}, {&cyl.mesh, &tc, 3} /* boundary */};
  for (const Case& k : cases) {
    INFO("vertex " << k.vertex);
    const SeededRing<double> d = seeded_ring<double>(*k.mesh, *k.topology, k.vertex);
    const SeededRing<Jet3> j = seeded_ring<Jet3>(*k.mesh, *k.topology, k.vertex);
    const SeededRing<Nested3> n = seeded_ring<Nested3>(*k.mesh, *k.topology, k.vertex);
    REQUIRE(d.ring.closed == (k.vertex != 3));

    // Values: the Jets' value parts run the same arithmetic as double.
    const RingCurvature<double> cd = ring_curvature(d.ring);
    const RingCurvature<Jet3> cj = ring_curvature(j.ring);
    const RingCurvature<Nested3> cn = ring_curvature(n.ring);
    const auto close = [](double a, double b) { return std::abs(a - b) <= 1e-14 * std::max(1.0, std::abs(b)); };
    for (const auto& [vj, vn, vd] : std::vector<std::tuple<double, double, double>>{
             {value_of(cj.mixed_area), value_of(cn.mixed_area), cd.mixed_area},
             {value_of(cj.mean), value_of(cn.mean), cd.mean},
             {value_of(cj.gaussian), value_of(cn.gaussian), cd.gaussian},
             {value_of(cj.k1), value_of(cn.k1), cd.k1},
             {value_of(cj.k2), value_of(cn.k2), cd.k2},
             {value_of(cj.direction1[0]), value_of(cn.direction1[0]), cd.direction1[0]}}) {
      CHECK(close(vj, vd));
      CHECK(close(vn, vd));
    }
    CHECK(close(value_of(umbrella_ring(n.ring)[2]), umbrella_ring(d.ring)[2]));
    CHECK(close(value_of(barycentric_area_ring(n.ring)), barycentric_area_ring(d.ring)));
    // A rest (double) area as the divisor compiles for every scalar (energies divide by rest areas).
    CHECK(close(value_of(mean_curvature_ring(n.ring, cd.mixed_area)), cd.mean));
    CHECK(close(value_of(gaussian_curvature_ring(j.ring, cd.mixed_area)), cd.gaussian));

    // ∂(ring area)/∂x_i = (L x)_i: the Jet gradient of the area equals the cotangent kernel (an independent
    // identity: the area is differentiated by AD, the kernel is a closed formula).
    const Jet3 area = 3.0 * barycentric_area_ring(j.ring);
    const Vec3<double> lx = cotangent_laplacian_ring(d.ring);
    CHECK((area.v - lx).norm() <= 1e-13 * lx.norm());
    // ∂²(ring area)/∂x_i² (nested Jet) = ∂(L x)_i/∂x_i (Jet Jacobian of the kernel), and is symmetric.
    const Nested3 area2 = 3.0 * barycentric_area_ring(n.ring);
    const Vec3<Jet3> lxj = cotangent_laplacian_ring(j.ring);
    Eigen::Matrix3d hessian, jacobian;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        hessian(a, b) = area2.v[a].v[b];
        jacobian(a, b) = lxj[a].v[b];
      }
    CHECK((hessian - hessian.transpose()).norm() <= 1e-13 * hessian.norm());
    CHECK((hessian - jacobian).norm() <= 1e-12 * hessian.norm());

    // Jet gradient of H (interior) and of the angle defect against central differences, step 1e-6 m: truncation
    // ~(1e-6)²·|H'''| and cancellation ~1e-16/1e-6, so 1e-7 relative.
    const auto fd_gradient = [&](const std::function<double(const OneRing<double>&)>& f) {
      Eigen::Vector3d g;
      for (int c = 0; c < 3; ++c) {
        OneRing<double> plus = d.ring, minus = d.ring;
        plus.center[c] += 1e-6;
        minus.center[c] -= 1e-6;
        g[c] = (f(plus) - f(minus)) / 2e-6;
      }
      return g;
    };
    const Eigen::Vector3d g_defect = fd_gradient([](const OneRing<double>& r) { return angle_defect_ring(r); });
    CHECK((angle_defect_ring(j.ring).v - g_defect).norm() <= 1e-7 * g_defect.norm());
    if (d.ring.closed) {
      const Eigen::Vector3d g_mean = fd_gradient([](const OneRing<double>& r) { return ring_curvature(r).mean; });
      CHECK((cj.mean.v - g_mean).norm() <= 1e-7 * g_mean.norm());
      // The nested Jet's first derivatives are the Jet's.
      for (int c = 0; c < 3; ++c) CHECK(cn.mean.v[c].a == Approx(cj.mean.v[c]).epsilon(1e-13));
    }
  }
}

// ---------------------------------------------------------------------------------------------------------------
// Errors
// ---------------------------------------------------------------------------------------------------------------

TEST_CASE("degenerate faces, non-finite positions and mismatched topology give clear errors, never NaN",
          "[mesh][curvature]") {
  TriangleMesh m = make_rectangle(1.0, 1.0, 2, 2);
  const MeshTopology t = build_topology(m.F, m.num_vertices());
  // Collapse face 5 (a deformed state can do this; validate_mesh would refuse the file).
  TriangleMesh collapsed = m;
  collapsed.V.row(collapsed.F(5, 2)) = 0.5 * (collapsed.V.row(collapsed.F(5, 0)) + collapsed.V.row(collapsed.F(5, 1)));
  int first_degenerate = -1;
  for (int f = 0; f < collapsed.num_faces() && first_degenerate < 0; ++f)
    if (test::face_normal(collapsed, f).norm() <= 1e-14) first_degenerate = f;
  REQUIRE(first_degenerate >= 0);
  const std::string face = "face " + std::to_string(first_degenerate) + " ";
  CHECK_THROWS_AS(compute_curvature(collapsed, t), MeshError);
  CHECK_THROWS_WITH(compute_curvature(collapsed, t), Contains(face) && Contains("degenerate"));
  CHECK_THROWS_AS(cotangent_laplacian(collapsed), MeshError);
  CHECK_THROWS_WITH(cotangent_laplacian(collapsed), Contains(face) && Contains("cotangent_laplacian"));
  CHECK_THROWS_AS(mixed_voronoi_areas(collapsed), MeshError);
  CHECK_THROWS_WITH(mixed_voronoi_areas(collapsed), Contains(face));

  TriangleMesh nan = m;
  nan.V(4, 1) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(compute_curvature(nan, t), MeshError);
  CHECK_THROWS_WITH(compute_curvature(nan, t), Contains("vertex 4") && Contains("non-finite"));

  const TriangleMesh other = make_rectangle(1.0, 1.0, 3, 3);
  CHECK_THROWS_AS(compute_curvature(other, t), PreconditionError);

  // Unreferenced vertices are allowed (validate.hpp): zero values, not interior, no NaN.
  TriangleMesh extra = m;
  extra.V.conservativeResize(m.num_vertices() + 1, 3);
  extra.V.row(m.num_vertices()) << 5.0, 5.0, 5.0;
  const MeshTopology te = build_topology(extra.F, extra.num_vertices());
  const VertexCurvature c = compute_curvature(extra, te);
  CHECK_FALSE(c.interior.back());
  CHECK(c.mixed_area[m.num_vertices()] == 0.0);
  CHECK(c.mean.allFinite());
  CHECK(c.normal.allFinite());
  const CurvatureSummary s = summarize_curvature(c, extra, te);
  CHECK(s.num_unreferenced == 1);
  CHECK(s.euler_characteristic == 1);
}
