// Slow-flow steady states and branches of the basic set with n = 10 over Ω ∈ [0.1, 3]: the
// branch from the state at Ω = 0.1 (the budget: 0.2 s), the whole diagram (every state at both
// ends continued, up to 8 branches), and the steady-state search at Ω = 2.074. Counters: points,
// Newton iterations per point, branches, events.
#include <benchmark/benchmark.h>

#include "chainlab/nonlinear/steady_state_continuation.hpp"
#include "chainlab/nonlinear/steady_states.hpp"

namespace {

using namespace chainlab;

void BM_SlowFlowBranchN10(benchmark::State& state) {
    Scenario s = basicScenario(10);
    s.excitation.Omega = 0.1;
    const SteadyStatesResult start = findSteadyStates(s);
    if (start.states.empty()) {
        state.SkipWithError("no steady state at Omega = 0.1");
        return;
    }
    std::string error;
    const ContinuationParameter omega = *parseContinuationParameter("Omega", &error);
    SteadyStateBranch branch;
    for (auto _ : state) {
        branch = continueSteadyStateBranch(s, omega, start.states[0].cartesian, 0.1, 3.0);
        benchmark::DoNotOptimize(branch.points.data());
    }
    state.counters["points"] = static_cast<double>(branch.points.size());
    state.counters["newton_per_point"] = branch.newtonIterationsPerPoint;
    state.counters["events"] = static_cast<double>(branch.events.size());
    state.counters["reached_end"] = branch.status == ContinuationStatus::ReachedEnd ? 1 : 0;
}
BENCHMARK(BM_SlowFlowBranchN10)->Unit(benchmark::kMillisecond);

void BM_SlowFlowDiagramN10(benchmark::State& state) {
    const Scenario s = basicScenario(10);
    SteadyStateContinuationResult result;
    for (auto _ : state) {
        result = continueSteadyStates(s, "Omega", 0.1, 3.0);
        benchmark::DoNotOptimize(result.branches.data());
    }
    std::size_t events = 0, regular = 0;
    long iterations = 0;
    for (const SteadyStateBranch& b : result.branches) {
        events += b.events.size();
        regular += b.points.size() - b.events.size();
        iterations += static_cast<long>(b.newtonIterationsPerPoint *
                                        static_cast<double>(b.points.size() - b.events.size()));
    }
    state.counters["branches"] = static_cast<double>(result.branches.size());
    state.counters["points"] = static_cast<double>(result.points());
    state.counters["events"] = static_cast<double>(events);
    state.counters["newton_per_point"] =
        regular == 0 ? 0.0 : static_cast<double>(iterations) / static_cast<double>(regular);
    state.counters["newton_total"] = static_cast<double>(result.newtonIterations());
}
BENCHMARK(BM_SlowFlowDiagramN10)->Unit(benchmark::kMillisecond);

void BM_SteadyStatesN10(benchmark::State& state) {
    Scenario s = basicScenario(10);
    s.excitation.Omega = 2.074;
    SteadyStatesResult result;
    for (auto _ : state) {
        result = findSteadyStates(s);
        benchmark::DoNotOptimize(result.states.data());
    }
    state.counters["states"] = static_cast<double>(result.states.size());
    state.counters["newton_total"] = static_cast<double>(result.newtonIterations);
}
BENCHMARK(BM_SteadyStatesN10)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
