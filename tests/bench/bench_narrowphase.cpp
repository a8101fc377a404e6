// Google Benchmark driver of the narrow-phase workload (src/bench): one iteration is one pair
// visit; each "step" visits every pair once, the steps cycling through the precomputed motions.
// Run: build/tests/bench/bench_narrowphase [--benchmark_filter=Fast]

#include <benchmark/benchmark.h>

#include "polydem/bench/narrowphase_bench.hpp"

namespace {

using polydem::bench::NarrowphaseWorkload;
using polydem::bench::PairCategory;

template <bool Fast> void run(benchmark::State &state, PairCategory category) {
  polydem::bench::NarrowphaseBenchOptions opt;
  opt.pairs = Fast ? 2000 : 200;
  opt.revisits = 50;
  NarrowphaseWorkload w(opt, category);
  int visit = 0;
  long contacts = 0;
  for (auto _ : state) {
    contacts += Fast ? w.step_fast(visit) : w.step_reference(visit);
    visit = (visit + 1) % w.visits();
  }
  state.SetItemsProcessed(state.iterations() * w.pairs());
  state.counters["ns_per_pair"] =
      benchmark::Counter(static_cast<double>(state.iterations() * w.pairs()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
  state.counters["contacts_per_pair"] =
      static_cast<double>(contacts) / static_cast<double>(state.iterations() * w.pairs());
  state.counters["vertices"] = w.mean_vertices();
}

void FastApart(benchmark::State &s) { run<true>(s, PairCategory::Apart); }
void FastTouching(benchmark::State &s) { run<true>(s, PairCategory::Touching); }
void FastDeep(benchmark::State &s) { run<true>(s, PairCategory::Deep); }
void ReferenceApart(benchmark::State &s) { run<false>(s, PairCategory::Apart); }
void ReferenceTouching(benchmark::State &s) { run<false>(s, PairCategory::Touching); }

BENCHMARK(FastApart)->Unit(benchmark::kMicrosecond);
BENCHMARK(FastTouching)->Unit(benchmark::kMicrosecond);
BENCHMARK(FastDeep)->Unit(benchmark::kMicrosecond);
BENCHMARK(ReferenceApart)->Unit(benchmark::kMicrosecond);
BENCHMARK(ReferenceTouching)->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
