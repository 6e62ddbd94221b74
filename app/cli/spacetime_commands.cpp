// spacetime: X_i(τ) of one run over a τ window as a heat map (core spacetime.hpp): the grid
// decimated to the figure's pixels as CSV and PNG, the full-resolution window as HDF5.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "chainlab/analyse/spacetime_run.hpp"
#include "chainlab/files/atomic_file.hpp"
#include "chainlab/files/scenario_json.hpp"
#include "chainlab/integrate/simulate.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "figure_output.hpp"
#include "hdf5_writers.hpp"

#ifndef CHAINLAB_VERSION
#define CHAINLAB_VERSION "0.0.0"
#endif

namespace chainlab::cli {

H5Attributes traceAttributes(const Scenario& scenario) {
    return {{"scenario", scenarioToJson(scenario).dump()},
            {"chainlab_version", CHAINLAB_VERSION},
            {"columns", "tau (K), X0 (K), X (K x n), V (K x n): sample k, oscillator i-1"}};
}

int spaceTimeCommand(const Options& options) {
    InterruptGuard guard;
    std::vector<Problem> problems;
    std::optional<Scenario> scenario = loadScenario(options, problems);
    const std::optional<PngRequest> png = readPngRequest(options, problems);
    std::string h5Missing;
    const Hdf5Writers* h5Writers = options.has("h5") ? hdf5Writers(&h5Missing) : nullptr;
    if (options.has("h5") && h5Writers == nullptr) problems.push_back({"--h5", h5Missing});
    if (!options.has("csv") && !options.has("h5") && !png) {
        problems.push_back({"--png", "give --png, --csv or --h5: the command writes nothing else"});
    }
    if (!scenario) return reportProblems(problems);
    Scenario& s = *scenario;
    SpaceTimeWindow window;
    window.to = options.number("to", problems);
    window.from = options.number("from", problems);
    // The grid: the figure's pixels when there is one, else the window's default.
    const auto side = [&](const char* name, long fallback, std::size_t& into) {
        const long v = options.integer(name, problems).value_or(fallback);
        if (v < 1 || v > static_cast<long>(kMaxSpaceTimeSide)) {
            problems.push_back(
                {std::string("--") + name, "must be 1.." + std::to_string(kMaxSpaceTimeSide)});
        } else {
            into = static_cast<std::size_t>(v);
        }
    };
    side("columns", png ? png->width : static_cast<long>(window.columns), window.columns);
    side("rows", png ? png->height : static_cast<long>(window.rows), window.rows);
    if (problems.empty()) {
        for (const Problem& p : validateSpaceTime(s, window)) {
            problems.push_back({"--" + p.field, p.message});
        }
    }
    if (!problems.empty() || !checkOutputs(options, {"csv", "h5"}, problems)) {
        return reportProblems(problems);
    }
    s.run.tauEnd = spaceTimeTo(s, window);
    const std::size_t n = s.size();
    const double from = spaceTimeFrom(s, window), to = s.run.tauEnd;
    const auto start = std::chrono::steady_clock::now();
    std::string error;
    std::unique_ptr<TraceFileWriter> h5;
    if (options.has("h5")) {
        h5 = h5Writers->traceWriter(options.get("h5"), n, traceAttributes(s));
        if (!h5->open(&error)) return reportProblems({{"--h5", error}});
    }
    const SpaceTimeRun run =
        runSpaceTime(s, window, &interruptFlag(), [&](const TraceChunk& chunk, std::size_t first) {
            if (h5) h5->write(chunk, first);
        });
    const SpaceTimeAccumulator& grid = run.grid;
    const RunOutcome& outcome = run.outcome;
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
            static_cast<unsigned long long>(run.steps), seconds);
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
