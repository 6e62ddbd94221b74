// Google Benchmark suite of the core: right-hand side per call (reference ChainDynamics and the
// inline kernel of the fast paths), one stepper step, W1–W5 end to end (shortened horizons by
// default; --benchmark_filter=Full for the peers' horizons), the correlation on 1e6 samples.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "chainlab/batch.hpp"
#include "chainlab/correlation.hpp"
#include "chainlab/dynamics.hpp"
#include "steppers/chain_kernel.hpp"
#include "steppers/dop853.hpp"
#include "workloads.hpp"

using namespace chainlab;

namespace {

ChainDynamics makeDynamics(std::size_t n, bool friction) {
    Excitation e;
    Friction f;
    f.enabled = friction;
    return ChainDynamics(uniformChain(n, 1.0, 0.1, 0.02), e, f);
}

std::vector<double> someState(std::size_t n) {
    std::vector<double> y(2 * n);
    for (std::size_t i = 0; i < y.size(); ++i) y[i] = 0.3 * std::sin(1.0 + 2.3 * double(i));
    return y;
}

void BM_RhsReference(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    const ChainDynamics d = makeDynamics(n, state.range(1) != 0);
    std::vector<double> y = someState(n), f(2 * n);
    double tau = 0.0;
    for (auto _ : state) {
        d.rhs(y.data(), f.data(), tau += 1e-3);
        benchmark::DoNotOptimize(f.data());
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_RhsReference)->ArgsProduct({{3, 10, 1000}, {0, 1}});

template <std::size_t N>
void BM_RhsKernel(benchmark::State& state) {
    const auto n = N > 0 ? N : static_cast<std::size_t>(state.range(0));
    const ChainDynamics d = makeDynamics(n, state.range(1) != 0);
    const detail::ChainKernel k(d);
    std::vector<double> y = someState(n), f(2 * n);
    double tau = 0.0;
    for (auto _ : state) {
        k.rhs<N>(y.data(), f.data(), tau += 1e-3);
        benchmark::DoNotOptimize(f.data());
    }
    state.SetItemsProcessed(state.iterations() * static_cast<long>(n));
}
BENCHMARK(BM_RhsKernel<3>)->Args({3, 0});
BENCHMARK(BM_RhsKernel<0>)->ArgsProduct({{3, 10, 1000}, {0, 1}});

// One accepted DOP853 step (12 evaluations) plus its dense output (3 more) on W1 / W2 chains.
template <std::size_t N>
void BM_Dop853Step(benchmark::State& state) {
    const ChainDynamics d = makeDynamics(N, false);
    const detail::ChainKernel k(d);
    auto system = [&k](const std::vector<double>& y, std::vector<double>& f, double t) {
        k.rhs<N>(y.data(), f.data(), t);
    };
    detail::Dop853Dense<2 * N> stepper(1e-10, 1e-8, 0.5);
    stepper.bind(&system);
    stepper.initialize(someState(N), 0.0, 0.01);
    std::vector<double> out(2 * N);
    for (auto _ : state) {
        const auto span = stepper.do_step(system);
        stepper.calc_state(0.5 * (span.first + span.second), out);
        benchmark::DoNotOptimize(out.data());
    }
}
BENCHMARK(BM_Dop853Step<3>);
BENCHMARK(BM_Dop853Step<10>);

void runWorkload(benchmark::State& state, const char* name, double tauScale, Method method) {
    bench::Workload w = bench::makeWorkload(name, tauScale);
    for (Scenario& s : w.cells) s.run.method = method;
    std::uint64_t rhs = 0;
    for (auto _ : state) {
        const std::vector<BatchResult> r = w.cells.size() == 1
                                               ? std::vector<BatchResult>{runAnalysed(w.cells[0])}
                                               : runBatch(w.cells, 0);
        rhs = 0;
        for (const BatchResult& b : r) rhs += b.outcome.stats.rhsEvaluations;
        benchmark::DoNotOptimize(r.data());
    }
    state.counters["rhs"] = double(rhs);
}

// Shortened horizons (1/10) by default, so that the whole suite runs in about a minute.
BENCHMARK_CAPTURE(runWorkload, W1, "W1", 0.1, Method::Automatic)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runWorkload, W1_dopri5, "W1", 0.1, Method::Dopri5)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runWorkload, W2, "W2", 0.1, Method::Automatic)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runWorkload, W3, "W3", 0.1, Method::Automatic)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runWorkload, W4, "W4", 0.1, Method::Automatic)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runWorkload, W5, "W5", 0.1, Method::Automatic)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runWorkload, Full_W1, "W1", 1.0, Method::Automatic)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runWorkload, Full_W5, "W5", 1.0, Method::Automatic)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

void BM_Correlation1e6(benchmark::State& state) {
    const std::size_t lags = 200, count = 1000000;
    std::vector<double> a(count), b(count);
    for (std::size_t i = 0; i < count; ++i) {
        a[i] = std::cos(2.0 * M_PI * double(i) / double(lags) + 0.3);
        b[i] = std::cos(2.0 * M_PI * double(i) / double(lags));
    }
    for (auto _ : state) {
        const CorrelationCurve c =
            crossCorrelation(a.data(), b.data(), count, count - lags + 1, lags);
        benchmark::DoNotOptimize(c.rMax);
    }
}
BENCHMARK(BM_Correlation1e6)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
