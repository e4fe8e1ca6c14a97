// Per-element cost of value, gradient, Hessian and PSD projection of the single-source energies, for the core's
// strategy and the alternatives it was chosen against (bench/strategies.hpp), beside the hand-derived
// references (bench/hand_derived.hpp) that are the yardstick. Results: docs/performance.md (scripts/bench).
#include <random>

#include <benchmark/benchmark.h>

#include <bendlab/energies/bending/discrete_shells.hpp>
#include <bendlab/energies/core/element_energy.hpp>
#include <bendlab/energies/membrane/stvk_triangle.hpp>

#include "hand_derived.hpp"
#include "strategies.hpp"

namespace {

using namespace bendlab;

template <class E>
struct Fixture {
  typename ElementTraits<E>::DofVector rest, q;
  typename E::Rest rest_data;
  typename E::Params params;
};

// A curved-rest, randomly deformed element: generic (no symmetry makes a derivative vanish).
template <class E>
Fixture<E> fixture(const typename ElementTraits<E>::DofVector& rest, unsigned seed) {
  Fixture<E> f;
  f.rest = rest;
  f.params = E::Params::from(Material{});
  f.rest_data = E::make_rest(f.rest, f.params);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.002, 0.002);
  f.q = f.rest;
  for (int i = 0; i < f.q.size(); ++i) f.q[i] += u(rng);
  return f;
}

Fixture<DiscreteShells> hinge() {
  Eigen::Matrix<double, 12, 1> rest;
  rest << 0, 0, 0, 0.01, 0, 0, 0.0045, 0.009, 0, 0.006, -0.011, 0;
  return fixture<DiscreteShells>(rest, 1);
}

Fixture<StVKTriangle> triangle() {
  Eigen::Matrix<double, 9, 1> rest;
  rest << 0, 0, 0, 0.01, 0, 0, 0.004, 0.009, 0;
  return fixture<StVKTriangle>(rest, 2);
}

template <class E>
Fixture<E> make();
template <>
Fixture<DiscreteShells> make<DiscreteShells>() { return hinge(); }
template <>
Fixture<StVKTriangle> make<StVKTriangle>() { return triangle(); }

// One benchmark loop around `evaluate(f, g, h)`, which returns the energy.
template <class E, class Evaluate>
void run(benchmark::State& state, Evaluate evaluate) {
  auto f = make<E>();
  typename ElementTraits<E>::DofVector g;
  typename ElementTraits<E>::DofMatrix h;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.q);
    benchmark::DoNotOptimize(evaluate(f, g, h));
    benchmark::DoNotOptimize(g);
    benchmark::DoNotOptimize(h);
  }
}

template <class E>
void value(benchmark::State& s) {
  run<E>(s, [](auto& f, auto&, auto&) { return ElementEvaluator<E>::value(f.q, f.rest_data, f.params); });
}
template <class E>
void gradient(benchmark::State& s) {
  run<E>(s, [](auto& f, auto& g, auto&) { return ElementEvaluator<E>::gradient(f.q, f.rest_data, f.params, g); });
}
template <class E, bool kProject>
void hessian_core(benchmark::State& s) {
  run<E>(s, [](auto& f, auto& g, auto& h) {
    return ElementEvaluator<E>::hessian(f.q, f.rest_data, f.params, g, h, kProject);
  });
}
template <class E>
void hessian_nested_jet_full(benchmark::State& s) {
  run<E>(s, [](auto& f, auto& g, auto& h) { return bench::nested_jet_full<E>(f.q, f.rest_data, f.params, g, h); });
}
template <class E>
void hessian_nested_jet_reduced(benchmark::State& s) {
  run<E>(s, [](auto& f, auto& g, auto& h) { return bench::nested_jet_reduced<E>(f.q, f.rest_data, f.params, g, h); });
}
template <class E>
void hessian_second_order_base(benchmark::State& s) {
  run<E>(s, [](auto& f, auto& g, auto& h) { return bench::second_order_base<E>(f.q, f.rest_data, f.params, g, h); });
}
template <class E>
void hessian_vector_product(benchmark::State& s) {
  run<E>(s, [](auto& f, auto& g, auto&) {
    const typename ElementTraits<E>::DofVector d = ElementTraits<E>::DofVector::Ones();
    return bench::hessian_vector<E>(f.q, d, f.rest_data, f.params, g);
  });
}

void discrete_shells_hessian_hand(benchmark::State& s) {
  run<DiscreteShells>(s, [](auto& f, auto& g, auto& h) {
    return bench::discrete_shells_hand(f.q, f.rest_data, f.params, g, h);
  });
}
void stvk_hessian_hand(benchmark::State& s) {
  run<StVKTriangle>(s, [](auto& f, auto& g, auto& h) { return bench::stvk_hand(f.q, f.rest_data, f.params, g, h); });
}

// The PSD projection alone: of the Hessian in the linear reduced variables (edge vectors, F: what the core
// projected before the primitives) and of the full 3N×3N one.
template <class Model, bool kReduced, bool kCholeskyFirst = true>
void psd_projection(benchmark::State& state) {
  using E = bench::LinearForm<Model>;
  using Tr = ElementTraits<E>;
  auto f = make<Model>();
  typename Tr::DofVector g;
  typename Tr::DofMatrix h;
  ElementEvaluator<E>::hessian(f.q, f.rest_data, f.params, g, h, false);
  constexpr int kK = kReduced ? Tr::kNumVariables : Tr::kNumDofs;
  Eigen::Matrix<double, kK, kK> m;
  if constexpr (kReduced) {
    // ∇²ψ recovered from H = Jᵀ∇²ψ J by the pseudo-inverse of J (J has full row rank).
    const typename Tr::Jacobian j = E::Variables::jacobian(f.rest_data);
    Eigen::Matrix<double, kK, Tr::kNumDofs> pinv = (j * j.transpose()).inverse() * j;
    m = pinv * h * pinv.transpose();
  } else {
    m = h;
  }
  for (auto _ : state) {
    Eigen::Matrix<double, kK, kK> p = m;
    benchmark::DoNotOptimize(p);
    if constexpr (kCholeskyFirst) {
      project_to_psd<kK>(p);
    } else {
      bench::project_to_psd_eigen_only<kK>(p);
    }
    benchmark::DoNotOptimize(p);
  }
}

}  // namespace

#define BENDLAB_ELEMENT_BENCHMARKS(E, name)                                  \
  BENCHMARK(value<E>)->Name(name "/value");                                  \
  BENCHMARK(gradient<E>)->Name(name "/gradient");                            \
  BENCHMARK(hessian_core<E, false>)->Name(name "/hessian/core");             \
  BENCHMARK(hessian_core<E, true>)->Name(name "/hessian_psd/core");          \
  BENCHMARK(hessian_nested_jet_full<E>)->Name(name "/hessian/nested_jet_full"); \
  BENCHMARK(hessian_nested_jet_reduced<E>)->Name(name "/hessian/nested_jet_reduced"); \
  BENCHMARK(hessian_second_order_base<E>)->Name(name "/hessian/second_order_base"); \
  BENCHMARK(hessian_vector_product<E>)->Name(name "/hessian_vector/nested_jet_1"); \
  BENCHMARK(psd_projection<E, true>)->Name(name "/psd/reduced");             \
  BENCHMARK(psd_projection<E, true, false>)->Name(name "/psd/reduced_eigen_only"); \
  BENCHMARK(psd_projection<E, false>)->Name(name "/psd/full")

BENDLAB_ELEMENT_BENCHMARKS(DiscreteShells, "GH+03");
BENDLAB_ELEMENT_BENCHMARKS(StVKTriangle, "stvk");
BENCHMARK(discrete_shells_hessian_hand)->Name("GH+03/hessian/hand");
BENCHMARK(stvk_hessian_hand)->Name("stvk/hessian/hand");
