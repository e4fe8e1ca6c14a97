#pragma once
/// \file
/// Unstructured (irregular) triangle meshes of a rectangle and a disk: what a user's own mesh — a garment panel, a
/// Delaunay disk — looks like, so that models can be verified on meshes no lattice resembles. All lengths are in
/// metres; the meshes lie in the z = 0 plane, counter-clockwise (normals +z), and pass `validate_mesh`.
///
/// How: boundary vertices evenly spaced on the outline; interior points by Poisson-disk sampling (Bridson's
/// dart throwing from the boundary inwards, radius 0.73·h(x) for the target edge length h(x)) from the seed; the
/// Delaunay triangulation of all of them (detail/delaunay.hpp: exact predicates, so it is deterministic); then
/// four rounds of smoothing — each interior vertex moves, one after the other, to the sizing-weighted average of
/// the centroids of its triangles, unless that would flatten one of them — each followed by a new Delaunay
/// triangulation. A seed gives the same mesh with every standard library (the random numbers are
/// std::mt19937_64's raw output, which the standard fixes; no std distributions), up to the last bits of the
/// maths library's cos and sin.
///
/// Quality (tests/mesh/unstructured.cpp asserts it; docs/scenes.md, "Unstructured meshes", has the table and the
/// commands). Uniform meshes, seeds 1–8, rectangle 1 × 0.6 m at 0.05 m and disk R = 0.15 m at 0.01 m (≈ 310 and
/// 880 vertices): smallest angle 27.4–34.0°; aspect ratio (longest edge over 2√3 × inradius, 1 for equilateral)
/// median 1.11–1.14, 99th percentile ≤ 1.56, largest ≤ 1.87; mean edge 1.00–1.02 × the target. At 102 000 and
/// 115 000 vertices the smallest angle is 26.9° and 25.9° (99th percentile 1.44). Graded disk (width = 3·h0,
/// ratio 1/4): smallest angle 26.3–29.9°. Irregular like a user's Delaunay mesh: interior valences 4–9, half of
/// them 6. Cost: about 1.8 s per 100 000 vertices (Release, this project's 2-core machine).

#include <optional>
#include <vector>

#include <Eigen/Core>

#include <bendlab/mesh/triangle_mesh.hpp>

namespace bendlab {

/// A radial refinement of a disk mesh towards the circle of radius `focus_radius` (a clamped support edge): the
/// target edge length at distance r from the centre is
///   h(r) = h0 · max(ratio, min(1, |r − focus_radius| / width)),
/// h0 the disk's edge_length: ratio·h0 within ratio·width of the circle, growing linearly (slope h0/width) to h0 at
/// distance `width` from it, h0 beyond. width >= 2·h0 (a slope |dh/dr| <= 1/2) is required: at slope 1 the
/// smallest angle fell to 14–16°, at 1/2 it stays above 20° (measured, docs/scenes.md).
struct RadialSizing {
  double focus_radius = 0.0;  ///< ρ, metres, in [0, radius]
  double width = 0.0;         ///< metres, finite and >= 2 × the disk's edge_length
  double ratio = 1.0;         ///< the finest edge over h0, in [0.05, 1]
};

/// h(r) of `RadialSizing` (h0 without sizing), metres.
double radial_edge_length(double r, double edge_length, const std::optional<RadialSizing>& sizing);

/// An unstructured mesh of [0, width] × [0, height] in the z = 0 plane with edges of about `edge_length`.
///
/// Vertices 0..B−1 are the boundary, counter-clockwise from the corner (0, 0): each side is split into
/// max(1, round(side/edge_length)) equal segments (the four corners included, every boundary vertex exactly on its
/// side); vertices B..B+K−1 are the K `fixed_points`, exactly where given (a load or measuring point that must be a
/// vertex: the sampling grows from them as from the outline, and the smoothing leaves them in place); the other
/// interior vertices follow. Without fixed points the mesh is the same as before they existed (same random
/// draws). About 1.15·width·height/edge_length² vertices (an equilateral lattice's density);
/// `unstructured_rectangle_vertex_bound` bounds the count before generating.
///
/// \param width, height  metres, in [1e-280, 1e280]
/// \param edge_length    metres, in [1e-280, min(width, height)/2]
/// \param seed           the random seed: the same seed gives the same mesh, another seed another mesh
/// \param fixed_points   metres; each at least edge_length/2 inside the outline and at least edge_length from
///                       the others (closer, the triangles around them could not be well shaped)
TriangleMesh make_unstructured_rectangle(double width, double height, double edge_length, unsigned seed = 1,
                                         const std::vector<Eigen::Vector2d>& fixed_points = {});

/// An unstructured mesh of the disk of radius `radius` centred at the origin, z = 0, with edges of about h(r)
/// (`RadialSizing`; edge_length everywhere without one).
///
/// Vertices 0..B−1 are on the circle, at angles 2πk/B counter-clockwise from +x, B = max(8, round(2π·radius /
/// h(radius))): the mesh covers the inscribed B-gon exactly. The interior vertices follow.
///
/// \param radius       metres, in [1e-280, 1e280]
/// \param edge_length  h0, metres, in [1e-280, radius/2]
/// \param seed         the random seed, as for the rectangle
/// \param sizing       optional radial refinement (`RadialSizing`); its fields are range-checked
TriangleMesh make_unstructured_disk(double radius, double edge_length, unsigned seed = 1,
                                    const std::optional<RadialSizing>& sizing = std::nullopt);

/// An upper bound of the vertex count of `make_unstructured_rectangle(width, height, edge_length, ·)`, from the
/// area and the edge length alone (for size limits before generating; no argument checks).
double unstructured_rectangle_vertex_bound(double width, double height, double edge_length);

/// An upper bound of the vertex count of `make_unstructured_disk(radius, edge_length, ·, sizing)`: the integral of
/// the vertex density over the disk, times a measured margin (no argument checks).
double unstructured_disk_vertex_bound(double radius, double edge_length,
                                      const std::optional<RadialSizing>& sizing = std::nullopt);

}  // namespace bendlab
