#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/shell_generators.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <unordered_map>

#include <bendlab/common/error.hpp>

namespace bendlab {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

void require_positive_length(const char* function, const char* name, double value) {
  if (!(std::isfinite(value) && value > 0.0))
    throw ParameterError(detail::concat(function, ": ", name, " = ", value,
                                        " is invalid; valid: a finite length > 0 (metres)"));
}

void require_at_least(const char* function, const char* name, int value, int minimum) {
  if (value < minimum)
    throw ParameterError(detail::concat(function, ": ", name, " = ", value, " is invalid; valid: an integer >= ",
                                        minimum));
}

// Vertex and face counts are stored as int indices; refuse sizes that would overflow rather than wrap.
void require_int_count(const char* function, const char* what, double count) {
  if (count > static_cast<double>(std::numeric_limits<int>::max()))
    throw ParameterError(detail::concat(function, ": the requested mesh would have ", count, " ", what,
                                        ", more than the ", std::numeric_limits<int>::max(),
                                        " that int indices can address; use fewer cells"));
}

// Uniform in [-1, 1) from the raw 32-bit output of mt19937, which the standard fixes bit for bit (unlike the
// distributions, whose algorithms differ between standard libraries).
double symmetric_unit(std::mt19937& rng) { return 2.0 * (static_cast<double>(rng()) / 4294967296.0) - 1.0; }

void set_face(Faces& F, int f, int a, int b, int c) { F.row(f) << a, b, c; }

// Moves the nodes of a Regular rectangle as documented in make_rectangle.
void jitter_nodes(TriangleMesh& mesh, int nx, int ny, double dx, double dy, double jitter, unsigned seed) {
  constexpr int kMaxDraws = 16;
  constexpr double kMinAreaFraction = 0.1;
  const double min_twice_area = kMinAreaFraction * dx * dy;  // a tenth of twice the unjittered area dx·dy/2

  // Vertex → incident faces, to check only the triangles a node move can change.
  const int nv = mesh.num_vertices(), nf = mesh.num_faces();
  std::vector<int> offsets(static_cast<std::size_t>(nv) + 1, 0);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) ++offsets[mesh.F(f, k) + 1];
  for (int v = 0; v < nv; ++v) offsets[v + 1] += offsets[v];
  std::vector<int> incident(static_cast<std::size_t>(offsets[nv]));
  {
    std::vector<int> fill(offsets.begin(), offsets.end() - 1);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) incident[fill[mesh.F(f, k)]++] = f;
  }
  const auto incident_faces_ok = [&](int v) {
    for (int n = offsets[v]; n < offsets[v + 1]; ++n) {
      const int f = incident[n];
      const Eigen::RowVector3d e1 = mesh.V.row(mesh.F(f, 1)) - mesh.V.row(mesh.F(f, 0));
      const Eigen::RowVector3d e2 = mesh.V.row(mesh.F(f, 2)) - mesh.V.row(mesh.F(f, 0));
      if (e1.x() * e2.y() - e1.y() * e2.x() < min_twice_area) return false;
    }
    return true;
  };

  // Nodes are placed in index order, each checked against its neighbours' current positions. The last node of a
  // triangle to be placed sees the final positions of the other two, so every triangle ends up checked; and
  // staying put always passes, because the neighbours were accepted with this node at its original position.
  std::mt19937 rng(seed);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const bool x_free = i > 0 && i < nx;  // nodes on the left/right edges keep their x
      const bool y_free = j > 0 && j < ny;  // nodes on the bottom/top edges keep their y
      if (!x_free && !y_free) continue;     // corners
      const int v = j * (nx + 1) + i;
      const Eigen::RowVector3d home = mesh.V.row(v);
      bool placed = false;
      for (int draw = 0; draw < kMaxDraws && !placed; ++draw) {
        const double ux = symmetric_unit(rng), uy = symmetric_unit(rng);
        mesh.V(v, 0) = home.x() + (x_free ? jitter * dx * ux : 0.0);
        mesh.V(v, 1) = home.y() + (y_free ? jitter * dy * uy : 0.0);
        placed = incident_faces_ok(v);
      }
      if (!placed) mesh.V.row(v) = home;
    }
}

// The faces of a strip closed around (i = 0..n_around−1, periodic) with n_along rows of cells between rings j and
// j+1 (vertex j·n_around + i), each cell split by its (i, j)–(i+1, j+1) diagonal; counter-clockwise when
// (around, along) is right-handed with the wanted normal.
Faces periodic_strip_faces(int n_around, int n_along) {
  Faces faces(2 * n_around * n_along, 3);
  int f = 0;
  for (int j = 0; j < n_along; ++j)
    for (int i = 0; i < n_around; ++i) {
      const int i1 = (i + 1) % n_around;
      const int a = j * n_around + i, b = j * n_around + i1, c = b + n_around, d = a + n_around;
      set_face(faces, f++, a, b, c);
      set_face(faces, f++, a, c, d);
    }
  return faces;
}

}  // namespace

std::string to_string(TriangulationPattern pattern) {
  switch (pattern) {
    case TriangulationPattern::Regular: return "regular";
    case TriangulationPattern::Alternating: return "alternating";
    case TriangulationPattern::CrissCross: return "criss-cross";
    case TriangulationPattern::Jittered: return "jittered";
  }
  throw ParameterError(detail::concat("to_string: invalid TriangulationPattern value ", static_cast<int>(pattern)));
}

TriangulationPattern pattern_from_string(const std::string& name) {
  for (const auto p : {TriangulationPattern::Regular, TriangulationPattern::Alternating,
                       TriangulationPattern::CrissCross, TriangulationPattern::Jittered})
    if (name == to_string(p)) return p;
  throw ParameterError(detail::concat("unknown triangulation pattern \"", name,
                                      "\"; valid names: \"regular\", \"alternating\", \"criss-cross\", \"jittered\""));
}

TriangleMesh make_rectangle(double width, double height, int nx, int ny, TriangulationPattern pattern, double jitter,
                            unsigned seed) {
  constexpr const char* fn = "make_rectangle";
  require_positive_length(fn, "width", width);
  require_positive_length(fn, "height", height);
  require_at_least(fn, "nx", nx, 1);
  require_at_least(fn, "ny", ny, 1);
  if (!(jitter >= 0.0 && jitter < 0.45))
    throw ParameterError(detail::concat(fn, ": jitter = ", jitter,
                                        " is invalid; valid: 0 <= jitter < 0.45 (a fraction of the cell size)"));
  const bool criss_cross = pattern == TriangulationPattern::CrissCross;
  const double cells = static_cast<double>(nx) * ny;
  require_int_count(fn, "vertices", (nx + 1.0) * (ny + 1.0) + (criss_cross ? cells : 0.0));
  require_int_count(fn, "faces", (criss_cross ? 4.0 : 2.0) * cells);

  const int num_grid = (nx + 1) * (ny + 1);
  const double dx = width / nx, dy = height / ny;
  TriangleMesh mesh;
  mesh.V.resize(num_grid + (criss_cross ? nx * ny : 0), 3);
  // i·dx would put the last node at nx·(width/nx), which need not round to width; the boundary must be exact.
  const auto x_at = [&](int i) { return i == nx ? width : i * dx; };
  const auto y_at = [&](int j) { return j == ny ? height : j * dy; };
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) mesh.V.row(j * (nx + 1) + i) << x_at(i), y_at(j), 0.0;

  mesh.F.resize((criss_cross ? 4 : 2) * nx * ny, 3);
  int f = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = j * (nx + 1) + i, b = a + 1, c = a + nx + 2, d = a + nx + 1;  // CCW from the lower left
      if (criss_cross) {
        const int m = num_grid + j * nx + i;
        mesh.V.row(m) << 0.5 * (x_at(i) + x_at(i + 1)), 0.5 * (y_at(j) + y_at(j + 1)), 0.0;
        set_face(mesh.F, f++, a, b, m);
        set_face(mesh.F, f++, b, c, m);
        set_face(mesh.F, f++, c, d, m);
        set_face(mesh.F, f++, d, a, m);
      } else if (pattern == TriangulationPattern::Alternating && (i + j) % 2 == 1) {
        set_face(mesh.F, f++, a, b, d);
        set_face(mesh.F, f++, b, c, d);
      } else {
        set_face(mesh.F, f++, a, b, c);
        set_face(mesh.F, f++, a, c, d);
      }
    }
  if (pattern == TriangulationPattern::Jittered && jitter > 0.0) jitter_nodes(mesh, nx, ny, dx, dy, jitter, seed);
  return mesh;
}

int QuadGrid::at(int i, int j) const {
  BENDLAB_REQUIRE(i >= 0 && i <= nx && j >= 0 && j <= ny, "grid node (", i, ", ", j, ") is outside [0, ", nx,
                  "] x [0, ", ny, "]");
  return node[static_cast<std::size_t>(j) * (nx + 1) + i];
}

QuadGrid quad_grid_view(int nx, int ny) {
  require_at_least("quad_grid_view", "nx", nx, 1);
  require_at_least("quad_grid_view", "ny", ny, 1);
  require_int_count("quad_grid_view", "nodes", (nx + 1.0) * (ny + 1.0));
  QuadGrid grid{nx, ny, std::vector<int>(static_cast<std::size_t>(nx + 1) * (ny + 1))};
  for (std::size_t n = 0; n < grid.node.size(); ++n) grid.node[n] = static_cast<int>(n);
  return grid;
}

std::vector<std::array<int, 3>> grid_thread_triples(const QuadGrid& grid) {
  std::vector<std::array<int, 3>> triples;
  triples.reserve(static_cast<std::size_t>(grid.ny + 1) * std::max(grid.nx - 1, 0) +
                  static_cast<std::size_t>(grid.nx + 1) * std::max(grid.ny - 1, 0));
  for (int j = 0; j <= grid.ny; ++j)
    for (int i = 0; i + 2 <= grid.nx; ++i) triples.push_back({grid.at(i, j), grid.at(i + 1, j), grid.at(i + 2, j)});
  for (int i = 0; i <= grid.nx; ++i)
    for (int j = 0; j + 2 <= grid.ny; ++j) triples.push_back({grid.at(i, j), grid.at(i, j + 1), grid.at(i, j + 2)});
  return triples;
}

std::vector<std::array<int, 2>> grid_skip_one_pairs(const QuadGrid& grid) {
  std::vector<std::array<int, 2>> pairs;
  for (const auto& t : grid_thread_triples(grid)) pairs.push_back({t[0], t[2]});
  return pairs;
}

TriangleMesh make_equilateral_sheet(double width, double height, double edge_length) {
  constexpr const char* fn = "make_equilateral_sheet";
  require_positive_length(fn, "width", width);
  require_positive_length(fn, "height", height);
  require_positive_length(fn, "edge_length", edge_length);
  const double a = edge_length, h = a * std::sqrt(3.0) / 2.0;
  const double nx_real = std::max(1.0, std::round(width / a)), ny_real = std::max(1.0, std::round(height / h));
  require_int_count(fn, "vertices", (nx_real + 1.0) * (ny_real + 1.0));
  require_int_count(fn, "faces", 2.0 * nx_real * ny_real);
  const int nx = static_cast<int>(nx_real), ny = static_cast<int>(ny_real);

  TriangleMesh mesh;
  mesh.V.resize((nx + 1) * (ny + 1), 3);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) mesh.V.row(j * (nx + 1) + i) << i * a + (j % 2 ? 0.5 * a : 0.0), j * h, 0.0;
  mesh.F.resize(2 * nx * ny, 3);
  int f = 0;
  for (int j = 0; j < ny; ++j) {
    const int lower = j * (nx + 1), upper = lower + nx + 1;
    for (int i = 0; i < nx; ++i) {
      if (j % 2 == 0) {  // upper row shifted right by a/2: node upper+i sits above the middle of lower+i, lower+i+1
        set_face(mesh.F, f++, lower + i, lower + i + 1, upper + i);
        set_face(mesh.F, f++, lower + i + 1, upper + i + 1, upper + i);
      } else {  // lower row shifted: node lower+i sits below the middle of upper+i, upper+i+1
        set_face(mesh.F, f++, lower + i, upper + i + 1, upper + i);
        set_face(mesh.F, f++, lower + i, lower + i + 1, upper + i + 1);
      }
    }
  }
  return mesh;
}

TriangleMesh make_disk(double radius, int num_rings, int num_segments0) {
  constexpr const char* fn = "make_disk";
  require_positive_length(fn, "radius", radius);
  require_at_least(fn, "num_rings", num_rings, 1);
  require_at_least(fn, "num_segments0", num_segments0, 3);
  const double n = num_rings, s = num_segments0;
  require_int_count(fn, "vertices", 1.0 + s * n * (n + 1.0) / 2.0);
  require_int_count(fn, "faces", s * n * n);

  const auto ring_start = [&](int k) {
    return k == 0 ? 0 : static_cast<int>(1 + static_cast<std::int64_t>(num_segments0) * (k - 1) * k / 2);
  };
  const auto ring_size = [&](int k) { return k == 0 ? 1 : k * num_segments0; };
  TriangleMesh mesh;
  mesh.V.resize(ring_start(num_rings + 1), 3);
  mesh.V.row(0).setZero();
  for (int k = 1; k <= num_rings; ++k) {
    const double r = k == num_rings ? radius : radius * k / num_rings;
    for (int m = 0; m < ring_size(k); ++m) {
      const double theta = kTwoPi * m / ring_size(k);
      mesh.V.row(ring_start(k) + m) << r * std::cos(theta), r * std::sin(theta), 0.0;
    }
  }

  mesh.F.resize(num_segments0 * num_rings * num_rings, 3);
  int f = 0;
  for (int m = 0; m < num_segments0; ++m) set_face(mesh.F, f++, 0, 1 + m, 1 + (m + 1) % num_segments0);
  for (int k = 2; k <= num_rings; ++k) {
    // Zip ring k−1 (inner, n0 nodes) and ring k (outer, n1 nodes): always advance on the ring whose next node
    // comes first in angle, compared exactly as (q+1)/n1 < (p+1)/n0 in integers. On a tie (the
    // radially aligned nodes that end each of the num_segments0 sectors) the inner ring advances first, which
    // avoids a 30° sliver at every sector boundary.
    const int n0 = ring_size(k - 1), n1 = ring_size(k), b0 = ring_start(k - 1), b1 = ring_start(k);
    const auto inner = [&](int p) { return b0 + p % n0; };
    const auto outer = [&](int q) { return b1 + q % n1; };
    int p = 0, q = 0;
    while (p < n0 || q < n1) {
      const bool advance_outer =
          p == n0 || (q < n1 && static_cast<std::int64_t>(q + 1) * n0 < static_cast<std::int64_t>(p + 1) * n1);
      if (advance_outer) {
        set_face(mesh.F, f++, inner(p), outer(q), outer(q + 1));
        ++q;
      } else {
        set_face(mesh.F, f++, inner(p), outer(q), inner(p + 1));
        ++p;
      }
    }
  }
  return mesh;
}

TriangleMesh make_annulus(double inner_radius, double outer_radius, int num_rings, int num_segments) {
  constexpr const char* fn = "make_annulus";
  require_positive_length(fn, "inner_radius", inner_radius);
  require_positive_length(fn, "outer_radius", outer_radius);
  if (!(outer_radius > inner_radius))
    throw ParameterError(detail::concat(fn, ": outer_radius = ", outer_radius, " m must exceed inner_radius = ",
                                        inner_radius, " m"));
  require_at_least(fn, "num_rings", num_rings, 1);
  require_at_least(fn, "num_segments", num_segments, 3);
  require_int_count(fn, "vertices", (num_rings + 1.0) * num_segments);
  require_int_count(fn, "faces", 2.0 * num_rings * num_segments);

  TriangleMesh mesh;
  mesh.V.resize((num_rings + 1) * num_segments, 3);
  for (int j = 0; j <= num_rings; ++j) {
    const double r = j == num_rings ? outer_radius : inner_radius + (outer_radius - inner_radius) * j / num_rings;
    for (int i = 0; i < num_segments; ++i) {
      const double theta = kTwoPi * i / num_segments;
      mesh.V.row(j * num_segments + i) << r * std::cos(theta), r * std::sin(theta), 0.0;
    }
  }
  mesh.F.resize(2 * num_rings * num_segments, 3);
  int f = 0;
  for (int j = 0; j < num_rings; ++j)
    for (int i = 0; i < num_segments; ++i) {
      const int a = j * num_segments + i, b = j * num_segments + (i + 1) % num_segments;
      const int c = a + num_segments, d = b + num_segments;  // (j+1, i), (j+1, i+1)
      set_face(mesh.F, f++, a, d, b);
      set_face(mesh.F, f++, a, c, d);
    }
  return mesh;
}

TriangleMesh grade_disk_radially(const TriangleMesh& disk, double focus_radius, double exponent) {
  constexpr const char* fn = "grade_disk_radially";
  if (disk.num_vertices() == 0 || (disk.V.col(2).array() != 0.0).any())
    throw ParameterError(detail::concat(fn, ": the disk must be a non-empty mesh in the z = 0 plane"));
  const double R = disk.V.leftCols<2>().rowwise().norm().maxCoeff();
  if (!(focus_radius > 0.0 && focus_radius < R))
    throw ParameterError(detail::concat(fn, ": focus_radius = ", focus_radius, " m; must lie in (0, ", R,
                                        ") (inside the disk)"));
  if (!(exponent >= 1.0 && std::isfinite(exponent)))
    throw ParameterError(detail::concat(fn, ": exponent = ", exponent, "; must be finite and >= 1"));
  const double s0 = focus_radius / R;
  const auto g = [&](double s) {
    return s >= s0 ? s0 + (1.0 - s0) * std::pow((s - s0) / (1.0 - s0), exponent)
                   : s0 - s0 * std::pow((s0 - s) / s0, exponent);
  };
  TriangleMesh graded = disk;
  for (int v = 0; v < graded.num_vertices(); ++v) {
    const double r = graded.V.row(v).head<2>().norm();
    if (r > 0.0) graded.V.row(v).head<2>() *= R * g(std::min(r / R, 1.0)) / r;
  }
  return graded;
}

TriangleMesh make_cylinder(double radius, double length, int n_around, int n_along) {
  constexpr const char* fn = "make_cylinder";
  require_positive_length(fn, "radius", radius);
  require_positive_length(fn, "length", length);
  require_at_least(fn, "n_around", n_around, 3);
  require_at_least(fn, "n_along", n_along, 1);
  require_int_count(fn, "vertices", static_cast<double>(n_around) * (n_along + 1.0));
  require_int_count(fn, "faces", 2.0 * n_around * n_along);

  TriangleMesh mesh;
  mesh.V.resize(n_around * (n_along + 1), 3);
  for (int j = 0; j <= n_along; ++j) {
    const double z = j == n_along ? length : length * j / n_along;
    for (int i = 0; i < n_around; ++i) {
      const double theta = kTwoPi * i / n_around;
      mesh.V.row(j * n_around + i) << radius * std::cos(theta), radius * std::sin(theta), z;
    }
  }
  // (around, along) is a right-handed pair with the outward radius: e_theta × e_z = e_r.
  mesh.F = periodic_strip_faces(n_around, n_along);
  return mesh;
}

TriangleMesh make_spherical_band(double radius, double hole_angle, int n_around, int n_polar) {
  constexpr const char* fn = "make_spherical_band";
  require_positive_length(fn, "radius", radius);
  if (!(hole_angle > 0.0 && hole_angle < 0.5 * std::numbers::pi))
    throw ParameterError(detail::concat(fn, ": hole_angle = ", hole_angle, " must be in (0, pi/2) rad"));
  require_at_least(fn, "n_around", n_around, 3);
  require_at_least(fn, "n_polar", n_polar, 1);
  require_int_count(fn, "vertices", static_cast<double>(n_around) * (n_polar + 1.0));
  TriangleMesh mesh;
  mesh.V.resize(n_around * (n_polar + 1), 3);
  for (int j = 0; j <= n_polar; ++j) {
    // Ring 0 is the equator, ring n_polar the hole's rim.
    const double polar = 0.5 * std::numbers::pi - (0.5 * std::numbers::pi - hole_angle) * j / n_polar;
    for (int i = 0; i < n_around; ++i) {
      const double azimuth = kTwoPi * i / n_around;
      mesh.V.row(j * n_around + i) << radius * std::sin(polar) * std::cos(azimuth),
          radius * std::sin(polar) * std::sin(azimuth), radius * std::cos(polar);
    }
  }
  // (around, towards the pole) is right-handed with the outward normal, as (around, along) on the cylinder.
  mesh.F = periodic_strip_faces(n_around, n_polar);
  return mesh;
}

namespace {

// A unit square [0, 1]² of n_around × n_along cells in make_rectangle's Jittered pattern, closed around: column
// n_around is welded onto column 0 (its draw replaced by column 0's), so vertex j·n_around + i is node (i, j) and the
// faces are make_rectangle's with that numbering — periodic_strip_faces's when jitter = 0. Columns are x, rows y.
TriangleMesh jittered_periodic_unit_strip(const char* fn, int n_around, int n_along, double jitter, unsigned seed) {
  if (!(jitter >= 0.0 && jitter <= 0.15))
    throw ParameterError(detail::concat(fn, ": jitter = ", jitter,
                                        " is invalid; valid: 0 <= jitter <= 0.15 (a fraction of the cell size; "
                                        "larger offsets could make the welded seam invert a face)"));
  const TriangleMesh square = make_rectangle(1.0, 1.0, n_around, n_along, TriangulationPattern::Jittered, jitter, seed);
  const auto welded = [&](int rectangle_vertex) {
    const int i = rectangle_vertex % (n_around + 1), j = rectangle_vertex / (n_around + 1);
    return j * n_around + i % n_around;
  };
  TriangleMesh strip;
  strip.V.resize(n_around * (n_along + 1), 3);
  for (int v = 0; v < square.num_vertices(); ++v)
    if (v % (n_around + 1) != n_around) strip.V.row(welded(v)) = square.V.row(v);
  strip.F.resize(square.num_faces(), 3);
  for (int f = 0; f < square.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) strip.F(f, k) = welded(square.F(f, k));
  return strip;
}

}  // namespace

TriangleMesh make_jittered_cylinder(double radius, double length, int n_around, int n_along, double jitter,
                                    unsigned seed) {
  TriangleMesh mesh = make_cylinder(radius, length, n_around, n_along);  // validates the arguments
  const TriangleMesh unit = jittered_periodic_unit_strip("make_jittered_cylinder", n_around, n_along, jitter, seed);
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const double theta = kTwoPi * unit.V(v, 0), z = length * unit.V(v, 1);
    mesh.V.row(v) << radius * std::cos(theta), radius * std::sin(theta), z;
  }
  mesh.F = unit.F;
  return mesh;
}

TriangleMesh make_jittered_spherical_band(double radius, double hole_angle, int n_around, int n_polar, double jitter,
                                          unsigned seed) {
  TriangleMesh mesh = make_spherical_band(radius, hole_angle, n_around, n_polar);  // validates the arguments
  const TriangleMesh unit =
      jittered_periodic_unit_strip("make_jittered_spherical_band", n_around, n_polar, jitter, seed);
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const double azimuth = kTwoPi * unit.V(v, 0);
    const double polar = 0.5 * std::numbers::pi - (0.5 * std::numbers::pi - hole_angle) * unit.V(v, 1);
    mesh.V.row(v) << radius * std::sin(polar) * std::cos(azimuth), radius * std::sin(polar) * std::sin(azimuth),
        radius * std::cos(polar);
  }
  mesh.F = unit.F;
  return mesh;
}

TriangleMesh make_cylindrical_panel(double radius, double length, double half_angle, int n_arc, int n_along,
                                    TriangulationPattern pattern, double jitter, unsigned seed) {
  constexpr const char* fn = "make_cylindrical_panel";
  require_positive_length(fn, "radius", radius);
  require_positive_length(fn, "length", length);
  if (!(half_angle > 0.0 && half_angle < std::numbers::pi))
    throw ParameterError(detail::concat(fn, ": half_angle = ", half_angle, " must be in (0, pi) rad"));
  // The panel is the rectangle (arc length, axial position) rolled onto the cylinder, so it inherits every
  // pattern (and the jitter) of make_rectangle; arc along x, axis along y, normals outward (+z at the crown).
  TriangleMesh mesh = make_rectangle(2.0 * half_angle * radius, length, n_arc, n_along, pattern, jitter, seed);
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const double angle = mesh.V(v, 0) / radius - half_angle;
    const double y = mesh.V(v, 1) - 0.5 * length;
    mesh.V.row(v) << radius * std::sin(angle), y, radius * std::cos(angle);
  }
  return mesh;
}

TriangleMesh make_icosphere(double radius, int subdivisions) {
  constexpr const char* fn = "make_icosphere";
  require_positive_length(fn, "radius", radius);
  if (subdivisions < 0 || subdivisions > 10)
    throw ParameterError(detail::concat(fn, ": subdivisions = ", subdivisions,
                                        " is invalid; valid: 0 to 10 (20·4^subdivisions faces)"));

  // The icosahedron's 12 vertices are the cyclic permutations of (0, ±1, ±φ). Its faces are found rather than
  // tabulated: the triples of vertices at mutual distance 2 (the edge length), oriented so that the normal
  // points away from the centre.
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> points;
  for (const double s1 : {-1.0, 1.0})
    for (const double s2 : {-1.0, 1.0}) {
      points.emplace_back(0.0, s1, s2 * phi);
      points.emplace_back(s1, s2 * phi, 0.0);
      points.emplace_back(s2 * phi, 0.0, s1);
    }
  const auto is_edge = [&](int a, int b) { return std::abs((points[a] - points[b]).norm() - 2.0) < 1e-9; };
  std::vector<std::array<int, 3>> faces;
  for (int a = 0; a < 12; ++a)
    for (int b = a + 1; b < 12; ++b)
      for (int c = b + 1; c < 12; ++c)
        if (is_edge(a, b) && is_edge(b, c) && is_edge(a, c)) {
          const Eigen::Vector3d normal = (points[b] - points[a]).cross(points[c] - points[a]);
          if (normal.dot(points[a] + points[b] + points[c]) > 0.0)
            faces.push_back({a, b, c});
          else
            faces.push_back({a, c, b});
        }
  for (auto& p : points) p.normalize();

  for (int level = 0; level < subdivisions; ++level) {
    std::unordered_map<std::uint64_t, int> midpoint_of_edge;
    midpoint_of_edge.reserve(faces.size() * 3 / 2);
    const auto midpoint = [&](int a, int b) {
      const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
      const auto [it, inserted] = midpoint_of_edge.try_emplace(key, static_cast<int>(points.size()));
      if (inserted) points.push_back((points[a] + points[b]).normalized());
      return it->second;
    };
    std::vector<std::array<int, 3>> finer;
    finer.reserve(faces.size() * 4);
    for (const auto& [a, b, c] : faces) {
      const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      finer.push_back({a, ab, ca});
      finer.push_back({b, bc, ab});
      finer.push_back({c, ca, bc});
      finer.push_back({ab, bc, ca});
    }
    faces = std::move(finer);
  }

  TriangleMesh mesh;
  mesh.V.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t v = 0; v < points.size(); ++v) mesh.V.row(static_cast<Eigen::Index>(v)) = radius * points[v];
  mesh.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f)
    mesh.F.row(static_cast<Eigen::Index>(f)) << faces[f][0], faces[f][1], faces[f][2];
  return mesh;
}

TriangleMesh make_torus(double major_radius, double minor_radius, int n_major, int n_minor) {
  constexpr const char* fn = "make_torus";
  require_positive_length(fn, "minor_radius", minor_radius);
  if (!(std::isfinite(major_radius) && major_radius > minor_radius))
    throw ParameterError(detail::concat(fn, ": major_radius = ", major_radius,
                                        " is invalid; valid: a finite length > minor_radius = ", minor_radius,
                                        " (metres), else the torus intersects itself"));
  require_at_least(fn, "n_major", n_major, 3);
  require_at_least(fn, "n_minor", n_minor, 3);
  require_int_count(fn, "faces", 2.0 * n_major * n_minor);

  TriangleMesh mesh;
  mesh.V.resize(n_major * n_minor, 3);
  for (int i = 0; i < n_major; ++i) {
    const double u = kTwoPi * i / n_major;
    for (int j = 0; j < n_minor; ++j) {
      const double v = kTwoPi * j / n_minor;
      const double rho = major_radius + minor_radius * std::cos(v);
      mesh.V.row(i * n_minor + j) << rho * std::cos(u), rho * std::sin(u), minor_radius * std::sin(v);
    }
  }
  // ∂/∂u × ∂/∂v points outward, so (u, v) quads split as (a, b, c), (a, c, d) face out.
  mesh.F.resize(2 * n_major * n_minor, 3);
  int f = 0;
  for (int i = 0; i < n_major; ++i)
    for (int j = 0; j < n_minor; ++j) {
      const int i1 = (i + 1) % n_major, j1 = (j + 1) % n_minor;
      const int a = i * n_minor + j, b = i1 * n_minor + j, c = i1 * n_minor + j1, d = i * n_minor + j1;
      set_face(mesh.F, f++, a, b, c);
      set_face(mesh.F, f++, a, c, d);
    }
  return mesh;
}

}  // namespace bendlab
