// The unstructured variants of the shell obstacle course's surfaces (declared in shell_generators.hpp): Delaunay
// meshes of each surface's parameter rectangle (make_unstructured_rectangle), mapped onto the surface; for the
// closed surfaces the rectangle's two sides across the periodic direction are welded into a seam.

#include <bendlab/mesh/shell_generators.hpp>

#include <cmath>
#include <map>
#include <numbers>
#include <vector>

#include <bendlab/common/error.hpp>
#include <bendlab/mesh/unstructured.hpp>

namespace bendlab {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * kPi;

void require_positive(const char* function, const char* name, double value) {
  if (!(value > 0.0 && std::isfinite(value)))
    throw ParameterError(detail::concat(function, ": ", name, " = ", value, " is invalid; valid: finite and > 0"));
}

// The rectangle [0, width] × [0, height] closed around x: every vertex of the side x = width replaced by the vertex
// of the side x = 0 at the same y, and dropped. make_unstructured_rectangle splits both sides into the same
// number of equal segments with the same expression for y, so each has an exact partner; the triangles on either
// side meet along the seam's edges, which become interior edges.
TriangleMesh weld_periodic_sides(const TriangleMesh& rectangle, double width) {
  std::map<double, int> left;  // y -> vertex on x = 0
  for (int v = 0; v < rectangle.num_vertices(); ++v)
    if (rectangle.V(v, 0) == 0.0) left.emplace(rectangle.V(v, 1), v);
  std::vector<int> index(rectangle.num_vertices(), -1);
  int kept = 0;
  for (int v = 0; v < rectangle.num_vertices(); ++v)
    if (rectangle.V(v, 0) != width) index[v] = kept++;
  for (int v = 0; v < rectangle.num_vertices(); ++v) {
    if (rectangle.V(v, 0) != width) continue;
    const auto partner = left.find(rectangle.V(v, 1));
    if (partner == left.end())
      throw PreconditionError("weld_periodic_sides: a vertex of the side x = width has no partner on x = 0 (a bug)");
    index[v] = index[partner->second];
  }
  TriangleMesh strip;
  strip.V.resize(kept, 3);
  for (int v = 0; v < rectangle.num_vertices(); ++v)
    if (rectangle.V(v, 0) != width) strip.V.row(index[v]) = rectangle.V.row(v);
  strip.F.resize(rectangle.num_faces(), 3);
  for (int f = 0; f < rectangle.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) strip.F(f, k) = index[rectangle.F(f, k)];
  return strip;
}

// The angle a − origin in [0, 2π).
double angle_from(double a, double origin) {
  const double d = std::fmod(a - origin, kTwoPi);
  return d < 0.0 ? d + kTwoPi : d;
}

// Mercator's coordinate of a latitude and its inverse (the Gudermannian): the map (azimuth, y) -> sphere is
// conformal, scaled by cos(latitude).
double mercator(double latitude) { return std::asinh(std::tan(latitude)); }
double latitude_of(double y) { return std::atan(std::sinh(y)); }

}  // namespace

TriangleMesh make_unstructured_cylindrical_panel(double radius, double length, double half_angle, double edge_length,
                                                 unsigned seed) {
  constexpr const char* fn = "make_unstructured_cylindrical_panel";
  require_positive(fn, "radius", radius);
  require_positive(fn, "length", length);
  if (!(half_angle > 0.0 && half_angle < kPi))
    throw ParameterError(detail::concat(fn, ": half_angle = ", half_angle, " is invalid; valid: in (0, pi) rad"));
  // The rectangle (arc length from the edge at −half_angle, axial position) rolled up as make_cylindrical_panel
  // rolls its grid: an isometry, so the triangles keep their shape.
  TriangleMesh mesh = make_unstructured_rectangle(2.0 * half_angle * radius, length, edge_length, seed);
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const double angle = mesh.V(v, 0) / radius - half_angle;
    const double y = mesh.V(v, 1) - 0.5 * length;
    mesh.V.row(v) << radius * std::sin(angle), y, radius * std::cos(angle);
  }
  return mesh;
}

TriangleMesh make_unstructured_cylinder(double radius, double length, double edge_length, double seam_angle,
                                        const std::vector<Eigen::Vector2d>& fixed_points, unsigned seed) {
  constexpr const char* fn = "make_unstructured_cylinder";
  require_positive(fn, "radius", radius);
  require_positive(fn, "length", length);
  if (!std::isfinite(seam_angle))
    throw ParameterError(detail::concat(fn, ": seam_angle = ", seam_angle, " is invalid; valid: finite (rad)"));
  const double circumference = kTwoPi * radius;
  // Unrolled: x = R·(angle − seam_angle) in [0, 2πR], y = z. (around, along) is right-handed with the outward
  // radius, as make_cylinder's, so the rectangle's +z normals become outward normals.
  std::vector<Eigen::Vector2d> unrolled;
  for (const Eigen::Vector2d& p : fixed_points) unrolled.emplace_back(radius * angle_from(p.x(), seam_angle), p.y());
  TriangleMesh rectangle;
  try {
    rectangle = make_unstructured_rectangle(circumference, length, edge_length, seed, unrolled);
  } catch (const ParameterError& e) {
    throw ParameterError(detail::concat(fn, ", on the unrolled surface x = R·(angle − seam_angle), y = z: ", e.what()));
  }
  TriangleMesh mesh = weld_periodic_sides(rectangle, circumference);
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const double angle = seam_angle + mesh.V(v, 0) / radius, z = mesh.V(v, 1);
    mesh.V.row(v) << radius * std::cos(angle), radius * std::sin(angle), z;
  }
  return mesh;
}

TriangleMesh make_unstructured_spherical_band(double radius, double hole_angle, int n_around, double seam_azimuth,
                                              unsigned seed) {
  constexpr const char* fn = "make_unstructured_spherical_band";
  require_positive(fn, "radius", radius);
  if (!(hole_angle > 0.0 && hole_angle < 0.5 * kPi))
    throw ParameterError(detail::concat(fn, ": hole_angle = ", hole_angle, " is invalid; valid: in (0, pi/2) rad"));
  if (!std::isfinite(seam_azimuth))
    throw ParameterError(detail::concat(fn, ": seam_azimuth = ", seam_azimuth, " is invalid; valid: finite (rad)"));
  // The Mercator strip: azimuth in [0, 2π) from the seam, y from 0 (equator) to Y (the rim, latitude
  // π/2 − hole_angle), edge 2π/n_around, so the equator and the rim have n_around segments each.
  const double height = mercator(0.5 * kPi - hole_angle), edge = kTwoPi / n_around;
  if (!(n_around >= 3 && edge <= 0.5 * height))
    throw ParameterError(detail::concat(fn, ": n_around = ", n_around, " is invalid; valid: >= 3 and >= 4π/Y = ",
                                        4.0 * kPi / height, " (Y = ", height,
                                        ", the Mercator height of the band: the strip must be two edges high)"));
  TriangleMesh mesh = weld_periodic_sides(make_unstructured_rectangle(kTwoPi, height, edge, seed), kTwoPi);
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    // (around, towards the pole) is right-handed with the outward normal, as make_spherical_band's.
    const double azimuth = seam_azimuth + mesh.V(v, 0);
    // The equator and the rim exactly at their latitudes (the round trip through Mercator's y is not exact).
    const double y = mesh.V(v, 1);
    const double latitude = y == 0.0 ? 0.0 : y == height ? 0.5 * kPi - hole_angle : latitude_of(y);
    mesh.V.row(v) << radius * std::cos(latitude) * std::cos(azimuth), radius * std::cos(latitude) * std::sin(azimuth),
        radius * std::sin(latitude);
  }
  return mesh;
}

}  // namespace bendlab
