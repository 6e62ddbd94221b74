// runBatch (batch.hpp): the runs of a batch spread over the cores, short chains without
// friction in SIMD lanes, each run's end reported once with the batch's progress.
#include "chainlab/batch/batch.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <mutex>

#include "integrate/steppers/dop853_lanes.hpp"

namespace chainlab {

namespace {

using Clock = std::chrono::steady_clock;

// Counts the runs that end and hands each to the caller's observer with the progress.
class ProgressReporter {
  public:
    ProgressReporter(const BatchOptions& options, std::size_t total)
        : options_(options), start_(Clock::now()) {
        progress_.total = total;
    }
    void operator()(std::size_t index, const BatchResult& result) {
        const std::lock_guard<std::mutex> lock(mutex_);
        ++progress_.done;
        if (result.outcome.status == RunStatus::Failed) ++progress_.failed;
        progress_.elapsedSeconds = std::chrono::duration<double>(Clock::now() - start_).count();
        progress_.remainingSeconds = progress_.elapsedSeconds *
                                     static_cast<double>(progress_.total - progress_.done) /
                                     static_cast<double>(progress_.done);
        if (!options_.onResult) return;
        try {
            options_.onResult(index, result, progress_);
        } catch (...) {
            // A failing observer must not stop the batch.
        }
    }

  private:
    const BatchOptions& options_;
    Clock::time_point start_;
    std::mutex mutex_;
    BatchProgress progress_;
};

bool cancelled(const BatchOptions& options) {
    return options.cancel != nullptr && options.cancel->load(std::memory_order_relaxed);
}

BatchResult cancelledResult() {
    BatchResult result;
    result.outcome.status = RunStatus::Cancelled;
    return result;
}

}  // namespace

std::vector<BatchResult> runBatch(const std::vector<Scenario>& scenarios,
                                  const BatchOptions& options) {
    ProgressReporter reporter(options, scenarios.size());
    const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
    // Short chains without friction: several runs at once in SIMD lanes, the same results; a
    // single run gains nothing from lanes.
    if (std::count_if(scenarios.begin(), scenarios.end(), detail::laneEligible) > 1) {
        std::vector<char> reported(scenarios.size(), 0);
        detail::LaneBatchOptions laneOptions;
        laneOptions.cancel = options.cancel;
        if (options.probe) laneOptions.probe = &options.probe;
        laneOptions.onResult = [&](std::size_t index, const BatchResult& result) {
            reported[index] = 1;
            reporter(index, result);
        };
        std::vector<BatchResult> results;
        try {
            results = detail::runBatchLanes(scenarios, threads, nullptr, laneOptions);
        } catch (const std::exception& error) {
            // Memory for the lanes' windows: the runs not reported fail, the rest stand.
            results.assign(scenarios.size(), BatchResult());
            for (BatchResult& result : results) {
                result.outcome.status = RunStatus::Failed;
                result.outcome.message = std::string("internal error: ") + error.what();
            }
        }
        for (std::size_t k = 0; k < scenarios.size(); ++k) {
            if (!reported[k]) reporter(k, results[k]);  // never started: cancelled or failed
        }
        return results;
    }
    std::vector<BatchResult> results(scenarios.size());
    const auto count = static_cast<long>(scenarios.size());
    // Dynamic schedule: run lengths differ a lot across a map (Ω sets the step count).
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (long k = 0; k < count; ++k) {
        const auto index = static_cast<std::size_t>(k);
        if (cancelled(options)) {
            results[index] = cancelledResult();
        } else if (options.probe) {
            results[index] =
                runAnalysedProbed(scenarios[index], options.cancel, options.probe, index);
        } else {
            results[index] = runAnalysed(scenarios[index], options.cancel);
        }
        reporter(index, results[index]);
    }
    return results;
}

}  // namespace chainlab
