#pragma once
/// \file
/// What a drape is measured by: the area of its vertical shadow, the Cusick drape coefficient and the number of
/// nodes (folds) around its rim.

#include <vector>

#include <Eigen/Core>

#include <bendlab/mesh/triangle_mesh.hpp>

namespace bendlab {

/// Area (m²) of the union of the triangles of `mesh` projected onto the xy-plane: the shadow a light far above
/// casts. Overlapping layers (folds) count once. Computed on `num_lines` horizontal scan lines across the shadow's
/// y-extent (midpoint rule in y, exact interval unions in x). Between the y-values of the vertices the width of
/// the shadow is continuous and piecewise linear, so the rule's error is O(Δy²) at each kink; at a smooth extreme
/// (a circle's top) it is O(Δy^1.5) — ≈ 3e-5 relative for a disk at the default; an edge lying exactly along
/// a scan direction (horizontal in the projection) makes the width jump and costs O(Δy) there.
/// \param num_lines  >= 1; default 2000
double projected_area(const TriangleMesh& mesh, int num_lines = 2000);

/// The shadow's outline as a function of angle: r(φ_k) for φ_k = 2πk/num_bins around `center` (xy, m), the
/// largest projected distance of the given rim vertices (a boundary loop) whose angle falls in bin k; empty bins
/// are filled by linear interpolation between their filled neighbours (periodic). Throws ParameterError when
/// fewer than 3 bins are filled.
Eigen::VectorXd rim_radius_profile(const Positions& positions, const std::vector<int>& rim_vertices,
                                   const Eigen::Vector2d& center, int num_bins = 360);

/// The specimen's rim among a mesh's boundary loops: the loop whose rest vertices lie farthest from `center` on
/// average (xy, m). A disk has one loop; an annulus (a specimen meshed without its clamped centre) has two of
/// equal length, so neither the first nor the longest loop would do. Returns its index in `loops`; throws
/// ParameterError when `loops` is empty.
int outer_boundary_loop(const Positions& rest, const std::vector<std::vector<int>>& loops,
                        const Eigen::Vector2d& center);

/// Options of count_nodes.
struct NodeCountOptions {
  /// Width of the periodic moving average applied to the profile before counting, in degrees. Default 10°:
  /// wider than the jitter of a rim sampled by ~1 cm edges at 15 cm radius (≈ 4°), narrower than half the
  /// period of a 12-node drape (15°).
  double smoothing_degrees = 10.0;
  /// A maximum counts as a node only when it rises above the lower of the two minima beside it by at least
  /// this fraction of the profile's range (max − min). Default 0.1.
  double min_prominence_fraction = 0.1;
  /// … and by at least this much, in m. Default 1e-3 (a flat, undraped rim has no nodes).
  double min_prominence = 1e-3;
};

/// The number of nodes of a drape — the local maxima of the (smoothed) rim profile r(φ) that stand out by the
/// prominence rules above. Cusick drape tests count nodes the same way, from the shadow's outline.
int count_nodes(const Eigen::VectorXd& profile, const NodeCountOptions& options = {});

/// Cusick drape coefficient DC = (A_shadow − A_disk)/(A_specimen − A_disk) (BS 5058 / ISO 9073-9): 1 for a sheet
/// that stays flat, 0 for one that hangs straight down from the support disk. Areas in m²; throws
/// ParameterError unless A_specimen > A_disk >= 0. A specimen meshed without its held centre (an annulus) passes
/// the areas without the hole — every area loses the same hole, so DC is unchanged — and A_disk is then the
/// held part of the annulus, 0 when no whole face lies inside the support.
double drape_coefficient(double shadow_area, double disk_area, double specimen_area);

}  // namespace bendlab
