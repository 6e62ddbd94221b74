// spacetime: X_i(τ) of one run over a τ window as a heat map (core spacetime.hpp): the grid
// decimated to the figure's pixels as CSV and PNG, the full-resolution window as HDF5.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "chainlab/hdf5_output.hpp"
#include "chainlab/io.hpp"
#include "chainlab/simulate.hpp"
#include "chainlab/spacetime.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "figure_output.hpp"

#ifndef CHAINLAB_VERSION
#define CHAINLAB_VERSION "0.0.0"
#endif

namespace chainlab::cli {

namespace {

constexpr long kMaxGridSide = 8192;

// One row per τ column: its first and last sample time, then one value per oscillator bin,
// headed X<first>-<last> (1-based; X<i> for a bin of one oscillator).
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

}  // namespace

H5Attributes traceAttributes(const Scenario& scenario) {
    return {{"scenario", scenarioToJson(scenario).dump()},
            {"chainlab_version", CHAINLAB_VERSION},
            {"columns", "tau (K), X0 (K), X (K x n), V (K x n): sample k, oscillator i-1"}};
}

int spaceTimeCommand(const Arguments& args) {
    if (helpRequested("spacetime", args)) return kExitOk;
    InterruptGuard guard;
    Options options;
    std::vector<std::string> valued{"from", "to", "columns", "rows", "csv", "h5"};
    valued.insert(valued.end(), pngOptions().begin(), pngOptions().end());
    valued.insert(valued.end(), scenarioOptions().begin(), scenarioOptions().end());
    int code = kExitOk;
    if (!parseOrReport(options, args, valued, {"quiet"}, code)) return code;
    std::vector<Problem> problems;
    std::optional<Scenario> scenario = loadScenario(options, problems);
    const std::optional<PngRequest> png = readPngRequest(options, problems);
    if (options.has("h5") && !hdf5Available()) problems.push_back({"--h5", kNoHdf5Message});
    if (!options.has("csv") && !options.has("h5") && !png) {
        problems.push_back({"--png", "give --png, --csv or --h5: the command writes nothing else"});
    }
    if (!scenario) return reportProblems(problems);
    Scenario& s = *scenario;
    const double period = s.excitation.period();
    const double to = options.number("to", problems).value_or(s.run.tauEnd);
    const double from = options.number("from", problems)
                            .value_or(std::max(0.0, to - s.analysis.windowPeriods * period));
    if (!(to > 0) || !std::isfinite(to)) problems.push_back({"--to", "must be a positive time"});
    if (!(from >= 0 && from < to)) {
        problems.push_back({"--from", "must be in [0, --to) (is " + std::to_string(from) + ")"});
    }
    // The grid: the figure's pixels when there is one, else 800 × 600.
    const long columns = options.integer("columns", problems).value_or(png ? png->width : 800);
    const long rows = options.integer("rows", problems).value_or(png ? png->height : 600);
    if (columns < 1 || columns > kMaxGridSide) problems.push_back({"--columns", "must be 1..8192"});
    if (rows < 1 || rows > kMaxGridSide) problems.push_back({"--rows", "must be 1..8192"});
    if (!problems.empty() || !checkOutputs(options, {"csv", "h5"}, problems)) {
        return reportProblems(problems);
    }
    s.run.tauEnd = to;
    const std::size_t n = s.size();
    const auto start = std::chrono::steady_clock::now();
    Simulator simulator(s);
    const double h = simulator.gridStep();
    const auto windowSamples = static_cast<std::size_t>(std::floor((to - from) / h + 1e-9)) + 1;
    SpaceTimeAccumulator grid(n, static_cast<std::size_t>(rows),
                              samplesPerColumnFor(windowSamples, static_cast<std::size_t>(columns)),
                              from - 1e-9 * h);
    std::string error;
    std::optional<TraceH5Writer> h5;
    if (options.has("h5")) {
        h5.emplace(options.get("h5"), n, traceAttributes(s));
        if (!h5->open(&error)) return reportProblems({{"--h5", error}});
    }
    // The transient unsampled up to the grid sample before the window.
    RunOutcome outcome;
    const double before = std::floor(from / h - 1e-9) * h;
    if (before > 0) {
        std::vector<double> y;
        outcome = simulator.skipTo(before, y, &interruptFlag());
    }
    if (outcome.status == RunStatus::Finished) {
        outcome = simulator.advanceTo(
            to,
            [&](TraceChunkPtr chunk) {
                grid.add(*chunk);
                if (!h5) return;
                std::size_t first = 0;
                while (first < chunk->samples() && chunk->tau[first] < from - 1e-9 * h) ++first;
                h5->write(*chunk, first);
            },
            &interruptFlag());
    }
    grid.finish();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // What was computed is written whatever happened.
    if (h5 && !h5->commit(&error)) return reportProblems({{"--h5", error}});
    if (options.has("csv") &&
        !writeFileAtomically(options.get("csv"), spaceTimeCsv(grid), &error)) {
        return reportProblems({{"--csv", error}});
    }
    if (png && !grid.columns().empty() && !writeSpaceTimeFigure(*png, s, grid, error)) {
        return reportProblems({{"--png", error}});
    }
    if (!options.has("quiet")) {
        std::printf(
            "space-time X_i(τ), n = %zu, τ ∈ [%g, %g]: %zu τ columns of %zu samples × %zu "
            "oscillator bins of ~%zu, %llu steps, %.3f s\n",
            n, from, std::min(to, outcome.tau), grid.columns().size(), grid.samplesPerColumn(),
            grid.oscillatorBins(), (n + grid.oscillatorBins() - 1) / grid.oscillatorBins(),
            static_cast<unsigned long long>(simulator.stats().steps), seconds);
    }
    if (outcome.status == RunStatus::Failed) {
        std::cerr << "chainlab-cli: solver failed: " << outcome.message
                  << " (data up to τ = " << outcome.tau << " written)\n";
        return kExitSolverFailed;
    }
    if (outcome.status == RunStatus::Cancelled) {
        std::cerr << "chainlab-cli: interrupted at τ = " << outcome.tau << "\n";
        return 130;
    }
    return kExitOk;
}

}  // namespace chainlab::cli
