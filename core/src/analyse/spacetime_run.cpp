#include "chainlab/analyse/spacetime_run.hpp"

#include <algorithm>
#include <cmath>

#include "chainlab/files/trace_csv.hpp"

namespace chainlab {

double spaceTimeTo(const Scenario& scenario, const SpaceTimeWindow& window) {
    return window.to.value_or(scenario.run.tauEnd);
}

double spaceTimeFrom(const Scenario& scenario, const SpaceTimeWindow& window) {
    const double to = spaceTimeTo(scenario, window);
    return window.from.value_or(
        std::max(0.0, to - scenario.analysis.windowPeriods * scenario.excitation.period()));
}

std::vector<Problem> validateSpaceTime(const Scenario& scenario, const SpaceTimeWindow& window) {
    std::vector<Problem> problems;
    const double to = spaceTimeTo(scenario, window);
    const double from = spaceTimeFrom(scenario, window);
    if (!(to > 0) || !std::isfinite(to)) problems.push_back({"to", "must be a positive time"});
    if (!(from >= 0 && from < to)) {
        problems.push_back({"from", "must be in [0, to) (is " + formatDouble(from) + ")"});
    }
    const std::string side = "must be 1.." + std::to_string(kMaxSpaceTimeSide);
    if (window.columns < 1 || window.columns > kMaxSpaceTimeSide) {
        problems.push_back({"columns", side});
    }
    if (window.rows < 1 || window.rows > kMaxSpaceTimeSide) problems.push_back({"rows", side});
    return problems;
}

SpaceTimeRun runSpaceTime(const Scenario& scenario, const SpaceTimeWindow& window,
                          const std::atomic<bool>* cancel, const SpaceTimeChunkSink& onChunk) {
    SpaceTimeRun run;
    run.to = spaceTimeTo(scenario, window);
    run.from = spaceTimeFrom(scenario, window);
    Scenario s = scenario;
    s.run.tauEnd = run.to;
    Simulator simulator(s);
    const double h = simulator.gridStep();
    const auto windowSamples =
        static_cast<std::size_t>(std::floor((run.to - run.from) / h + 1e-9)) + 1;
    run.grid = SpaceTimeAccumulator(s.size(), window.rows,
                                    samplesPerColumnFor(windowSamples, window.columns),
                                    run.from - 1e-9 * h);
    // The transient unsampled up to the grid sample before the window.
    const double before = std::floor(run.from / h - 1e-9) * h;
    if (before > 0) {
        std::vector<double> y;
        run.outcome = simulator.skipTo(before, y, cancel);
    }
    if (run.outcome.status == RunStatus::Finished) {
        run.outcome = simulator.advanceTo(
            run.to,
            [&](TraceChunkPtr chunk) {
                run.grid.add(*chunk);
                if (!onChunk) return;
                std::size_t first = 0;
                while (first < chunk->samples() && chunk->tau[first] < run.from - 1e-9 * h) {
                    ++first;
                }
                onChunk(*chunk, first);
            },
            cancel);
    }
    run.grid.finish();
    run.steps = simulator.stats().steps;
    return run;
}

std::string spaceTimeCsv(const SpaceTimeAccumulator& grid) {
    const std::size_t n = grid.n(), bins = grid.oscillatorBins();
    std::string text = "tau_from,tau_to";
    for (std::size_t b = 0; b < bins; ++b) {
        const std::size_t first = oscillatorBinFirst(n, bins, b) + 1;
        const std::size_t last = oscillatorBinFirst(n, bins, b + 1);
        text += ",X" + std::to_string(first);
        if (last > first) text += "-" + std::to_string(last);
    }
    text += "\n";
    for (const SpaceTimeColumn& column : grid.columns()) {
        text += formatDouble(column.tauFrom) + "," + formatDouble(column.tauTo);
        for (double x : column.X) text += "," + formatDouble(x);
        text += "\n";
    }
    return text;
}

}  // namespace chainlab
