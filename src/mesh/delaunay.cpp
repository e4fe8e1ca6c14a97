#include <bendlab/mesh/detail/delaunay.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

#include <bendlab/common/error.hpp>

namespace bendlab::detail {
namespace {

using I64 = std::int64_t;
using I128 = __int128;

// 2^30 grid steps across the bounding box: coordinate differences stay below 2^30 + 1, so orientation products fit
// in 61 bits and the in-circle determinant (three products of two 62-bit factors) in 125 bits.
constexpr int kGridBits = 30;

struct GridPoint {
  I64 x, y;
};

// Twice the signed area of (a, b, c): > 0 counter-clockwise, exact.
I64 orient(const GridPoint& a, const GridPoint& b, const GridPoint& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// > 0 when d is strictly inside the circle through the counter-clockwise a, b, c; 0 on it; exact.
int in_circle(const GridPoint& a, const GridPoint& b, const GridPoint& c, const GridPoint& d) {
  const I64 adx = a.x - d.x, ady = a.y - d.y, bdx = b.x - d.x, bdy = b.y - d.y, cdx = c.x - d.x, cdy = c.y - d.y;
  const I128 det = I128(adx * adx + ady * ady) * I128(bdx * cdy - cdx * bdy) +
                   I128(bdx * bdx + bdy * bdy) * I128(cdx * ady - adx * cdy) +
                   I128(cdx * cdx + cdy * cdy) * I128(adx * bdy - bdx * ady);
  return det > 0 ? 1 : (det < 0 ? -1 : 0);
}

// Index along a Hilbert curve of 2^16 × 2^16 cells (the classic rotate-and-reflect construction).
std::uint64_t hilbert_index(std::uint32_t x, std::uint32_t y) {
  constexpr std::uint32_t n = 1u << 16;
  std::uint64_t d = 0;
  for (std::uint32_t s = n / 2; s > 0; s /= 2) {
    const std::uint32_t rx = (x & s) ? 1 : 0, ry = (y & s) ? 1 : 0;
    d += std::uint64_t(s) * s * ((3 * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) {
        x = n - 1 - x;
        y = n - 1 - y;
      }
      std::swap(x, y);
    }
  }
  return d;
}

// A triangle: vertices counter-clockwise; n[i] is the triangle across the edge opposite v[i] (-1: the boundary).
struct Tri {
  std::array<int, 3> v, n;
};

class Triangulation {
 public:
  explicit Triangulation(std::vector<GridPoint> p) : p_(std::move(p)) {}

  // The boundary polygon 0..nb−1 fanned from the interior point c, then made Delaunay by flips.
  void fan(int nb, int c) {
    for (int k = 0; k < nb; ++k)
      t_.push_back({{c, k, (k + 1) % nb}, {-1, (k + 1) % nb, (k + nb - 1) % nb}});
    for (int k = 0; k < nb; ++k) stack_.push_back({k, 1});
    legalize();
    last_ = 0;
  }

  void insert(int p) {
    const auto [t, edge] = locate(p);
    if (edge < 0) {  // strictly inside t: three triangles around p
      const Tri old = t_[t];
      const int ids[3] = {t, new_tri(), new_tri()};
      const std::array<int, 4> ring = {old.v[0], old.v[1], old.v[2]};
      const std::array<int, 4> outer = {old.n[2], old.n[0], old.n[1]};
      fill_star(p, ids, 3, ring, outer);
    } else {  // on the edge opposite v[edge] of t: four triangles, two on each side
      const Tri tt = t_[t];
      const int u = tt.n[edge];
      if (u < 0) throw PreconditionError("delaunay_in_convex_polygon: an interior point lies on the boundary");
      const int a = tt.v[edge], b = tt.v[(edge + 1) % 3], c = tt.v[(edge + 2) % 3];
      const Tri uu = t_[u];  // a copy: new_tri below may reallocate
      const int j = slot_of_neighbour(uu, t);
      const int d = uu.v[j];
      const int ids[4] = {t, u, new_tri(), new_tri()};
      const std::array<int, 4> ring = {a, b, d, c};
      const std::array<int, 4> outer = {tt.n[(edge + 2) % 3], uu.n[(j + 1) % 3], uu.n[(j + 2) % 3],
                                        tt.n[(edge + 1) % 3]};
      fill_star(p, ids, 4, ring, outer);
    }
    legalize();
  }

  const std::vector<Tri>& triangles() const { return t_; }

 private:
  int new_tri() {
    t_.push_back({});
    return static_cast<int>(t_.size()) - 1;
  }

  static int slot_of_neighbour(const Tri& tri, int other) {
    for (int i = 0; i < 3; ++i)
      if (tri.n[i] == other) return i;
    throw PreconditionError("delaunay_in_convex_polygon: broken adjacency (a bug)");
  }

  // In triangle `tri`, point the slot of the edge {a, b} at `to`.
  void relink(int tri, int a, int b, int to) {
    if (tri < 0) return;
    Tri& x = t_[tri];
    for (int i = 0; i < 3; ++i)
      if (x.v[i] != a && x.v[i] != b) {
        x.n[i] = to;
        return;
      }
  }

  // Triangles ids[k] = (p, ring[k], ring[k+1]) around p, outer[k] across (ring[k], ring[k+1]).
  void fill_star(int p, const int* ids, int m, const std::array<int, 4>& ring, const std::array<int, 4>& outer) {
    for (int k = 0; k < m; ++k) {
      const int w0 = ring[k], w1 = ring[(k + 1) % m];
      t_[ids[k]] = {{p, w0, w1}, {outer[k], ids[(k + 1) % m], ids[(k + m - 1) % m]}};
      relink(outer[k], w0, w1, ids[k]);
      stack_.push_back({ids[k], 0});
    }
    last_ = ids[0];
  }

  // Flips every edge on the stack whose opposite point lies strictly inside the circle (Lawson), pushing the
  // edges a flip exposes, until none is left: then every edge is locally Delaunay.
  void legalize() {
    while (!stack_.empty()) {
      const auto [x, i] = stack_.back();
      stack_.pop_back();
      const int y = t_[x].n[i];
      if (y < 0) continue;
      // Rotate x so that the edge is opposite v[0] = p; the edge is (a, b), y = (d, b, a).
      Tri X = t_[x];
      std::rotate(X.v.begin(), X.v.begin() + i, X.v.end());
      std::rotate(X.n.begin(), X.n.begin() + i, X.n.end());
      const int p = X.v[0], a = X.v[1], b = X.v[2];
      const Tri& Y = t_[y];
      const int j = slot_of_neighbour(Y, x);
      const int d = Y.v[j];
      if (in_circle(p_[p], p_[a], p_[b], p_[d]) <= 0) continue;
      const int ya = Y.n[(j + 1) % 3], yb = Y.n[(j + 2) % 3];  // across (a, d) and (d, b)
      const int xa = X.n[2], xb = X.n[1];                      // across (p, a) and (b, p)
      t_[x] = {{p, a, d}, {ya, y, xa}};
      t_[y] = {{p, d, b}, {yb, xb, x}};
      relink(ya, a, d, x);
      relink(xb, b, p, y);
      stack_.push_back({x, 0});
      stack_.push_back({y, 0});
      stack_.push_back({x, 2});
      stack_.push_back({y, 1});
    }
  }

  // The triangle holding point q, and the edge it lies on (-1: strictly inside). A visibility walk from the last
  // triangle made, which terminates on a Delaunay triangulation (Edelsbrunner 1990); capped, with a scan of all
  // triangles as the fallback, so that a bug cannot hang it.
  std::pair<int, int> locate(int q) {
    const GridPoint& g = p_[q];
    int t = last_;
    const std::size_t cap = 4 * t_.size() + 64;
    for (std::size_t step = 0; step < cap; ++step) {
      const int next = step_towards(t, g);
      if (next == t) return classify(t, g);
      if (next < 0) throw PreconditionError("delaunay_in_convex_polygon: an interior point is outside the polygon");
      t = next;
    }
    for (int s = 0; s < static_cast<int>(t_.size()); ++s)
      if (step_towards(s, g) == s) return classify(s, g);
    throw PreconditionError("delaunay_in_convex_polygon: an interior point is outside the polygon");
  }

  // t itself when g is in the closed triangle t, else the neighbour across the first edge that separates them.
  int step_towards(int t, const GridPoint& g) const {
    const Tri& x = t_[t];
    for (int i = 0; i < 3; ++i)
      if (orient(p_[x.v[(i + 1) % 3]], p_[x.v[(i + 2) % 3]], g) < 0) return x.n[i];
    return t;
  }

  std::pair<int, int> classify(int t, const GridPoint& g) const {
    const Tri& x = t_[t];
    int edge = -1, zeros = 0;
    for (int i = 0; i < 3; ++i)
      if (orient(p_[x.v[(i + 1) % 3]], p_[x.v[(i + 2) % 3]], g) == 0) {
        edge = i;
        ++zeros;
      }
    if (zeros > 1)
      throw PreconditionError("delaunay_in_convex_polygon: two points round to the same grid point (duplicates)");
    return {t, edge};
  }

  std::vector<GridPoint> p_;
  std::vector<Tri> t_;
  std::vector<std::pair<int, int>> stack_;
  int last_ = 0;
};

}  // namespace

Faces delaunay_in_convex_polygon(const Points2& points, int num_boundary) {
  const int n = static_cast<int>(points.rows());
  if (num_boundary < 3 || n <= num_boundary)
    throw PreconditionError(concat("delaunay_in_convex_polygon: needs >= 3 boundary points and >= 1 interior ",
                                   "point (got ", num_boundary, " of ", n, ")"));
  if (!points.allFinite()) throw PreconditionError("delaunay_in_convex_polygon: a point is not finite");
  const Eigen::RowVector2d lo = points.colwise().minCoeff(), hi = points.colwise().maxCoeff();
  const double extent = (hi - lo).maxCoeff();
  if (!(extent > 0.0)) throw PreconditionError("delaunay_in_convex_polygon: all points coincide");
  const double scale = std::ldexp(1.0, kGridBits) / extent;
  std::vector<GridPoint> grid(n);
  for (int i = 0; i < n; ++i)
    grid[i] = {std::llround((points(i, 0) - lo.x()) * scale), std::llround((points(i, 1) - lo.y()) * scale)};

  // The fan below needs the first interior point strictly inside every boundary edge (the walk rejects any other
  // point outside the polygon).
  for (int k = 0; k < num_boundary; ++k)
    if (orient(grid[k], grid[(k + 1) % num_boundary], grid[num_boundary]) <= 0)
      throw PreconditionError(concat("delaunay_in_convex_polygon: interior point ", num_boundary,
                                     " is not strictly inside the boundary polygon (or the polygon is not convex ",
                                     "and counter-clockwise)"));

  std::vector<int> order(n - num_boundary - 1);
  std::iota(order.begin(), order.end(), num_boundary + 1);
  std::vector<std::uint64_t> key(n);
  // The top 16 of the 31 bits (a coordinate can be 2^30 itself: clamped into the curve's last cell).
  const auto cell = [](I64 c) { return std::uint32_t(std::min<I64>(c >> (kGridBits - 16), 0xffff)); };
  for (int i : order) key[i] = hilbert_index(cell(grid[i].x), cell(grid[i].y));
  std::sort(order.begin(), order.end(), [&](int a, int b) { return key[a] != key[b] ? key[a] < key[b] : a < b; });

  Triangulation dt(grid);
  dt.fan(num_boundary, num_boundary);
  for (int i : order) dt.insert(i);

  const auto& tris = dt.triangles();
  Faces F(static_cast<Eigen::Index>(tris.size()), 3);
  for (std::size_t f = 0; f < tris.size(); ++f) {
    const auto& v = tris[f].v;
    const Eigen::RowVector2d e1 = points.row(v[1]) - points.row(v[0]), e2 = points.row(v[2]) - points.row(v[0]);
    if (!(e1.x() * e2.y() - e1.y() * e2.x() > 0.0))
      throw PreconditionError(concat("delaunay_in_convex_polygon: triangle (", v[0], ", ", v[1], ", ", v[2],
                                     ") has a non-positive area: points too close for the 2^-30 rounding"));
    F.row(static_cast<Eigen::Index>(f)) << v[0], v[1], v[2];
  }
  return F;
}

}  // namespace bendlab::detail
