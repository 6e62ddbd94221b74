// One run of the full equations reduced to its space–time picture over a τ window
// (spacetime.hpp): the transient up to the window integrated without sampling, the window's
// grid samples folded into the accumulator. `chainlab-cli spacetime`, the GUI-free scripts and
// the Python module share it, with the window's defaults.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "chainlab/analyse/spacetime.hpp"
#include "chainlab/integrate/simulate.hpp"
#include "chainlab/model/model.hpp"

namespace chainlab {

constexpr std::size_t kMaxSpaceTimeSide = 8192;

struct SpaceTimeWindow {
    std::optional<double> from;  // default: max(0, to − analysis.window_periods · T)
    std::optional<double> to;    // default: run.tau_end
    std::size_t columns = 800;   // τ columns at most
    std::size_t rows = 600;      // oscillator bins at most
};

// The window's bounds with the defaults filled in from the scenario.
double spaceTimeTo(const Scenario& scenario, const SpaceTimeWindow& window);
double spaceTimeFrom(const Scenario& scenario, const SpaceTimeWindow& window);

// Problems by field: "from", "to", "columns", "rows" (the scenario itself is validate()'s).
std::vector<Problem> validateSpaceTime(const Scenario& scenario, const SpaceTimeWindow& window);

struct SpaceTimeRun {
    SpaceTimeAccumulator grid{1, 1, 1};
    RunOutcome outcome;  // finished, cancelled or failed; the columns up to outcome.tau are kept
    double from = 0.0, to = 0.0;
    std::uint64_t steps = 0;
};

// Samples of a chunk: `first` is the first in the window (the samples before it precede `from`).
using SpaceTimeChunkSink = std::function<void(const TraceChunk& chunk, std::size_t first)>;

// Runs the scenario to `to` (run.tau_end replaced) and accumulates the window [from, to];
// onChunk sees every chunk as it comes, e.g. to write the full-resolution samples. The window
// must be valid (validateSpaceTime empty).
SpaceTimeRun runSpaceTime(const Scenario& scenario, const SpaceTimeWindow& window,
                          const std::atomic<bool>* cancel = nullptr,
                          const SpaceTimeChunkSink& onChunk = {});

// CSV, one row per τ column: tau_from, tau_to, then one value per oscillator bin headed
// X<first>-<last> (1-based; X<i> for a bin of one oscillator).
std::string spaceTimeCsv(const SpaceTimeAccumulator& grid);

}  // namespace chainlab
