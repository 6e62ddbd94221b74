// Basin maps of n = 3 on the batch engine (basins.hpp): a grid of X_10 × V_10 over [-3, 3]² of
// the basic data set (γ = 0.02, whose cells hardly settle within 300 periods) and with γ = 0.1
// (most stop early), 2 threads, with the recognition by recurrence (the default) and without;
// the 256² map of the basic set that the basins target is set on; and the cost of the stroboscopic
// probe on a plain batch. Counters: settled cells, mean periods run per cell.
#include <benchmark/benchmark.h>

#include "chainlab/batch/basins.hpp"

namespace chainlab {
namespace {

BasinMapDefinition basicBasins(std::size_t side, double gamma) {
    BasinMapDefinition d;
    d.base = basicScenario(3);
    d.base.chain.gamma = gamma;
    const double step = 6.0 / static_cast<double>(side - 1);
    d.x = {"X0.1", rangeValues(-3.0, 3.0, step)};
    d.y = {"V0.1", rangeValues(-3.0, 3.0, step)};
    return d;
}

void BM_BasinMapN3(benchmark::State& state) {
    BasinMapDefinition d =
        basicBasins(static_cast<std::size_t>(state.range(0)), state.range(1) / 1000.0);
    if (state.range(2) == 0) d.settings.recurrenceRadius = 0.0;
    BasinOptions options;
    options.threads = 2;
    std::size_t settled = 0;
    double periods = 0.0;
    for (auto _ : state) {
        const BasinMap map = runBasinMap(d, options);
        settled = map.cells.size() - map.attractor(kNotSettledId)->cells;
        periods = 0.0;
        for (std::int64_t k : map.settledAt) periods += static_cast<double>(k);
        periods /= static_cast<double>(map.cells.size());
        benchmark::DoNotOptimize(settled);
    }
    state.counters["settled"] = static_cast<double>(settled);
    state.counters["periods"] = periods;
    state.SetItemsProcessed(state.iterations() * state.range(0) * state.range(0));
}
// side, γ × 1000, recurrence (1) or not (0)
BENCHMARK(BM_BasinMapN3)
    ->Args({64, 20, 1})
    ->Args({64, 20, 0})
    ->Args({64, 100, 1})
    ->Args({64, 100, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// The target map: 256², the basic set, ≤ 10 s on 2 cores.
BENCHMARK(BM_BasinMapN3)
    ->Args({256, 20, 1})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// 256 runs of 300 periods, without a probe and with one that never stops them.
void BM_ProbeOverhead(benchmark::State& state) {
    std::vector<Scenario> runs;
    const BasinMapDefinition d = basicBasins(16, 0.02);
    for (std::size_t c = 0; c < d.cellCount(); ++c) runs.push_back(basinCellScenario(d, c));
    BatchOptions options;
    options.threads = 1;
    if (state.range(0) != 0) {
        options.probe = [](std::size_t, std::int64_t, const double*) { return false; };
    }
    for (auto _ : state) benchmark::DoNotOptimize(runBatch(runs, options).size());
}
BENCHMARK(BM_ProbeOverhead)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace chainlab

BENCHMARK_MAIN();
