// COS00 against continuum references: the rolled-cylinder bending energy and the linear square plates.

#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/SparseCholesky>
#include <catch2/catch.hpp>

#include <bendlab/energies/calibration.hpp>
#include <bendlab/energies/core/objective.hpp>
#include <bendlab/energies/registry.hpp>
#include <bendlab/energies/shell/loop_patch.hpp>
#include <bendlab/energies/shell/subdivision_shell.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/topology.hpp>

using namespace bendlab;

namespace {

// Bending-only energy of the unit square (n × n cells, regular) rolled onto R = 0.5 m along direction ψ, over
// the Kirchhoff energy (D/2)(1/R²)·1 m² (docs/design.md, "Calibration and conventions").
double cylinder_ratio(int n, double direction) {
  const TriangleMesh flat = make_rectangle(1.0, 1.0, n, n);
  const MeshTopology t = build_topology(flat.F, flat.num_vertices());
  const double d = 1.0, radius = 0.5;
  const SubdivisionShellTerm term(flat, t, {0.0, d, 0.3});
  return term.value(as_dof_vector(roll_onto_cylinder(flat.V, radius, direction))) / (0.5 * d / (radius * radius));
}

enum class Support { Clamped, SimplySupported };

// Centre deflection of the unit square plate (n × n cells, regular, n even) under a uniform load q = 1 Pa, as the
// coefficient α of w = α q a⁴/D: the linear problem H_ff u = −f solved at the flat rest state (the COS00 Hessian
// there is the linear Kirchhoff–Love stiffness, membrane and bending decoupled). Load: the `gravity` term's lumped
// vertex forces. Supports (subdivision_shell.hpp): simply supported = boundary vertices fixed; clamped = boundary
// vertices and their neighbours fixed. w is read on the limit surface at the centre vertex.
double plate_coefficient(int n, Support support) {
  const TriangleMesh mesh = make_rectangle(1.0, 1.0, n, n);
  const MeshTopology t = build_topology(mesh.F, mesh.num_vertices());
  Material m;
  m.youngs_modulus = 1e6;
  m.poisson_ratio = 0.3;
  m.thickness = 0.01;
  m.areal_density = 1.0 / 9.81;  // q = ρ_A g = 1 Pa
  Objective objective(mesh.num_vertices());
  objective.add_term(make_subdivision_shell_term(ModelContext{mesh, t, m}));
  objective.add_term(find_model("gravity").make(ModelContext{mesh, t, m}));
  const Eigen::VectorXd x0 = as_dof_vector(mesh.V);
  Eigen::VectorXd g;
  Eigen::SparseMatrix<double> h;
  objective.hessian(x0, g, h);

  std::vector<bool> fixed(mesh.num_vertices(), false);
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (t.is_boundary_vertex[v]) {
      fixed[v] = true;
      if (support == Support::Clamped)
        for (int u : t.one_rings[v]) fixed[u] = true;
    }
  std::vector<int> free_index(objective.num_dofs(), -1);
  int num_free = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (!fixed[v])
      for (int c = 0; c < 3; ++c) free_index[3 * v + c] = num_free++;
  std::vector<Eigen::Triplet<double>> entries;
  for (int col = 0; col < h.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(h, col); it; ++it)
      if (free_index[it.row()] >= 0 && free_index[it.col()] >= 0)
        entries.emplace_back(free_index[it.row()], free_index[it.col()], it.value());
  Eigen::SparseMatrix<double> hff(num_free, num_free);
  hff.setFromTriplets(entries.begin(), entries.end());
  Eigen::VectorXd f(num_free);
  for (int i = 0; i < objective.num_dofs(); ++i)
    if (free_index[i] >= 0) f[free_index[i]] = g[i];
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(hff);
  REQUIRE(solver.info() == Eigen::Success);
  const Eigen::VectorXd u_free = solver.solve(-f);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(objective.num_dofs());
  for (int i = 0; i < objective.num_dofs(); ++i)
    if (free_index[i] >= 0) u[i] = u_free[free_index[i]];

  const int centre = (n / 2) * (n + 1) + n / 2;
  const int face = t.vertex_faces[centre].front();
  const double v = mesh.F(face, 1) == centre ? 1.0 : 0.0, w = mesh.F(face, 2) == centre ? 1.0 : 0.0;
  const LimitPointWeights lw = loop_limit_point(mesh, t, face, v, w);
  double deflection = 0.0;
  for (std::size_t k = 0; k < lw.vertices.size(); ++k) deflection += lw.weights(0, static_cast<int>(k)) * u[3 * lw.vertices[k] + 2];
  return -deflection * m.bending_stiffness();  // q = 1, a = 1; gravity pulls towards −z
}

}  // namespace

TEST_CASE("COS00 cylinder: bending energy converges to (D/2)(1/R^2) Area", "[energies][shell]") {
  // The reflected ghosts are the linear extrapolation of the boundary row, so the limit surface has zero normal
  // curvature at the boundary (the free-edge condition): across a boundary of the rolled sheet the curvature is
  // lost in a strip of width O(h), a deficit ∝ 1/n. So: first order (measured 1.04 at n = 16 → 32, 1.02 at
  // 32 → 64), and the order-1 Richardson value 2r(32) − r(16) carries only the second-order remainder, which must
  // at least halve from the (8, 16) to the (16, 32) pair (measured ×3.2, ≈ ×4 for an O(h²) remainder) and be
  // below 5e-3 (measured 2.6e-3 at 0° and 90°, 3.2e-3 at 45°).
  for (double direction : {0.0, 0.25 * std::numbers::pi, 0.5 * std::numbers::pi}) {
    const double r8 = cylinder_ratio(8, direction), r16 = cylinder_ratio(16, direction),
                 r32 = cylinder_ratio(32, direction);
    const double order = std::log2(std::abs(r16 - 1.0) / std::abs(r32 - 1.0));
    const double coarse = 2.0 * r16 - r8, fine = 2.0 * r32 - r16;
    INFO("direction " << direction << ": r(8) = " << r8 << ", r(16) = " << r16 << ", r(32) = " << r32
                      << ", observed order " << order << ", extrapolated " << coarse << ", " << fine);
    CHECK(order >= 0.9);
    CHECK(order <= 1.2);
    CHECK(std::abs(fine - 1.0) <= 0.5 * std::abs(coarse - 1.0));
    CHECK(fine == Approx(1.0).margin(5e-3));
  }
}

TEST_CASE("COS00 clamped square plate: centre deflection converges to 0.001265319 q a^4/D", "[energies][shell][slow]") {
  // Reference: Taylor & Govindjee, Commun. Numer. Meth. Engng 20 (2004), α = 0.001265319 (Timoshenko &
  // Woinowsky-Krieger: 0.00126). The clamp fixes the boundary row and the next one, an O(h) perturbation of the
  // clamped edge, so the error is first order: the observed order from n = 16, 32, 64 must lie in [0.8, 1.5]
  // (measured 1.16; 1.04 from 32, 64, 128). Richardson with that observed order removes the leading term; the
  // remainder is of the size of the drift of the observed order between mesh triples (1.27 at 8–16–32), measured
  // 0.28 % at 16–32–64: asserted ≤ 0.5 %, and at least 5× below the finest mesh's own error (2.2 %).
  const double reference = 0.001265319;
  const double a16 = plate_coefficient(16, Support::Clamped), a32 = plate_coefficient(32, Support::Clamped),
               a64 = plate_coefficient(64, Support::Clamped);
  const double order = std::log2((a32 - a16) / (a64 - a32));
  const double extrapolated = a64 + (a64 - a32) / (std::pow(2.0, order) - 1.0);
  INFO("alpha(16) = " << a16 << ", alpha(32) = " << a32 << ", alpha(64) = " << a64 << ", order " << order
                      << ", extrapolated " << extrapolated);
  CHECK(a16 < a32);
  CHECK(a32 < a64);
  CHECK(a64 < reference);
  CHECK(order >= 0.8);
  CHECK(order <= 1.5);
  CHECK(extrapolated == Approx(reference).epsilon(5e-3));
  CHECK(std::abs(extrapolated - reference) <= 0.2 * std::abs(a64 - reference));
}

TEST_CASE("COS00 simply supported square plate: centre deflection approaches 0.00406 q a^4/D",
          "[energies][shell][slow]") {
  // Reference: Timoshenko & Woinowsky-Krieger, Theory of Plates and Shells, Navier series α = 0.0040624 (ν = 0.3).
  // Measured α = 0.004105, 0.004034, 0.0040353, 0.0040454, 0.0040530 at n = 8 … 128: two error terms of opposite
  // sign cross near n = 16, so no asymptotic order can be read off these meshes (the last ratio of errors is 1.8,
  // tending to first order). Asserted: the error shrinks from n = 32 to 64 and is below 1 % at n = 64 (measured
  // 0.42 %; 0.23 % at n = 128).
  const double reference = 0.0040624;
  const double a32 = plate_coefficient(32, Support::SimplySupported);
  const double a64 = plate_coefficient(64, Support::SimplySupported);
  INFO("alpha(32) = " << a32 << ", alpha(64) = " << a64);
  CHECK(std::abs(a64 - reference) < std::abs(a32 - reference));
  CHECK(a64 == Approx(reference).epsilon(1e-2));
}
