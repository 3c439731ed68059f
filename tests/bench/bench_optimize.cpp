// bench_optimize: wall time of the thesis's 400-trial FEA optimisation (BOXPLX on the
// approach-phase ITAE cost, configs/optimize/fea_approach.yaml) and cost evaluations per
// second, serial and with all hardware threads. Timings belong here, not in the tests.
//   build/bin/bench_optimize [--benchmark_repetitions=3]
#include <benchmark/benchmark.h>

#include <thread>

#include "helmsman/plugin.hpp"
#include "optimize.hpp"

namespace {

helmsman::PluginHost& Host() {
  static auto* h = [] {
    auto* p = new helmsman::PluginHost();
    p->LoadDirectory(HELMSMAN_BENCH_PLUGIN_DIR);
    return p;
  }();
  return *h;
}

void BM_FeaOptimisation(benchmark::State& state) {
  auto L = helmsman::optimize::LoadSpec(HELMSMAN_BENCH_FEA, Host());
  helmsman::optimize::Objective obj(L.spec, Host());
  obj.set_threads(static_cast<int>(state.range(0)));
  long evals = 0;
  double best = 0;
  for (auto _ : state) {
    auto r = L.optimizer->Minimize(obj.Problem());
    evals += r.evaluations;
    best = r.f;
  }
  state.SetItemsProcessed(evals);  // evaluations per second
  state.counters["best_cost"] = best;
  state.counters["evaluations"] = static_cast<double>(evals) / state.iterations();
}

void BM_FeaEvaluation(benchmark::State& state) {
  auto L = helmsman::optimize::LoadSpec(HELMSMAN_BENCH_FEA, Host());
  helmsman::optimize::Objective obj(L.spec, Host());
  const std::vector<double> x{1.86642, 2.3869, 23.4185, 4.35162};
  double f = 0;
  for (auto _ : state) benchmark::DoNotOptimize(f = obj.Evaluate(x));
  state.counters["cost"] = f;
}

}  // namespace

BENCHMARK(BM_FeaEvaluation)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FeaOptimisation)
    ->Arg(1)
    ->Arg(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())))
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_MAIN();
