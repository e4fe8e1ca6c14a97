// The director shell (KL-director-tan, and -sin where cheap) with true supports against continuum references
// (issue 18): Kirchhoff's small-deflection plates — square and circular, simply supported and clamped, uniform
// and point loads — and the large-deflection cantilever under its own weight (the heavy elastica; Peirce's
// cantilever). Every reference is computed here from its series or closed form, independently of bendlab's
// models; the heavy elastica comes from src/study/heavy_elastica.hpp, a shooting solution of the beam ODE (another
// method than the shell). Orders are asserted, not only values.
//
// Supports (docs/models.md, KL-director): simply supported = the boundary vertices held, boundary directors free
// (the natural M_nn = 0); clamped = the boundary vertices held and the boundary directors held at 0 (the mid-edge
// normal is the rest normal: one row of vertices holds position and tangent plane).
//
// The tables of docs/models.md ("Plates and cantilevers") print with `test_director_plates "<test name>" -s`.
// The 64-cell rows of the cases too costly for ctest are in hidden tests ([.]) of the same names with
// "at 64 cells", run by name.

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include <bendlab/energies/registry.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/topology.hpp>
#include <bendlab/mesh/unstructured.hpp>
#include <bendlab/solvers/dof_map.hpp>
#include <bendlab/solvers/energy_function.hpp>
#include <bendlab/solvers/newton.hpp>
#include <bendlab/solvers/time_integrator.hpp>
#include <bendlab/study/heavy_elastica.hpp>

#include "bending/director_plate_solve.hpp"

using namespace bendlab;

namespace {

constexpr double kPi = std::numbers::pi;

// ---------------------------------------------------------------------------------------------------------------
// Kirchhoff plate references (dimensionless coefficients), from series and closed forms only.
// ---------------------------------------------------------------------------------------------------------------

// Sums over odd n = 1, 3, 5, … in closed form, x > 0, β = πx/2 — the partial-fraction expansions of tanh and sech
// (Gradshteyn & Ryzhik, 1.421) and their derivatives in x:
//   Σ 1/(n² + x²) = π tanh β / (4x),                    Σ 1/(n² + x²)² = π/(8x³) (tanh β − β sech² β),
//   Σ s_n n/(n² + x²)² = π²/(16x) sech β tanh β,        s_n = sin(nπ/2) = (−1)^((n−1)/2).
double odd_sum_inverse(double x) { return kPi * std::tanh(kPi * x / 2) / (4 * x); }
double odd_sum_inverse_squared(double x) {
  const double b = kPi * x / 2;
  return kPi / (8 * x * x * x) * (std::tanh(b) - b / std::pow(std::cosh(b), 2));
}
double odd_sum_alternating(double x) {
  const double b = kPi * x / 2;
  return kPi * kPi / (16 * x) * std::tanh(b) / std::cosh(b);
}
double odd_sign(int n) { return ((n - 1) / 2) % 2 == 0 ? 1.0 : -1.0; }

// Simply supported square, uniform load q: w(centre) = α q a⁴/D, Navier's double series (Timoshenko &
// Woinowsky-Krieger, Theory of Plates and Shells, 1959, ch. 5): α = (16/π⁶) Σ_{m,n odd} s_m s_n / (mn (m² + n²)²).
// Terms fall like 1/(mn r⁴): truncated at 401 the tail is below 1e-12.
double ss_square_uniform() {
  double sum = 0.0;
  for (int m = 1; m <= 401; m += 2)
    for (int n = 1; n <= 401; n += 2) sum += odd_sign(m) * odd_sign(n) / (m * n * std::pow(m * m + n * n, 2.0));
  return 16.0 / std::pow(kPi, 6) * sum;
}

// Simply supported square, central point load P: w(centre) = β P a²/D (TWK, concentrated load on a simply
// supported rectangular plate), β = (4/π⁴) Σ_{m,n odd} 1/(m² + n²)², the inner sum in closed form (TWK's single
// series). Its terms fall like π/(8m³): summed to m = 2·10⁵ the tail is 1/(8π³m²) ≈ 1e-13.
double ss_square_point() {
  double sum = 0.0;
  for (int m = 1; m <= 200001; m += 2) sum += odd_sum_inverse_squared(m);
  return 4.0 / std::pow(kPi, 4) * sum;
}

// Clamped square by superposition (TWK ch. 6, plates with all edges built in: the simply supported plate plus edge
// moments cancelling the edge slopes), written in Navier form on [0, a]²: w = Σ W_mn sin(mπx/a) sin(nπy/a), minimise
// the energy (D/2)∫(Δw)² − work of the load subject to ∂w/∂n = 0 on the four edges (for the symmetric loads here, odd
// m, n: Σ_n n W_mn = 0 for each m, and the same with m, n exchanged), the multipliers λ_m being the edge moments.
// Stationarity gives W_mn ∝ g_mn (F_mn − λ_m n − λ_n m), g_mn = 1/(m² + n²)², F the load's Navier coefficients,
// and the constraints the linear system (A_m δ_mk + m k g_mk) λ_k = Σ_n n g_mn F_mn with A_m = Σ_n n² g_mn, whose
// infinite sums over n are in closed form. The centre deflection is (4/π⁴)[Σ g_mn s_m s_n F_mn −
// 2 Σ_m λ_m s_m Σ_n s_n n g_mn]. `modes` odd m are kept in the system; the truncation error falls like modes^−4.6
// (measured relative changes 3.5e-10, 1.4e-11, 3e-14 from 25 → 50 → 100 → 200 modes): 200 are exact to round-off (the
// references' test compares 100 with 200).
struct ClampedSquare {
  double uniform;  // w(centre) = α q a⁴/D
  double point;    // w(centre) = β P a²/D under a central point load
};

ClampedSquare clamped_square(int modes) {
  Eigen::MatrixXd system(modes, modes);
  Eigen::VectorXd rhs_uniform(modes), rhs_point(modes);
  for (int i = 0; i < modes; ++i) {
    const int m = 2 * i + 1;
    for (int j = 0; j < modes; ++j) {
      const int k = 2 * j + 1;
      system(i, j) = m * k / std::pow(m * m + k * k, 2.0);
    }
    system(i, i) += odd_sum_inverse(m) - m * m * odd_sum_inverse_squared(m);  // A_m = Σ n²g = Σ 1/(..) − m² Σ g
    // F_mn: q → 4/(π² mn) (∫ of the sines), P at the centre → s_m s_n.
    rhs_uniform[i] = 4.0 / (kPi * kPi * m) * odd_sum_inverse_squared(m);
    rhs_point[i] = odd_sign(m) * odd_sum_alternating(m);
  }
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(system);
  const Eigen::VectorXd lambda_uniform = lu.solve(rhs_uniform), lambda_point = lu.solve(rhs_point);
  double moment_uniform = 0.0, moment_point = 0.0;
  for (int i = 0; i < modes; ++i) {
    const int m = 2 * i + 1;
    moment_uniform += lambda_uniform[i] * odd_sign(m) * odd_sum_alternating(m);
    moment_point += lambda_point[i] * odd_sign(m) * odd_sum_alternating(m);
  }
  // The simply supported parts, Σ g s_m s_n F_mn: (π⁴/4)·α and (π⁴/4)·β of the functions above.
  const double c = 4.0 / std::pow(kPi, 4);
  return {ss_square_uniform() - c * 2.0 * moment_uniform, ss_square_point() - c * 2.0 * moment_point};
}

// Circular plate of radius a, centre deflection (TWK ch. 3, uniform load and load at the centre):
//   simply supported: (5 + ν) q a⁴/(64(1 + ν)D),  (3 + ν) P a²/(16π(1 + ν)D);  clamped: q a⁴/(64D),  P a²/(16πD).
double circular_uniform(bool clamped, double nu) { return clamped ? 1.0 / 64 : (5 + nu) / (64 * (1 + nu)); }
double circular_point(bool clamped, double nu) { return clamped ? 1.0 / (16 * kPi) : (3 + nu) / (16 * kPi * (1 + nu)); }

// ---------------------------------------------------------------------------------------------------------------
// Convergence bookkeeping.
// ---------------------------------------------------------------------------------------------------------------

// A quantity on a sequence of meshes, each twice as fine as the last, against its reference.
struct Series {
  Series(std::string name, double expected) : label(std::move(name)), reference(expected) {}

  std::string label;
  double reference;
  std::vector<int> cells;
  std::vector<double> values;

  void add(int n, double value) {
    cells.push_back(n);
    values.push_back(value);
  }
  double error(std::size_t i) const { return values[i] / reference - 1.0; }
  // |e_{i−1}| / |e_i|: 4 for second order, 2^1.5 ≈ 2.83 for order 1.5.
  double ratio(std::size_t i) const { return std::abs(error(i - 1)) / std::abs(error(i)); }
  // Markdown rows: label | cells | value | reference | relative error | observed order per halving.
  std::string rows() const {
    std::ostringstream out;
    out.precision(7);
    for (std::size_t i = 0; i < values.size(); ++i) {
      out << "| " << label << " | " << cells[i] << " | " << values[i] << " | " << reference << " | " << std::showpos
          << std::scientific << std::setprecision(3) << error(i) << std::noshowpos << std::defaultfloat
          << std::setprecision(7) << " | ";
      if (i > 0) out << std::setprecision(3) << std::log2(ratio(i)) << std::setprecision(7);
      out << " |\n";
    }
    return out.str();
  }
};

// Second order on a lattice: each halving divides the error by at least 2^1.5 (an observed order >= 1.5; the
// theory's O(h²) gives 4 — the director shell's II is exact to O(h²) on every mesh, the cylinder and sphere tests
// of kl_director.cpp, and the clamp holds the tangent plane on the boundary itself).
void check_second_order(const Series& s) {
  for (std::size_t i = 1; i < s.values.size(); ++i) CHECK(s.ratio(i) >= std::pow(2.0, 1.5));
}

// Convergence on irregular meshes (jittered, unstructured: not nested, so no asymptotic ratio to assert): the
// error falls from each mesh to the next.
void check_falling(const Series& s) {
  for (std::size_t i = 1; i < s.values.size(); ++i) CHECK(std::abs(s.error(i)) < std::abs(s.error(i - 1)));
}

// ---------------------------------------------------------------------------------------------------------------
// Plates: mesh, supports, loads, one Newton solve.
// ---------------------------------------------------------------------------------------------------------------

// A thin plate: E = 1e6 Pa, h = 1 cm, ν = 0.3 (D = 0.0916 N·m). The loads give a centre deflection of 1e-3 h, so
// the von Kármán (membrane) coupling changes w by O((w/h)²) = 1e-6 relative: the linear regime, far below the
// errors measured. Kirchhoff's plate has no thickness effect beyond D.
Material plate_material() {
  Material m;
  m.youngs_modulus = 1e6;
  m.poisson_ratio = 0.3;
  m.thickness = 0.01;
  return m;
}

constexpr double kDeflection = 1e-3 * 0.01;  // m: the reference centre deflection of every plate case

enum class Support { Simple, Clamped };

const char* to_string(Support s) { return s == Support::Simple ? "simply supported" : "clamped"; }

// The face of the flat mesh holding the point p and p's barycentric weights in it (the face whose smallest weight
// is largest: the containing one, or the nearest for a point on an edge).
struct MeshPoint {
  int face = -1;
  Eigen::Vector3d weight = Eigen::Vector3d::Zero();
};

MeshPoint locate(const TriangleMesh& mesh, const Eigen::Vector2d& p) {
  MeshPoint best;
  double best_smallest = -1e300;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    Eigen::Vector2d q[3];
    for (int k = 0; k < 3; ++k) q[k] = mesh.V.row(mesh.F(f, k)).head<2>().transpose();
    const auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); };
    const double area = cross(q[1] - q[0], q[2] - q[0]);
    const Eigen::Vector3d w(cross(q[1] - p, q[2] - p) / area, cross(q[2] - p, q[0] - p) / area,
                            cross(q[0] - p, q[1] - p) / area);
    if (w.minCoeff() > best_smallest) {
      best_smallest = w.minCoeff();
      best = {f, w};
    }
  }
  return best;
}

// The downward deflection (m) at `centre` of the flat `mesh` under a uniform pressure q (N/m², −z, on the lumped
// vertex areas) and a point load P (N, −z) at `centre`, split over the vertices of its face by the barycentric
// weights — the same weights read the deflection there, so P·w is the load's work (on a lattice the centre is a
// vertex). stvk + `model`, every boundary vertex held; Clamped holds every boundary director at 0 as well. Newton
// from the flat state to |g| <= 1e-10 |g0| (the first step is the linear solution: the Hessian at rest is the
// linear stiffness), required to converge.
double plate_deflection(const TriangleMesh& mesh, const char* model, Support support, double q, double p,
                        const Eigen::Vector2d& centre) {
  const MeshTopology topology = build_topology(mesh.F, mesh.num_vertices());
  std::vector<int> held;
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (topology.is_boundary_vertex[v]) held.push_back(v);
  const std::vector<int> clamped = support == Support::Clamped ? topology.boundary_edges : std::vector<int>{};
  Eigen::VectorXd load = test::uniform_transverse_load(mesh, q);
  const MeshPoint at = locate(mesh, centre);
  for (int k = 0; k < 3; ++k) load[3 * mesh.F(at.face, k) + 2] -= p * at.weight[k];
  const Eigen::VectorXd x = test::solve_director_plate(mesh, topology, plate_material(), model, held, clamped, load);
  double w = 0.0;
  for (int k = 0; k < 3; ++k) w -= at.weight[k] * x[3 * mesh.F(at.face, k) + 2];
  return w;
}

// The unit square [0, 1]² with n cells per side: a make_rectangle pattern (jittered by 0.25 of a cell, seed 7), or
// "unstructured" (a Delaunay mesh of edge 1/n, seed 3). n even: the centre is a vertex of the lattices.
TriangleMesh unit_square(const std::string& pattern, int n) {
  if (pattern == "unstructured") return make_unstructured_rectangle(1.0, 1.0, 1.0 / n, 3);
  return make_rectangle(1.0, 1.0, n, n, pattern_from_string(pattern), 0.25, 7);
}

// The centre deflection coefficient of the unit square, w·D/(q a⁴) (uniform) or w·D/(P a²) (point load); the load
// is scaled so that the reference deflection is kDeflection.
double square_coefficient(const std::string& pattern, int n, const char* model, Support support, bool point,
                          double reference) {
  const double d = plate_material().bending_stiffness();
  const double load = kDeflection * d / reference;  // q (a = 1) or P
  const double w =
      plate_deflection(unit_square(pattern, n), model, support, point ? 0.0 : load, point ? load : 0.0, {0.5, 0.5});
  return w * d / load;
}

// The disk of radius a = 1 m with `rings` cells along the radius (2·rings across): make_disk's rings of 6k vertices
// ("disk", the centre a vertex) or an unstructured Delaunay disk of edge a/rings ("unstructured", seed 1). Both
// cover the inscribed polygon of their rim vertices: an O(h²) change of the domain.
TriangleMesh unit_disk(const std::string& kind, int rings) {
  if (kind == "unstructured") return make_unstructured_disk(1.0, 1.0 / rings, 1);
  return make_disk(1.0, rings, 6);
}

double disk_coefficient(const std::string& kind, int rings, Support support, bool point, double reference) {
  const double d = plate_material().bending_stiffness();
  const double load = kDeflection * d / reference;
  const double w = plate_deflection(unit_disk(kind, rings), "KL-director-tan", support, point ? 0.0 : load,
                                    point ? load : 0.0, {0.0, 0.0});
  return w * d / load;
}

const std::vector<std::string> kLattices = {"regular", "alternating", "criss-cross"};
const std::vector<std::string> kIrregular = {"jittered", "unstructured"};

Series square_series(const std::string& pattern, Support support, bool point, double reference,
                     const std::vector<int>& sizes, const char* model = "KL-director-tan") {
  Series s{pattern, reference};
  for (int n : sizes) s.add(n, square_coefficient(pattern, n, model, support, point, reference));
  return s;
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------------

TEST_CASE("KL-director plates: the Kirchhoff references reproduce the published coefficients",
          "[energies][bending][director][plates]") {
  // The closed-form odd sums against their partial sums to N = 2·10⁶ + 1. The tail of Σ 1/(n² + x²) beyond N is
  // 1/(2(N + 1)) to O(x²/N³ + 1/N²) ≈ 1e-13, so it is added; the other two tails are O(1/N³) ≈ 1e-19 and
  // O(1/N³) (alternating: half the last term) — all compared to 1e-11 absolute, with sums of order 0.1–1.
  constexpr int kTerms = 2000001;
  for (double x : {1.0, 3.0, 7.0}) {
    double s1 = 0.0, s2 = 0.0, s3 = 0.0;
    for (int n = 1; n <= kTerms; n += 2) {
      s1 += 1.0 / (n * double(n) + x * x);
      s2 += 1.0 / std::pow(n * double(n) + x * x, 2);
      s3 += odd_sign(n) * n / std::pow(n * double(n) + x * x, 2);
    }
    CHECK(std::abs(s1 + 0.5 / (kTerms + 1) - odd_sum_inverse(x)) <= 1e-11);
    CHECK(std::abs(s2 - odd_sum_inverse_squared(x)) <= 1e-11);
    CHECK(std::abs(s3 - odd_sum_alternating(x)) <= 1e-11);
  }
  // TWK's tables give three significant digits: Navier 0.00406, the central load 0.01160, both within half a
  // unit of their last digit.
  CHECK(std::abs(ss_square_uniform() - 0.00406) <= 5e-6);
  CHECK(std::abs(ss_square_point() - 0.01160) <= 5e-6);
  // The clamped square: Taylor & Govindjee (Commun. Numer. Meth. Engng 20, 2004) give α = 0.001265319 to seven
  // digits (TWK: 0.00126); the superposition here reproduces it to half a unit of their last digit, which checks
  // the method; the point load from the same system is then 0.0056120, where TWK's table has 0.00560 — 0.2 % lower
  // (three digits, from a shorter series); asserted within 0.3 % of it (a sign or factor error would be O(1)).
  const ClampedSquare c100 = clamped_square(100), c200 = clamped_square(200);
  INFO(std::setprecision(10) << "SS uniform " << ss_square_uniform() << ", SS point " << ss_square_point()
                             << ", clamped uniform " << c200.uniform << ", clamped point " << c200.point);
  CHECK(std::abs(c200.uniform - 0.001265319) <= 5e-10);
  CHECK(std::abs(c200.point / 0.00560 - 1.0) <= 3e-3);
  // 100 modes against 200: the same to 1e-12 relative (measured 3e-14).
  CHECK(c100.uniform == Approx(c200.uniform).epsilon(1e-12));
  CHECK(c100.point == Approx(c200.point).epsilon(1e-12));
  // Peirce (J. Text. Inst. 21, 1930; the cantilever test of ASTM D1388): a strip of overhang l = 2c, c = (B/w)^(1/3)
  // the bending length (B the flexural rigidity per width, w the weight per area), so α = w l³/B = 8, droops until
  // the chord from the clamp to the tip makes 41.5° with the horizontal. The heavy elastica gives it to Peirce's
  // 0.1°: asserted within 0.05°.
  const HeavyElastica peirce = solve_heavy_elastica(8.0);
  const double chord = std::atan2(peirce.tip_deflection, peirce.tip_abscissa) * 180.0 / kPi;
  INFO("heavy elastica at alpha = 8: chord angle " << chord << " deg");
  CHECK(std::abs(chord - 41.5) <= 0.05);
}

namespace {

// The series as one Markdown table, for INFO (shown on failure) and, with -s, printed whole on stdout (Catch's
// console reporter wraps INFO at 80 columns, which breaks the rows): the tables of docs/models.md.
std::string table(const std::string& title, const std::vector<Series>& all) {
  std::string out = title + "\n| mesh | cells | value | reference | error | order |\n|---|---|---|---|---|---|\n";
  for (const Series& s : all) out += s.rows();
  if (Catch::getCurrentContext().getConfig()->includeSuccessfulResults()) std::cout << out << std::endl;
  return out;
}

// The simply supported square under uniform load on `sizes` (tan; the lattices must be second order, the irregular
// meshes must converge) — shared by the ctest case and its 64-cell run.
void simply_supported_square_uniform(const std::vector<int>& sizes) {
  const double reference = ss_square_uniform();
  std::vector<Series> lattices, irregular;
  for (const std::string& p : kLattices) lattices.push_back(square_series(p, Support::Simple, false, reference, sizes));
  for (const std::string& p : kIrregular)
    irregular.push_back(square_series(p, Support::Simple, false, reference, sizes));
  std::vector<Series> all = lattices;
  all.insert(all.end(), irregular.begin(), irregular.end());
  std::ostringstream title;
  title << std::setprecision(10)
        << "simply supported square, uniform load, w = alpha q a^4/D, Navier alpha = " << reference;
  INFO(table(title.str(), all));
  for (const Series& s : lattices) check_second_order(s);
  for (const Series& s : irregular) check_falling(s);
  // Within 0.1 % at 64 cells (the target), on every mesh.
  if (sizes.back() == 64)
    for (const Series& s : all) CHECK(std::abs(s.error(s.values.size() - 1)) < 1e-3);
}

}  // namespace

TEST_CASE("KL-director plates: a simply supported square under uniform load converges to Navier at second order",
          "[energies][bending][director][plates][slow]") {
  // Measured (docs/models.md, "Plates and cantilevers"): the error falls by 3.9–4.1 per halving on the lattices,
  // 3.8–4.2 on the jittered mesh, and is 4e-4–8e-4 at n = 64 on every mesh.
  simply_supported_square_uniform({16, 32, 64});
}

TEST_CASE("KL-director plates: KL-director-sin is the same linear plate", "[energies][bending][director][plates]") {
  // tan and sin agree to first order in the director angle (f(ψ) = ψ + O(ψ³)), and the angles of a small-deflection
  // plate are O(w/h_mesh) ≈ 1e-4 here: the coefficients agree to 1e-6 relative (they differ by O(ψ²) = 1e-8).
  const double reference = ss_square_uniform();
  for (const char* pattern : {"criss-cross", "jittered"}) {
    const double tan = square_coefficient(pattern, 16, "KL-director-tan", Support::Simple, false, reference);
    const double sin = square_coefficient(pattern, 16, "KL-director-sin", Support::Simple, false, reference);
    INFO(pattern << ": tan " << tan << ", sin " << sin);
    CHECK(sin == Approx(tan).epsilon(1e-6));
  }
}

namespace {

void clamped_square_uniform(const std::vector<int>& sizes) {
  const double reference = clamped_square(200).uniform;
  std::vector<Series> lattices, irregular;
  for (const std::string& p : kLattices)
    lattices.push_back(square_series(p, Support::Clamped, false, reference, sizes));
  for (const std::string& p : kIrregular)
    irregular.push_back(square_series(p, Support::Clamped, false, reference, sizes));
  std::vector<Series> all = lattices;
  all.insert(all.end(), irregular.begin(), irregular.end());
  std::ostringstream title;
  title << std::setprecision(10) << "clamped square, uniform load, w = alpha q a^4/D, alpha = " << reference
        << "; Richardson (order 2) from the two finest meshes:";
  for (const Series& s : all) {
    const std::size_t k = s.values.size() - 1;
    const double r = s.values[k] + (s.values[k] - s.values[k - 1]) / 3.0;
    title << " " << s.label << " " << r << " (" << std::showpos << r / reference - 1.0 << std::noshowpos << ")";
  }
  INFO(table(title.str(), all));
  for (const Series& s : lattices) check_second_order(s);
  for (const Series& s : irregular) check_falling(s);
  // Richardson with the theory's order 2 on the lattices, from the two finest meshes: within 0.1 %.
  for (const Series& s : lattices) {
    const std::size_t k = s.values.size() - 1;
    CHECK(std::abs((s.values[k] + (s.values[k] - s.values[k - 1]) / 3.0) / reference - 1.0) < 1e-3);
  }
}

}  // namespace

TEST_CASE("KL-director plates: a clamped square under uniform load converges at second order",
          "[energies][bending][director][plates]") {
  // One row held and the boundary directors clamped. Second order on the lattices as for the simple support, but
  // the error constant is larger — measured +1.1 % (criss-cross) to +2.4 % (jittered) at n = 32 and +0.27 % to
  // +0.59 % at n = 64: this case does NOT reach 0.1 % at 64 cells (about 150 would be needed at the measured
  // constant); the 64-cell run is the hidden case of the same name "at 64 cells". Asserted here on n = 16, 32: the
  // orders, and the order-2 Richardson value within 0.1 % on the lattices (which uses the order, not a looser
  // tolerance; measured +0.9e-4 to +4.2e-4 from 16, 32 and +0.5e-5 to +2.9e-5 from 32, 64).
  clamped_square_uniform({16, 32});
}

TEST_CASE("KL-director plates: a clamped square under uniform load at 64 cells", "[.][director][plates]") {
  clamped_square_uniform({16, 32, 64});
}

namespace {

// A central point load: Kirchhoff's deflection under it is finite, but the solution carries P r² ln r/(8πD), so
// w'' is unbounded at the load and the discrete error at the load point is O(h² |ln h|) rather than O(h²): the
// ratio per halving tends to 4 from below, 4·ln(1/h)/ln(2/h) = 3.2 from n = 16 to 32 and 3.33 from 32 to 64.
// Asserted: at least 2^1.5 on the lattices, falling on the irregular meshes.
void square_point_load(Support support, const std::vector<int>& sizes) {
  const double reference = support == Support::Simple ? ss_square_point() : clamped_square(200).point;
  std::vector<Series> lattices, irregular;
  for (const std::string& p : kLattices) lattices.push_back(square_series(p, support, true, reference, sizes));
  for (const std::string& p : kIrregular) irregular.push_back(square_series(p, support, true, reference, sizes));
  std::vector<Series> all = lattices;
  all.insert(all.end(), irregular.begin(), irregular.end());
  std::ostringstream title;
  title << std::setprecision(10) << to_string(support)
        << " square, central point load, w = beta P a^2/D, beta = " << reference;
  INFO(table(title.str(), all));
  for (const Series& s : lattices) check_second_order(s);
  for (const Series& s : irregular) check_falling(s);
}

}  // namespace

TEST_CASE("KL-director plates: a square under a central point load converges at the order of its singularity",
          "[energies][bending][director][plates][slow]") {
  square_point_load(Support::Simple, {16, 32});
  square_point_load(Support::Clamped, {16, 32});
}

TEST_CASE("KL-director plates: a square under a central point load at 64 cells", "[.][director][plates]") {
  square_point_load(Support::Simple, {16, 32, 64});
  square_point_load(Support::Clamped, {16, 32, 64});
}

namespace {

// Circular plates (a = 1 m, ν = 0.3) on make_disk (a structured polar mesh, asserted second order) and on an
// unstructured disk (asserted falling), `rings` cells along the radius.
void circular_plates(const std::vector<int>& rings) {
  const double nu = plate_material().poisson_ratio;
  std::vector<Series> all;
  for (Support support : {Support::Simple, Support::Clamped})
    for (bool point : {false, true}) {
      const bool clamped = support == Support::Clamped;
      const double reference = point ? circular_point(clamped, nu) : circular_uniform(clamped, nu);
      for (const char* kind : {"disk", "unstructured"}) {
        Series s{std::string(kind) + ", " + to_string(support) + (point ? ", point" : ", uniform"), reference};
        for (int n : rings) s.add(n, disk_coefficient(kind, n, support, point, reference));
        all.push_back(s);
      }
    }
  INFO(
      table("circular plates (a = 1 m, nu = 0.3), w(0) = alpha q a^4/D or beta P a^2/D; cells = cells along the "
            "radius",
            all));
  for (const Series& s : all) {
    if (s.label.rfind("disk", 0) == 0)
      check_second_order(s);
    else
      check_falling(s);
  }
  // No Babuška paradox: the simple support of the inscribed polygons converges to the circle's simple support,
  // not to the limit of polygonal plates with w = 0 on straight edges (the Navier condition Δw = 0, i.e. the
  // closed form at ν = 1: 3/64 under uniform load, 26 % below (5 + ν)/(64(1 + ν)) at ν = 0.3). The finest
  // simply supported uniform values are within 0.5 % of the true one.
  for (const Series& s : all)
    if (s.label.find("simply supported, uniform") != std::string::npos) {
      CHECK(std::abs(s.error(s.values.size() - 1)) < 5e-3);
      CHECK(std::abs(s.values.back() / circular_uniform(false, 1.0) - 1.0) > 0.2);
    }
}

}  // namespace

TEST_CASE("KL-director plates: circular plates converge to Kirchhoff's closed forms without Babuska's paradox",
          "[energies][bending][director][plates]") {
  circular_plates({8, 16});
}

TEST_CASE("KL-director plates: circular plates at 64 cells", "[.][director][plates]") { circular_plates({8, 16, 32}); }

// ---------------------------------------------------------------------------------------------------------------
// Large deflection: the cantilever strip under its own weight.
// ---------------------------------------------------------------------------------------------------------------

namespace {

// A strip L = 0.2 m by b = L/8, ν = 0 (so that it bends as a beam of EI = D·b, without anticlastic curvature),
// h = 1 mm, E = 1e8 Pa (D = 8.33e-3 N·m), clamped along x = 0 by one row of vertices with its boundary directors
// clamped, under its own weight ρ_A g with ρ_A = α D/(g L³): the heavy elastica of parameter α = q L³/EI. The
// membrane (stvk, E h = 1e5 N/m) stretches by ρ_A g L/(E h) ≈ 1e-5 (α = 5) to 1.7e-5 (α = 8): measured at α = 8,
// n = 32, w/L with h = 1 mm exceeds that with 0.5 mm (a 4× smaller stretch) by 7e-6 relative, so the stretch adds
// ≈ 9e-6 — a floor under the 64-cell errors (4e-5 to 4e-4), below what is asserted: the inextensible elastica
// is the reference to that order. (Thinner is costlier: 118 Newton iterations at 0.5 mm against 70.)
struct StripResult {
  double tip_deflection;  // mean downward displacement of the tip vertices (rest x = L) over L
  double tip_abscissa;    // their mean x over L
};

constexpr double kStripLength = 0.2;  // m

StripResult hang_strip(const char* model, const std::string& pattern, int n, double alpha) {
  const double length = kStripLength, width = length / 8;
  Material material;
  material.youngs_modulus = 1e8;
  material.poisson_ratio = 0.0;
  material.thickness = 1e-3;
  material.areal_density = alpha * material.bending_stiffness() / (9.81 * std::pow(length, 3));  // g of `gravity`
  const TriangleMesh mesh = pattern == "unstructured" ? make_unstructured_rectangle(length, width, length / n, 3)
                                                      : make_rectangle(length, width, n, std::max(2, n / 8),
                                                                       pattern_from_string(pattern), 0.25, 7);
  const MeshTopology topology = build_topology(mesh.F, mesh.num_vertices());
  std::vector<int> held, clamped, tip;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (mesh.V(v, 0) <= 1e-12 * length) held.push_back(v);
    if (mesh.V(v, 0) >= (1.0 - 1e-12) * length) tip.push_back(v);
  }
  for (int e : topology.boundary_edges)
    if (mesh.V(topology.edges[e][0], 0) <= 1e-12 * length && mesh.V(topology.edges[e][1], 0) <= 1e-12 * length)
      clamped.push_back(e);
  REQUIRE(clamped.size() + 1 == held.size());  // the clamp is one straight boundary row
  REQUIRE(tip.size() >= 3);

  const ModelContext context{mesh, topology, material, nullptr, &clamped};
  const Objective internal = make_objective(context, {"stvk", model});
  const Objective weight = make_objective(context, {"gravity"});
  const DofLayout& layout = internal.layout();
  const Eigen::VectorXd load = layout.with_zero_scalars(constant_load(weight, as_dof_vector(mesh.V)));
  std::vector<int> fixed = vertex_dofs(held);
  for (int e : clamped) fixed.push_back(layout.num_position_dofs() + e);
  const DofMap dofs(layout.num_dofs(), fixed);
  // One Newton solve from flat under the whole weight: the line search carries it through the large rotation
  // (measured: 58–72 iterations on every mesh here; load steps do not lower the total, which is set by the stiff
  // membrane bounding each step's rotation).
  const ObjectiveFunction base(internal);
  const LoadScaledFunction loaded(base, load);
  Eigen::VectorXd x = layout.with_zero_scalars(as_dof_vector(mesh.V));
  SolverOptions options;
  options.gradient_tolerance = 1e-10;
  options.max_iterations = 300;
  const SolverSummary summary = newton_solve(loaded, dofs, x, options);
  INFO(summary.report());
  REQUIRE(summary.converged());
  StripResult r{0.0, 0.0};
  for (int v : tip) {
    r.tip_deflection -= x[3 * v + 2] / (tip.size() * length);
    r.tip_abscissa += x[3 * v] / (tip.size() * length);
  }
  return r;
}

const std::vector<std::string> kStripMeshes = {"regular", "alternating", "criss-cross", "jittered", "unstructured"};

double chord_angle_degrees(double deflection, double abscissa) {
  return std::atan2(deflection, abscissa) * 180.0 / kPi;
}

// The strip of `hang_strip` on every mesh, n cells along the length (n/8 across), against the heavy elastica of
// parameter α: the tip deflection w(L)/L and the chord angle atan(w/x) from the clamp to the tip (Peirce's
// quantity). Asserted for w/L on the rectangle patterns: the error falls by at least 2^1.5 per halving (measured
// 3.4–4.8 on regular, alternating and jittered; criss-cross 3.5–100, from a stiffer coarse mesh whose error changes
// sign), and
// at the finest n it is below 1e-3·(64/n)^1.5 — the 0.1 % at 64 cells that the asserted order then guarantees
// (exactly 0.1 % when n = 64). On the unstructured strips (8 cells across, the mesh redrawn at each size) the error
// is at the 1e-4 level, where the draw dominates, and need not fall: asserted below 0.1 % at every n >= 32. The
// chord angle's relative error is (sin θ cos θ/θ)(e_w − e_x): the errors of w and x partly cancel, so it is
// smaller than w's but no clean power of h (measured orders 0.8–4.8): only its size is asserted, as for w.
void heavy_strip(const char* model, double alpha, const std::vector<int>& sizes) {
  const HeavyElastica reference = solve_heavy_elastica(alpha);
  std::vector<Series> deflection, chord;
  for (const std::string& pattern : kStripMeshes) {
    Series w{pattern, reference.tip_deflection};
    Series c{pattern, chord_angle_degrees(reference.tip_deflection, reference.tip_abscissa)};
    for (int n : sizes) {
      const StripResult r = hang_strip(model, pattern, n, alpha);
      w.add(n, r.tip_deflection);
      c.add(n, chord_angle_degrees(r.tip_deflection, r.tip_abscissa));
    }
    deflection.push_back(w);
    chord.push_back(c);
  }
  std::ostringstream title;
  title << std::setprecision(10) << model << ", heavy elastica alpha = " << alpha << ": ";
  INFO(table(title.str() + "w(L)/L", deflection));
  INFO(table(title.str() + "chord angle (deg)", chord));
  const double bound = 1e-3 * std::pow(64.0 / sizes.back(), 1.5);
  for (const std::vector<Series>* kind : {&deflection, &chord})
    for (const Series& s : *kind) {
      if (s.label == "unstructured") {
        for (std::size_t i = 0; i < s.values.size(); ++i)
          if (s.cells[i] >= 32) CHECK(std::abs(s.error(i)) < 1e-3);
        continue;
      }
      if (kind == &deflection) check_second_order(s);
      CHECK(std::abs(s.error(s.values.size() - 1)) < bound);
    }
}

}  // namespace

TEST_CASE("KL-director: the heavy elastica, a strip clamped by one row bending under its own weight",
          "[energies][bending][director][plates][slow]") {
  // α = 5: tip at w/L = 0.496, tip slope 40° — the linear theory (α/8 = 0.625) is 26 % off. n = 16, 32 here;
  // 64 cells in the hidden case "... at 64 cells" (measured within 0.1 % on every mesh there).
  heavy_strip("KL-director-tan", 5.0, {16, 32});
}

TEST_CASE("KL-director: Peirce's cantilever, the chord angle at twice the bending length",
          "[energies][bending][director][plates][slow]") {
  // α = 8 (overhang twice the bending length): the chord angle of the heavy elastica, 41.49° (Peirce: 41.5°, see
  // the references' test). Both director forms.
  heavy_strip("KL-director-tan", 8.0, {16, 32});
  heavy_strip("KL-director-sin", 8.0, {16, 32});
}

TEST_CASE("KL-director: the heavy elastica and Peirce's cantilever at 64 cells", "[.][director][plates]") {
  for (const char* model : {"KL-director-tan", "KL-director-sin"})
    for (double alpha : {5.0, 8.0}) heavy_strip(model, alpha, {16, 32, 64});
}
