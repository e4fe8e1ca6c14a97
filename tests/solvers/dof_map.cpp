#include <catch2/catch.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/solvers/dof_map.hpp>

using namespace bendlab;

TEST_CASE("DofMap: free/fixed split, restrict/scatter, and the free-by-free block", "[solvers]") {
  const DofMap map(6, {4, 1, 4});
  REQUIRE(map.num_free() == 4);
  REQUIRE(map.fixed_dofs() == std::vector<int>{1, 4});
  REQUIRE(map.free_dofs() == std::vector<int>{0, 2, 3, 5});
  Eigen::VectorXd full(6);
  full << 0, 1, 2, 3, 4, 5;
  const Eigen::VectorXd f = map.restrict(full);
  CHECK(f == (Eigen::VectorXd(4) << 0, 2, 3, 5).finished());
  Eigen::VectorXd out = Eigen::VectorXd::Constant(6, -1.0);
  map.scatter(f, out);
  CHECK(out == (Eigen::VectorXd(6) << 0, -1, 2, 3, -1, 5).finished());

  // A dense symmetric matrix stored sparse: the free block must equal the dense submatrix, also on reuse.
  Eigen::MatrixXd dense = Eigen::MatrixXd::Random(6, 6);
  dense = (dense + dense.transpose()).eval();
  Eigen::SparseMatrix<double> a = dense.sparseView(), af;
  for (int round = 0; round < 2; ++round) {
    map.restrict_matrix(a, af);
    const std::vector<int>& fr = map.free_dofs();
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) CHECK(af.coeff(i, j) == dense(fr[i], fr[j]));
    a = (2.0 * dense).sparseView();
    dense *= 2.0;
  }
  CHECK_THROWS_AS(DofMap(3, {3}), ParameterError);
  CHECK(vertex_dofs({2}) == std::vector<int>{6, 7, 8});
}
