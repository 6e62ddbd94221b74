// Basin maps of n = 3 on the batch engine (basins.hpp): a grid of X_10 × V_10 over [-3, 3]² of
// the basic data set (γ = 0.02, whose cells hardly settle within 300 periods) and with γ = 0.1
// (most stop early), 2 threads; and the cost of the stroboscopic probe on a plain batch.
#include <benchmark/benchmark.h>

#include "chainlab/basins.hpp"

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
    const BasinMapDefinition d =
        basicBasins(static_cast<std::size_t>(state.range(0)), state.range(1) / 1000.0);
    BasinOptions options;
    options.threads = 2;
    std::size_t settled = 0;
    for (auto _ : state) {
        const BasinMap map = runBasinMap(d, options);
        settled = map.cells.size() - map.attractor(kNotSettledId)->cells;
        benchmark::DoNotOptimize(settled);
    }
    state.counters["settled"] = static_cast<double>(settled);
    state.SetItemsProcessed(state.iterations() * state.range(0) * state.range(0));
}
// side, γ × 1000
BENCHMARK(BM_BasinMapN3)
    ->Args({64, 20})
    ->Args({64, 100})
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
