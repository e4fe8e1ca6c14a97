// What the optimisation level does to AD code: one element Hessian by the core's second-order scalar
// (ElementEvaluator, src/energies/core/element_energy.hpp) for a hinge energy k(θ − θ̄)² written over the nine
// edge-vector variables — no closed-form primitive, so all of it is second-order arithmetic. bench/CMakeLists.txt
// builds this file twice, at -O0 (bench_optimization_O0) and at the build type's level (bench_optimization); the
// ratio of the two times is what docs/design.md ("Build facts") quotes. Prints ns per Hessian.
#include <chrono>
#include <cstdio>

#include <bendlab/common/geometry.hpp>
#include <bendlab/energies/core/element_energy.hpp>

namespace {

struct AngleSquared {
  using Variables = bendlab::EdgeVectorsFromFirst<4>;
  struct Params {
    double k = 1.0;  ///< J
  };
  struct Rest {
    double theta = 0.1;  ///< rad
  };
  static Rest make_rest(const Eigen::Matrix<double, 12, 1>&, const Params&) { return {}; }
  template <class T>
  static T energy(const Eigen::Matrix<T, 9, 1>& y, const Rest& rest, const Params& params) {
    const Eigen::Matrix<T, 3, 1> e = y.template segment<3>(0), a = y.template segment<3>(3),
                                 b = y.template segment<3>(6);
    const T d = bendlab::hinge_angle<T>(e, a, b) - rest.theta;
    return params.k * d * d;
  }
};

}  // namespace

int main() {
  Eigen::Matrix<double, 12, 1> q;
  q << 0, 0, 0, 1, 0, 0, 0.4, 0.8, 0.05, 0.6, -0.9, 0.1;  // a generic folded hinge, m
  Eigen::Matrix<double, 12, 1> g;
  Eigen::Matrix<double, 12, 12> h;
  const int n = 20000;
  double sum = 0.0;  // keeps the loop from being optimised away
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) {
    q[5] = 1e-6 * i;
    sum += bendlab::ElementEvaluator<AngleSquared>::hessian(q, {}, {}, g, h);
  }
  const auto stop = std::chrono::steady_clock::now();
  std::printf("%.0f ns per element Hessian (checksum %.6g)\n",
              std::chrono::duration<double, std::nano>(stop - start).count() / n, sum);
}
