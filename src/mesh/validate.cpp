#include <bendlab/mesh/validate.hpp>

#include <algorithm>
#include <array>
#include <cmath>

#include <bendlab/common/error.hpp>
#include <bendlab/mesh/detail/build_topology.hpp>

namespace bendlab {

std::string to_string(MeshProblemKind kind) {
  switch (kind) {
    case MeshProblemKind::EmptyMesh: return "empty mesh";
    case MeshProblemKind::NonFiniteCoordinate: return "non-finite coordinate";
    case MeshProblemKind::IndexOutOfRange: return "vertex index out of range";
    case MeshProblemKind::RepeatedVertex: return "repeated vertex in a face";
    case MeshProblemKind::ZeroAreaFace: return "zero-area face";
    case MeshProblemKind::DuplicateFace: return "duplicate face";
    case MeshProblemKind::NonManifoldEdge: return "non-manifold edge";
    case MeshProblemKind::InconsistentOrientation: return "inconsistent orientation";
    case MeshProblemKind::NonManifoldVertex: return "non-manifold vertex";
  }
  return "unknown mesh problem";
}

std::optional<MeshProblem> find_mesh_problem(const TriangleMesh& mesh) {
  const Positions& V = mesh.V;
  const Faces& F = mesh.F;
  const int nv = mesh.num_vertices(), nf = mesh.num_faces();

  if (nv == 0 || nf == 0)
    return MeshProblem{MeshProblemKind::EmptyMesh,
                       detail::concat("the mesh is empty (", nv, " vertices, ", nf,
                                      " faces); a mesh needs at least 3 vertices and 1 face"),
                       {}};

  static constexpr char kAxis[3] = {'x', 'y', 'z'};
  for (int v = 0; v < nv; ++v)
    for (int d = 0; d < 3; ++d)
      if (!std::isfinite(V(v, d)))
        return MeshProblem{MeshProblemKind::NonFiniteCoordinate,
                           detail::concat("vertex ", v, " has ", kAxis[d], " = ", V(v, d),
                                          "; every coordinate must be a finite number (metres)"),
                           {},
                           v};

  // Index range and repeated indices are checked by the topology pass too, but they must come before the
  // geometric checks below, which read V through the indices.
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k)
      if (F(f, k) < 0 || F(f, k) >= nv)
        return MeshProblem{MeshProblemKind::IndexOutOfRange,
                           detail::concat("face ", f, ", corner ", k, " has vertex index ", F(f, k),
                                          "; valid vertex indices are 0 to ", nv - 1, " (the mesh has ", nv,
                                          " vertices)"),
                           {f}};
    for (int k = 0; k < 3; ++k)
      if (F(f, k) == F(f, (k + 1) % 3))
        return MeshProblem{MeshProblemKind::RepeatedVertex,
                           detail::concat("face ", f, " = (", F(f, 0), ", ", F(f, 1), ", ", F(f, 2),
                                          ") uses vertex ", F(f, k),
                                          " twice; a triangle needs three distinct vertex indices"),
                           {f},
                           F(f, k)};
  }

  for (int f = 0; f < nf; ++f) {
    const Eigen::RowVector3d x0 = V.row(F(f, 0)), x1 = V.row(F(f, 1)), x2 = V.row(F(f, 2));
    // The test is scale-free, so evaluate it on edges divided by their largest component: squaring raw edges
    // would overflow for coordinates beyond ~1e154 and underflow below ~1e-154, misjudging valid faces.
    Eigen::RowVector3d e1 = x1 - x0, e2 = x2 - x0;
    const double scale = std::max(e1.cwiseAbs().maxCoeff(), e2.cwiseAbs().maxCoeff());
    if (scale > 0.0) {
      e1 /= scale;
      e2 /= scale;
    }
    const double longest2 = std::max({e1.squaredNorm(), (e2 - e1).squaredNorm(), e2.squaredNorm()});
    const double twice_area = e1.cross(e2).norm();
    if (scale == 0.0 || twice_area <= kZeroAreaTolerance * longest2)
      return MeshProblem{
          MeshProblemKind::ZeroAreaFace,
          detail::concat("face ", f, " = (", F(f, 0), ", ", F(f, 1), ", ", F(f, 2),
                         ") has zero area: |(x1 - x0) x (x2 - x0)| / (longest edge)^2 = ",
                         scale == 0.0 ? 0.0 : twice_area / longest2, "; a valid face has a ratio > ",
                         kZeroAreaTolerance, " (its vertices must not be collinear or coincident)"),
          {f}};
  }

  {
    // Sorting the faces by their sorted vertex triple brings duplicates next to each other.
    std::vector<std::array<int, 4>> sorted(static_cast<std::size_t>(nf));
    for (int f = 0; f < nf; ++f) {
      std::array<int, 3> t = {F(f, 0), F(f, 1), F(f, 2)};
      std::sort(t.begin(), t.end());
      sorted[f] = {t[0], t[1], t[2], f};
    }
    std::sort(sorted.begin(), sorted.end());
    for (int i = 0; i + 1 < nf; ++i) {
      const auto& a = sorted[i];
      const auto& b = sorted[i + 1];
      if (a[0] == b[0] && a[1] == b[1] && a[2] == b[2])
        return MeshProblem{MeshProblemKind::DuplicateFace,
                           detail::concat("faces ", a[3], " and ", b[3], " use the same vertices {", a[0], ", ",
                                          a[1], ", ", a[2], "}; every face of a mesh must be distinct"),
                           {a[3], b[3]}};
    }
  }

  MeshTopology topology;
  return detail::build_topology_or_problem(F, nv, topology);
}

void validate_mesh(const TriangleMesh& mesh) {
  if (auto problem = find_mesh_problem(mesh)) throw MeshError(problem->message);
}

}  // namespace bendlab
