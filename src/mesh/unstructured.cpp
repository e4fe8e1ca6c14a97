#include <bendlab/mesh/unstructured.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include <bendlab/common/error.hpp>
#include <bendlab/mesh/detail/delaunay.hpp>

namespace bendlab {
namespace {

using detail::Points2;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Poisson-disk radius over target edge length. The smoothed meshes' mean edge is ~1.37 r (measured: 0.8 gave
// 1.10 h), so 0.73 gives edges of about h (1.00–1.02 h: the mean-edge check in tests/mesh/unstructured.cpp).
constexpr double kPoissonRadius = 0.73;
constexpr int kDartsPerPoint = 30;     // Bridson's k: candidates tried around an active point before retiring it
constexpr double kBoundaryMargin = 0.5;  // interior points stay >= 0.5 r(x) from the outline
constexpr int kSmoothingRounds = 4;
// Vertex density of an equilateral lattice of edge h is 2/(√3 h²); the generated meshes have at most ~1.14 times
// it (measured over seeds and sizes); the bounds add a 1.5× margin and the boundary.
constexpr double kLatticeDensity = 2.0 / 1.7320508075688772;
constexpr double kBoundMargin = 1.5;
// Refuse meshes whose vertex count int indices (and memory) could not handle.
constexpr double kMaxVertices = 1e8;

// A convex domain: its boundary polygon (counter-clockwise), target edge length h(x) and its largest value, and
// the distance of a point inside to the outline.
struct Domain {
  Points2 boundary;
  std::vector<Eigen::Vector2d> fixed;  // interior points that must be vertices, exactly there
  std::function<double(const Eigen::Vector2d&)> h;
  double h_max;
  double max_points;  // the vertex bound (unstructured_*_vertex_bound): more is a bug
  std::function<double(const Eigen::Vector2d&)> distance_inside;  // < 0 outside
  Eigen::Vector2d lo, hi;                                         // bounding box
};

// Uniform in [0, 1) from mt19937_64's raw output (fixed by the standard, unlike the distributions).
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Bridson's dart throwing with a variable radius r(x) = kPoissonRadius·h(x): points conflict when closer than the
// mean of their radii. The boundary vertices and then the fixed points are the first active points, so the sampling
// grows inwards from the outline and outwards from the fixed points. Returns the fixed points, then the samples.
std::vector<Eigen::Vector2d> poisson_interior(const Domain& d, unsigned seed) {
  const double cell = kPoissonRadius * d.h_max;  // >= any conflict distance: a 3 × 3 block of cells suffices
  const int nx = static_cast<int>(std::ceil((d.hi.x() - d.lo.x()) / cell)) + 1;
  const int ny = static_cast<int>(std::ceil((d.hi.y() - d.lo.y()) / cell)) + 1;
  std::vector<int> head(static_cast<std::size_t>(nx) * ny, -1), next;
  std::vector<Eigen::Vector2d> pts;
  std::vector<double> radius;
  const auto cell_of = [&](const Eigen::Vector2d& x) {
    const int i = std::clamp(static_cast<int>((x.x() - d.lo.x()) / cell), 0, nx - 1);
    const int j = std::clamp(static_cast<int>((x.y() - d.lo.y()) / cell), 0, ny - 1);
    return std::pair{i, j};
  };
  const auto add = [&](const Eigen::Vector2d& x, double r) {
    const auto [i, j] = cell_of(x);
    pts.push_back(x);
    radius.push_back(r);
    next.push_back(head[static_cast<std::size_t>(j) * nx + i]);
    head[static_cast<std::size_t>(j) * nx + i] = static_cast<int>(pts.size()) - 1;
  };
  const auto no_conflict = [&](const Eigen::Vector2d& x, double r) {
    const auto [ci, cj] = cell_of(x);
    for (int j = std::max(0, cj - 1); j <= std::min(ny - 1, cj + 1); ++j)
      for (int i = std::max(0, ci - 1); i <= std::min(nx - 1, ci + 1); ++i)
        for (int q = head[static_cast<std::size_t>(j) * nx + i]; q >= 0; q = next[q]) {
          const double reach = 0.5 * (r + radius[q]);
          if ((pts[q] - x).squaredNorm() < reach * reach) return false;
        }
    return true;
  };

  const int nb = static_cast<int>(d.boundary.rows());
  std::vector<int> active;
  for (int k = 0; k < nb; ++k) {
    const Eigen::Vector2d x = d.boundary.row(k).transpose();
    add(x, kPoissonRadius * d.h(x));
    active.push_back(k);
  }
  for (const Eigen::Vector2d& x : d.fixed) {
    add(x, kPoissonRadius * d.h(x));
    active.push_back(static_cast<int>(pts.size()) - 1);
  }
  std::mt19937_64 rng(seed);
  while (!active.empty()) {
    const std::size_t slot = static_cast<std::size_t>(unit(rng) * static_cast<double>(active.size()));
    const int p = active[std::min(slot, active.size() - 1)];
    bool placed = false;
    for (int attempt = 0; attempt < kDartsPerPoint && !placed; ++attempt) {
      const double rho = radius[p] * (1.0 + unit(rng)), angle = kTwoPi * unit(rng);
      const Eigen::Vector2d x = pts[p] + rho * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      const double dist = d.distance_inside(x);
      if (dist <= 0.0) continue;
      const double r = kPoissonRadius * d.h(x);
      if (dist < kBoundaryMargin * r || !no_conflict(x, r)) continue;
      add(x, r);
      if (static_cast<double>(pts.size()) > d.max_points)  // cannot happen for a valid domain: a guard, not a limit
        throw PreconditionError("unstructured mesh: the Poisson-disk sampling exceeded its vertex bound (a bug)");
      active.push_back(static_cast<int>(pts.size()) - 1);
      placed = true;
    }
    if (!placed) {
      active[std::min(slot, active.size() - 1)] = active.back();
      active.pop_back();
    }
  }
  return {pts.begin() + nb, pts.end()};
}

double twice_area(const Points2& P, int a, int b, int c) {
  const Eigen::RowVector2d e1 = P.row(b) - P.row(a), e2 = P.row(c) - P.row(a);
  return e1.x() * e2.y() - e1.y() * e2.x();
}

// One round of smoothing on the triangulation F of P: every vertex from index `first_movable` on (the interior
// vertices that are not fixed points), in index order (Gauss–Seidel, so deterministic), moves to the average of
// its triangles' centroids weighted by area/h(centroid)² — each triangle counted by its area in units of the local
// target size, so that on a graded disk the small triangles pull as hard as the large ones (weights area alone or area/h⁴ left the smallest angle of a graded disk at 20°, this one
// at 25°; uniform meshes are the same under all three) — unless that would leave one of its triangles with less
// than a tenth of the smallest area around it before the move (then it stays). So every triangle keeps a positive
// area and the points stay distinct and strictly inside the outline.
void smooth(Points2& P, const Faces& F, int first_movable,
            const std::function<double(const Eigen::Vector2d&)>& h) {
  const int nv = static_cast<int>(P.rows()), nf = static_cast<int>(F.rows());
  std::vector<int> offset(static_cast<std::size_t>(nv) + 1, 0), incident(3 * static_cast<std::size_t>(nf));
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) ++offset[F(f, k) + 1];
  for (int v = 0; v < nv; ++v) offset[v + 1] += offset[v];
  std::vector<int> fill(offset.begin(), offset.end() - 1);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) incident[fill[F(f, k)]++] = f;

  for (int v = first_movable; v < nv; ++v) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    double weight = 0.0, smallest = std::numeric_limits<double>::infinity();
    for (int n = offset[v]; n < offset[v + 1]; ++n) {
      const int f = incident[n];
      const double a = twice_area(P, F(f, 0), F(f, 1), F(f, 2));
      const Eigen::Vector2d g = ((P.row(F(f, 0)) + P.row(F(f, 1)) + P.row(F(f, 2))) / 3.0).transpose();
      const double s = h(g), w = a / (s * s);
      sum += w * g;
      weight += w;
      smallest = std::min(smallest, a);
    }
    const Eigen::RowVector2d old = P.row(v);
    P.row(v) = (sum / weight).transpose();
    for (int n = offset[v]; n < offset[v + 1]; ++n) {
      const int f = incident[n];
      if (!(twice_area(P, F(f, 0), F(f, 1), F(f, 2)) > 0.1 * smallest)) {
        P.row(v) = old;
        break;
      }
    }
  }
}

TriangleMesh generate(const Domain& d, unsigned seed) {
  const std::vector<Eigen::Vector2d> interior = poisson_interior(d, seed);
  const int nb = static_cast<int>(d.boundary.rows());
  Points2 P(nb + std::max<std::size_t>(interior.size(), 1), 2);
  P.topRows(nb) = d.boundary;
  if (interior.empty())  // a domain too small for any dart: its centroid (inside, since it is convex)
    P.row(nb) = d.boundary.colwise().mean();
  for (std::size_t i = 0; i < interior.size(); ++i) P.row(nb + static_cast<Eigen::Index>(i)) = interior[i].transpose();

  Faces F = detail::delaunay_in_convex_polygon(P, nb);
  const int first_movable = nb + static_cast<int>(d.fixed.size());
  for (int round = 0; round < kSmoothingRounds; ++round) {
    smooth(P, F, first_movable, d.h);
    F = detail::delaunay_in_convex_polygon(P, nb);
  }
  TriangleMesh mesh;
  mesh.V = Positions::Zero(P.rows(), 3);
  mesh.V.leftCols(2) = P;
  mesh.F = std::move(F);
  return mesh;
}

// Lengths in [1e-280, 1e280] m: the ratios to the edge length are bounded by the vertex limit, so in the units
// of `unit_scale` every coordinate is then a normal double far from overflow (a subnormal edge length would make
// the scale itself overflow).
constexpr double kMinLength = 1e-280, kMaxLength = 1e280;

void require_length(const char* function, const char* name, double value, double max, const char* max_text) {
  if (!(value >= kMinLength && value <= kMaxLength && value <= max))
    throw ParameterError(detail::concat(function, ": ", name, " = ", value, " is invalid; valid: a length in [1e-280, 1e280]",
                                        max_text, " (metres)"));
}

void require_vertex_count(const char* function, double bound) {
  if (!(bound <= kMaxVertices))
    throw ParameterError(detail::concat(function, ": the mesh would have up to ", bound, " vertices, more than the ",
                                        kMaxVertices, " this generator makes; use a larger edge_length"));
}

// Fixed points of a rectangle at least edge_length/2 inside the outline (the boundary's own points are edge_length
// apart, so a triangle between a fixed point and the outline can still be well shaped) and edge_length apart.
void require_fixed_points_apart(const char* function, double width, double height, double edge_length,
                                const std::vector<Eigen::Vector2d>& points) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d& x = points[i];
    const double inside = std::min({x.x(), width - x.x(), x.y(), height - x.y()});
    if (!(inside >= 0.5 * edge_length))
      throw ParameterError(detail::concat(function, ": fixed_points[", i, "] = (", x.x(), ", ", x.y(),
                                          ") is invalid; valid: at least edge_length/2 = ", 0.5 * edge_length,
                                          " inside the rectangle [0, ", width, "] x [0, ", height, "] (metres)"));
    for (std::size_t k = 0; k < i; ++k)
      if (!((points[k] - x).norm() >= edge_length))
        throw ParameterError(detail::concat(function, ": fixed_points[", k, "] and [", i, "] are ",
                                            (points[k] - x).norm(), " apart; valid: at least edge_length = ",
                                            edge_length, " (metres)"));
  }
}

// ∫ 2π r / h(r)² dr over [0, R] by the midpoint rule on 4000 intervals (h is piecewise linear, so this is far
// more accurate than the margin applied to it).
double disk_density_integral(double radius, double edge_length, const std::optional<RadialSizing>& sizing) {
  constexpr int n = 4000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) * radius / n, h = radial_edge_length(r, edge_length, sizing);
    sum += kTwoPi * r / (h * h);
  }
  return sum * radius / n;
}

double disk_vertex_bound_in_units(double radius, double edge_length, const std::optional<RadialSizing>& sizing) {
  const double boundary = kTwoPi * radius / radial_edge_length(radius, edge_length, sizing) + 9.0;
  return kBoundMargin * kLatticeDensity * disk_density_integral(radius, edge_length, sizing) + boundary;
}

// The generators work in units of a power of two near the edge length, so that no length overflows or underflows
// whatever the caller's units; scaling by a power of two is exact, so the mesh is the same as in metres.
double unit_scale(double edge_length) { return std::ldexp(1.0, -std::ilogb(edge_length)); }

std::optional<RadialSizing> scaled(const std::optional<RadialSizing>& sizing, double s) {
  if (!sizing) return sizing;
  return RadialSizing{sizing->focus_radius * s, sizing->width * s, sizing->ratio};
}

// The meshes in the units of `unit_scale` (so edge_length is in [1, 2)); the public functions check and scale.
TriangleMesh rectangle_in_units(double width, double height, double edge_length, unsigned seed,
                                const std::vector<Eigen::Vector2d>& fixed_points) {
  const int nx = std::max(1, static_cast<int>(std::lround(width / edge_length)));
  const int ny = std::max(1, static_cast<int>(std::lround(height / edge_length)));
  Domain d;
  d.boundary.resize(2 * (nx + ny), 2);
  int row = 0;
  // Counter-clockwise from (0, 0); the coordinate along a side is i·side/n, and the other is exactly 0 or the side.
  for (int i = 0; i < nx; ++i) d.boundary.row(row++) << i * width / nx, 0.0;
  for (int j = 0; j < ny; ++j) d.boundary.row(row++) << width, j * height / ny;
  for (int i = nx; i > 0; --i) d.boundary.row(row++) << i * width / nx, height;
  for (int j = ny; j > 0; --j) d.boundary.row(row++) << 0.0, j * height / ny;
  d.h = [edge_length](const Eigen::Vector2d&) { return edge_length; };
  d.h_max = edge_length;
  d.max_points = unstructured_rectangle_vertex_bound(width, height, edge_length);
  d.distance_inside = [width, height](const Eigen::Vector2d& x) {
    return std::min({x.x(), width - x.x(), x.y(), height - x.y()});
  };
  d.lo = Eigen::Vector2d::Zero();
  d.hi = Eigen::Vector2d(width, height);
  d.fixed = fixed_points;
  return generate(d, seed);
}

TriangleMesh disk_in_units(double radius, double edge_length, unsigned seed,
                           const std::optional<RadialSizing>& sizing) {
  const double h_rim = radial_edge_length(radius, edge_length, sizing);
  const int nb = std::max(8, static_cast<int>(std::lround(kTwoPi * radius / h_rim)));
  Domain d;
  d.boundary.resize(nb, 2);
  for (int k = 0; k < nb; ++k) {
    const double angle = kTwoPi * k / nb;
    d.boundary.row(k) << radius * std::cos(angle), radius * std::sin(angle);
  }
  d.h = [edge_length, sizing](const Eigen::Vector2d& x) { return radial_edge_length(x.norm(), edge_length, sizing); };
  d.h_max = edge_length;
  d.max_points = disk_vertex_bound_in_units(radius, edge_length, sizing);
  // The distance to the inscribed polygon is at least the distance to its incircle, radius·cos(π/nb).
  const double inradius = radius * std::cos(std::numbers::pi / nb);
  d.distance_inside = [inradius](const Eigen::Vector2d& x) { return inradius - x.norm(); };
  d.lo = Eigen::Vector2d(-radius, -radius);
  d.hi = Eigen::Vector2d(radius, radius);
  return generate(d, seed);
}

}  // namespace

double radial_edge_length(double r, double edge_length, const std::optional<RadialSizing>& sizing) {
  if (!sizing) return edge_length;
  return edge_length * std::max(sizing->ratio, std::min(1.0, std::abs(r - sizing->focus_radius) / sizing->width));
}

double unstructured_rectangle_vertex_bound(double width, double height, double edge_length) {
  return kBoundMargin * kLatticeDensity * (width / edge_length) * (height / edge_length) +
         2.0 * (width / edge_length + height / edge_length) + 8.0;
}

double unstructured_disk_vertex_bound(double radius, double edge_length, const std::optional<RadialSizing>& sizing) {
  if (!(edge_length > 0.0 && std::isfinite(edge_length))) return std::numeric_limits<double>::infinity();
  const double s = unit_scale(edge_length);
  return disk_vertex_bound_in_units(radius * s, edge_length * s, scaled(sizing, s));
}

TriangleMesh make_unstructured_rectangle(double width, double height, double edge_length, unsigned seed,
                                         const std::vector<Eigen::Vector2d>& fixed_points) {
  constexpr const char* fn = "make_unstructured_rectangle";
  require_length(fn, "width", width, kMaxLength, "");
  require_length(fn, "height", height, kMaxLength, "");
  require_length(fn, "edge_length", edge_length, 0.5 * std::min(width, height), " and <= min(width, height)/2");
  require_vertex_count(fn, unstructured_rectangle_vertex_bound(width, height, edge_length));
  require_fixed_points_apart(fn, width, height, edge_length, fixed_points);
  const double s = unit_scale(edge_length);
  std::vector<Eigen::Vector2d> fixed_in_units = fixed_points;
  for (Eigen::Vector2d& x : fixed_in_units) x *= s;  // a power of two: exact, so they come back exactly
  TriangleMesh mesh = rectangle_in_units(width * s, height * s, edge_length * s, seed, fixed_in_units);
  mesh.V /= s;
  return mesh;
}

TriangleMesh make_unstructured_disk(double radius, double edge_length, unsigned seed,
                                    const std::optional<RadialSizing>& sizing) {
  constexpr const char* fn = "make_unstructured_disk";
  require_length(fn, "radius", radius, kMaxLength, "");
  require_length(fn, "edge_length", edge_length, 0.5 * radius, " and <= radius/2");
  if (sizing) {
    if (!(sizing->focus_radius >= 0.0 && sizing->focus_radius <= radius))
      throw ParameterError(detail::concat(fn, ": sizing.focus_radius = ", sizing->focus_radius,
                                          " is invalid; valid: in [0, radius = ", radius, "] (metres)"));
    if (!(std::isfinite(sizing->width) && sizing->width >= 2.0 * edge_length))
      throw ParameterError(detail::concat(fn, ": sizing.width = ", sizing->width, " is invalid; valid: a finite ",
                                          "length >= 2·edge_length = ", 2.0 * edge_length,
                                          " (metres; a steeper grading gives badly shaped triangles)"));
    if (!(sizing->ratio >= 0.05 && sizing->ratio <= 1.0))
      throw ParameterError(detail::concat(fn, ": sizing.ratio = ", sizing->ratio, " is invalid; valid: in [0.05, 1]"));
  }
  require_vertex_count(fn, unstructured_disk_vertex_bound(radius, edge_length, sizing));
  const double s = unit_scale(edge_length);
  TriangleMesh mesh = disk_in_units(radius * s, edge_length * s, seed, scaled(sizing, s));
  mesh.V /= s;
  return mesh;
}

}  // namespace bendlab
