#include <bendlab/energies/bending/thread_rest.hpp>

#include <algorithm>

#include <bendlab/common/error.hpp>

namespace bendlab {

ThreadRestGeometry thread_rest_geometry(const Eigen::Matrix<double, 9, 1>& x) {
  ThreadRestGeometry g;
  g.a = x.segment<3>(3) - x.segment<3>(0);
  g.b = x.segment<3>(6) - x.segment<3>(3);
  g.length0 = g.a.norm();
  g.length1 = g.b.norm();
  if (!(std::min(g.length0, g.length1) > 1e-10 * std::max(g.length0, g.length1)))
    throw Error(detail::concat("rest thread segment of length ", std::min(g.length0, g.length1),
                               " m is degenerate (coincident grid nodes)"));
  g.mean_length = 0.5 * (g.length0 + g.length1);
  return g;
}

const QuadGrid& require_grid(const ModelContext& context, const std::string& id) {
  if (context.grid == nullptr)
    throw ParameterError(detail::concat("model ", id, " needs a structured quad grid (a rectangle from "
                                        "make_rectangle); this mesh has none"));
  return *context.grid;
}

std::vector<double> thread_strip_widths(const QuadGrid& grid, const Positions& rest,
                                        const std::vector<std::array<int, 3>>& triples) {
  // Grid coordinates of every vertex that is a grid node.
  std::vector<std::array<int, 2>> where(static_cast<std::size_t>(rest.rows()), {-1, -1});
  for (int j = 0; j <= grid.ny; ++j)
    for (int i = 0; i <= grid.nx; ++i) {
      const int v = grid.at(i, j);
      if (v < 0 || v >= rest.rows())
        throw ParameterError(detail::concat("quad grid node (", i, ", ", j, ") is vertex ", v, " but the mesh has ",
                                            rest.rows(), " vertices: the grid does not belong to this mesh"));
      where[v] = {i, j};
    }
  std::vector<double> widths;
  widths.reserve(triples.size());
  for (const auto& t : triples) {
    const auto [i, j] = where[t[1]];
    const bool along_i = where[t[0]][1] == j;  // a row thread: its neighbours across are (i, j ± 1)
    double sum = 0.0;
    for (int step : {-1, 1}) {
      const int ni = along_i ? i : i + step, nj = along_i ? j + step : j;
      if (ni >= 0 && ni <= grid.nx && nj >= 0 && nj <= grid.ny)
        sum += (rest.row(grid.at(ni, nj)) - rest.row(t[1])).norm();
    }
    widths.push_back(0.5 * sum);
  }
  return widths;
}

}  // namespace bendlab
