// simulate, slowflow, modes, response, presets.
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <deque>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "chainlab/analyse/analysis.hpp"
#include "chainlab/batch/batch.hpp"
#include "chainlab/files/atomic_file.hpp"
#include "chainlab/files/run_summary_json.hpp"
#include "chainlab/files/trace_csv.hpp"
#include "chainlab/integrate/process_heap.hpp"
#include "chainlab/integrate/simulate.hpp"
#include "chainlab/integrate/window_memory.hpp"
#include "chainlab/model/averaging.hpp"
#include "chainlab/model/modes.hpp"
#include "chainlab/model/predictions.hpp"
#include "chainlab/model/presets.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "figure_output.hpp"
#include "hdf5_writers.hpp"
#include "provenance.hpp"

namespace chainlab::cli {

namespace {

void printSummary(const Scenario& s, const SteadyStateSummary& summary, const RunOutcome& outcome,
                  double finalTau, double seconds) {
    std::printf("%s\n", s.title.empty() ? "ChainLab simulation" : s.title.c_str());
    std::printf(
        "n = %zu, a0 = %.4g, Ω = %.6g, τ ∈ [0, %g], friction %s; %s: %llu steps, %llu "
        "RHS evaluations, %.3f s\n",
        s.size(), s.excitation.a0, s.excitation.Omega, finalTau, s.friction.enabled ? "on" : "off",
        methodName(outcome.stats.method), static_cast<unsigned long long>(outcome.stats.steps),
        static_cast<unsigned long long>(outcome.stats.rhsEvaluations), seconds);
    if (!summary.valid) {
        std::printf("(run too short for the steady-state analysis: it needs %d + 1 periods)\n",
                    s.analysis.windowPeriods);
        return;
    }
    std::printf("steady state over the last %zu periods (Δτ_max as a fraction of T = 2π/Ω):\n",
                summary.windowSamples / static_cast<std::size_t>(s.run.samplesPerPeriod));
    std::printf("%4s %12s %12s %10s %11s %12s %12s  %s\n", "i", "amplitude", "harmonic",
                "Δτmax(X0)", "r_max(X0)", "ΔX (range)", "Δτmax(Xi-1)", "regime vs Xi-1");
    for (const OscillatorSummary& o : summary.oscillators) {
        std::printf("%4zu %12.5g %12.5g %10.4f %11.4g %12.5g %12.4f  %s\n", o.i, o.amplitude,
                    o.harmonicAmplitude, o.dtauMax, o.rMax, o.range, o.dtauMaxNeighbour,
                    regimeName(o.regime));
    }
    std::printf("chain regime: %s\n", regimeName(summary.chainRegime));
}

}  // namespace

int simulateCommand(const Options& options) {
    growHeapOnHugePages();
    // Before any output file exists: Ctrl+C then always ends in a consistent trace, never
    // in a leftover temporary file.
    InterruptGuard guard;
    std::vector<Problem> problems;
    const std::optional<Scenario> scenario = loadScenario(options, problems);
    const std::optional<PngRequest> png = readPngRequest(options, problems);
    std::string h5Missing;
    const Hdf5Writers* h5Writers = options.has("h5") ? hdf5Writers(&h5Missing) : nullptr;
    if (options.has("h5") && h5Writers == nullptr) problems.push_back({"--h5", h5Missing});
    if (!scenario || !checkOutputs(options, {"csv", "json", "h5"}, problems)) {
        return reportProblems(problems);
    }
    const Scenario& s = *scenario;
    // The window is held whole until the run ends: refused before the run when it cannot fit.
    const bool traced = options.has("csv") || options.has("h5");
    const std::string tooLarge = windowTooLarge(
        s, traced ? WindowContents::PositionsAndVelocities : WindowContents::Positions,
        windowMemoryLimit());
    if (!tooLarge.empty()) return reportProblems({{"analysis.window_periods", tooLarge}});
    std::string error;
    const auto start = std::chrono::steady_clock::now();
    // A summary needs only the analysis window; every sample is computed only for --csv/--h5.
    BatchResult run;
    if (traced) {
        std::optional<TraceCsvWriter> csv;
        std::unique_ptr<TraceFileWriter> h5;
        if (options.has("csv")) {
            csv.emplace(options.get("csv"), s.size());
            if (!csv->open(&error)) return reportProblems({{"--csv", error}});
        }
        if (options.has("h5")) {
            h5 = h5Writers->traceWriter(options.get("h5"), s.size(), traceAttributes(s));
            if (!h5->open(&error)) return reportProblems({{"--h5", error}});
        }
        run = runAnalysedTrace(s, &interruptFlag(), [&](TraceChunkPtr chunk) {
            if (csv) csv->write(*chunk);
            if (h5) h5->write(*chunk, 0);
        });
        // Whatever happened, what was computed is kept.
        if (csv && !csv->commit(&error)) return reportProblems({{"--csv", error}});
        if (h5 && !h5->commit(&error)) return reportProblems({{"--h5", error}});
    } else {
        run = runAnalysedAlone(s, &interruptFlag());
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const SteadyStateSummary& summary = run.summary;
    const RunOutcome& outcome = run.outcome;
    const double finalTau = outcome.status == RunStatus::Finished ? s.run.tauEnd : outcome.tau;
    if (options.has("json")) {
        // Streamed: the document of a long chain would cost more than its analysis.
        const std::string path = options.get("json");
        nlohmann::json extra = nlohmann::json::object();
        extra["provenance"] = provenance(s);
        AtomicFile file(path);
        if (!file.open(&error)) return reportProblems({{"--json", error}});
        if (!writeRunSummaryJson(file.stream(), summary, outcome, s.run.tauEnd, run.endState,
                                 finalTau, seconds, extra, 2) ||
            std::fputc('\n', file.stream()) == EOF) {
            return reportProblems(
                {{"--json", "cannot write " + path + ": " + std::strerror(errno)}});
        }
        if (!file.commit(&error)) return reportProblems({{"--json", error}});
    }
    if (png) {
        if (!summary.valid) return reportProblems({{"--png", "no steady-state window to draw"}});
        if (!writeTransmissionFigure(*png, s, transmissionAlongChain(summary), error)) {
            return reportProblems({{"--png", error}});
        }
    }
    if (!options.has("quiet")) printSummary(s, summary, outcome, finalTau, seconds);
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

int slowFlowCommand(const Options& options) {
    // Before any output file exists: Ctrl+C then always ends in a consistent trace, never
    // in a leftover temporary file.
    InterruptGuard guard;
    std::vector<Problem> problems;
    const std::optional<Scenario> scenario = loadScenario(options, problems);
    if (!scenario || !checkOutputs(options, {"csv", "error-csv"}, problems)) {
        return reportProblems(problems);
    }
    const Scenario& s = *scenario;
    const std::size_t n = s.size();
    std::string error;
    std::optional<TraceCsvWriter> csv;
    if (options.has("csv")) {
        csv.emplace(options.get("csv"), n);
        if (!csv->open(&error)) return reportProblems({{"--csv", error}});
    }
    // The error e_i (Eq. 21) needs the full solution on the same grid: keep the slow samples
    // until the full run reaches them.
    const bool wantError = options.has("error-csv");
    std::deque<SlowFlowChunkPtr> pending;
    std::vector<double> lastA(n), lastPhi(n);
    const RunOutcome outcome = simulateSlowFlow(
        s,
        [&](SlowFlowChunkPtr chunk) {
            if (csv) csv->write(*chunk);
            if (wantError) pending.push_back(chunk);
            const std::size_t last = chunk->samples() - 1;
            std::copy_n(chunk->a.begin() + long(last * n), n, lastA.begin());
            std::copy_n(chunk->phi.begin() + long(last * n), n, lastPhi.begin());
        },
        &interruptFlag());
    if (csv && !csv->commit(&error)) return reportProblems({{"--csv", error}});
    if (wantError) {
        AtomicFile file(options.get("error-csv"));
        if (!file.open(&error)) return reportProblems({{"--error-csv", error}});
        std::string header = "tau";
        for (std::size_t i = 1; i <= n; ++i) header += ",e" + std::to_string(i);
        std::fprintf(file.stream(), "%s\n", header.c_str());
        std::size_t offset = 0;  // position in pending.front()
        Simulator full(s);
        full.advanceTo(outcome.tau, [&](TraceChunkPtr chunk) {
            for (std::size_t k = 0; k < chunk->samples() && !pending.empty(); ++k) {
                const SlowFlowChunk& slow = *pending.front();
                std::string line = formatDouble(chunk->tau[k]);
                for (std::size_t i = 0; i < n; ++i) {
                    const double approx =
                        reconstructedPosition(slow.a[offset * n + i], slow.phi[offset * n + i],
                                              s.excitation.Omega, chunk->tau[k]);
                    line += "," + formatDouble(chunk->position(k, i) - approx);
                }
                std::fprintf(file.stream(), "%s\n", line.c_str());
                if (++offset == slow.samples()) {
                    pending.pop_front();
                    offset = 0;
                }
            }
        });
        if (!file.commit(&error)) return reportProblems({{"--error-csv", error}});
    }
    if (!options.has("quiet")) {
        std::printf("slow flow (Eqs. 18–19), n = %zu, Ω = %.6g, τ ∈ [0, %g]: %llu steps\n", n,
                    s.excitation.Omega, outcome.tau,
                    static_cast<unsigned long long>(outcome.stats.steps));
        std::printf("%4s %12s %12s\n", "i", "a_i", "φ_i (rad)");
        for (std::size_t i = 0; i < n; ++i) {
            std::printf("%4zu %12.5g %12.5g\n", i + 1, lastA[i], lastPhi[i]);
        }
    }
    if (outcome.status == RunStatus::Failed) {
        std::cerr << "chainlab-cli: slow flow failed: " << outcome.message << "\n";
        return kExitSolverFailed;
    }
    return outcome.status == RunStatus::Cancelled ? 130 : kExitOk;
}

int modesCommand(const Options& options) {
    std::vector<Problem> problems;
    const std::optional<Scenario> scenario = loadScenario(options, problems);
    if (!scenario || !checkOutputs(options, {"json"}, problems)) return reportProblems(problems);
    const Chain chain = scenario->buildChain();
    nlohmann::json j;
    // The shapes are n × n numbers: a long chain gets its frequencies alone unless asked.
    if (chain.size() <= kDenseModeShapesLimit || options.has("shapes")) {
        const NaturalModes modes = naturalModes(chain);
        j["frequencies"] = modes.frequencies;
        j["shapes"] = modes.shapes;
    } else {
        j["frequencies"] = naturalFrequencies(chain);
        j["shapes_omitted"] = "n > " + std::to_string(kDenseModeShapesLimit) + ": give --shapes";
    }
    j["predictions"] = {{"in_phase", kInPhasePrediction},
                        {"anti_phase", antiPhasePrediction(*scenario)},
                        {"per_oscillator", antiPhasePredictions(chain, scenario->excitation.a0)}};
    j["excitation"] = {{"a0", scenario->excitation.a0}, {"Omega", scenario->excitation.Omega}};
    const std::string text = withProvenance(j, *scenario);
    if (options.has("json")) {
        std::string error;
        if (!writeFileAtomically(options.get("json"), text, &error)) {
            return reportProblems({{"--json", error}});
        }
    } else {
        std::fputs(text.c_str(), stdout);
    }
    return kExitOk;
}

int responseCommand(const Options& options) {
    std::vector<Problem> problems;
    const std::optional<Scenario> scenario = loadScenario(options, problems);
    const double from = options.number("from", problems).value_or(0.01);
    const double to = options.number("to", problems).value_or(3.0);
    const long points = options.integer("points", problems).value_or(600);
    if (!(from > 0)) problems.push_back({"--from", "must be positive"});
    if (!(to > from)) problems.push_back({"--to", "must be larger than --from"});
    if (points < 2 || points > 10000000) problems.push_back({"--points", "must be 2..1e7"});
    if (!scenario || !problems.empty() || !checkOutputs(options, {"csv"}, problems)) {
        return reportProblems(problems);
    }
    const Chain chain = scenario->buildChain();
    const ResponseCurve curve =
        linearResponseCurve(chain, scenario->excitation.a0, from, to, static_cast<int>(points));
    const std::size_t n = chain.size();
    std::string text = "Omega";
    for (std::size_t i = 1; i <= n; ++i) text += ",amplitude" + std::to_string(i);
    for (std::size_t i = 1; i <= n; ++i) text += ",phase" + std::to_string(i);
    text += "\n";
    for (std::size_t k = 0; k < curve.Omega.size(); ++k) {
        text += formatDouble(curve.Omega[k]);
        for (std::size_t i = 0; i < n; ++i) text += "," + formatDouble(curve.amplitude[i][k]);
        for (std::size_t i = 0; i < n; ++i) text += "," + formatDouble(curve.phase[i][k]);
        text += "\n";
    }
    if (options.has("csv")) {
        std::string error;
        if (!writeFileAtomically(options.get("csv"), text, &error)) {
            return reportProblems({{"--csv", error}});
        }
    } else {
        std::fputs(text.c_str(), stdout);
    }
    return kExitOk;
}

int presetsCommand(const Options& options) {
    const std::vector<PresetInfo> presets = listPresets();
    if (presets.empty()) {
        std::cerr << "chainlab-cli: no presets found (searched:";
        for (const std::string& dir : presetDirectories()) std::cerr << " " << dir;
        std::cerr << ")\n";
        return kExitBadInput;
    }
    for (const PresetInfo& p : presets) {
        std::printf("%-16s %s\n", p.name.c_str(), p.title.c_str());
        if (options.has("paths")) std::printf("%-16s %s\n", "", p.path.c_str());
    }
    return kExitOk;
}

}  // namespace chainlab::cli
