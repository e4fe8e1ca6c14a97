#pragma once
/// \file
/// The sparsity pattern of a global Hessian, built once per topology from the element stencils of all terms.

#include <vector>

#include <Eigen/SparseCore>

#include <bendlab/energies/core/dof_layout.hpp>
#include <bendlab/energies/core/element_list.hpp>

namespace bendlab {

/// A num_dofs × num_dofs column-major sparse matrix made of full node blocks — 3×3 between two vertices, 3×1 and
/// 1×3 between a vertex and a scalar, 1×1 between two scalars (dof_layout.hpp) — one for every pair of nodes that
/// share an element (both triangles stored), with sorted row indices.
///
/// Assembly writes values in place: the entry (row r of node a, column c of node b) lives at
/// `values[block_offset(a, b) + c * column_stride(b) + r]`, because the columns of node b have the same rows (its
/// neighbour nodes' DOFs, in DOF order) and the rows of node a are consecutive within them.
class HessianPattern {
 public:
  HessianPattern() = default;
  /// Builds the pattern of the given element lists (node indices) over the nodes of `layout`.
  HessianPattern(const DofLayout& layout, const std::vector<ElementList>& lists);
  /// The same over `num_vertices` vertices and no scalars.
  HessianPattern(int num_vertices, const std::vector<ElementList>& lists)
      : HessianPattern(DofLayout{num_vertices, 0}, lists) {}

  /// The structure, with all values zero. Copy it once per Hessian you want to keep.
  const Eigen::SparseMatrix<double>& matrix() const { return matrix_; }
  /// Offset in the value array of the entry (first row of node a, first column of node b). Precondition: a and b
  /// share an element.
  int block_offset(int a, int b) const;
  /// Distance in the value array between consecutive columns of node b (its number of rows).
  int column_stride(int b) const { return column_rows_[b]; }
  const DofLayout& layout() const { return layout_; }
  int num_vertices() const { return layout_.num_vertices; }

 private:
  DofLayout layout_;
  std::vector<int> neighbor_start_;  // per node, into neighbors_: its sorted neighbour nodes (itself included)
  std::vector<int> neighbors_;
  std::vector<int> neighbor_row_;    // per neighbour entry: its first row's position within the column
  std::vector<int> column_rows_;     // per node: rows in each of its columns
  Eigen::SparseMatrix<double> matrix_;
};

}  // namespace bendlab
