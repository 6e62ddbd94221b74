// section and bifurcation: the stroboscopic (Poincaré) section of one run and its response
// class (core section.hpp), and the sections over a range of one parameter swept up and down
// (core bifurcation.hpp), as CSV, JSON and PNG.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "chainlab/analyse/lyapunov.hpp"
#include "chainlab/analyse/section.hpp"
#include "chainlab/batch/bifurcation.hpp"
#include "chainlab/files/atomic_file.hpp"
#include "chainlab/files/scenario_json.hpp"
#include "chainlab/files/trace_csv.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "distributed_jobs.hpp"
#include "figure_output.hpp"
#include "mpi_jobs.hpp"
#include "provenance.hpp"

namespace chainlab::cli {

namespace {

// --transient-periods, --periods, --phase, --tolerance into the settings.
void readSectionOptions(const Options& options, SectionSettings& section,
                        ClassificationSettings& classification, std::vector<Problem>& problems) {
    if (const auto p = options.integer("transient-periods", problems)) {
        section.transientPeriods = static_cast<int>(std::clamp<long>(*p, -1, 1L << 30));
    }
    if (const auto k = options.integer("periods", problems)) {
        section.periods = static_cast<int>(std::clamp<long>(*k, -1, 1L << 30));
    }
    if (const auto phase = options.number("phase", problems)) section.phase = *phase;
    if (const auto tolerance = options.number("tolerance", problems)) {
        classification.tolerance = *tolerance;
        if (!(*tolerance > 0)) problems.push_back({"--tolerance", "must be positive"});
    }
    for (const Problem& p : validateSectionSettings(section)) {
        std::string option = p.field;
        std::replace(option.begin(), option.end(), '_', '-');
        problems.push_back({"--" + option, p.message});
    }
}

std::string sectionCsv(const StroboscopicSection& section) {
    std::string text = "k,tau";
    for (std::size_t i = 1; i <= section.n; ++i) text += ",X" + std::to_string(i);
    for (std::size_t i = 1; i <= section.n; ++i) text += ",V" + std::to_string(i);
    text += "\n";
    for (std::size_t k = 0; k < section.points(); ++k) {
        text += std::to_string(k) + "," + formatDouble(section.tau[k]);
        for (std::size_t i = 0; i < section.n; ++i) text += "," + formatDouble(section.X(k, i));
        for (std::size_t i = 0; i < section.n; ++i) text += "," + formatDouble(section.V(k, i));
        text += "\n";
    }
    return text;
}

}  // namespace

int sectionCommand(const Options& options) {
    InterruptGuard guard;
    std::vector<Problem> problems;
    const std::optional<Scenario> scenario = loadScenario(options, problems);
    SectionSettings settings;
    ClassificationSettings classification;
    readSectionOptions(options, settings, classification, problems);
    const long lyapunovPeriods = options.integer("lyapunov-periods", problems).value_or(0);
    if (lyapunovPeriods < 0 || lyapunovPeriods > 1000000) {
        problems.push_back({"--lyapunov-periods", "must be between 0 (off) and 1e6"});
    }
    const std::optional<PngRequest> png = readPngRequest(options, problems);
    if (options.has("oscillators") && !png) {
        problems.push_back({"--oscillators", "chooses what --png draws (the CSV has them all)"});
    }
    const std::vector<std::size_t> drawn =
        scenario && png ? figureOscillators(options, scenario->size(), problems)
                        : std::vector<std::size_t>{};
    if (!scenario || !checkOutputs(options, {"csv", "json"}, problems))
        return reportProblems(problems);
    const auto start = std::chrono::steady_clock::now();
    const StroboscopicSection section = stroboscopicSection(*scenario, settings, &interruptFlag());
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ResponseClassification response = classifyResponse(section, classification);
    // The section's end state is a whole number of periods on: the exponent continues its run.
    if (lyapunovPeriods > 0 && response.kind != ResponseKind::Periodic &&
        section.outcome.status == RunStatus::Finished) {
        const double lambda = largestExponentFrom(
            *scenario, section.endState, 0.0, static_cast<int>(lyapunovPeriods), &interruptFlag());
        if (std::isfinite(lambda)) applyLargestLyapunov(response, lambda, classification);
    }
    std::string error;
    if (options.has("csv") &&
        !writeFileAtomically(options.get("csv"), sectionCsv(section), &error)) {
        return reportProblems({{"--csv", error}});
    }
    if (options.has("json")) {
        nlohmann::json j = sectionSummaryToJson(section, settings, response);
        j["scenario"] = scenarioToJson(*scenario);
        j["wall_seconds"] = seconds;
        if (!writeJsonWithProvenance(options.get("json"), j, *scenario, &error)) {
            return reportProblems({{"--json", error}});
        }
    }
    if (png && !writeSectionFigure(*png, *scenario, section, response, drawn, error)) {
        return reportProblems({{"--png", error}});
    }
    if (!options.has("quiet")) {
        std::printf(
            "stroboscopic section, n = %zu, Ω = %.6g, τ_s = %g T after %d periods: %zu "
            "points, %llu steps, %.3f s\n",
            section.n, section.Omega, settings.phase, settings.transientPeriods, section.points(),
            static_cast<unsigned long long>(section.outcome.stats.steps), seconds);
        std::printf("response: %s (mismatch %.3g of the amplitude scale %.4g; tolerance %.3g)\n",
                    responseLabel(response).c_str(), response.mismatch, response.scale,
                    response.tolerance);
        if (section.points() > 0) {
            const std::size_t last = section.points() - 1;
            std::printf("%4s %14s %14s   (last point, τ = %.6g)\n", "i", "X_i", "V_i",
                        section.tau[last]);
            for (std::size_t i = 0; i < section.n; ++i) {
                std::printf("%4zu %14.8g %14.8g\n", i + 1, section.X(last, i), section.V(last, i));
            }
        }
    }
    if (section.outcome.status == RunStatus::Failed) {
        std::cerr << "chainlab-cli: solver failed: " << section.outcome.message << "\n";
        return kExitSolverFailed;
    }
    return section.outcome.status == RunStatus::Cancelled ? 130 : kExitOk;
}

int bifurcationCommand(const Options& options) {
    InterruptGuard guard;
    std::vector<Problem> problems;
    const std::optional<Scenario> scenario = loadScenario(options, problems);
    BifurcationDefinition definition;
    if (scenario) definition.base = *scenario;
    readSectionOptions(options, definition.section, definition.classification, problems);
    if (!options.has("param")) problems.push_back({"--param", "name the swept parameter"});
    const std::string spec = axisSpec(options, problems);
    if (problems.empty()) {
        const Parsed<SweepAxis> axis = parseAxisSpec(spec);
        if (axis.ok()) {
            definition.parameter = axis.value->parameter;
            definition.values = axis.value->values;
        }
        for (const Problem& p : axis.problems) problems.push_back({"--param", p.message});
    }
    if (options.has("direction") &&
        !directionsFromName(options.get("direction"), definition.directions)) {
        problems.push_back({"--direction", "must be up, down or both"});
    }
    if (options.has("oscillators")) {
        const auto list = parseOscillatorList(options.get("oscillators"));
        if (list.ok()) definition.oscillators = *list.value;
        for (const Problem& p : list.problems) problems.push_back({"--oscillators", p.message});
    }
    const long threads = options.integer("threads", problems).value_or(0);
    if (threads < 0 || threads > 1024) problems.push_back({"--threads", "must be 0..1024"});
    const std::optional<PngRequest> png = readPngRequest(options, problems);
    if (!options.has("csv") && !options.has("json") && !png) {
        problems.push_back({"--csv", "give at least one of --csv, --json, --png"});
    }
    if (!scenario) return reportProblems(problems);
    if (problems.empty()) {
        for (const Problem& p : validateBifurcation(definition)) {
            const bool option =
                p.field == "param" || p.field == "values" || p.field == "oscillators";
            problems.push_back({option ? "--" + p.field : p.field, p.message});
        }
    }
    if (!checkOutputs(options, {"csv", "json"}, problems)) return reportProblems(problems);

    BifurcationOptions run;
    run.threads = static_cast<int>(threads);
    run.cancel = &interruptFlag();
    const bool quiet = options.has("quiet");
    const bool tty = isatty(2) != 0;
    auto lastPrint = std::chrono::steady_clock::now() - std::chrono::seconds(10);
    run.onCell = [&](const BifurcationCell&, const SweepProgress& p) {
        if (quiet) return;
        const auto now = std::chrono::steady_clock::now();
        if (p.done != p.total && now - lastPrint < std::chrono::milliseconds(tty ? 100 : 5000)) {
            return;
        }
        lastPrint = now;
        std::fprintf(stderr, "%sbifurcation: %zu/%zu cells (%zu failed), %.1f s elapsed%s",
                     tty ? "\r" : "", p.done, p.total, p.failed, p.elapsedSeconds,
                     tty ? "   " : "\n");
        std::fflush(stderr);
    };
    const MpiJobs* mpi = mpiJobs();
    std::string lost;
    const BifurcationResult result =
        mpi != nullptr && mpi->size > 1 && definition.directions == BifurcationDirections::Both
            ? runBifurcationOverRanks(*mpi, definition, run, lost)
            : runBifurcation(definition, run);
    if (!lost.empty()) std::cerr << "bifurcation: " << lost << "\n";
    if (!quiet) {
        if (tty) std::fprintf(stderr, "\n");
        std::fprintf(stderr,
                     "bifurcation: %zu ok, %zu failed, %zu cancelled in %.2f s with %d "
                     "threads\n",
                     result.count(CellStatus::Ok), result.count(CellStatus::Failed),
                     result.count(CellStatus::Cancelled), result.wallSeconds, result.threads);
    }
    std::string error;
    // What was computed is written, also after Ctrl+C (those cells say "cancelled").
    if (options.has("csv") &&
        !writeFileAtomically(options.get("csv"), bifurcationCsv(result), &error)) {
        return reportProblems({{"--csv", error}});
    }
    if (options.has("json") &&
        !writeJsonWithProvenance(options.get("json"), bifurcationResultToJson(result),
                                 definition.base, &error, 1)) {
        return reportProblems({{"--json", error}});
    }
    if (png && !writeBifurcationFigure(*png, result, error)) {
        return reportProblems({{"--png", error}});
    }
    const BifurcationCell* failed = nullptr;
    for (const auto* cells : {&result.upCells, &result.downCells}) {
        for (const BifurcationCell& c : *cells) {
            if (failed == nullptr && c.status == CellStatus::Failed) failed = &c;
        }
    }
    if (failed != nullptr) {
        std::cerr << "chainlab-cli: first failed cell (" << directionName(failed->direction) << ", "
                  << definition.parameter << " = " << failed->value << "): " << failed->message
                  << "\n";
    }
    if (interrupted()) return 130;
    return result.count(CellStatus::Ok) == 0 ? kExitSolverFailed : kExitOk;
}

}  // namespace chainlab::cli
