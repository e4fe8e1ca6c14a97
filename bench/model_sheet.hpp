#pragma once
// The sheet every catalogue model is benchmarked on (bench/model_elements.cpp): a 24 cm × 24 cm jittered
// rectangle of 24 × 24 cells (1 cm, two triangles each), with its quad grid for the grid (thread) models, in two
// rest states — gently rolled onto a cylinder (the default) and flat (for the models that refuse a curved rest,
// BWH+06 and KP-linear) — and one deformed state: rolled more tightly in another direction, plus a small random
// perturbation of every coordinate, so that every element bends and stretches and no derivative vanishes by
// symmetry.
#include <random>

#include <Eigen/Core>

#include <bendlab/energies/calibration.hpp>
#include <bendlab/energies/core/material.hpp>
#include <bendlab/mesh/generators.hpp>
#include <bendlab/mesh/topology.hpp>
#include <bendlab/mesh/triangle_mesh.hpp>

namespace bendlab::bench {

struct ModelSheet {
  static constexpr int kCells = 24;         ///< cells per side
  static constexpr double kSize = 0.24;     ///< side length, m
  TriangleMesh flat;                        ///< the jittered rectangle in the z = 0 plane
  TriangleMesh curved;                      ///< the same connectivity, rolled onto a cylinder of radius 0.6 m
  MeshTopology topology;                    ///< of both (same faces)
  QuadGrid grid;                            ///< quad_grid_view(kCells, kCells)
  Material material;                        ///< the default Material
  Eigen::VectorXd x;                        ///< the deformed state, 3·#V, m
};

/// The sheet, built once.
inline const ModelSheet& model_sheet() {
  static const ModelSheet sheet = [] {
    ModelSheet s;
    // Jitter 0.15: the largest for which make_rectangle never redraws a node (generators.hpp), so the mesh is
    // irregular (no two elements alike) with no sliver triangles.
    s.flat = make_rectangle(ModelSheet::kSize, ModelSheet::kSize, ModelSheet::kCells, ModelSheet::kCells,
                            TriangulationPattern::Jittered, 0.15, 7);
    s.curved = s.flat;
    // Radius 0.6 m over a 0.24 m sheet: the rest sheet turns through 0.4 rad, a gentle curvature.
    s.curved.V = roll_onto_cylinder(s.flat.V, 0.6, 0.0);
    s.topology = build_topology(s.flat.F, s.flat.num_vertices());
    s.grid = quad_grid_view(ModelSheet::kCells, ModelSheet::kCells);
    // Deformed: radius 0.25 m about a direction 1.1 rad from the rest's, then ±0.5 mm (5 % of a cell) on every
    // coordinate — small enough that no triangle inverts (the barrier membrane stays finite).
    s.x = as_dof_vector(roll_onto_cylinder(s.flat.V, 0.25, 1.1));
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-0.05 * ModelSheet::kSize / ModelSheet::kCells,
                                             0.05 * ModelSheet::kSize / ModelSheet::kCells);
    for (int i = 0; i < s.x.size(); ++i) s.x[i] += u(rng);
    return s;
  }();
  return sheet;
}

}  // namespace bendlab::bench
