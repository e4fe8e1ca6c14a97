#pragma once
/// \file
/// Curved test surfaces of the shell obstacle course (Belytschko et al., CMAME 51, 1985; MacNeal & Harder, FEAD 1,
/// 1985), generated in code like those of generators.hpp (implemented in generators.cpp, the unstructured variants
/// in unstructured_shells.cpp; a separate header so that the energies, which include generators.hpp, do not
/// depend on it). Lengths in metres, angles in radians;
/// invalid arguments throw ParameterError naming the parameter and its valid range.

#include <vector>

#include <Eigen/Core>

#include <bendlab/mesh/generators.hpp>

namespace bendlab {

/// A cylindrical panel (the Scordelis–Lo roof): the arc of half-angle `half_angle` of a cylinder of radius `radius`
/// about the y axis, crown at (0, 0, radius), y from −length/2 to length/2. It is `make_rectangle(2·half_angle·R,
/// length, n_arc, n_along, pattern, jitter, seed)` rolled up, so vertex numbering, patterns and jitter are those of
/// make_rectangle with x ↦ arc length from the edge at angle −half_angle: node (i, j) at angle
/// (2i/n_arc − 1)·half_angle, y = (j/n_along − ½)·length. Outward normals (+z at the crown). Straight edges at
/// angle ±half_angle (i = 0, n_arc), curved ends at y = ±length/2 (j = 0, n_along).
///
/// \param radius, length  metres, finite and > 0
/// \param half_angle      rad, in (0, π)
/// \param n_arc, n_along  cells around and along, >= 1
TriangleMesh make_cylindrical_panel(double radius, double length, double half_angle, int n_arc, int n_along,
                                    TriangulationPattern pattern = TriangulationPattern::Regular,
                                    double jitter = 0.25, unsigned seed = 1);

/// A hemisphere with a polar hole (the pinched-hemisphere test): the band of the sphere of radius `radius` about the
/// origin between the equator (z = 0) and the polar angle `hole_angle` from +z. Vertex j·n_around + i is at
/// azimuth 2π·i/n_around on ring j = 0..n_polar, ring 0 the equator and ring n_polar the rim of the hole, rings
/// equally spaced in polar angle. Two boundary loops; outward normals; #F = 2·n_around·n_polar.
///
/// \param radius      metres, finite and > 0
/// \param hole_angle  rad, in (0, π/2)
/// \param n_around    >= 3
/// \param n_polar     >= 1
TriangleMesh make_spherical_band(double radius, double hole_angle, int n_around, int n_polar);

/// The irregular variant of make_cylinder: the same vertex numbering, faces and boundary rings, with the nodes
/// moved on the cylinder in (angle, z) as make_rectangle's Jittered pattern moves them in (x, y) (offsets up to
/// `jitter` of the cell size; boundary-ring nodes only around). The grid is closed around by giving the seam's two
/// columns the same draw, so the seam nodes move along z only. Every vertex lies on the cylinder; jitter = 0 gives
/// make_cylinder's mesh.
///
/// \param jitter  in [0, 0.15]: up to 0.15 every draw is accepted by make_rectangle's area test, so welding the
///                seam (which replaces one column's draw by another's) cannot create a sliver or an inverted face
/// \param seed    of the pseudo-random offsets (deterministic)
TriangleMesh make_jittered_cylinder(double radius, double length, int n_around, int n_along, double jitter = 0.15,
                                    unsigned seed = 1);

/// The irregular variant of make_spherical_band, as make_jittered_cylinder is of make_cylinder: nodes moved on the
/// sphere in (azimuth, polar angle), the equator and the hole's rim keep their polar angle. Every vertex lies on
/// the sphere; jitter = 0 gives make_spherical_band's mesh. Arguments as there; jitter in [0, 0.15].
TriangleMesh make_jittered_spherical_band(double radius, double hole_angle, int n_around, int n_polar,
                                          double jitter = 0.15, unsigned seed = 1);

/// An unstructured cylindrical panel: make_cylindrical_panel's surface (same placement, numbering aside, and
/// orientation) meshed by make_unstructured_rectangle(2·half_angle·R, length, edge_length, seed) of the unrolled
/// panel, rolled up — an isometry, so the triangles keep the rectangle's quality. The straight edges at angle
/// ±half_angle and the curved ends at y = ±length/2 are the rectangle's sides, split into equal segments of about
/// edge_length: a side of length L has a vertex at its midpoint when round(L/edge_length) is even.
///
/// \param edge_length  metres, at most min(2·half_angle·R, length)/2
TriangleMesh make_unstructured_cylindrical_panel(double radius, double length, double half_angle, double edge_length,
                                                 unsigned seed = 1);

/// An unstructured closed cylinder: make_cylinder's surface (axis z from 0 to length, outward normals) meshed by
/// make_unstructured_rectangle of the unrolled surface [0, 2πR] × [0, length], rolled up with its side x = 0 at
/// `seam_angle` and the side x = 2πR welded onto it. The seam is a line of vertices evenly spaced in z (the
/// rectangle splits its sides evenly; across it the triangles of the two sides meet), the rims z = 0 and z = length
/// are the two boundary loops. Each of `fixed_points`, given as (angle in rad, z in m), is a vertex at exactly that
/// place (make_unstructured_rectangle's fixed points; on the surface up to the round-off of cos and sin): each
/// at least edge_length/2 from the seam and the rims, and edge_length from the others.
///
/// \param edge_length  metres, at most min(2πR, length)/2
TriangleMesh make_unstructured_cylinder(double radius, double length, double edge_length, double seam_angle,
                                        const std::vector<Eigen::Vector2d>& fixed_points = {}, unsigned seed = 1);

/// An unstructured spherical band: make_spherical_band's surface (equator to the rim of the hole at polar angle
/// hole_angle, outward normals) meshed by make_unstructured_rectangle of its Mercator strip — azimuth φ ∈ [0, 2π)
/// from `seam_azimuth` × y ∈ [0, Y], y = asinh(tan(latitude)), Y at the rim — with edge 2π/n_around, mapped onto
/// the sphere. Mercator's map is conformal, so the triangles keep their shape and shrink by cos(latitude) towards
/// the hole, as the regular band's cells do around. The equator and the rim each have n_around vertices, at
/// azimuths seam_azimuth + 2πk/n_around, exactly on their latitudes; the seam is welded as the cylinder's.
///
/// \param n_around  >= 3 and >= 4π/Y (the strip two edges high; Y = 1.84 for an 18° hole)
TriangleMesh make_unstructured_spherical_band(double radius, double hole_angle, int n_around, double seam_azimuth,
                                              unsigned seed = 1);

}  // namespace bendlab
