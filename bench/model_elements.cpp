// Per-element cost of every model in the catalogue (energies/registry.hpp), one thread: value, gradient, Hessian
// and Hessian with PSD projection of its term (force models: force and force Jacobian), each evaluated over the
// whole term on the benchmark sheet of bench/model_sheet.hpp and reported per element of that term as
// items_per_second (time per element = 1 / items_per_second). The models are read from the registry, so a new
// model is benchmarked without touching this file; a model that cannot be built on the sheet stops the program
// with an error naming it. Results: docs/performance.md, "Per-element cost of every model" (scripts/bench).
//
// Benchmarks are named model/<id>/<quantity>, quantity one of value, gradient, hessian, hessian_psd (energy
// models) or force, force_jacobian (force models). Label: "<curved|flat> rest: <the registry's stencil>".
// Counters: elements (of the term), stencil_vertices (its widest stencil).
#include <omp.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/registry.hpp>

#include "model_sheet.hpp"

namespace {

using namespace bendlab;

// One model's term on the sheet, with what its benchmarks evaluate into.
struct ModelCase {
  const ModelInfo* model = nullptr;
  bool curved_rest = true;
  std::unique_ptr<Objective> objective;  // holds the one term (energy or force)
  ElementList elements;
  Eigen::SparseMatrix<double> h;  // energy models: the term's bound Hessian pattern
  Eigen::VectorXd x;              // the deformed sheet in the objective's layout (directors, if any, at 0.05 rad)
};

// Builds the model's objective on the curved rest, or on the flat one when the model rejects the curved rest
// (a bendlab::Error from its factory); rethrows, naming the model, when the flat rest fails too.
std::unique_ptr<ModelCase> build_case(const ModelInfo& model) {
  const bench::ModelSheet& s = bench::model_sheet();
  auto c = std::make_unique<ModelCase>();
  c->model = &model;
  std::string curved_error;
  for (const TriangleMesh* rest : {&s.curved, &s.flat}) {
    try {
      c->objective = std::make_unique<Objective>(
          make_objective(ModelContext{*rest, s.topology, s.material, &s.grid}, {model.id}));
      c->curved_rest = rest == &s.curved;
      break;
    } catch (const Error& e) {
      if (rest == &s.flat)
        throw Error(detail::concat("bench_models: model ", model.id, " cannot be built on the benchmark sheet "
                                   "(bench/model_sheet.hpp), curved rest: ", curved_error, "; flat rest: ",
                                   e.what()));
      curved_error = e.what();
    }
  }
  // One evaluation of everything the benchmarks time, so that a model that fails at the deformed state (a
  // NumericalError) is reported here, by id, rather than from inside a benchmark loop.
  c->x = c->objective->layout().with_zero_scalars(s.x);
  c->objective->layout().scalars(c->x).setConstant(0.05);  // a generic director state
  const Eigen::VectorXd& x = c->x;
  Eigen::VectorXd g;
  try {
    if (model.is_force_model()) {
      Eigen::SparseMatrix<double> jacobian;
      c->objective->force_jacobian(x, g, jacobian);
    } else {
      Eigen::SparseMatrix<double> h;
      c->objective->hessian(x, g, h, HessianOptions{.project_psd = true});
    }
  } catch (const Error& e) {
    throw Error(detail::concat("bench_models: model ", model.id, " fails at the deformed state of the benchmark "
                               "sheet (bench/model_sheet.hpp): ", e.what()));
  }
  if (model.is_force_model()) {
    c->elements = c->objective->force_terms().at(0)->elements();
  } else {
    c->elements = c->objective->terms().at(0)->elements();
    c->h = c->objective->pattern().matrix();  // pattern() binds the term to it
  }
  return c;
}

// The loop around `evaluate()` (one evaluation of the whole term), with the per-element rate and the counters.
template <class Evaluate>
void run(benchmark::State& state, const ModelCase& c, Evaluate evaluate) {
  for (auto _ : state) evaluate();
  state.SetItemsProcessed(state.iterations() * c.elements.num_elements);
  state.counters["elements"] = c.elements.num_elements;
  state.counters["stencil_vertices"] = c.elements.stencil_size;
  state.SetLabel(std::string(c.curved_rest ? "curved" : "flat") + " rest: " + c.model->stencil);
}

// Registers the benchmarks of one model. Gradients, forces and Hessians accumulate across iterations (the term's
// add_* contract); zeroing them would add an O(#DOF) pass per iteration that is not the elements' cost.
void register_case(const ModelCase& c) {
  const Eigen::VectorXd& x = c.x;
  const std::string prefix = "model/" + c.model->id + "/";
  const auto add = [&](const std::string& quantity, auto evaluate) {
    benchmark::RegisterBenchmark((prefix + quantity).c_str(),
                                 [&c, evaluate](benchmark::State& state) { run(state, c, evaluate); });
  };
  if (c.model->is_force_model()) {
    const ForceTermBase* term = c.objective->force_terms().front().get();
    auto f = std::make_shared<Eigen::VectorXd>(Eigen::VectorXd::Zero(x.size()));
    auto triplets = std::make_shared<std::vector<Eigen::Triplet<double>>>();
    add("force", [term, &x, f] {
      term->add_forces(x, *f);
      benchmark::DoNotOptimize(f->data());
    });
    add("force_jacobian", [term, &x, f, triplets] {
      triplets->clear();  // keeps its capacity: what a time step that reuses the vector pays
      term->add_force_jacobian(x, *f, *triplets);
      benchmark::DoNotOptimize(triplets->data());
    });
    return;
  }
  const TermBase* term = c.objective->terms().front().get();
  auto g = std::make_shared<Eigen::VectorXd>(Eigen::VectorXd::Zero(x.size()));
  auto h = std::make_shared<Eigen::SparseMatrix<double>>(c.h);
  add("value", [term, &x] { benchmark::DoNotOptimize(term->value(x)); });
  add("gradient", [term, &x, g] { benchmark::DoNotOptimize(term->add_gradient(x, *g)); });
  for (const bool psd : {false, true})
    add(psd ? "hessian_psd" : "hessian", [term, &x, g, h, psd] {
      benchmark::DoNotOptimize(term->add_hessian(x, *g, *h, HessianOptions{.project_psd = psd}));
      benchmark::DoNotOptimize(h->valuePtr());
    });
}

}  // namespace

int main(int argc, char** argv) {
  // Per-element costs are single-threaded by definition, whatever OMP_NUM_THREADS says.
  omp_set_num_threads(1);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  std::vector<std::unique_ptr<ModelCase>> cases;
  try {
    for (const ModelInfo& model : model_registry()) cases.push_back(build_case(model));
  } catch (const Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  for (const auto& c : cases) register_case(*c);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
