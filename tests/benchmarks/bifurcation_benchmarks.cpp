// Google Benchmark of a bifurcation diagram (core bifurcation.hpp): the basic data set, n = 3,
// over 400 values of Ω, 300 periods per value (200 of transient, 100 section points), both
// directions side by side, one per core.
#include <benchmark/benchmark.h>

#include "chainlab/batch/bifurcation.hpp"

using namespace chainlab;

namespace {

BifurcationDefinition basicDiagram(std::size_t values) {
    BifurcationDefinition d;
    d.base = basicScenario(3);
    d.parameter = "Omega";
    for (std::size_t k = 0; k < values; ++k) d.values.push_back(1.5 + 0.0025 * double(k));
    d.directions = BifurcationDirections::Both;
    d.oscillators = {1, 2, 3};
    d.section.transientPeriods = 200;
    d.section.periods = 100;
    return d;
}

void BM_BifurcationN3(benchmark::State& state) {
    const BifurcationDefinition d = basicDiagram(static_cast<std::size_t>(state.range(0)));
    BifurcationOptions options;
    options.threads = 2;
    std::size_t ok = 0;
    for (auto _ : state) {
        const BifurcationResult r = runBifurcation(d, options);
        ok = r.count(CellStatus::Ok);
        benchmark::DoNotOptimize(ok);
    }
    state.counters["cells_ok"] = static_cast<double>(ok);
    state.SetItemsProcessed(state.iterations() * 2 * state.range(0));  // cells
}
BENCHMARK(BM_BifurcationN3)->Arg(400)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_BifurcationN3)->Arg(8)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
