// Per-element cost of value, gradient, Hessian and PSD projection for the single-source energies.
#include <random>

#include <benchmark/benchmark.h>

#include <bendlab/energies/bending/discrete_shells.hpp>
#include <bendlab/energies/core/element_energy.hpp>
#include <bendlab/energies/membrane/stvk_triangle.hpp>

namespace {

using namespace bendlab;

template <class E>
struct Fixture {
  typename ElementTraits<E>::DofVector rest, q;
  typename E::Rest rest_data;
  typename E::Params params;
};

Fixture<DiscreteShells> hinge() {
  Fixture<DiscreteShells> f;
  f.rest << 0, 0, 0, 0.01, 0, 0, 0.0045, 0.009, 0, 0.006, -0.011, 0;
  f.params = DiscreteShells::Params::from(Material{});
  f.rest_data = DiscreteShells::make_rest(f.rest, f.params);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-0.002, 0.002);
  f.q = f.rest;
  for (int i = 0; i < 12; ++i) f.q[i] += u(rng);
  return f;
}

Fixture<StVKTriangle> triangle() {
  Fixture<StVKTriangle> f;
  f.rest << 0, 0, 0, 0.01, 0, 0, 0.004, 0.009, 0;
  f.params = StVKTriangle::Params::from(Material{});
  f.rest_data = StVKTriangle::make_rest(f.rest, f.params);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-0.002, 0.002);
  f.q = f.rest;
  for (int i = 0; i < 9; ++i) f.q[i] += u(rng);
  return f;
}

template <class E, class MakeFixture>
void value(benchmark::State& state, MakeFixture make) {
  auto f = make();
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.q);
    benchmark::DoNotOptimize(ElementEvaluator<E>::value(f.q, f.rest_data, f.params));
  }
}

template <class E, class MakeFixture>
void gradient(benchmark::State& state, MakeFixture make) {
  auto f = make();
  typename ElementTraits<E>::DofVector g;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.q);
    benchmark::DoNotOptimize(ElementEvaluator<E>::gradient(f.q, f.rest_data, f.params, g));
    benchmark::DoNotOptimize(g);
  }
}

template <class E, class MakeFixture>
void hessian(benchmark::State& state, MakeFixture make, bool project) {
  auto f = make();
  typename ElementTraits<E>::DofVector g;
  typename ElementTraits<E>::DofMatrix h;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.q);
    benchmark::DoNotOptimize(ElementEvaluator<E>::hessian(f.q, f.rest_data, f.params, g, h, project));
    benchmark::DoNotOptimize(h);
  }
}

void psd_projection_12(benchmark::State& state) {
  auto f = hinge();
  typename ElementTraits<DiscreteShells>::DofVector g;
  Eigen::Matrix<double, 12, 12> h;
  ElementEvaluator<DiscreteShells>::hessian(f.q, f.rest_data, f.params, g, h, false);
  for (auto _ : state) {
    Eigen::Matrix<double, 12, 12> p = h;
    project_to_psd<12>(p);
    benchmark::DoNotOptimize(p);
  }
}

// Named wrappers: BENCHMARK() takes a plain function name.
void discrete_shells_value(benchmark::State& s) { value<DiscreteShells>(s, hinge); }
void discrete_shells_gradient(benchmark::State& s) { gradient<DiscreteShells>(s, hinge); }
void discrete_shells_hessian(benchmark::State& s) { hessian<DiscreteShells>(s, hinge, false); }
void discrete_shells_hessian_psd(benchmark::State& s) { hessian<DiscreteShells>(s, hinge, true); }
void stvk_value(benchmark::State& s) { value<StVKTriangle>(s, triangle); }
void stvk_gradient(benchmark::State& s) { gradient<StVKTriangle>(s, triangle); }
void stvk_hessian(benchmark::State& s) { hessian<StVKTriangle>(s, triangle, false); }
void stvk_hessian_psd(benchmark::State& s) { hessian<StVKTriangle>(s, triangle, true); }

BENCHMARK(discrete_shells_value);
BENCHMARK(discrete_shells_gradient);
BENCHMARK(discrete_shells_hessian);
BENCHMARK(discrete_shells_hessian_psd);
BENCHMARK(stvk_value);
BENCHMARK(stvk_gradient);
BENCHMARK(stvk_hessian);
BENCHMARK(stvk_hessian_psd);
BENCHMARK(psd_projection_12);

}  // namespace
