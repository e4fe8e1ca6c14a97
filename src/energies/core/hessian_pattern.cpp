#include <bendlab/energies/core/hessian_pattern.hpp>

#include <algorithm>
#include <limits>

#include <bendlab/common/error.hpp>

namespace bendlab {

HessianPattern::HessianPattern(int num_vertices, const std::vector<ElementList>& lists) {
  // Vertex adjacency: every ordered pair inside a stencil, counted then filled (CSR), then sorted and deduplicated.
  std::vector<std::vector<int>> adjacency(num_vertices);
  for (int v = 0; v < num_vertices; ++v) adjacency[v].push_back(v);
  for (const ElementList& list : lists)
    for (int e = 0; e < list.num_elements; ++e) {
      const int* v = list.element(e);
      for (int a = 0; a < list.stencil_size; ++a)
        for (int b = 0; b < list.stencil_size; ++b)
          if (a != b) adjacency[v[a]].push_back(v[b]);
    }
  neighbor_start_.assign(num_vertices + 1, 0);
  for (int v = 0; v < num_vertices; ++v) {
    auto& n = adjacency[v];
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
    neighbor_start_[v + 1] = neighbor_start_[v] + static_cast<int>(n.size());
  }
  neighbors_.reserve(neighbor_start_.back());
  for (auto& n : adjacency) neighbors_.insert(neighbors_.end(), n.begin(), n.end());

  const long nnz = 9L * neighbor_start_.back();
  if (nnz > std::numeric_limits<int>::max())
    throw Error(detail::concat("Hessian pattern has ", nnz, " non-zeros, more than the 32-bit index limit"));

  const int n = 3 * num_vertices;
  matrix_.resize(n, n);
  matrix_.resizeNonZeros(static_cast<int>(nnz));
  int* outer = matrix_.outerIndexPtr();
  int* inner = matrix_.innerIndexPtr();
  int k = 0;
  for (int b = 0; b < num_vertices; ++b)
    for (int c = 0; c < 3; ++c) {
      outer[3 * b + c] = k;
      for (int i = neighbor_start_[b]; i < neighbor_start_[b + 1]; ++i)
        for (int r = 0; r < 3; ++r) inner[k++] = 3 * neighbors_[i] + r;
    }
  outer[n] = k;
  std::fill(matrix_.valuePtr(), matrix_.valuePtr() + nnz, 0.0);
}

int HessianPattern::block_offset(int a, int b) const {
  const int* first = neighbors_.data() + neighbor_start_[b];
  const int* last = neighbors_.data() + neighbor_start_[b + 1];
  const int* it = std::lower_bound(first, last, a);
  BENDLAB_REQUIRE(it != last && *it == a, "vertices ", a, " and ", b, " share no element of the pattern");
  return matrix_.outerIndexPtr()[3 * b] + 3 * static_cast<int>(it - first);
}

}  // namespace bendlab
