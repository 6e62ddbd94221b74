// Google Benchmark of orbit continuation (core orbit_continuation.hpp): the basic data set with
// n = 10 continued in Ω by shooting, from the linear steady state at the low end (nearly exact
// there: the response is small and Newton needs one or two steps). The tangent columns run in
// two blocks, one per core. Counters: points, Newton iterations per point (the chord's, each a
// period map of the state alone), the variational solves, the last Ω reached
// and whether the branch reached the end of the interval (the first resonance's hardening
// branch bends to Ω ≈ 0.29 at amplitude ~50 before it returns, with Neimark–Sacker points,
// and the next modes' resonances do the same: most of the points are there).
#include <benchmark/benchmark.h>

#include <cmath>

#include "chainlab/model/modes.hpp"
#include "chainlab/nonlinear/orbit_continuation.hpp"

using namespace chainlab;

namespace {

void BM_OrbitContinuationN10(benchmark::State& state) {
    const double from = static_cast<double>(state.range(0)) / 100.0;
    const double to = static_cast<double>(state.range(1)) / 100.0;
    Scenario s = basicScenario(10);
    s.excitation.Omega = from;
    OrbitContinuationSettings settings;
    settings.parameter = "Omega";
    settings.from = from;
    settings.to = to;
    settings.shooting.flow.threads = 2;
    settings.shooting.flow.rtol = 1e-9;
    settings.shooting.flow.atol = 1e-10;
    settings.continuation.maxPoints = static_cast<std::size_t>(state.range(2));
    // The linear steady state X_i = Re(Z_i e^{iΩτ}) at τ = 0 as the start's guess.
    std::vector<double> guess(20);
    const auto Z = linearResponse(s.buildChain(), s.excitation.a0, from);
    for (std::size_t i = 0; i < 10; ++i) {
        guess[i] = Z[i].real();
        guess[10 + i] = -from * Z[i].imag();
    }
    OrbitContinuationResult r;
    for (auto _ : state) {
        r = continueOrbits(s, guess, settings);
        benchmark::DoNotOptimize(r.points.size());
    }
    state.counters["points"] = static_cast<double>(r.points.size());
    state.counters["newton_per_point"] = r.newtonIterationsPerPoint();
    state.counters["newton_total"] = static_cast<double>(r.branch.newtonIterations);
    // Variational solves (F_u with the monodromy), all of them: the dominant cost.
    state.counters["jacobians_total"] = static_cast<double>(r.branch.jacobianEvaluations);
    state.counters["rejected"] = static_cast<double>(r.branch.rejectedSteps);
    state.counters["last_Omega"] = r.points.empty() ? NAN : r.points.back().parameter;
    state.counters["reached_end"] = r.branch.status == ContinuationStatus::ReachedEnd ? 1 : 0;
    state.counters["events"] = static_cast<double>(r.branch.events.size());
}
// Ω ∈ [1.5, 3]: above the first resonances; then the whole range [0.1, 3] (~1400 points).
// On a machine shared with other jobs run it with OMP_WAIT_POLICY=passive: threads that spin
// at the blocks' barrier then do not take the cores from the thread with the work.
BENCHMARK(BM_OrbitContinuationN10)
    ->Args({150, 300, 5000})
    ->Args({10, 300, 8000})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
