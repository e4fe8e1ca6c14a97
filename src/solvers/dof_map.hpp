#pragma once
/// \file
/// Constraints by elimination: a DofMap splits the full DOF vector x (3·#V, metres) into free DOFs, which the
/// solvers move, and fixed DOFs, which keep the values they have in x (pinned vertices, clamped rows, prescribed
/// positions — write the prescribed value into x before a solve; move it between solves for prescribed motion).
/// Solvers work on the free DOFs only: g_f = P g, H_ff = P H Pᵀ.
///
/// What a support means for the hinge models (GH+03): pinning a row of vertices (all three coordinates) leaves the
/// hinge at the boundary free to rotate — a simple support; a clamp holds the first two rows of vertices, which
/// fixes the boundary triangles and so the slope.

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace bendlab {

class DofMap {
 public:
  /// All `num_dofs` DOFs free.
  explicit DofMap(int num_dofs = 0);
  /// `fixed_dofs` (any order, duplicates allowed) fixed; throws ParameterError for an index outside [0, num_dofs).
  DofMap(int num_dofs, std::vector<int> fixed_dofs);

  int num_dofs() const { return static_cast<int>(free_index_.size()); }
  int num_free() const { return static_cast<int>(free_.size()); }
  int num_fixed() const { return num_dofs() - num_free(); }
  const std::vector<int>& free_dofs() const { return free_; }
  const std::vector<int>& fixed_dofs() const { return fixed_; }
  bool is_fixed(int dof) const { return free_index_[dof] < 0; }
  /// Position of `dof` among the free DOFs, −1 when fixed.
  int free_index(int dof) const { return free_index_[dof]; }

  /// The free entries of a full vector.
  Eigen::VectorXd restrict(const Eigen::VectorXd& full) const;
  /// Writes the free entries `free` into the full vector `full` (fixed entries untouched).
  void scatter(const Eigen::VectorXd& free, Eigen::VectorXd& full) const;
  /// A full vector that is `free` on the free DOFs and zero on the fixed ones.
  Eigen::VectorXd extend(const Eigen::VectorXd& free) const;

  /// H_ff: the free-by-free block of a full symmetric sparse matrix. The structure is built the first time
  /// (and again when the full pattern changes); afterwards only values are copied — keep `free` between calls.
  /// Not thread-safe (caches the index map).
  void restrict_matrix(const Eigen::SparseMatrix<double>& full, Eigen::SparseMatrix<double>& free) const;

 private:
  std::vector<int> free_, fixed_, free_index_;
  // Cache of restrict_matrix: the full pattern it was built for, and for each free entry its source slot.
  mutable std::vector<int> cached_outer_, cached_inner_, source_slot_;
};

/// The DOFs (3v, 3v+1, 3v+2) of each vertex v in `vertices`.
std::vector<int> vertex_dofs(const std::vector<int>& vertices);

}  // namespace bendlab
