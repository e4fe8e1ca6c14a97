#include <bendlab/mesh/deformation_transfer.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <bendlab/common/error.hpp>

namespace bendlab {

namespace {

// The parameter t ∈ [0, 1] of the point a + t·(b − a) closest to p (t = 0 for a zero-length segment).
double closest_on_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d e = b - a;
  const double ee = e.squaredNorm();
  return ee > 0.0 ? std::clamp((p - a).dot(e) / ee, 0.0, 1.0) : 0.0;
}

// Squared distance from p to the axis-aligned box [lo, hi]: a lower bound of the distance to what the box holds.
double squared_distance_to_box(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).squaredNorm();
}

}  // namespace

Eigen::Vector3d closest_point_barycentric(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& c) {
  // If p projects into the triangle, the projection is the closest point; otherwise the closest point lies on
  // the boundary, so the best of the three edges is it. A degenerate triangle (|n| ≈ 0 against its edge lengths,
  // where the projection is ill-defined) goes straight to the edges.
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double nn = n.squaredNorm();
  const double scale = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  if (nn > 1e-24 * scale * scale) {
    const Eigen::Vector3d q = p - (p - a).dot(n) / nn * n;
    const double wa = (c - b).cross(q - b).dot(n) / nn;
    const double wb = (a - c).cross(q - c).dot(n) / nn;
    const double wc = 1.0 - wa - wb;
    if (wa >= 0.0 && wb >= 0.0 && wc >= 0.0) return {wa, wb, wc};
  }
  const double tab = closest_on_segment(p, a, b), tbc = closest_on_segment(p, b, c), tca = closest_on_segment(p, c, a);
  const double dab = (a + tab * (b - a) - p).squaredNorm();
  const double dbc = (b + tbc * (c - b) - p).squaredNorm();
  const double dca = (c + tca * (a - c) - p).squaredNorm();
  if (dab <= dbc && dab <= dca) return {1.0 - tab, tab, 0.0};
  if (dbc <= dca) return {0.0, 1.0 - tbc, tbc};
  return {tca, 0.0, 1.0 - tca};
}

Positions transfer_deformation(const TriangleMesh& from_rest, const Positions& from_deformed, const Positions& to_rest,
                               double max_distance) {
  if (from_rest.num_faces() == 0)
    throw ParameterError("transfer_deformation: the source mesh has no triangles; nothing to interpolate from");
  if (from_deformed.rows() != from_rest.V.rows())
    throw ParameterError(detail::concat("transfer_deformation: the source mesh has ", from_rest.num_vertices(),
                                        " rest vertices but ", from_deformed.rows(), " deformed positions; they must ",
                                        "be the same mesh (same vertex count and order)"));
  if (!(max_distance >= 0.0))
    throw ParameterError(detail::concat("transfer_deformation: max_distance = ", max_distance, " m; must be >= 0"));
  const int nf = from_rest.num_faces();
  std::vector<Eigen::Vector3d> lo(nf), hi(nf);
  for (int t = 0; t < nf; ++t) {
    lo[t] = hi[t] = from_rest.V.row(from_rest.F(t, 0)).transpose();
    for (int k = 1; k < 3; ++k) {
      lo[t] = lo[t].cwiseMin(from_rest.V.row(from_rest.F(t, k)).transpose());
      hi[t] = hi[t].cwiseMax(from_rest.V.row(from_rest.F(t, k)).transpose());
    }
  }
  Positions out(to_rest.rows(), 3);
  for (Eigen::Index i = 0; i < to_rest.rows(); ++i) {
    const Eigen::Vector3d p = to_rest.row(i).transpose();
    double best = std::numeric_limits<double>::infinity();
    int best_face = -1;
    Eigen::Vector3d best_w = Eigen::Vector3d::Zero();
    for (int t = 0; t < nf; ++t) {
      if (squared_distance_to_box(p, lo[t], hi[t]) >= best) continue;  // cannot beat the best so far
      const Eigen::Vector3d a = from_rest.V.row(from_rest.F(t, 0)), b = from_rest.V.row(from_rest.F(t, 1)),
                            c = from_rest.V.row(from_rest.F(t, 2));
      const Eigen::Vector3d w = closest_point_barycentric(p, a, b, c);
      const double d = (w[0] * a + w[1] * b + w[2] * c - p).squaredNorm();
      if (d < best) best = d, best_face = t, best_w = w;
    }
    if (!(std::sqrt(best) <= max_distance))
      throw ParameterError(detail::concat("transfer_deformation: vertex ", i, " of the target mesh, at rest (", p[0],
                                          ", ", p[1], ", ", p[2], ") m, is ", std::sqrt(best), " m from the source ",
                                          "mesh's rest surface (allowed: ", max_distance, " m); the two meshes must "
                                          "discretise the same rest surface"));
    out.row(i) = to_rest.row(i);
    for (int k = 0; k < 3; ++k) {
      const int v = from_rest.F(best_face, k);
      out.row(i) += best_w[k] * (from_deformed.row(v) - from_rest.V.row(v));
    }
  }
  return out;
}

}  // namespace bendlab
