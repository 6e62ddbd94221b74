// One run of a scenario to its steady-state summary (batch.hpp): the window-only path, and the
// traced path through a Simulator that reports what the window-only path cannot.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "analyse/correlation_engine.hpp"
#include "chainlab/batch/batch.hpp"
#include "chainlab/model/dynamics.hpp"
#include "integrate/column_block.hpp"
#include "integrate/engine_factory.hpp"
#include "integrate/exciter_sampler.hpp"
#include "integrate/grid_sampler.hpp"
#include "integrate/window_writer.hpp"

namespace chainlab {

namespace {

// Finished or Cancelled (result filled), or Fallback: invalid scenario, failed run or a grid
// overflow, which the Simulator path then reports.
enum class WindowedEnd { Finished, Cancelled, Fallback };

// Joins a thread on every way out of a scope.
struct JoinOnExit {
    std::thread& thread;
    ~JoinOnExit() {
        if (thread.joinable()) thread.join();
    }
};

// The window's pages and the analysis's transform plans, made on another thread while the run
// integrates its transient (a run alone: the second core is free). No thread to be had: none.
std::thread prepareWindowAside(const detail::ColumnBlock& columns, std::size_t expected,
                               const Scenario& scenario) {
    try {
        return std::thread([&columns, expected, &scenario] {
            columns.populate();
            try {
                detail::prepareWindowAnalysis(expected, scenario.size(),
                                              scenario.run.samplesPerPeriod,
                                              scenario.analysis.windowPeriods);
            } catch (const std::exception&) {
                // Only a head start: the analysis makes the plans itself and reports a failure.
            }
        });
    } catch (const std::system_error&) {
        return {};
    }
}

// runAnalysed without a trace: nobody sees the samples before the analysis window, so the
// transient is only stepped (no dense output, no chunks), and the window's samples go straight
// into the columns the analysis reads. The steps are those of Simulator::advanceTo (sampling
// does not change the step sequence), so the window and the end state are the same.
// A probe of one run (batch.hpp's StroboscopicProbe with the run's index bound).
using RunProbe = std::function<bool(std::int64_t k, const double* state)>;

WindowedEnd runWindowed(const Scenario& scenario, const std::atomic<bool>* cancel,
                        bool prepareAside, BatchResult& result, const RunProbe* probe = nullptr) {
    if (!validate(scenario).empty()) return WindowedEnd::Fallback;
    const Chain chain = scenario.buildChain();
    const ChainDynamics dynamics(chain, scenario.excitation, scenario.friction);
    const std::size_t n = chain.size();
    const double period = scenario.excitation.period();
    detail::GridPosition grid;
    grid.h = period / scenario.run.samplesPerPeriod;
    detail::EvaluationCounters counters;
    detail::ChainKernel kernel;
    std::unique_ptr<detail::AnyEngine> engine = detail::makeEngine(
        scenario.resolvedMethod(), &dynamics, scenario.run, period / 4.0, counters, kernel);
    std::vector<double> y = scenario.initialState();
    y.resize(2 * n, 0.0);
    engine->initialize(y.data(), 0.0, grid.h / 16.0);

    // The window: the samples with τ ≥ from, as WindowCollector takes them.
    const double from = analysisWindowStart(scenario) - 1e-6 * grid.h;
    auto first = static_cast<std::int64_t>(std::max(0.0, std::ceil(from / grid.h)));
    while (first > 0 && static_cast<double>(first - 1) * grid.h >= from) --first;
    while (static_cast<double>(first) * grid.h < from) ++first;
    const auto last = static_cast<std::int64_t>(std::floor(scenario.run.tauEnd / grid.h + 1e-9));
    // One block of columns (X_0, X_1..X_n) that the analysis reads where the sampler wrote.
    const auto expected = static_cast<std::size_t>(std::max<std::int64_t>(0, last - first + 1));
    detail::ColumnBlock columns(n + 1, expected);
    std::thread aside;
    const JoinOnExit joinAside{aside};
    if (prepareAside) aside = prepareWindowAside(columns, expected, scenario);
    detail::WindowWriter window(columns, n, expected,
                                detail::ExciterSampler(scenario.excitation, grid.h));
    if (first == 0) window(0.0, y.data());
    grid.nextSample = std::max<std::int64_t>(first, 1);
    const auto fillStats = [&](std::uint64_t steps) {
        result.outcome.stats.method = scenario.resolvedMethod();
        result.outcome.stats.steps = steps;
        result.outcome.stats.rhsEvaluations = counters.rhs + dynamics.rhsEvaluations();
        result.outcome.stats.jacobianEvaluations =
            counters.jacobian + dynamics.jacobianEvaluations();
    };
    detail::GridResult run;
    if (probe == nullptr) {
        engine->denseFrom(grid.tau());  // the window's first sample
        run = engine->sample(grid, scenario.run.tauEnd, window, cancel);
    } else {
        // The same steps, in segments from one period to the next: the window's samples up to
        // τ_k, then the state at τ_k (by dense output, after the steps on to τ_k when no sample
        // asked for them).
        std::vector<double> state(2 * n);
        for (std::int64_t k = 1;; ++k) {
            const double tauK = static_cast<double>(k) * period;
            const bool atEnd = !(tauK < scenario.run.tauEnd);
            const detail::GridResult segment =
                engine->sample(grid, atEnd ? scenario.run.tauEnd : tauK, window, cancel);
            run.steps += segment.steps;
            if (segment.status != RunStatus::Finished) {
                run.status = segment.status;
                run.message = segment.message;
                break;
            }
            if (atEnd) break;
            const detail::GridResult toK = engine->stateAt(tauK, state.data(), cancel);
            run.steps += toK.steps;
            if (toK.status == RunStatus::Cancelled) {
                run.status = RunStatus::Cancelled;
                break;
            }
            if (toK.status != RunStatus::Finished) return WindowedEnd::Fallback;  // reported there
            if ((*probe)(k, state.data())) {
                result.outcome.status = RunStatus::Finished;
                result.outcome.tau = tauK;
                result.endState = state;
                result.stoppedByProbe = true;
                fillStats(run.steps);
                return WindowedEnd::Finished;
            }
        }
    }
    if (run.status == RunStatus::Cancelled) {
        result.outcome.status = RunStatus::Cancelled;
        result.outcome.tau = engine->currentTime();
        result.endState.assign(engine->currentState(), engine->currentState() + 2 * n);
        fillStats(run.steps);
        return WindowedEnd::Cancelled;
    }
    if (run.status != RunStatus::Finished || window.overflowed()) return WindowedEnd::Fallback;
    // The state at exactly τ_end, as Simulator::stateAt.
    result.endState.resize(2 * n);
    const detail::GridResult toEnd =
        engine->stateAt(scenario.run.tauEnd, result.endState.data(), nullptr);
    if (toEnd.status != RunStatus::Finished) return WindowedEnd::Fallback;
    const std::uint64_t steps = run.steps + toEnd.steps;
    window.flush();
    if (aside.joinable()) aside.join();
    detail::WindowView view;
    view.count = window.taus().size();
    view.tau = window.taus().data();
    for (std::size_t i = 0; i <= n; ++i) view.X.push_back(columns.column(i));
    result.outcome.status = RunStatus::Finished;
    result.outcome.tau = static_cast<double>(last) * grid.h;
    fillStats(steps);
    result.summary =
        detail::analyseWindow(view, scenario.run.samplesPerPeriod, scenario.analysis.windowPeriods,
                              scenario.excitation.Omega, scenario.excitation.phase, prepareAside);
    return WindowedEnd::Finished;
}

}  // namespace

BatchResult runAnalysedTrace(const Scenario& scenario, const std::atomic<bool>* cancel,
                             const ChunkSink& observer) {
    BatchResult result;
    Simulator simulator(scenario);
    WindowCollector collector(scenario.size(), analysisWindowStart(scenario), simulator.gridStep());
    collector.reserve(windowSamplesExpected(scenario));
    result.outcome = simulator.advanceTo(
        scenario.run.tauEnd,
        [&](TraceChunkPtr chunk) {
            collector.add(*chunk);
            if (observer) observer(chunk);
        },
        cancel);
    result.summary = analyseSteadyState(collector.window(), scenario.run.samplesPerPeriod,
                                        scenario.analysis.windowPeriods,
                                        simulator.excitation().Omega, simulator.excitation().phase);
    if (result.outcome.status != RunStatus::Finished ||
        !simulator.stateAt(scenario.run.tauEnd, result.endState)) {
        result.endState = simulator.state();
    }
    result.outcome.stats = simulator.stats();
    return result;
}

namespace {

BatchResult runAnalysedWith(const Scenario& scenario, const std::atomic<bool>* cancel,
                            bool prepareAside, const RunProbe* probe = nullptr) {
    try {
        BatchResult result;
        if (runWindowed(scenario, cancel, prepareAside, result, probe) != WindowedEnd::Fallback) {
            return result;
        }
        return runAnalysedTrace(scenario, cancel);  // invalid or failed: the Simulator's report
    } catch (const std::exception& error) {
        // Out of memory for the window, say: this run fails, the caller's batch goes on.
        BatchResult result;
        result.outcome.status = RunStatus::Failed;
        result.outcome.message = std::string("internal error: ") + error.what();
        return result;
    }
}

}  // namespace

BatchResult runAnalysed(const Scenario& scenario, const std::atomic<bool>* cancel) {
    return runAnalysedWith(scenario, cancel, false);
}

BatchResult runAnalysedProbed(const Scenario& scenario, const std::atomic<bool>* cancel,
                              const StroboscopicProbe& probe, std::size_t index) {
    if (!probe) return runAnalysed(scenario, cancel);
    const RunProbe bound = [&](std::int64_t k, const double* state) {
        return probe(index, k, state);
    };
    return runAnalysedWith(scenario, cancel, false, &bound);
}

BatchResult runAnalysedAlone(const Scenario& scenario, const std::atomic<bool>* cancel) {
    return runAnalysedWith(scenario, cancel, std::thread::hardware_concurrency() > 1);
}

}  // namespace chainlab
