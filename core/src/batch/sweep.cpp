#include "chainlab/batch/sweep.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>

#include "chainlab/analyse/analysis.hpp"
#include "chainlab/analyse/lyapunov.hpp"
#include "chainlab/batch/batch.hpp"
#include "chainlab/integrate/simulate.hpp"

namespace chainlab {

const char* cellStatusName(CellStatus status) {
    switch (status) {
        case CellStatus::Pending:
            return "pending";
        case CellStatus::Ok:
            return "ok";
        case CellStatus::Failed:
            return "failed";
        case CellStatus::Cancelled:
            return "cancelled";
    }
    return "?";
}

std::size_t SweepResult::count(CellStatus status) const {
    return static_cast<std::size_t>(std::count_if(
        cells.begin(), cells.end(), [&](const SweepCell& c) { return c.status == status; }));
}

namespace {

// The cell's figures from a finished run of its scenario s; false (cell failed) when the run
// was too short for the steady-state window.
void fillCell(const SweepDefinition& d, const Scenario& s, const SteadyStateSummary& summary,
              SweepCell& cell) {
    if (!summary.valid) {
        cell.status = CellStatus::Failed;
        cell.message = "run too short for the steady-state window (τ_end below " +
                       std::to_string(s.analysis.windowPeriods + 1) + " periods)";
        return;
    }
    for (std::size_t k = 0; k < d.oscillators.size(); ++k) {
        const std::size_t i = d.oscillators[k] == kLastOscillator ? s.size() : d.oscillators[k];
        if (i < 1 || i > summary.oscillators.size()) continue;  // beyond this cell's n
        const OscillatorSummary& o = summary.oscillators[i - 1];
        CellOscillator& c = cell.oscillators[k];
        c.i = i;
        c.dtauMax = o.dtauMax;
        c.rMax = o.rMax;
        c.dtauMaxNeighbour = o.dtauMaxNeighbour;
        c.rMaxNeighbour = o.rMaxNeighbour;
        c.amplitude = o.amplitude;
        c.harmonicAmplitude = o.harmonicAmplitude;
        c.range = o.range;
        c.regime = o.regimeVsExciter;
        c.regimeNeighbour = o.regime;
    }
    cell.response = summary.response;
    cell.status = CellStatus::Ok;
}

bool needsChaosTest(const SweepDefinition& d, const SweepCell& cell) {
    return d.lyapunovPeriods > 0 && cell.status == CellStatus::Ok && cell.response &&
           cell.response->kind != ResponseKind::Periodic;
}

// The largest exponent of the cell's attractor, from the state its run ended in (τ_end).
void testForChaos(const SweepDefinition& d, const Scenario& s, const std::vector<double>& endState,
                  SweepCell& cell, const std::atomic<bool>* cancel) {
    const double lambda = largestExponentFrom(s, endState, s.run.tauEnd, d.lyapunovPeriods, cancel);
    if (std::isfinite(lambda)) applyLargestLyapunov(*cell.response, lambda);
}

// The cell of a run that ended (finished, failed or cancelled).
void cellFromOutcome(const SweepDefinition& d, const Scenario& s, const RunOutcome& outcome,
                     const SteadyStateSummary& summary, SweepCell& cell) {
    cell.Omega = s.excitation.Omega;
    if (outcome.status == RunStatus::Cancelled) {
        cell.status = CellStatus::Cancelled;
    } else if (outcome.status == RunStatus::Failed) {
        cell.status = CellStatus::Failed;
        cell.message = outcome.message;
    } else {
        fillCell(d, s, summary, cell);
    }
}

}  // namespace

SweepCell runSweepCell(const SweepDefinition& d, std::size_t index,
                       const std::atomic<bool>* cancel) {
    SweepCell cell;
    cell.values = cellValues(d, index);
    cell.oscillators.resize(d.oscillators.size());
    const Parsed<Scenario> parsed = cellScenario(d, index);
    if (!parsed.ok()) {
        cell.status = CellStatus::Failed;
        cell.message = parsed.problems.empty() ? "invalid" : toString(parsed.problems.front());
        return cell;
    }
    const BatchResult run = runAnalysed(*parsed.value, cancel);
    cellFromOutcome(d, *parsed.value, run.outcome, run.summary, cell);
    if (needsChaosTest(d, cell)) testForChaos(d, *parsed.value, run.endState, cell, cancel);
    return cell;
}

SweepResult runSweep(const SweepDefinition& d, const SweepOptions& options) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    SweepResult result;
    result.definition = d;
    const std::vector<Problem> problems = validateSweep(d);
    const std::size_t total = d.cellCount();
    result.cells.resize(total);
    for (std::size_t k = 0; k < total; ++k) {
        result.cells[k].values = cellValues(d, k);
        result.cells[k].oscillators.resize(d.oscillators.size());
    }
    std::vector<std::size_t> toRun = options.cells;
    if (toRun.empty()) {
        toRun.resize(total);
        for (std::size_t k = 0; k < total; ++k) toRun[k] = k;
    }
    toRun.erase(
        std::remove_if(toRun.begin(), toRun.end(), [&](std::size_t k) { return k >= total; }),
        toRun.end());
    if (!problems.empty()) {
        for (std::size_t k : toRun) {
            result.cells[k].status = CellStatus::Failed;
            result.cells[k].message = toString(problems.front());
        }
        return result;
    }
    const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
    result.threads = threads;
    SweepProgress progress;
    progress.total = toRun.size();
    std::mutex progressMutex;
    // Called once per cell, after it is stored, from any worker thread.
    auto cellDone = [&](std::size_t index) {
        const std::lock_guard<std::mutex> lock(progressMutex);
        ++progress.done;
        if (result.cells[index].status == CellStatus::Failed) ++progress.failed;
        progress.elapsedSeconds = std::chrono::duration<double>(Clock::now() - start).count();
        progress.remainingSeconds = progress.elapsedSeconds *
                                    static_cast<double>(progress.total - progress.done) /
                                    static_cast<double>(progress.done);
        if (options.onCell) {
            try {
                options.onCell(index, result.cells[index], progress);
            } catch (...) {
                // A failing observer must not abort the sweep.
            }
        }
    };

    // The valid cells as one batch (SIMD lanes for short chains, both cores); a cell whose
    // values cannot be applied fails alone.
    std::vector<Scenario> scenarios;
    std::vector<std::size_t> batchCells;
    for (std::size_t k : toRun) {
        Parsed<Scenario> parsed = cellScenario(d, k);
        if (parsed.ok()) {
            scenarios.push_back(std::move(*parsed.value));
            batchCells.push_back(k);
            continue;
        }
        result.cells[k].status = CellStatus::Failed;
        result.cells[k].message =
            parsed.problems.empty() ? "invalid" : toString(parsed.problems.front());
        cellDone(k);
    }
    BatchOptions batch;
    batch.threads = threads;
    batch.cancel = options.cancel;
    // Cells that need a chaos test wait for it (after the batch, in parallel) to be done.
    std::vector<std::pair<std::size_t, std::vector<double>>> chaosTests;
    batch.onResult = [&](std::size_t j, const BatchResult& run, const BatchProgress&) {
        SweepCell& cell = result.cells[batchCells[j]];
        cellFromOutcome(d, scenarios[j], run.outcome, run.summary, cell);
        if (needsChaosTest(d, cell)) {
            chaosTests.emplace_back(j, run.endState);
            return;
        }
        cellDone(batchCells[j]);
    };
    runBatch(scenarios, batch);
    const auto tests = static_cast<std::ptrdiff_t>(chaosTests.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (std::ptrdiff_t t = 0; t < tests; ++t) {
        const auto& [j, endState] = chaosTests[static_cast<std::size_t>(t)];
        testForChaos(d, scenarios[j], endState, result.cells[batchCells[j]], options.cancel);
        cellDone(batchCells[j]);
    }
    result.wallSeconds = std::chrono::duration<double>(Clock::now() - start).count();
    return result;
}

}  // namespace chainlab
