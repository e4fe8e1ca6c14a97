#pragma once
/// \file
/// Internal: the Delaunay triangulation of points in a convex polygon, for the unstructured generators
/// (unstructured.hpp). Small on purpose — the domains are convex and every boundary vertex is given — so it needs
/// neither a super-triangle nor constrained edges: the boundary polygon is fanned from one interior point, made
/// Delaunay by Lawson flips, and the other points are inserted one by one (walk, split, flip).

#include <Eigen/Core>

#include <bendlab/mesh/triangle_mesh.hpp>

namespace bendlab::detail {

/// Points in the plane, one row each, in metres.
using Points2 = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;

/// The Delaunay triangulation of `points`, whose first `num_boundary` rows are the vertices of a convex polygon in
/// counter-clockwise order (consecutive collinear vertices allowed, as on a rectangle's sides) and whose other
/// rows lie strictly inside it; at least one interior point. Returns faces over the row indices, counter-clockwise
/// (normals +z), covering the polygon; boundary edges are the polygon's sides.
///
/// Predicates are exact: the points are rounded to an integer grid of 2^30 steps across their bounding box and
/// orientation and in-circle tests are evaluated in 64/128-bit integers. So the result is the exact Delaunay
/// triangulation of the rounded points (a step is ~1e-9 of the extent: far below any mesh size a user asks for),
/// and a cocircular quadrilateral is never flipped back and forth: an edge is flipped only when the opposite point
/// is strictly inside the circle, so which diagonal it keeps depends only on the input order — deterministic.
/// Interior points are inserted in Hilbert-curve order, so the walk that locates each is short: O(n log n) for the
/// sort and about O(n) for the rest on well-spread points.
///
/// Throws PreconditionError when fewer than 3 boundary points or no interior point is given, when two points round
/// to the same grid point, when an interior point is not strictly inside the polygon, or when a face comes out
/// with a non-positive area in the unrounded coordinates (points closer than the rounding can resolve).
Faces delaunay_in_convex_polygon(const Points2& points, int num_boundary);

}  // namespace bendlab::detail
