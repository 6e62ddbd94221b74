// sweep and map: a scenario run over one parameter or a grid of two (core sweep.hpp), written as
// CSV (one row per cell), JSON (definition + results, reloadable) and optionally a PNG drawn by
// the GUI's plot classes offscreen.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "chainlab/batch/sweep.hpp"
#include "chainlab/batch/sweep_shards.hpp"
#include "chainlab/files/atomic_file.hpp"
#include "chainlab/files/sweep_files.hpp"
#include "chainlab/model/parsed.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "distributed_jobs.hpp"
#include "hdf5_writers.hpp"
#include "mpi_jobs.hpp"
#include "provenance.hpp"
#ifdef CHAINLAB_CLI_PLOTS
#include "figure_writers.hpp"
#endif

#ifndef CHAINLAB_VERSION
#define CHAINLAB_VERSION "0.0.0"
#endif

namespace chainlab::cli {

namespace {

std::string duration(double seconds) {
    char buffer[32];
    if (seconds < 120)
        std::snprintf(buffer, sizeof buffer, "%.1f s", seconds);
    else if (seconds < 7200)
        std::snprintf(buffer, sizeof buffer, "%.1f min", seconds / 60);
    else
        std::snprintf(buffer, sizeof buffer, "%.1f h", seconds / 3600);
    return buffer;
}

}  // namespace

SweepRunReport runSweepWithProgress(const SweepDefinition& definition, int threads, bool quiet,
                                    const std::string& label,
                                    const std::vector<std::size_t>& cells) {
    SweepOptions options;
    options.threads = threads;
    options.cells = cells;
    options.cancel = &interruptFlag();
    const bool tty = isatty(2) != 0;
    auto lastPrint = std::chrono::steady_clock::now() - std::chrono::seconds(10);
    options.onCell = [&](std::size_t, const SweepCell&, const SweepProgress& p) {
        if (quiet) return;
        const auto now = std::chrono::steady_clock::now();
        // A terminal gets a live line; a log file one line every few seconds.
        if (p.done != p.total && now - lastPrint < std::chrono::milliseconds(tty ? 100 : 5000)) {
            return;
        }
        lastPrint = now;
        std::fprintf(stderr, "%s%s: %zu/%zu cells (%zu failed), %s elapsed, ~%s left   %s",
                     tty ? "\r" : "", label.c_str(), p.done, p.total, p.failed,
                     duration(p.elapsedSeconds).c_str(), duration(p.remainingSeconds).c_str(),
                     tty ? "" : "\n");
        std::fflush(stderr);
    };
    SweepRunReport report;
    {
        const InterruptGuard guard;
        const MpiJobs* mpi = mpiJobs();
        if (mpi != nullptr && mpi->size > 1 && cells.empty()) {
            std::string lost;
            report.result = runSweepOverRanks(*mpi, definition, options, lost);
            if (!lost.empty()) std::fprintf(stderr, "%s: %s\n", label.c_str(), lost.c_str());
        } else {
            report.result = runSweep(definition, options);
        }
    }
    report.interrupted = interrupted();
    if (!quiet) {
        if (tty) std::fprintf(stderr, "\n");
        const MpiJobs* mpi = mpiJobs();
        const std::string ranks = mpi != nullptr && mpi->size > 1 && cells.empty()
                                      ? " on each of " + std::to_string(mpi->size) + " ranks"
                                      : "";
        std::fprintf(
            stderr, "%s: %zu ok, %zu failed, %zu cancelled in %s with %d threads%s\n",
            label.c_str(), report.result.count(CellStatus::Ok),
            report.result.count(CellStatus::Failed), report.result.count(CellStatus::Cancelled),
            duration(report.result.wallSeconds).c_str(), report.result.threads, ranks.c_str());
    }
    for (const SweepCell& c : report.result.cells) {
        if (c.status == CellStatus::Failed) {
            report.firstFailure = c.message;
            break;
        }
    }
    return report;
}

bool writePng(const SweepResult& result, const std::string& path, const std::string& quantity,
              const std::string& title, std::string& error) {
#ifdef CHAINLAB_CLI_PLOTS
    const FigureWriters* writers = figureWriters(&error);
    if (writers == nullptr) return false;
    ui::FigureOptions figure;
    if (!writers->sweepQuantityFromName(quantity, figure.quantity)) {
        error = "unknown quantity \"" + quantity +
                "\" (dtau_max, r_max, amplitude, range, dtau_max_neighbour, r_max_neighbour, "
                "period)";
        return false;
    }
    figure.title = title.empty() ? writers->sweepFigureTitle(result.definition) : title;
    return result.definition.isMap() ? writers->writeMapPng(result, figure, path, &error)
                                     : writers->writeSweepPng(result, figure, path, &error);
#else
    (void)result, (void)path, (void)quantity, (void)title;
    error = "PNG output needs the GUI build (CHAINLAB_BUILD_GUI=ON)";
    return false;
#endif
}

namespace {

bool writeSweepH5File(const std::string& path, const SweepResult& result, std::string& error) {
    const Hdf5Writers* writers = hdf5Writers(&error);
    return writers != nullptr &&
           writers->writeSweep(path, result, {{"chainlab_version", CHAINLAB_VERSION}}, &error);
}

// --load FILE: a saved result (JSON) written again as CSV / PNG, nothing recomputed.
int writeSaved(const Options& options) {
    const Parsed<SweepResult> loaded = loadSweepResultFile(options.get("load"));
    if (!loaded.ok()) return reportProblems(loaded.problems);
    std::string error;
    if (options.has("csv") &&
        !writeFileAtomically(options.get("csv"), sweepCsv(*loaded.value), &error)) {
        return reportProblems({{"--csv", error}});
    }
    if (options.has("png") &&
        !writePng(*loaded.value, options.get("png"), options.get("plot", "dtau_max"), "", error)) {
        return reportProblems({{"--png", error}});
    }
    if (options.has("h5") && !writeSweepH5File(options.get("h5"), *loaded.value, error)) {
        return reportProblems({{"--h5", error}});
    }
    return kExitOk;
}

int runAndWrite(const Options& options, SweepDefinition definition,
                std::vector<Problem>& problems) {
    if (options.has("omega-from") &&
        !omegaRuleFromName(options.get("omega-from"), definition.omegaRule)) {
        problems.push_back({"--omega-from", "must be \"prediction\" (Eq. 35/29) or \"fixed\""});
    }
    if (options.has("oscillators")) {
        const auto list = parseOscillatorList(options.get("oscillators"));
        if (list.ok()) definition.oscillators = *list.value;
        problems.insert(problems.end(), list.problems.begin(), list.problems.end());
    }
    const long threads = options.integer("threads", problems).value_or(0);
    if (threads < 0 || threads > 1024) problems.push_back({"--threads", "must be 0..1024"});
    if (const auto periods = options.integer("lyapunov-periods", problems)) {
        definition.lyapunovPeriods = static_cast<int>(std::clamp<long>(*periods, -1, 1L << 30));
    }
    if (!options.has("csv") && !options.has("json") && !options.has("png") && !options.has("h5")) {
        problems.push_back({"--csv", "give at least one of --csv, --json, --png, --h5"});
    }
    std::vector<std::size_t> cells;  // empty: all
    if (options.has("shard")) {
        const Parsed<Shard> shard = parseShard(options.get("shard"));
        for (const Problem& p : shard.problems) problems.push_back({"--shard", p.message});
        if (shard.ok()) {
            cells = shardCells(definition.cellCount(), *shard.value);
            if (cells.empty()) problems.push_back({"--shard", "this shard has no cells"});
            if (!options.has("json")) {
                problems.push_back(
                    {"--json", "a shard needs --json (chainlab-cli merge reads it)"});
            }
            const MpiJobs* mpi = mpiJobs();
            if (mpi != nullptr && mpi->size > 1) {
                problems.push_back({"--shard", "is for separate jobs; under mpirun give no shard"});
            }
        }
    }
    std::string h5Missing;
    if (options.has("h5") && hdf5Writers(&h5Missing) == nullptr) {
        problems.push_back({"--h5", h5Missing});
    }
#ifndef CHAINLAB_CLI_PLOTS
    if (options.has("png")) problems.push_back({"--png", "needs the GUI build of ChainLab"});
#endif
    if (problems.empty()) {
        for (const Problem& p : validateSweep(definition)) {
            problems.push_back({p.field == "param" || p.field == "x" || p.field == "y"
                                    ? "--" + p.field
                                : p.field == "lyapunov_periods" ? "--lyapunov-periods"
                                                                : p.field,
                                p.message});
        }
    }
    checkOutputs(options, {"csv", "json", "png", "h5"}, problems);
    if (!problems.empty()) return reportProblems(problems);
    const SweepRunReport report =
        runSweepWithProgress(definition, static_cast<int>(threads), false,
                             std::string(definition.isMap() ? "map" : "sweep") +
                                 (options.has("shard") ? " shard " + options.get("shard") : ""),
                             cells);
    const SweepResult& result = report.result;
    std::string error;
    // What was computed is written, also after Ctrl+C (those cells say "cancelled").
    if (options.has("csv") && !writeFileAtomically(options.get("csv"), sweepCsv(result), &error)) {
        return reportProblems({{"--csv", error}});
    }
    if (options.has("json") &&
        !writeJsonWithProvenance(options.get("json"), sweepResultToJson(result),
                                 result.definition.base, &error, 1)) {
        return reportProblems({{"--json", error}});
    }
    if (options.has("png") &&
        !writePng(result, options.get("png"), options.get("plot", "dtau_max"), "", error)) {
        return reportProblems({{"--png", error}});
    }
    if (options.has("h5") && !writeSweepH5File(options.get("h5"), result, error)) {
        return reportProblems({{"--h5", error}});
    }
    if (!report.firstFailure.empty()) {
        std::cerr << "chainlab-cli: first failed cell: " << report.firstFailure << "\n";
    }
    if (report.interrupted) return 130;
    return result.count(CellStatus::Ok) == 0 && !result.cells.empty() ? kExitSolverFailed : kExitOk;
}

}  // namespace

int sweepCommand(const Options& options) {
    if (options.has("load")) return writeSaved(options);
    std::vector<Problem> problems;
    const std::optional<Scenario> scenario = loadScenario(options, problems);
    SweepDefinition definition;
    if (scenario) definition.base = *scenario;
    if (!options.has("param")) problems.push_back({"--param", "name the swept parameter"});
    const std::string spec = axisSpec(options, problems);
    if (problems.empty()) {
        const Parsed<SweepAxis> axis = parseAxisSpec(spec);
        if (axis.ok()) definition.axes.push_back(*axis.value);
        for (const Problem& p : axis.problems) problems.push_back({"--param", p.message});
    }
    if (!scenario) return reportProblems(problems);
    return runAndWrite(options, definition, problems);
}

int mapCommand(const Options& options) {
    if (options.has("load")) return writeSaved(options);
    std::vector<Problem> problems;
    const std::optional<Scenario> scenario = loadScenario(options, problems);
    SweepDefinition definition;
    if (scenario) definition.base = *scenario;
    for (const char* name : {"x", "y"}) {
        if (!options.has(name)) {
            problems.push_back({std::string("--") + name, "needs NAME:FROM:TO:STEP or NAME=V1,V2"});
            continue;
        }
        const Parsed<SweepAxis> axis = parseAxisSpec(options.get(name));
        if (axis.ok()) definition.axes.push_back(*axis.value);
        for (const Problem& p : axis.problems) {
            problems.push_back({std::string("--") + name, p.message});
        }
    }
    if (!scenario) return reportProblems(problems);
    return runAndWrite(options, definition, problems);
}

}  // namespace chainlab::cli
