// Runs of scenarios to their steady-state summary: one run (runAnalysed), or many independent
// runs at once (runBatch: maps, sweeps, bifurcation diagrams, the CLI's reproduce). Each
// scenario is integrated to its τ_end with the sampling and steady-state analysis of a single
// run (simulate.hpp, analysis.hpp); only the analysis window is held per run. Many runs spread
// over the cores with OpenMP, and short chains without friction share SIMD lanes
// (steppers/dop853_lanes.hpp) with the same results bit for bit.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "chainlab/analyse/analysis.hpp"
#include "chainlab/integrate/simulate.hpp"
#include "chainlab/model/model.hpp"

namespace chainlab {

struct BatchResult {
    RunOutcome outcome;  // outcome.tau: the last grid sample reached
    SteadyStateSummary summary;
    // [X_1..X_n, V_1..V_n] at exactly τ_end (dense output) for a finished run; at the time
    // reached (outcome.tau) for a failed or cancelled one.
    std::vector<double> endState;
    // The probe (BatchOptions::probe) ended the run at outcome.tau: summary not computed.
    bool stoppedByProbe = false;
};

// A look at a run's state [X_1..X_n, V_1..V_n] at every whole forcing period τ_k = kT < τ_end
// (k = 1, 2, ...; T = 2π/Ω), from the thread running it, in order of k; different runs call it
// concurrently. Returning true ends the run at τ_k: Finished, stoppedByProbe, outcome.tau = τ_k
// and endState that state. The states come from dense output, so taking them changes no step:
// a run the probe never stops ends as it would without one. A run the SIMD lanes give up is run
// again from τ = 0, so k may start over at 1.
using StroboscopicProbe =
    std::function<bool(std::size_t index, std::int64_t k, const double* state)>;

struct BatchProgress {
    std::size_t done = 0, total = 0, failed = 0;
    double elapsedSeconds = 0.0;
    double remainingSeconds = 0.0;  // estimate from the mean time per finished run
};

struct BatchOptions {
    int threads = 0;  // 0: OpenMP's default (OMP_NUM_THREADS or all cores)
    const std::atomic<bool>* cancel =
        nullptr;  // polled at every step; unfinished runs end Cancelled
    // Called once per run that ends (finished, failed or cancelled), from a worker thread,
    // serialised: never two calls at once. Keep it short; it must not call runBatch. An
    // exception it throws is swallowed: an observer never stops the batch.
    std::function<void(std::size_t index, const BatchResult& result, const BatchProgress& progress)>
        onResult;
    StroboscopicProbe probe;  // none: every run goes to τ_end
};

// Every scenario's result, in the order of the scenarios, independent of the number of
// threads. An invalid scenario or a run that fails (or throws) fails alone; the rest go on.
std::vector<BatchResult> runBatch(const std::vector<Scenario>& scenarios,
                                  const BatchOptions& options = {});
inline std::vector<BatchResult> runBatch(const std::vector<Scenario>& scenarios, int threads) {
    BatchOptions options;
    options.threads = threads;
    return runBatch(scenarios, options);
}

// One run of the batch. No trace is kept, so the samples before the analysis window are not
// computed (the steps are the same as with a trace).
BatchResult runAnalysed(const Scenario& scenario, const std::atomic<bool>* cancel = nullptr);
// runAnalysed with a batch's probe, as run `index` of the batch.
BatchResult runAnalysedProbed(const Scenario& scenario, const std::atomic<bool>* cancel,
                              const StroboscopicProbe& probe, std::size_t index);

// runAnalysed for a run that has the machine to itself (the CLI's simulate, a script): the
// window's memory and the analysis's transform plans are prepared on a second thread while the
// transient integrates, which a fresh process otherwise pays for after the run. The same result.
BatchResult runAnalysedAlone(const Scenario& scenario, const std::atomic<bool>* cancel = nullptr);

// The same result through a Simulator delivering every sample of the run, as an interactive
// run or the CLI's --csv does: each chunk also goes to observer when one is given.
BatchResult runAnalysedTrace(const Scenario& scenario, const std::atomic<bool>* cancel = nullptr,
                             const ChunkSink& observer = {});

}  // namespace chainlab
