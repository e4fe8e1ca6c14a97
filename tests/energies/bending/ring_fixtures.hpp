#pragma once
// Shared fixtures of the one-ring (curvature-operator) model tests, MDSB03, EKS03 and Tau95: fan meshes of any
// valence, a registry model's objective on a mesh, the cylinder ratio on a calibration sheet, and the energy of a
// closed mesh measured against a flat reference (the sphere measurement).

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include <bendlab/energies/calibration.hpp>
#include <bendlab/energies/core/objective.hpp>
#include <bendlab/energies/core/ring_term.hpp>
#include <bendlab/energies/model_check.hpp>
#include <bendlab/energies/registry.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/topology.hpp>
#include <bendlab/mesh/triangle_mesh.hpp>

#include "test_support.hpp"

namespace bendlab::test {

/// A closed fan: vertex 0 at the origin, n neighbours at radius ℓ(1 + jitter·u) and angle 2πk/n + jitter·u·(π/n)
/// (u uniform in [−1, 1] from rng), faces (0, k, k+1) counter-clockwise (normals +z). The centre is an interior
/// vertex of valence n, the neighbours boundary fans of valence 3.
inline TriangleMesh ring_fan(int n, double l, double jitter, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  TriangleMesh mesh;
  mesh.V.resize(n + 1, 3);
  mesh.V.row(0).setZero();
  for (int k = 0; k < n; ++k) {
    const double r = l * (1.0 + jitter * u(rng));
    const double phi = 2.0 * std::numbers::pi * k / n + jitter * u(rng) * std::numbers::pi / n;
    mesh.V.row(k + 1) << r * std::cos(phi), r * std::sin(phi), 0.0;
  }
  mesh.F.resize(n, 3);
  for (int k = 0; k < n; ++k) mesh.F.row(k) << 0, k + 1, (k + 1) % n + 1;
  return mesh;
}

/// The positions of `mesh` lifted onto the quadratic height field z += ½(a x² + 2b xy + c y²), as a DOF vector.
inline Eigen::VectorXd lifted(const TriangleMesh& mesh, double a, double b, double c) {
  Positions p = mesh.V;
  for (int i = 0; i < p.rows(); ++i) {
    const double x = p(i, 0), y = p(i, 1);
    p(i, 2) += 0.5 * (a * x * x + 2.0 * b * x * y + c * y * y);
  }
  return as_dof_vector(p);
}

/// The objective of registry model `id` on the rest mesh `rest` with the default material.
inline Objective model_objective(const std::string& id, const TriangleMesh& rest) {
  const MeshTopology topology = build_topology(rest.F, rest.num_vertices());
  Objective objective(rest.num_vertices());
  objective.add_term(find_model(id).make(ModelContext{rest, topology, Material{}}));
  return objective;
}

/// The cylinder ratio (energy / Kirchhoff energy) of model `id` on calibration_sheet(pattern, n) rolled onto
/// R = 0.5 m along direction ψ (radians).
inline double ring_calibration(const std::string& id, const std::string& pattern, int n, double direction) {
  return cylinder_calibration(find_model(id), calibration_sheet(pattern, n), Material{}, 0.5, direction).ratio;
}

/// Σ_i E::energy over every vertex ring of the closed (or open) mesh `mesh`, each ring's rest data from
/// E::make_rest on the same mesh and then `flatten(rest)`, which must set its rest curvature to that of a flat
/// sheet: the energy of `mesh` relative to a flat rest state with the same vertex areas (J). For a sphere this is
/// what (D/2)(κ1+κ2)²·Area and the Kirchhoff energy are compared with (a sphere has no isometric flat state, so
/// the rest areas are the sphere's own).
template <class E, class Flatten>
double flat_reference_energy(const TriangleMesh& mesh, const typename E::Params& params, Flatten flatten) {
  const MeshTopology topology = build_topology(mesh.F, mesh.num_vertices());
  const Eigen::VectorXd x = as_dof_vector(mesh.V);
  std::vector<Eigen::Vector3d> storage;
  double sum = 0.0;
  for (int v : ring_vertices(topology)) {
    const OneRing<double> ring = relative_ring(topology, x, v, storage);
    typename E::Rest rest = E::make_rest(ring, params);
    flatten(rest);
    sum += E::template energy<double>(ring, rest, params);
  }
  return sum;
}

}  // namespace bendlab::test

namespace bendlab::test {

/// Asserts that the cylinder ratio of model `id` on `pattern` (n = 16, 32, 64), bent along direction ψ, converges
/// at first order to `limit`: the boundary strip (fans whose curvature estimate is off by O(1)) covers a share
/// ∝ 1/n, so the observed order of the last halving must lie in [0.8, 1.2] (a slope-1 law; measured 0.89–1.05)
/// and the order-1 Richardson extrapolation 2r(64) − r(32) within `tolerance` of `limit`. Returns that
/// extrapolation.
inline double require_first_order_limit(const std::string& id, const std::string& pattern, double direction,
                                        double limit, double tolerance) {
  const double r16 = ring_calibration(id, pattern, 16, direction);
  const double r32 = ring_calibration(id, pattern, 32, direction);
  const double r64 = ring_calibration(id, pattern, 64, direction);
  const double order = std::log2(std::abs(r32 - limit) / std::abs(r64 - limit));
  const double extrapolated = 2.0 * r64 - r32;
  INFO(id << " on " << pattern << ", direction " << direction << ": r(16) = " << r16 << ", r(32) = " << r32
          << ", r(64) = " << r64 << ", order " << order << ", extrapolated " << extrapolated);
  CHECK(order >= 0.8);
  CHECK(order <= 1.2);
  CHECK(extrapolated == Approx(limit).margin(tolerance));
  return extrapolated;
}

}  // namespace bendlab::test

namespace bendlab::test {

/// The Taylor tests every one-ring model must pass (registry id `id`):
///  - what `bendlab check-derivatives --model ID` runs: the jittered check sheet, rolled and perturbed (seeds 1–3);
///  - the flat state (measure exactly 0) on fans of valence 3, 5, 7, 10 and 12, which fill all four valence buckets
///    (kRingBuckets) with 1, 1, 1, 2 and 0 padded slots (their neighbours are boundary fans of valence 3), and on a
///    criss-cross sheet (valences 3 to 8);
///  - curved states: fans of valence 4, 6, 9, 11 lifted onto random quadrics (curvatures up to 30/m, ~0.3 rad of
///    slope across a 1 cm ring) and perturbed by 1e-3 m;
///  - curved rest: an icosphere of radius 5 cm (valences 5 and 6, closed), perturbed by 2e-3 m.
inline void require_ring_model_derivatives(const std::string& id) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const DerivativeCheckReport r = check_model_derivatives(find_model(id), derivative_check_sheet(), Material{}, seed);
    INFO(id << ", check sheet, seed " << seed << "\n" << r.log());
    CHECK(r.passed);
  }
  std::mt19937 rng(3);
  for (int n : {3, 5, 7, 10, 12}) {
    const TriangleMesh fan = ring_fan(n, 0.01, 0.2, rng);
    INFO(id << ", flat fan of valence " << n);
    require_derivatives_pass(model_objective(id, fan), as_dof_vector(fan.V));
  }
  const TriangleMesh sheet = make_rectangle(0.03, 0.03, 3, 3, TriangulationPattern::CrissCross);
  require_derivatives_pass(model_objective(id, sheet), as_dof_vector(sheet.V));
  std::uniform_real_distribution<double> curvature(-30.0, 30.0);
  for (int n : {4, 6, 9, 11}) {
    const TriangleMesh fan = ring_fan(n, 0.01, 0.2, rng);
    const Eigen::VectorXd x = lifted(fan, curvature(rng), curvature(rng), curvature(rng));
    INFO(id << ", lifted fan of valence " << n);
    require_derivatives_pass(model_objective(id, fan), perturbed(x, 1e-3, rng));
  }
  const TriangleMesh sphere = make_icosphere(0.05, 1);
  require_derivatives_pass(model_objective(id, sphere), perturbed(as_dof_vector(sphere.V), 2e-3, rng));
}

/// Rigid-motion invariance of a one-ring model for a curved rest shape (an icosphere) and for a flat sheet with
/// boundary fans, and exactly zero energy at both rest shapes (S − S̄ is evaluated by the same operations as S̄).
inline void require_ring_model_invariance(const std::string& id) {
  std::mt19937 rng(6);
  for (const TriangleMesh& rest :
       {make_icosphere(0.05, 1), make_rectangle(0.04, 0.03, 4, 3, TriangulationPattern::Jittered)}) {
    const Objective objective = model_objective(id, rest);
    CHECK(objective.value(as_dof_vector(rest.V)) == 0.0);
    require_rigid_motion_invariance(objective, perturbed(as_dof_vector(rest.V), 2e-3, rng), rng);
  }
}

}  // namespace bendlab::test

namespace bendlab::test {

/// Asserts that the cylinder ratio of model `id` on jittered sheets (a different random mesh at each n) stays
/// within `margin` of 1 at n = 32 and 64 in the three bending directions: the bounded, non-vanishing bias of the
/// cotangent operators on irregular meshes (docs/models.md, MDSB03: 1–6 % measured on jittered sheets).
inline void require_bounded_jittered_bias(const std::string& id, double margin) {
  for (double direction : {0.0, 0.25 * std::numbers::pi, 0.5 * std::numbers::pi})
    for (int n : {32, 64}) {
      const double r = ring_calibration(id, "jittered", n, direction);
      INFO(id << ": direction " << direction << ", n = " << n << ": ratio " << r);
      CHECK(r == Approx(1.0).margin(margin));
    }
}

}  // namespace bendlab::test
