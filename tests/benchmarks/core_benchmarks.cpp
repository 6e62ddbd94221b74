// Google Benchmark suite of the core: right-hand side per call (reference ChainDynamics and the
// inline kernel of the fast paths), one stepper step, W1–W5 end to end (shortened horizons by
// default; --benchmark_filter=Full for the peers' horizons), the correlation on 1e6 samples and
// those of one W4 oscillator.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "analyse/correlation_engine.hpp"
#include "chainlab/analyse/correlation.hpp"
#include "chainlab/batch/batch.hpp"
#include "chainlab/model/dynamics.hpp"
#include "integrate/steppers/chain_kernel.hpp"
#include "integrate/steppers/dop853.hpp"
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

// One accepted DOP853 step (12 evaluations) plus its dense output (3 more) on W1 / W2 chains,
// through the stage hooks on raw arrays, as the simulation's fast path drives it.
template <std::size_t N>
struct StageSystem {
    detail::ChainKernel k;
    double xe[16] = {}, ve[16] = {};
    void operator()(const std::vector<double>& y, std::vector<double>& f, double t) const {
        k.rhs<N>(y.data(), f.data(), t);
    }
    void beginStep(double t, double h) { k.exciterAt(t, h, detail::Dop853Tableau::c, 16, xe, ve); }
    void stageRaw(const double* y, double* f, int s) const {
        k.rhsWithExciter<N>(y, f, xe[s], ve[s]);
    }
};
template <std::size_t N>
void BM_Dop853Step(benchmark::State& state) {
    const ChainDynamics d = makeDynamics(N, false);
    StageSystem<N> system{detail::ChainKernel(d)};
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
BENCHMARK_CAPTURE(runWorkload, W1_dopri5, "W1", 0.1, Method::Dopri5)->Unit(benchmark::kMillisecond);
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

// The steady-state analysis' correlations of one W4 oscillator: window 20 periods of 200
// samples, against X_0 and the left neighbour (4 transforms of 4320 points, FFTW).
void BM_CorrelationW4Oscillator(benchmark::State& state) {
    const std::size_t lags = 200, W = 20 * lags, count = W + 2 * lags, n = 64;
    std::vector<std::vector<double>> x(n + 1, std::vector<double>(count));
    for (std::size_t i = 0; i <= n; ++i) {
        for (std::size_t I = 0; I < count; ++I) {
            x[i][I] = std::cos(2.0 * M_PI * double(I) / double(lags) + 0.1 * double(i));
        }
    }
    for (auto _ : state) {
        // A correlator per analysis, as analyseSteadyState makes it.
        detail::CrossCorrelator correlator(count, W, lags);
        double sum = 0.0;
        for (std::size_t i = 1; i <= n; ++i) {
            sum += correlator.correlate(x[i].data(), x[0].data()).rMax;
            sum += correlator.correlate(x[i].data(), x[i - 1].data()).rMax;
        }
        benchmark::DoNotOptimize(sum);
    }
    state.SetItemsProcessed(state.iterations() * static_cast<long>(n));
}
BENCHMARK(BM_CorrelationW4Oscillator)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
