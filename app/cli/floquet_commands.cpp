// floquet: a periodic orbit of the full equations by shooting from a scenario's end state, a
// slow-flow state or a given state, with its Floquet multipliers and stability (core
// periodic_orbit.hpp), as a table and JSON.
#include <cmath>
#include <complex>
#include <cstdio>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "chainlab/files/trace_csv.hpp"
#include "chainlab/nonlinear/periodic_orbit.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "provenance.hpp"

namespace chainlab::cli {

namespace {

// A comma-separated list of numbers; a problem naming the option otherwise.
std::vector<double> numberList(const Options& options, const std::string& name,
                               std::vector<Problem>& problems) {
    std::vector<double> values;
    std::stringstream text(options.get(name));
    std::string item;
    while (std::getline(text, item, ',')) {
        char* end = nullptr;
        const double v = std::strtod(item.c_str(), &end);
        if (item.empty() || end == item.c_str() || *end != '\0' || !std::isfinite(v)) {
            problems.push_back({"--" + name, "'" + item + "' is not a number"});
            return {};
        }
        values.push_back(v);
    }
    return values;
}

void printTable(const Scenario& scenario, const PeriodicOrbit& orbit) {
    const std::size_t n = scenario.size();
    std::printf(
        "periodic orbit of period %.6g (%d T, T = %.6g), %d segment%s: %s after %d Newton "
        "iterations, matching error %.3g (tolerance %.3g)\n",
        orbit.period, orbit.periods, scenario.excitation.period(), orbit.segments,
        orbit.segments == 1 ? "" : "s", orbit.converged ? "converged" : "NOT converged",
        orbit.iterations, orbit.residual, orbit.tolerance);
    if (orbit.state.size() == 2 * n) {
        std::printf("state at tau = 0 mod %.6g:\n  %4s %18s %18s\n", orbit.period, "i", "X_i",
                    "V_i");
        for (std::size_t i = 0; i < n; ++i) {
            std::printf("  %4zu %18.10g %18.10g\n", i + 1, orbit.state[i], orbit.state[n + i]);
        }
    }
    std::printf("Floquet multipliers:\n  %4s %18s %18s %14s\n", "k", "re", "im", "|mu|");
    for (std::size_t k = 0; k < orbit.multipliers.size(); ++k) {
        const std::complex<double>& mu = orbit.multipliers[k];
        std::printf("  %4zu %18.10g %18.10g %14.10f\n", k + 1, mu.real(), mu.imag(), std::abs(mu));
    }
    std::printf("stable: %s\n", orbit.stable ? "yes (every |mu| < 1)" : "no");
}

}  // namespace

int floquetCommand(const Arguments& args) {
    if (helpRequested("floquet", args)) return kExitOk;
    Options options;
    int code = kExitOk;
    if (!parseOrReport(
            options, args,
            withScenarioOptions({"state", "slow-flow", "periods", "segments", "tolerance",
                                 "max-iterations", "rtol", "atol", "threads", "json"}),
            {"quiet"}, code)) {
        return code;
    }
    std::vector<Problem> problems;
    const std::optional<Scenario> scenario = loadScenario(options, problems);
    ShootingSettings settings;
    settings.periods = boundedOption(options, "periods", 1, 1000, settings.periods, problems);
    settings.segments = boundedOption(options, "segments", 1, 1000, settings.segments, problems);
    settings.maxIterations =
        boundedOption(options, "max-iterations", 0, 10000, settings.maxIterations, problems);
    settings.flow.threads = boundedOption(options, "threads", 0, 1024, 0, problems);
    for (const auto& [name, target] :
         {std::pair<const char*, double*>{"tolerance", &settings.tolerance},
          {"rtol", &settings.flow.rtol},
          {"atol", &settings.flow.atol}}) {
        if (const auto v = options.number(name, problems)) {
            if (*v > 0.0 && *v < 1.0) {
                *target = *v;
            } else {
                problems.push_back({std::string("--") + name, "must be between 0 and 1"});
            }
        }
    }
    if (options.has("state") && options.has("slow-flow")) {
        problems.push_back({"--state", "give one of --state and --slow-flow"});
    }
    std::vector<double> guess;
    const std::size_t n = scenario ? scenario->size() : 0;
    for (const char* name : {"state", "slow-flow"}) {
        if (!options.has(name) || !scenario) continue;
        std::vector<double> values = numberList(options, name, problems);
        if (!values.empty() && values.size() != 2 * n) {
            problems.push_back({std::string("--") + name, "needs 2n = " + std::to_string(2 * n) +
                                                              " values (has " +
                                                              std::to_string(values.size()) + ")"});
        } else if (values.size() == 2 * n && std::string(name) == "state") {
            guess = values;
        } else if (values.size() == 2 * n) {
            const std::vector<double> a(values.begin(), values.begin() + static_cast<long>(n));
            const std::vector<double> phi(values.begin() + static_cast<long>(n), values.end());
            guess = stateFromSlowFlow(*scenario, a, phi);
        }
    }
    if (!scenario || !problems.empty() || !checkOutputs(options, {"json"}, problems)) {
        return reportProblems(problems);
    }
    std::string origin = "given state";
    if (guess.empty()) {
        const OrbitGuess fromRun = guessFromRun(*scenario, settings.flow);
        if (fromRun.state.empty()) {
            std::cerr << "chainlab-cli: failed: " << fromRun.message << "\n";
            return kExitSolverFailed;
        }
        guess = fromRun.state;
        origin = "the run's end state at tau = " + formatDouble(fromRun.tau);
    } else if (options.has("slow-flow")) {
        origin = "slow-flow state";
    }
    const PeriodicOrbit orbit = shootPeriodicOrbit(*scenario, guess, settings);
    if (!options.has("quiet")) {
        std::printf("from %s\n", origin.c_str());
        printTable(*scenario, orbit);
    }
    if (options.has("json")) {
        nlohmann::json j = periodicOrbitToJson(*scenario, settings, orbit);
        j["guess"] = {{"origin", origin}, {"state", guess}};
        std::string error;
        if (!writeJsonWithProvenance(options.get("json"), j, *scenario, &error)) {
            return reportProblems({{"--json", error}});
        }
    }
    if (orbit.converged) return kExitOk;
    std::cerr << "chainlab-cli: failed: " << orbit.message << "\n";
    return kExitSolverFailed;
}

}  // namespace chainlab::cli
