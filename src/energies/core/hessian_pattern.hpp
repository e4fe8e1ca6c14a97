#pragma once
/// \file
/// The sparsity pattern of a global Hessian, built once per topology from the element stencils of all terms.

#include <vector>

#include <Eigen/SparseCore>

#include <bendlab/energies/core/element_list.hpp>

namespace bendlab {

/// A 3·#V by 3·#V column-major sparse matrix made of full 3×3 blocks, one for every pair of vertices that share
/// an element (both triangles stored), with sorted row indices.
///
/// Assembly writes values in place: the entry (3a + r, 3b + c) lives at
/// `values[block_offset(a, b) + c * column_stride(b) + r]`, because the three columns of block column b have the
/// same rows and the three rows of vertex a are consecutive.
class HessianPattern {
 public:
  HessianPattern() = default;
  /// Builds the pattern of the given element lists over `num_vertices` vertices.
  HessianPattern(int num_vertices, const std::vector<ElementList>& lists);

  /// The structure, with all values zero. Copy it once per Hessian you want to keep.
  const Eigen::SparseMatrix<double>& matrix() const { return matrix_; }
  /// Offset in the value array of entry (3a, 3b). Precondition: a and b share an element.
  int block_offset(int a, int b) const;
  /// Distance in the value array between consecutive columns of block column b.
  int column_stride(int b) const { return 3 * (neighbor_start_[b + 1] - neighbor_start_[b]); }
  int num_vertices() const { return static_cast<int>(neighbor_start_.size()) - 1; }

 private:
  std::vector<int> neighbor_start_;  // CSR over vertices: sorted neighbour sets (including the vertex itself)
  std::vector<int> neighbors_;
  Eigen::SparseMatrix<double> matrix_;
};

}  // namespace bendlab
