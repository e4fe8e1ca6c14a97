#include <bendlab/energies/core/coloring.hpp>

#include <cstdint>

namespace bendlab {

std::vector<std::vector<int>> color_elements(const ElementList& elements, int num_nodes) {
  // used[v] is a bit mask of the colours (< 64) already touching vertex v; colours ≥ 64 are found by a slower
  // scan of `colors_of_vertex`, which real meshes (≤ ~30 colours for hinges) never reach.
  std::vector<std::uint64_t> used(num_nodes, 0);
  std::vector<std::vector<int>> colors_of_vertex;
  std::vector<std::vector<int>> colors;
  for (int e = 0; e < elements.num_elements; ++e) {
    const int* v = elements.element(e);
    std::uint64_t mask = 0;
    for (int k = 0; k < elements.stencil_size; ++k) mask |= used[v[k]];
    int color = 0;
    if (~mask != 0) {
      color = __builtin_ctzll(~mask);
    } else {
      if (colors_of_vertex.empty()) colors_of_vertex.resize(num_nodes);
      color = 64;
      for (bool clash = true; clash; ) {
        clash = false;
        for (int k = 0; k < elements.stencil_size && !clash; ++k)
          for (int c : colors_of_vertex[v[k]])
            if (c == color) { clash = true; ++color; break; }
      }
    }
    if (color >= static_cast<int>(colors.size())) colors.resize(color + 1);
    colors[color].push_back(e);
    for (int k = 0; k < elements.stencil_size; ++k) {
      if (color < 64) used[v[k]] |= std::uint64_t{1} << color;
      else colors_of_vertex[v[k]].push_back(color);
    }
  }
  return colors;
}

}  // namespace bendlab
