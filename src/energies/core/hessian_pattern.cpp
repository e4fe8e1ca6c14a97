#include <bendlab/energies/core/hessian_pattern.hpp>

#include <algorithm>
#include <limits>

#include <bendlab/common/error.hpp>

namespace bendlab {

HessianPattern::HessianPattern(const DofLayout& layout, const std::vector<ElementList>& lists) : layout_(layout) {
  const int num_nodes = layout.num_nodes();
  // Node adjacency: every ordered pair inside a stencil, then sorted and deduplicated per node. Nodes are numbered
  // in DOF order (vertices, then scalars), so sorted neighbour nodes give sorted rows.
  std::vector<std::vector<int>> adjacency(num_nodes);
  for (int v = 0; v < num_nodes; ++v) adjacency[v].push_back(v);
  for (const ElementList& list : lists)
    for (int e = 0; e < list.num_elements; ++e) {
      const int* v = list.element(e);
      for (int a = 0; a < list.stencil_size; ++a)
        for (int b = 0; b < list.stencil_size; ++b)
          if (a != b) adjacency[v[a]].push_back(v[b]);
    }
  neighbor_start_.assign(num_nodes + 1, 0);
  column_rows_.assign(num_nodes, 0);
  long nnz = 0;
  for (int v = 0; v < num_nodes; ++v) {
    auto& n = adjacency[v];
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
    neighbor_start_[v + 1] = neighbor_start_[v] + static_cast<int>(n.size());
    for (int a : n) column_rows_[v] += layout.node_size(a);
    nnz += static_cast<long>(column_rows_[v]) * layout.node_size(v);
  }
  if (nnz > std::numeric_limits<int>::max())
    throw Error(detail::concat("Hessian pattern has ", nnz, " non-zeros, more than the 32-bit index limit"));
  neighbors_.reserve(neighbor_start_.back());
  neighbor_row_.reserve(neighbor_start_.back());
  for (auto& n : adjacency) {
    int row = 0;
    for (int a : n) {
      neighbors_.push_back(a);
      neighbor_row_.push_back(row);
      row += layout.node_size(a);
    }
  }

  const int n = layout.num_dofs();
  matrix_.resize(n, n);
  matrix_.resizeNonZeros(static_cast<int>(nnz));
  int* outer = matrix_.outerIndexPtr();
  int* inner = matrix_.innerIndexPtr();
  int k = 0;
  for (int b = 0; b < num_nodes; ++b)
    for (int c = 0; c < layout.node_size(b); ++c) {
      outer[layout.node_dof(b) + c] = k;
      for (int i = neighbor_start_[b]; i < neighbor_start_[b + 1]; ++i)
        for (int r = 0; r < layout.node_size(neighbors_[i]); ++r) inner[k++] = layout.node_dof(neighbors_[i]) + r;
    }
  outer[n] = k;
  std::fill(matrix_.valuePtr(), matrix_.valuePtr() + nnz, 0.0);
}

int HessianPattern::block_offset(int a, int b) const {
  const int* first = neighbors_.data() + neighbor_start_[b];
  const int* last = neighbors_.data() + neighbor_start_[b + 1];
  const int* it = std::lower_bound(first, last, a);
  BENDLAB_REQUIRE(it != last && *it == a, "nodes ", a, " and ", b, " share no element of the pattern");
  return matrix_.outerIndexPtr()[layout_.node_dof(b)] + neighbor_row_[it - neighbors_.data()];
}

}  // namespace bendlab
