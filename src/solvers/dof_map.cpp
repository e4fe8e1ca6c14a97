#include <bendlab/solvers/dof_map.hpp>

#include <algorithm>

#include <bendlab/common/error.hpp>

namespace bendlab {

DofMap::DofMap(int num_dofs) : DofMap(num_dofs, {}) {}

DofMap::DofMap(int num_dofs, std::vector<int> fixed_dofs) {
  if (num_dofs < 0) throw ParameterError(detail::concat("DofMap: num_dofs = ", num_dofs, " must be >= 0"));
  free_index_.assign(num_dofs, 0);
  for (int d : fixed_dofs) {
    if (d < 0 || d >= num_dofs)
      throw ParameterError(detail::concat("DofMap: fixed DOF ", d, " outside [0, ", num_dofs, ")"));
    free_index_[d] = -1;
  }
  for (int d = 0; d < num_dofs; ++d) {
    if (free_index_[d] < 0) {
      fixed_.push_back(d);
    } else {
      free_index_[d] = static_cast<int>(free_.size());
      free_.push_back(d);
    }
  }
}

Eigen::VectorXd DofMap::restrict(const Eigen::VectorXd& full) const {
  BENDLAB_REQUIRE(full.size() == num_dofs(), "vector has ", full.size(), " entries, the map ", num_dofs());
  Eigen::VectorXd r(num_free());
  for (int i = 0; i < num_free(); ++i) r[i] = full[free_[i]];
  return r;
}

void DofMap::scatter(const Eigen::VectorXd& free, Eigen::VectorXd& full) const {
  BENDLAB_REQUIRE(free.size() == num_free() && full.size() == num_dofs(), "sizes ", free.size(), ", ",
                  full.size(), " do not match the map (", num_free(), " free of ", num_dofs(), ")");
  for (int i = 0; i < num_free(); ++i) full[free_[i]] = free[i];
}

Eigen::VectorXd DofMap::extend(const Eigen::VectorXd& free) const {
  Eigen::VectorXd full = Eigen::VectorXd::Zero(num_dofs());
  scatter(free, full);
  return full;
}

void DofMap::restrict_matrix(const Eigen::SparseMatrix<double>& full, Eigen::SparseMatrix<double>& free) const {
  BENDLAB_REQUIRE(full.rows() == num_dofs() && full.cols() == num_dofs() && full.isCompressed(),
                  "matrix is ", full.rows(), "x", full.cols(), ", the map needs a compressed ", num_dofs(), "x",
                  num_dofs());
  const int nnz = static_cast<int>(full.nonZeros());
  const bool same = static_cast<int>(cached_inner_.size()) == nnz &&
                    std::equal(cached_outer_.begin(), cached_outer_.end(), full.outerIndexPtr()) &&
                    std::equal(cached_inner_.begin(), cached_inner_.end(), full.innerIndexPtr());
  if (!same || free.rows() != num_free() || free.nonZeros() != static_cast<int>(source_slot_.size())) {
    cached_outer_.assign(full.outerIndexPtr(), full.outerIndexPtr() + full.cols() + 1);
    cached_inner_.assign(full.innerIndexPtr(), full.innerIndexPtr() + nnz);
    source_slot_.clear();
    std::vector<int> outer(num_free() + 1, 0), inner;
    for (int jf = 0; jf < num_free(); ++jf) {
      const int j = free_[jf];
      for (int k = full.outerIndexPtr()[j]; k < full.outerIndexPtr()[j + 1]; ++k) {
        const int i = full.innerIndexPtr()[k];
        if (free_index_[i] < 0) continue;
        inner.push_back(free_index_[i]);  // rows stay sorted: free_index_ is increasing in the DOF
        source_slot_.push_back(k);
      }
      outer[jf + 1] = static_cast<int>(inner.size());
    }
    free = Eigen::SparseMatrix<double>(num_free(), num_free());
    free.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
    std::copy(outer.begin(), outer.end(), free.outerIndexPtr());
    std::copy(inner.begin(), inner.end(), free.innerIndexPtr());
  }
  const double* src = full.valuePtr();
  double* dst = free.valuePtr();
  for (std::size_t k = 0; k < source_slot_.size(); ++k) dst[k] = src[source_slot_[k]];
}

std::vector<int> vertex_dofs(const std::vector<int>& vertices) {
  std::vector<int> dofs;
  dofs.reserve(3 * vertices.size());
  for (int v : vertices)
    for (int c = 0; c < 3; ++c) dofs.push_back(3 * v + c);
  return dofs;
}

}  // namespace bendlab
