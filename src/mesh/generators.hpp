#pragma once
/// \file
/// Meshes generated in code: flat sheets (structured and equilateral), a disk, and closed or open test surfaces
/// with known geometry (cylinder, sphere, torus). All lengths are in metres. Every generator returns a mesh that
/// passes `validate_mesh`, oriented counter-clockwise: flat sheets lie in the z = 0 plane with normals +z, the
/// cylinder, sphere and torus have outward normals. Invalid arguments throw ParameterError naming the parameter
/// and its valid range.

#include <array>
#include <string>
#include <vector>

#include <bendlab/mesh/triangle_mesh.hpp>

namespace bendlab {

/// How `make_rectangle` splits each grid cell into triangles. Hinge models are sensitive to this (the diagonals
/// become hinges), so studies sweep it.
enum class TriangulationPattern {
  Regular,      ///< every cell split by the same diagonal, node (i, j) to node (i+1, j+1)
  Alternating,  ///< diagonals alternate in a checkerboard: (i, j)–(i+1, j+1) when i + j is even, else the other
  CrissCross,   ///< a centre vertex per cell, four triangles per cell
  Jittered,     ///< Regular connectivity with randomly displaced nodes
};

/// "regular", "alternating", "criss-cross" or "jittered".
std::string to_string(TriangulationPattern pattern);

/// The inverse of `to_string`; throws ParameterError listing the valid names for any other string.
TriangulationPattern pattern_from_string(const std::string& name);

/// A width × height rectangle in the z = 0 plane, [0, width] × [0, height], on a grid of nx by ny cells.
///
/// The (nx+1)(ny+1) grid nodes come first: node (i, j), i = 0..nx along x and j = 0..ny along y, is vertex
/// j·(nx+1) + i, at (i·width/nx, j·height/ny, 0) — so `quad_grid_view(nx, ny)` describes the grid.
/// CrissCross appends one centre vertex per cell after the grid nodes: cell (i, j) (i < nx, j < ny) has centre
/// vertex (nx+1)(ny+1) + j·nx + i.
///
/// Jittered moves interior nodes by independent uniform offsets in [−jitter·dx, jitter·dx] × [−jitter·dy,
/// jitter·dy] (dx = width/nx, dy = height/ny); nodes on an edge of the rectangle move only along that edge and
/// the four corners stay fixed, so the outline is unchanged. A draw that would leave an incident triangle with
/// less than a tenth of its unjittered area (or inverted) is redrawn, up to 16 times, after which that node stays
/// put; for jitter <= 0.15 no draw is ever rejected (in the worst case the offsets leave a fraction 1 − 6·jitter
/// of a triangle's area). The offsets come from std::mt19937(seed) mapped to [−1, 1) by hand rather than through
/// std::uniform_real_distribution, so a seed gives the same mesh with every standard library.
///
/// \param width, height  side lengths in metres, finite and > 0
/// \param nx, ny         number of cells along x and y, >= 1
/// \param pattern        how cells are split into triangles
/// \param jitter         Jittered only: the largest offset as a fraction of the cell size, in [0, 0.45)
/// \param seed           Jittered only: the random seed
/// \return V: #V by 3, #V = (nx+1)(ny+1) (+ nx·ny for CrissCross); F: #F by 3, #F = 2·nx·ny (4·nx·ny for
///         CrissCross); normals +z
TriangleMesh make_rectangle(double width, double height, int nx, int ny,
                            TriangulationPattern pattern = TriangulationPattern::Regular, double jitter = 0.25,
                            unsigned seed = 1);

/// The nodes of a structured quad grid, for the models whose stencils are grid lines (warp and weft threads)
/// rather than triangles. node[j·(nx+1) + i] is the vertex index of grid node (i, j), i = 0..nx, j = 0..ny.
struct QuadGrid {
  int nx, ny;             ///< number of cells along i (x, warp direction) and j (y, weft direction)
  std::vector<int> node;  ///< (nx+1)(ny+1) vertex indices, i fastest
  /// The vertex index of node (i, j); throws PreconditionError when (i, j) is outside [0, nx] × [0, ny].
  int at(int i, int j) const;
};

/// The quad grid of a rectangle made by `make_rectangle(w, h, nx, ny, ...)`, any pattern: node(i, j) =
/// j·(nx+1) + i. Throws ParameterError unless nx, ny >= 1.
QuadGrid quad_grid_view(int nx, int ny);

/// Every three consecutive nodes along a grid line, as vertex indices (a, b, c) with b the middle node — the
/// stencil of the thread-bending models (BHW94, EWS96, EB00). Order: rows first (warp: for j = 0..ny, for
/// i = 0..nx−2: (i, j), (i+1, j), (i+2, j)), then columns (weft: for i = 0..nx, for j = 0..ny−2: (i, j), (i, j+1),
/// (i, j+2)). (ny+1)(nx−1) + (nx+1)(ny−1) triples.
std::vector<std::array<int, 3>> grid_thread_triples(const QuadGrid& grid);

/// Node pairs two apart along a grid line, (i, j)–(i+2, j) and (i, j)–(i, j+2): the flexion springs of Choi & Ko
/// (CK02). Same order as `grid_thread_triples` (rows first, then columns); pair k joins the ends of triple k.
std::vector<std::array<int, 2>> grid_skip_one_pairs(const QuadGrid& grid);

/// A sheet of equilateral triangles with edge `edge_length` in the z = 0 plane, normals +z.
///
/// With a = edge_length and h = a·√3/2, it has ny + 1 rows of nx + 1 nodes, where nx = max(1, round(width/a)) and
/// ny = max(1, round(height/h)); node i of row j is vertex j·(nx+1) + i, at (i·a + (j odd ? a/2 : 0), j·h, 0).
/// Every row strip holds 2·nx triangles, all equilateral. The covered region is bounded by y = 0 and y = ny·h and
/// by zigzag sides: the left side alternates between x = 0 (even rows) and x = a/2 (odd rows), the right side
/// between nx·a and nx·a + a/2. So it contains [a/2, nx·a] × [0, ny·h], lies inside [0, nx·a + a/2] × [0, ny·h],
/// and has area exactly nx·a · ny·h ≈ width × height.
///
/// \param width, height  the approximate extent in metres, finite and > 0
/// \param edge_length    triangle edge length in metres, finite and > 0
TriangleMesh make_equilateral_sheet(double width, double height, double edge_length);

/// A disk of radius `radius` centred at the origin in the z = 0 plane, normals +z.
///
/// Vertex 0 is the centre; ring k = 1..num_rings has k·num_segments0 vertices at radius k·radius/num_rings,
/// starting on the +x axis, counter-clockwise (ring k's vertices follow ring k−1's). Neighbouring rings are
/// zipped by angle, which gives near-equilateral triangles for num_segments0 = 6.
/// #V = 1 + num_segments0·num_rings·(num_rings+1)/2, #F = num_segments0·num_rings².
///
/// \param radius         metres, finite and > 0
/// \param num_rings      >= 1
/// \param num_segments0  vertices on the innermost ring, >= 3
TriangleMesh make_disk(double radius, int num_rings, int num_segments0 = 6);

/// A flat annulus in the z = 0 plane: a polar lattice of num_rings + 1 rings of num_segments vertices each.
///
/// Vertex j·num_segments + i is at radius r_j = inner_radius + j·(outer_radius − inner_radius)/num_rings and
/// angle 2π·i/num_segments (j = 0..num_rings, counter-clockwise from +x); every cell (j, i)–(j+1, i+1) is split
/// along that same diagonal, counter-clockwise (normals +z). Unlike `make_disk`, whose rings grow by a sector's
/// worth of vertices each and so mix triangle shapes, every cell is the same up to the smooth polar map: locally
/// a translation-invariant lattice, on which KL-midedge is consistent (docs/models.md). For a specimen whose
/// centre is held anyway (the Cusick drape): only the free part and the clamp's rings are meshed. Two boundary
/// loops of num_segments vertices (inner and outer); #V = (num_rings + 1)·num_segments, #F = 2·num_rings·num_segments.
///
/// \param inner_radius  metres, finite and > 0
/// \param outer_radius  metres, finite and > inner_radius
/// \param num_rings     radial cells, >= 1
/// \param num_segments  vertices per ring, >= 3
TriangleMesh make_annulus(double inner_radius, double outer_radius, int num_rings, int num_segments);

/// The radial grading of a disk mesh towards the circle of radius `focus_radius`: every vertex at distance r from
/// the origin (in the plane, R = the largest r) moves radially to R·g(r/R) with, for s0 = focus_radius/R and
/// exponent p,
///   g(s) = s0 + (1 − s0)·((s − s0)/(1 − s0))^p  for s ≥ s0,   g(s) = s0 − s0·((s0 − s)/s0)^p  for s < s0.
/// g is increasing with g(0) = 0, g(s0) = s0 and g(1) = 1, so the outline, the order of the rings and a ring on
/// the focus circle stay; for p > 1 the rings crowd towards the focus circle (the spacing of the first ring
/// next to it shrinks like h^p for a uniform spacing h) and spread out elsewhere (by up to p at the centre and
/// rim). For a boundary layer along a circle — a clamped edge — at the cost of anisotropic triangles there.
///
/// \param disk          a mesh in the z = 0 plane centred at the origin (`make_disk`, `make_annulus`), not modified
/// \param focus_radius  metres, in (0, R)
/// \param exponent      p, finite and >= 1 (1: no change)
TriangleMesh grade_disk_radially(const TriangleMesh& disk, double focus_radius, double exponent);

/// An open cylinder (no caps) of radius `radius` about the z axis, from z = 0 to z = length, outward normals.
///
/// Vertex j·n_around + i is at angle 2π·i/n_around on ring z = j·length/n_along (i = 0..n_around−1,
/// j = 0..n_along). Two boundary loops (z = 0 and z = length) of n_around vertices each. #F = 2·n_around·n_along.
///
/// \param radius, length  metres, finite and > 0
/// \param n_around        >= 3
/// \param n_along         >= 1
TriangleMesh make_cylinder(double radius, double length, int n_around, int n_along);

/// A sphere of radius `radius` centred at the origin: an icosahedron whose faces are split into four,
/// `subdivisions` times, with every new vertex projected onto the sphere. Outward normals.
/// #F = 20·4^subdivisions, #V = 10·4^subdivisions + 2.
///
/// \param radius        metres, finite and > 0
/// \param subdivisions  0..10
TriangleMesh make_icosphere(double radius, int subdivisions);

/// A torus about the z axis: the circle of radius `minor_radius` in the xz half-plane centred at
/// (major_radius, 0, 0), swept around z. Vertex i·n_minor + j is at major angle u = 2π·i/n_major and minor angle
/// v = 2π·j/n_minor: ((R + r cos v) cos u, (R + r cos v) sin u, r sin v). Outward normals. #F = 2·n_major·n_minor.
///
/// \param major_radius  metres, finite, > minor_radius
/// \param minor_radius  metres, finite, > 0
/// \param n_major       segments around z, >= 3
/// \param n_minor       segments around the tube, >= 3
TriangleMesh make_torus(double major_radius, double minor_radius, int n_major, int n_minor);

}  // namespace bendlab
