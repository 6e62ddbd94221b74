// lyapunov, spectrum: the nonlinear-dynamics analyses of a scenario.
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "chainlab/analyse/lyapunov.hpp"
#include "chainlab/analyse/spectrum.hpp"
#include "chainlab/files/atomic_file.hpp"
#include "chainlab/files/trace_csv.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "figure_output.hpp"
#include "provenance.hpp"

namespace chainlab::cli {

namespace {

constexpr long kMaxPeriods = 10000000;

// A whole-number option in [lo, hi], or fallback when absent; a problem naming it otherwise.
int boundedInteger(const Options& options, const std::string& name, long lo, long hi, int fallback,
                   std::vector<Problem>& problems) {
    const std::size_t before = problems.size();
    const std::optional<long> v = options.integer(name, problems);
    if (!v) return fallback;
    if (*v < lo || *v > hi) {
        problems.push_back({"--" + name, "must be between " + std::to_string(lo) + " and " +
                                             std::to_string(hi) + " (is " + std::to_string(*v) +
                                             ")"});
    }
    return problems.size() == before ? static_cast<int>(*v) : fallback;
}

// The core's settings problems name the settings ("transient_periods"); here they are options.
std::vector<Problem> asOptionProblems(std::vector<Problem> problems) {
    for (Problem& p : problems) {
        if (p.field == "exponents" || p.field == "periods" || p.field == "transient_periods") {
            std::string option = "--" + p.field;
            for (char& c : option) c = c == '_' ? '-' : c;
            p.field = option;
        }
    }
    return problems;
}

int writeOrPrint(const Options& options, const std::string& name, const std::string& text) {
    if (options.has(name)) {
        std::string error;
        if (!writeFileAtomically(options.get(name), text, &error)) {
            return reportProblems({{"--" + name, error}});
        }
    } else {
        std::fputs(text.c_str(), stdout);
    }
    return kExitOk;
}

}  // namespace

int lyapunovCommand(const Arguments& args) {
    if (helpRequested("lyapunov", args)) return kExitOk;
    InterruptGuard guard;
    Options options;
    int code = kExitOk;
    if (!parseOrReport(options, args,
                       withScenarioOptions({"json", "exponents", "transient-periods", "periods"}),
                       {}, code)) {
        return code;
    }
    std::vector<Problem> problems;
    const std::optional<Scenario> scenario = loadScenario(options, problems);
    LyapunovSettings settings;
    settings.exponents =
        boundedInteger(options, "exponents", 1, 2L * kMaxOscillators, settings.exponents, problems);
    settings.transientPeriods = boundedInteger(options, "transient-periods", 0, kMaxPeriods,
                                               settings.transientPeriods, problems);
    settings.periods =
        boundedInteger(options, "periods", 1, kMaxPeriods, settings.periods, problems);
    if (scenario) {  // with the defaults for options already reported
        for (const Problem& p : asOptionProblems(validateLyapunov(*scenario, settings))) {
            problems.push_back(p);
        }
    }
    if (!scenario || !problems.empty() || !checkOutputs(options, {"json"}, problems)) {
        return reportProblems(problems);
    }
    const auto start = std::chrono::steady_clock::now();
    const LyapunovResult r = lyapunovExponents(*scenario, settings, &interruptFlag());
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (r.periods == 0) {
        std::cerr << "chainlab-cli: " << (interrupted() ? "interrupted" : "failed") << ": "
                  << r.message << " (at τ = " << r.tau << ", nothing written)\n";
        return interrupted() ? 130 : kExitSolverFailed;
    }
    nlohmann::json j = lyapunovSummaryToJson(*scenario, settings, r);
    j["wall_time_s"] = seconds;
    if (const int written = writeOrPrint(options, "json", withProvenance(j, *scenario));
        written != kExitOk) {
        return written;
    }
    if (r.finished) return kExitOk;
    std::cerr << "chainlab-cli: " << (interrupted() ? "interrupted" : "failed") << ": " << r.message
              << " (the estimate over the " << r.periods << " periods done is written)\n";
    return interrupted() ? 130 : kExitSolverFailed;
}

int spectrumCommand(const Arguments& args) {
    if (helpRequested("spectrum", args)) return kExitOk;
    InterruptGuard guard;
    Options options;
    int code = kExitOk;
    if (!parseOrReport(
            options, args,
            withScenarioOptions({"csv", "json", "transient-periods", "periods", "harmonics",
                                 "peak-floor", "png", "png-size", "oscillators"}),
            {}, code)) {
        return code;
    }
    std::vector<Problem> problems;
    const std::optional<Scenario> scenario = loadScenario(options, problems);
    SpectrumSettings settings;
    int harmonics = 10;
    if (scenario) {
        // By default the steady-state window of `simulate`: the last window_periods whole
        // periods of the scenario's run.
        settings.periods = scenario->analysis.windowPeriods;
        const double runPeriods = std::floor(scenario->run.tauEnd / scenario->excitation.period());
        settings.transientPeriods =
            static_cast<int>(std::clamp(runPeriods - settings.periods, 0.0, double(kMaxPeriods)));
    }
    settings.transientPeriods = boundedInteger(options, "transient-periods", 0, kMaxPeriods,
                                               settings.transientPeriods, problems);
    settings.periods =
        boundedInteger(options, "periods", 1, kMaxPeriods, settings.periods, problems);
    harmonics = boundedInteger(options, "harmonics", 1, 1000000, harmonics, problems);
    const double peakFloor = options.number("peak-floor", problems).value_or(1e-4);
    if (!(peakFloor > 0.0 && peakFloor < 1.0)) {
        problems.push_back({"--peak-floor", "must be between 0 and 1 (exclusive)"});
    }
    if (scenario) {  // with the defaults for options already reported
        for (const Problem& p : asOptionProblems(validateSpectrum(*scenario, settings))) {
            problems.push_back(p);
        }
    }
    const std::optional<PngRequest> png = readPngRequest(options, problems);
    if (options.has("oscillators") && !png) {
        problems.push_back({"--oscillators", "chooses what --png draws (the CSV has them all)"});
    }
    const std::vector<std::size_t> drawn =
        scenario && png ? figureOscillators(options, scenario->size(), problems)
                        : std::vector<std::size_t>{};
    if (!scenario || !problems.empty() || !checkOutputs(options, {"csv", "json"}, problems)) {
        return reportProblems(problems);
    }
    const auto start = std::chrono::steady_clock::now();
    const SpectrumRun run = runSpectrum(*scenario, settings, &interruptFlag());
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!run.finished) {
        std::cerr << "chainlab-cli: " << (interrupted() ? "interrupted" : "solver failed") << ": "
                  << run.message << " (nothing written)\n";
        return interrupted() ? 130 : kExitSolverFailed;
    }
    const AmplitudeSpectrum& s = run.spectrum;
    const std::size_t n = s.oscillators();
    if (options.has("csv") || (!options.has("json") && !png)) {
        std::string text = "omega";
        for (std::size_t i = 1; i <= n; ++i) text += ",X" + std::to_string(i);
        text += "\n";
        for (std::size_t k = 0; k < s.bins(); ++k) {
            text += formatDouble(s.omega[k]);
            for (std::size_t i = 0; i < n; ++i) text += "," + formatDouble(s.amplitude[i][k]);
            text += "\n";
        }
        if (const int written = writeOrPrint(options, "csv", text); written != kExitOk) {
            return written;
        }
    }
    if (options.has("json")) {
        nlohmann::json j;
        j["Omega"] = s.Omega;
        j["periods"] = s.periods;
        j["transient_periods"] = settings.transientPeriods;
        j["samples_per_period"] = s.samplesPerPeriod;
        j["bin_width"] = s.Omega / s.periods;
        j["peak_floor"] = peakFloor;
        j["oscillators"] = nlohmann::json::array();
        for (std::size_t i = 0; i < n; ++i) {
            nlohmann::json o;
            o["i"] = i + 1;
            std::vector<double> h;
            for (int k = 0; k <= harmonics; ++k) h.push_back(s.harmonic(i, k));
            o["harmonics"] = h;  // amplitude at kΩ, k = 0..harmonics
            o["peaks"] = nlohmann::json::array();
            for (const SpectralPeak& p : spectralPeaks(s, i, peakFloor)) {
                o["peaks"].push_back({{"omega", p.omega},
                                      {"amplitude", p.amplitude},
                                      {"harmonic", p.harmonic},
                                      {"is_harmonic", p.isHarmonic}});
            }
            j["oscillators"].push_back(o);
        }
        j["wall_time_s"] = seconds;
        std::string error;
        if (!writeJsonWithProvenance(options.get("json"), j, *scenario, &error)) {
            return reportProblems({{"--json", error}});
        }
    }
    std::string error;
    if (png && !writeSpectrumFigure(*png, *scenario, s, drawn, harmonics, error)) {
        return reportProblems({{"--png", error}});
    }
    return kExitOk;
}

}  // namespace chainlab::cli
