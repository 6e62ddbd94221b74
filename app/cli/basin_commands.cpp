// basins and multistability: the attractors reached from a grid of initial states (core
// basins.hpp) and the number of attractors over a grid of two parameters (multistability.hpp),
// as CSV (one row per cell), JSON and a PNG through the figure plugin; progress on stderr and
// Ctrl+C as cancel, the cells done written.
#include <unistd.h>

#include <chrono>
#include <complex>
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "chainlab/batch/basin_cells.hpp"
#include "chainlab/batch/basins.hpp"
#include "chainlab/batch/multistability.hpp"
#include "chainlab/files/atomic_file.hpp"
#include "chainlab/model/parsed.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "distributed_jobs.hpp"
#include "figure_output.hpp"
#include "mpi_jobs.hpp"
#include "provenance.hpp"
#ifdef CHAINLAB_CLI_PLOTS
#include "figure_writers.hpp"
#endif

namespace chainlab::cli {

namespace {

// --periods, --check-every, --points, --max-cycle and the tolerances into the settings; their
// problems named by option.
void readAttractorOptions(const Options& options, AttractorSettings& s,
                          std::vector<Problem>& problems) {
    const auto integer = [&](const char* name, int& into) {
        if (const auto v = options.integer(name, problems)) {
            into = static_cast<int>(std::clamp<long>(*v, -1, 1L << 30));
        }
    };
    const auto number = [&](const char* name, double& into) {
        if (const auto v = options.number(name, problems)) into = *v;
    };
    integer("periods", s.maxPeriods);
    integer("check-every", s.checkEvery);
    integer("points", s.points);
    integer("max-cycle", s.maxCycle);
    number("settle-tolerance", s.settleTolerance);
    number("match-tolerance", s.matchTolerance);
    number("divergence-bound", s.divergenceBound);
    number("extrapolation-tolerance", s.extrapolationTolerance);
}

// The core's field names as the options that set them.
Problem asOption(const Problem& p) {
    static const std::vector<std::pair<std::string, std::string>> names{
        {"x", "--x"},
        {"y", "--y"},
        {"max_periods", "--periods"},
        {"check_every", "--check-every"},
        {"points", "--points"},
        {"max_cycle", "--max-cycle"},
        {"settle_tolerance", "--settle-tolerance"},
        {"match_tolerance", "--match-tolerance"},
        {"divergence_bound", "--divergence-bound"},
        {"extrapolation_tolerance", "--extrapolation-tolerance"},
        {"recurrence_radius", "--recurrence-radius"},
        {"recurrence_periods", "--recurrence-periods"},
        {"linearity_tolerance", "--linearity-tolerance"},
        {"scout_stride", "--scout-stride"},
        {"starts", "--starts"},
        {"box_x", "--box-x"},
        {"box_v", "--box-v"}};
    for (const auto& [field, option] : names) {
        if (p.field == field) return {option, p.message};
    }
    return p;
}

bool readAxes(const Options& options, SweepAxis& x, SweepAxis& y, std::vector<Problem>& problems) {
    bool ok = true;
    for (const char* name : {"x", "y"}) {
        if (!options.has(name)) {
            problems.push_back({std::string("--") + name, "needs NAME:FROM:TO:STEP or NAME=V1,V2"});
            ok = false;
            continue;
        }
        const Parsed<SweepAxis> axis = parseAxisSpec(options.get(name));
        if (axis.ok()) (name[0] == 'x' ? x : y) = *axis.value;
        for (const Problem& p : axis.problems) {
            problems.push_back({std::string("--") + name, p.message});
            ok = false;
        }
    }
    return ok;
}

// A live progress line on a terminal, one every few seconds into a log.
class ProgressLine {
  public:
    ProgressLine(const char* label, bool quiet)
        : label_(label),
          quiet_(quiet),
          tty_(isatty(2) != 0),
          last_(std::chrono::steady_clock::now() - std::chrono::seconds(10)) {}
    void operator()(const BatchProgress& p, const char* unit) {
        if (quiet_) return;
        const auto now = std::chrono::steady_clock::now();
        if (p.done != p.total && now - last_ < std::chrono::milliseconds(tty_ ? 100 : 5000)) {
            return;
        }
        last_ = now;
        std::fprintf(stderr, "%s%s: %zu/%zu %s (%zu failed), %.1f s elapsed, ~%.1f s left%s",
                     tty_ ? "\r" : "", label_, p.done, p.total, unit, p.failed, p.elapsedSeconds,
                     p.remainingSeconds, tty_ ? "   " : "\n");
        std::fflush(stderr);
    }
    void end() const {
        if (!quiet_ && tty_) std::fprintf(stderr, "\n");
    }

  private:
    const char* label_;
    bool quiet_, tty_;
    std::chrono::steady_clock::time_point last_;
};

#ifdef CHAINLAB_CLI_PLOTS
ui::FigureOptions figureOptionsOf(const PngRequest& png) {
    ui::FigureOptions options;
    options.width = png.width;
    options.height = png.height;
    return options;
}
#endif

bool writeBasinFigure(const PngRequest& png, const BasinMap& map, std::string& error) {
#ifdef CHAINLAB_CLI_PLOTS
    const FigureWriters* writers = figureWriters(&error);
    return writers != nullptr &&
           writers->writeBasinPng(map, figureOptionsOf(png), png.path, &error);
#else
    (void)png, (void)map;
    error = "PNG output needs the GUI build (CHAINLAB_BUILD_GUI=ON)";
    return false;
#endif
}

bool writeMultistabilityFigure(const PngRequest& png, const MultistabilityMap& map,
                               std::string& error) {
#ifdef CHAINLAB_CLI_PLOTS
    const FigureWriters* writers = figureWriters(&error);
    return writers != nullptr &&
           writers->writeMultistabilityPng(map, figureOptionsOf(png), png.path, &error);
#else
    (void)png, (void)map;
    error = "PNG output needs the GUI build (CHAINLAB_BUILD_GUI=ON)";
    return false;
#endif
}

// The shot orbit of a periodic attractor: "stable 0.9919" (its largest |μ|), "unstable ...",
// "no match" (converged elsewhere), "failed" or "-" (not shot).
std::string orbitColumn(const Attractor& a) {
    const AttractorOrbit& o = a.orbit;
    if (a.kind != AttractorKind::Periodic || (!o.converged && o.message.empty())) return "-";
    if (!o.converged) return "failed";
    if (!o.matched) return "no match";
    char text[48];
    std::snprintf(text, sizeof text, "%s %.4f", o.stable ? "stable" : "unstable",
                  o.multipliers.empty() ? 0.0 : std::abs(o.multipliers.front()));
    return text;
}

void printAttractors(const BasinMap& map) {
    std::printf("%-12s %-12s %6s %8s %9s %-16s %s\n", "attractor", "kind", "period", "cells",
                "fraction", "orbit |mu|max", "amplitude X_1..X_n");
    for (const Attractor& a : map.attractors) {
        std::printf("%-12s %-12s %6d %8zu %9.4f %-16s", a.label.c_str(), attractorKindName(a.kind),
                    a.period, a.cells, a.fraction, orbitColumn(a).c_str());
        for (double v : a.amplitude) std::printf(" %.6g", v);
        std::printf("\n");
    }
}

// --shard K/N: this shard's cells to their verdicts, written for `merge`.
int runBasinShard(const BasinMapDefinition& definition, const Shard& shard, int threads, bool quiet,
                  const Options& options) {
    const std::vector<std::size_t> cells = shardCells(definition.cellCount(), shard);
    const std::string label = "basins shard " + options.get("shard");
    ProgressLine progress(label.c_str(), quiet);
    BasinOptions run;
    run.threads = threads;
    run.cancel = &interruptFlag();
    run.onCell = [&](std::size_t, const BatchProgress& p) { progress(p, "cells"); };
    BasinCellVerdicts verdicts;
    {
        const InterruptGuard guard;
        verdicts = runBasinCells(definition, cells, run);
    }
    progress.end();
    std::string error;
    if (!writeJsonWithProvenance(options.get("json"),
                                 basinShardToJson(definition, shard, cells, verdicts),
                                 definition.base, &error, 1)) {
        return reportProblems({{"--json", error}});
    }
    return interrupted() ? 130 : kExitOk;
}

}  // namespace

int basinsCommand(const Options& options) {
    std::vector<Problem> problems;
    const std::optional<Scenario> scenario = loadScenario(options, problems);
    BasinMapDefinition definition;
    if (scenario) definition.base = *scenario;
    const bool axesOk = readAxes(options, definition.x, definition.y, problems);
    readAttractorOptions(options, definition.settings, problems);
    definition.settings.shootOrbits = !options.has("no-orbits");
    AttractorSettings& settings = definition.settings;
    if (const auto v = options.number("recurrence-radius", problems))
        settings.recurrenceRadius = *v;
    if (const auto v = options.integer("recurrence-periods", problems)) {
        settings.recurrencePeriods = static_cast<int>(std::clamp<long>(*v, -1, 1L << 30));
    }
    if (const auto v = options.number("linearity-tolerance", problems)) {
        settings.linearityTolerance = *v;
    }
    if (const auto v = options.integer("scout-stride", problems)) {
        settings.scoutStride = static_cast<int>(std::clamp<long>(*v, -1, 1L << 30));
    }
    const long threads = options.integer("threads", problems).value_or(0);
    if (threads < 0 || threads > 1024) problems.push_back({"--threads", "must be 0..1024"});
    const std::optional<PngRequest> png = readPngRequest(options, problems);
    if (!options.has("csv") && !options.has("json") && !png) {
        problems.push_back({"--csv", "give at least one of --csv, --json, --png"});
    }
    if (!scenario) return reportProblems(problems);
    if (axesOk) {
        for (const Problem& p : validateBasinMap(definition)) problems.push_back(asOption(p));
    }
    std::optional<Shard> shard;
    if (options.has("shard")) {
        const Parsed<Shard> parsed = parseShard(options.get("shard"));
        for (const Problem& p : parsed.problems) problems.push_back({"--shard", p.message});
        if (parsed.ok()) shard = *parsed.value;
        if (!options.has("json")) {
            problems.push_back({"--json", "a shard needs --json (chainlab-cli merge reads it)"});
        }
        if (options.has("csv") || png) {
            problems.push_back({"--shard", "writes only --json; merge writes the CSV and PNG"});
        }
        const MpiJobs* mpi = mpiJobs();
        if (mpi != nullptr && mpi->size > 1) {
            problems.push_back({"--shard", "is for separate jobs; under mpirun give no shard"});
        }
    }
    if (!checkOutputs(options, {"csv", "json"}, problems)) return reportProblems(problems);

    const bool quiet = options.has("quiet");
    if (shard) return runBasinShard(definition, *shard, static_cast<int>(threads), quiet, options);
    ProgressLine progress("basins", quiet);
    BasinOptions run;
    run.threads = static_cast<int>(threads);
    run.cancel = &interruptFlag();
    run.onCell = [&](std::size_t, const BatchProgress& p) { progress(p, "cells"); };
    BasinMap map;
    {
        const InterruptGuard guard;
        const MpiJobs* mpi = mpiJobs();
        std::string lost;
        map = mpi != nullptr && mpi->size > 1 ? runBasinMapOverRanks(*mpi, definition, run, lost)
                                              : runBasinMap(definition, run);
        if (!lost.empty()) std::fprintf(stderr, "basins: %s\n", lost.c_str());
    }
    progress.end();
    if (!quiet) {
        std::fprintf(stderr, "basins: %zu cells, %zu cancelled in %.2f s with %d threads\n",
                     map.cells.size(), map.cancelledCells(), map.wallSeconds, map.threads);
        printAttractors(map);
    }
    std::string error;
    // What was computed is written, also after Ctrl+C (those cells say "cancelled").
    if (options.has("csv") && !writeFileAtomically(options.get("csv"), basinCsv(map), &error)) {
        return reportProblems({{"--csv", error}});
    }
    if (options.has("json") && !writeJsonWithProvenance(options.get("json"), basinMapToJson(map),
                                                        map.definition.base, &error, 1)) {
        return reportProblems({{"--json", error}});
    }
    if (png && !writeBasinFigure(*png, map, error)) return reportProblems({{"--png", error}});
    if (interrupted()) return 130;
    return kExitOk;
}

int multistabilityCommand(const Options& options) {
    std::vector<Problem> problems;
    const std::optional<Scenario> scenario = loadScenario(options, problems);
    MultistabilityDefinition definition;
    if (scenario) definition.base = *scenario;
    const bool axesOk = readAxes(options, definition.x, definition.y, problems);
    readAttractorOptions(options, definition.settings, problems);
    if (const auto v = options.integer("starts", problems)) {
        definition.starts = static_cast<int>(std::clamp<long>(*v, -1, 1L << 30));
    }
    if (options.has("seed")) {
        const std::string text = options.get("seed");
        char* end = nullptr;
        const unsigned long long seed = std::strtoull(text.c_str(), &end, 10);
        if (text.empty() || end == nullptr || *end != '\0' || text[0] == '-') {
            problems.push_back({"--seed", "must be a whole number ≥ 0 (is \"" + text + "\")"});
        } else {
            definition.seed = seed;
        }
    }
    if (const auto v = options.number("box-x", problems)) definition.boxX = *v;
    if (const auto v = options.number("box-v", problems)) definition.boxV = *v;
    const long threads = options.integer("threads", problems).value_or(0);
    if (threads < 0 || threads > 1024) problems.push_back({"--threads", "must be 0..1024"});
    const std::optional<PngRequest> png = readPngRequest(options, problems);
    if (!options.has("csv") && !options.has("json") && !png) {
        problems.push_back({"--csv", "give at least one of --csv, --json, --png"});
    }
    if (!scenario) return reportProblems(problems);
    if (axesOk) {
        for (const Problem& p : validateMultistability(definition)) {
            problems.push_back(asOption(p));
        }
    }
    if (!checkOutputs(options, {"csv", "json"}, problems)) return reportProblems(problems);

    const bool quiet = options.has("quiet");
    ProgressLine progress("multistability", quiet);
    MultistabilityOptions run;
    run.threads = static_cast<int>(threads);
    run.cancel = &interruptFlag();
    run.onRun = [&](const BatchProgress& p) { progress(p, "runs"); };
    MultistabilityMap map;
    {
        const InterruptGuard guard;
        map = runMultistability(definition, run);
    }
    progress.end();
    std::size_t failed = 0;
    const MultistabilityCell* firstFailed = nullptr;
    for (const MultistabilityCell& c : map.cells) {
        if (c.status != CellStatus::Failed) continue;
        ++failed;
        if (firstFailed == nullptr) firstFailed = &c;
    }
    if (!quiet) {
        std::fprintf(stderr,
                     "multistability: %zu cells (%zu failed), up to %zu attractors, in %.2f s "
                     "with %d threads\n",
                     map.cells.size(), failed, map.maxAttractors(), map.wallSeconds, map.threads);
    }
    std::string error;
    if (options.has("csv") &&
        !writeFileAtomically(options.get("csv"), multistabilityCsv(map), &error)) {
        return reportProblems({{"--csv", error}});
    }
    if (options.has("json") &&
        !writeJsonWithProvenance(options.get("json"), multistabilityToJson(map),
                                 map.definition.base, &error, 1)) {
        return reportProblems({{"--json", error}});
    }
    if (png && !writeMultistabilityFigure(*png, map, error)) {
        return reportProblems({{"--png", error}});
    }
    if (firstFailed != nullptr) {
        std::cerr << "chainlab-cli: first failed cell: " << firstFailed->message << "\n";
    }
    if (interrupted()) return 130;
    return failed == map.cells.size() && !map.cells.empty() ? kExitSolverFailed : kExitOk;
}

}  // namespace chainlab::cli
