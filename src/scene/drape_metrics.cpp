#include <bendlab/scene/drape_metrics.hpp>

#include <algorithm>
#include <cmath>

#include <bendlab/common/error.hpp>

namespace bendlab {

namespace {
constexpr double kPi = 3.14159265358979323846;

// The x-interval where the horizontal line at height y crosses triangle (a, b, c); false when it misses.
bool scanline_interval(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, double y,
                       double& x0, double& x1) {
  x0 = std::numeric_limits<double>::infinity();
  x1 = -x0;
  const Eigen::Vector2d* p[3] = {&a, &b, &c};
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector2d& u = *p[k];
    const Eigen::Vector2d& v = *p[(k + 1) % 3];
    if ((u.y() - y) * (v.y() - y) > 0.0 || u.y() == v.y()) continue;  // the edge does not cross, or lies along
    const double t = (y - u.y()) / (v.y() - u.y());
    const double x = u.x() + t * (v.x() - u.x());
    x0 = std::min(x0, x), x1 = std::max(x1, x);
  }
  return x0 <= x1;
}
}  // namespace

int outer_boundary_loop(const Positions& rest, const std::vector<std::vector<int>>& loops,
                        const Eigen::Vector2d& center) {
  if (loops.empty())
    throw ParameterError("outer_boundary_loop: the mesh has no boundary loop (a closed surface has no rim)");
  int outer = 0;
  double outer_distance = -1.0;
  for (int l = 0; l < static_cast<int>(loops.size()); ++l) {
    double sum = 0.0;
    for (int v : loops[l]) sum += (rest.row(v).head<2>().transpose() - center).norm();
    const double mean = loops[l].empty() ? 0.0 : sum / loops[l].size();
    if (mean > outer_distance) outer = l, outer_distance = mean;
  }
  return outer;
}

double projected_area(const TriangleMesh& mesh, int num_lines) {
  BENDLAB_REQUIRE(num_lines >= 1, "projected_area: num_lines ", num_lines, " must be >= 1");
  if (mesh.num_faces() == 0) return 0.0;
  const double y_min = mesh.V.col(1).minCoeff(), y_max = mesh.V.col(1).maxCoeff();
  if (!(y_max > y_min)) return 0.0;  // every triangle projects to a segment
  const double dy = (y_max - y_min) / num_lines;
  std::vector<std::vector<std::pair<double, double>>> intervals(num_lines);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Eigen::Vector2d a = mesh.V.row(mesh.F(f, 0)).head<2>().transpose();
    const Eigen::Vector2d b = mesh.V.row(mesh.F(f, 1)).head<2>().transpose();
    const Eigen::Vector2d c = mesh.V.row(mesh.F(f, 2)).head<2>().transpose();
    const double lo = std::min({a.y(), b.y(), c.y()}), hi = std::max({a.y(), b.y(), c.y()});
    const int k0 = std::max(0, static_cast<int>(std::floor((lo - y_min) / dy - 0.5)));
    const int k1 = std::min(num_lines - 1, static_cast<int>(std::ceil((hi - y_min) / dy - 0.5)));
    for (int k = k0; k <= k1; ++k) {
      double x0, x1;
      if (scanline_interval(a, b, c, y_min + (k + 0.5) * dy, x0, x1)) intervals[k].emplace_back(x0, x1);
    }
  }
  double area = 0.0;
  for (auto& line : intervals) {
    std::sort(line.begin(), line.end());
    double covered = 0.0, start = 0.0, end = -std::numeric_limits<double>::infinity();
    for (const auto& [x0, x1] : line) {
      if (x0 > end) {
        if (std::isfinite(end)) covered += end - start;
        start = x0, end = x1;
      } else {
        end = std::max(end, x1);
      }
    }
    if (std::isfinite(end)) covered += end - start;
    area += covered * dy;
  }
  return area;
}

Eigen::VectorXd rim_radius_profile(const Positions& positions, const std::vector<int>& rim_vertices,
                                   const Eigen::Vector2d& center, int num_bins) {
  BENDLAB_REQUIRE(num_bins >= 3, "rim_radius_profile: num_bins ", num_bins, " must be >= 3");
  Eigen::VectorXd profile = Eigen::VectorXd::Constant(num_bins, -1.0);
  for (int v : rim_vertices) {
    BENDLAB_REQUIRE(v >= 0 && v < positions.rows(), "rim_radius_profile: vertex ", v, " outside [0, ",
                    positions.rows(), ")");
    const Eigen::Vector2d d = positions.row(v).head<2>().transpose() - center;
    const double phi = std::atan2(d.y(), d.x()) + kPi;  // in [0, 2π]
    const int bin = std::min(num_bins - 1, static_cast<int>(phi / (2.0 * kPi) * num_bins));
    profile[bin] = std::max(profile[bin], d.norm());
  }
  std::vector<int> filled;
  for (int k = 0; k < num_bins; ++k)
    if (profile[k] >= 0.0) filled.push_back(k);
  if (filled.size() < 3)
    throw ParameterError(detail::concat("rim_radius_profile: only ", filled.size(), " of ", num_bins,
                                        " angle bins hold a rim vertex; give a rim with more vertices or fewer bins"));
  for (std::size_t i = 0; i < filled.size(); ++i) {
    const int a = filled[i], b = filled[(i + 1) % filled.size()];
    const int gap = (b - a + num_bins) % num_bins;
    for (int s = 1; s < gap; ++s)
      profile[(a + s) % num_bins] = profile[a] + (profile[b] - profile[a]) * s / static_cast<double>(gap);
  }
  return profile;
}

int count_nodes(const Eigen::VectorXd& profile, const NodeCountOptions& o) {
  const int n = static_cast<int>(profile.size());
  BENDLAB_REQUIRE(n >= 3, "count_nodes: the profile needs >= 3 samples, has ", n);
  const int half = std::max(0, static_cast<int>(std::lround(o.smoothing_degrees / 360.0 * n / 2.0)));
  Eigen::VectorXd r(n);
  for (int k = 0; k < n; ++k) {
    double sum = 0.0;
    for (int s = -half; s <= half; ++s) sum += profile[((k + s) % n + n) % n];
    r[k] = sum / (2 * half + 1);
  }
  const double threshold = std::max(o.min_prominence, o.min_prominence_fraction * (r.maxCoeff() - r.minCoeff()));
  // Walk the circle once from the global minimum: alternate between looking for a maximum that rises by the
  // threshold above the last minimum and a minimum that falls by the threshold below the last maximum (a
  // hysteresis peak counter: each counted node is separated from the next by a dip of at least the threshold).
  int start = 0;
  r.minCoeff(&start);
  int nodes = 0;
  bool rising = true;
  double low = r[start], high = r[start];
  for (int i = 1; i <= n; ++i) {
    const double v = r[(start + i) % n];
    if (rising) {
      high = std::max(high, v);
      if (high - v >= threshold && high - low >= threshold) ++nodes, rising = false, low = v;
    } else {
      low = std::min(low, v);
      if (v - low >= threshold) rising = true, high = v;
    }
  }
  return nodes;
}

double drape_coefficient(double shadow_area, double disk_area, double specimen_area) {
  if (!(disk_area >= 0.0 && specimen_area > disk_area))
    throw ParameterError(detail::concat("drape_coefficient: needs A_specimen > A_disk >= 0, got A_disk = ", disk_area,
                                        " m^2, A_specimen = ", specimen_area, " m^2"));
  return (shadow_area - disk_area) / (specimen_area - disk_area);
}

}  // namespace bendlab
