// steady and continue: the slow flow's steady states with their stability (core
// steady_states.hpp), and branches of steady states (or, as another method, periodic orbits)
// continued in one scenario parameter (core steady_state_continuation.hpp), as a table, CSV,
// JSON and PNG.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "chainlab/files/atomic_file.hpp"
#include "chainlab/files/scenario_json.hpp"
#include "chainlab/nonlinear/orbit_continuation.hpp"
#include "chainlab/nonlinear/steady_state_continuation.hpp"
#include "chainlab/nonlinear/steady_states.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "figure_output.hpp"
#include "provenance.hpp"

#ifdef CHAINLAB_CLI_PLOTS
#include "figure_writers.hpp"
#endif

namespace chainlab::cli {

namespace {

bool checkWritable(const Options& options, std::vector<Problem>& problems) {
    for (const char* name : {"csv", "json"}) {
        std::string error;
        if (options.has(name) && !outputWritable(options.get(name), error)) {
            problems.push_back({std::string("--") + name, error});
        }
    }
    return problems.empty();
}

// --random-starts N and --seed S into the search options.
void readSearchOptions(const Options& options, SteadyStateOptions& search,
                       std::vector<Problem>& problems) {
    if (const auto starts = options.integer("random-starts", problems)) {
        if (*starts < 0 || *starts > 100000) {
            problems.push_back({"--random-starts", "must be 0..100000"});
        } else {
            search.randomStarts = static_cast<int>(*starts);
        }
    }
    if (const auto seed = options.integer("seed", problems)) {
        if (*seed < 0 || *seed > 4294967295L) {
            problems.push_back({"--seed", "must be 0..4294967295"});
        } else {
            search.seed = static_cast<unsigned>(*seed);
        }
    }
}

double largestRealPart(const SteadyState& state) {
    return state.eigenvalues.empty() ? NAN : state.eigenvalues.front().real();
}

double seconds(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int steadyCommand(const Arguments& args) {
    if (helpRequested("steady", args)) return kExitOk;
    InterruptGuard guard;
    Options options;
    int code = kExitOk;
    if (!parseOrReport(options, args, withScenarioOptions({"json", "random-starts", "seed"}),
                       {"quiet"}, code)) {
        return code;
    }
    std::vector<Problem> problems;
    const std::optional<Scenario> scenario = loadScenario(options, problems);
    SteadyStateOptions search;
    readSearchOptions(options, search, problems);
    if (scenario) {
        for (const Problem& p : slowFlowSteadyStateProblems(*scenario)) problems.push_back(p);
    }
    if (!scenario || !checkWritable(options, problems) || !problems.empty()) {
        return reportProblems(problems);
    }
    search.cancel = &interruptFlag();
    const auto start = std::chrono::steady_clock::now();
    const SteadyStatesResult result = findSteadyStates(*scenario, search);
    const double wall = seconds(start);
    if (!result.problems.empty()) return reportProblems(result.problems);
    if (options.has("json")) {
        nlohmann::json j = steadyStatesToJson(result);
        j["scenario"] = scenarioToJson(*scenario);
        j["wall_seconds"] = wall;
        std::string error;
        if (!writeJsonWithProvenance(options.get("json"), j, *scenario, &error)) {
            return reportProblems({{"--json", error}});
        }
    }
    if (!options.has("quiet")) {
        const std::size_t n = scenario->size();
        std::printf(
            "slow-flow steady states (Eqs. 18-19), n = %zu, Ω = %.6g, a0 = %.6g: %zu found from "
            "%d starts, %ld Newton iterations, %.3f s\n",
            n, scenario->excitation.Omega, scenario->excitation.a0, result.states.size(),
            result.starts, result.newtonIterations, wall);
        std::printf("%3s %-9s %13s", "#", "stability", "max Re λ");
        for (std::size_t i = 1; i <= n; ++i)
            std::printf(" %11s", ("a" + std::to_string(i)).c_str());
        for (std::size_t i = 1; i <= n; ++i) {
            std::printf(" %9s", ("phi" + std::to_string(i)).c_str());
        }
        std::printf("\n");
        for (std::size_t k = 0; k < result.states.size(); ++k) {
            const SteadyState& s = result.states[k];
            std::printf("%3zu %-9s %13.5e", k + 1, steadyStabilityName(s.stability),
                        largestRealPart(s));
            for (double a : s.a) std::printf(" %11.6g", a);
            for (double phi : s.phi) std::printf(" %9.5f", phi);
            std::printf("\n");
        }
    }
    return result.cancelled ? 130 : kExitOk;
}

namespace {

enum class ContinuationMethod { SlowFlow, Orbit };

struct ContinueRequest {
    Scenario scenario;
    std::string parameter;
    double from = 0.0, to = 0.0;
    std::optional<PngRequest> png;
    std::vector<std::size_t> drawn;  // oscillators in the PNG; empty: all
};

// What the figure draws of a branch: per point the parameter, the amplitude of each
// oscillator and the stability; the located events by point index.
struct FigureBranch {
    std::vector<double> parameter;
    std::vector<std::vector<double>> amplitude;
    std::vector<bool> stable;
    std::vector<ContinuationEvent> events;
};

#ifdef CHAINLAB_CLI_PLOTS
// The letters AUTO and MatCont mark events with (NS for Neimark–Sacker, AUTO's TR).
std::string eventLetters(const ContinuationEvent& e) {
    switch (e.type) {
        case ContinuationEventType::Fold:
            return "LP";
        case ContinuationEventType::Hopf:
            return "H";
        case ContinuationEventType::PeriodDoubling:
            return "PD";
        case ContinuationEventType::NeimarkSacker:
            return "NS";
        case ContinuationEventType::BranchPoint:
            return "BP";
        case ContinuationEventType::TestFunction:
            break;
    }
    return e.name;
}

// Each branch as pieces that are monotone in the parameter and of one stability: stable solid,
// unstable dashed, one colour per oscillator (the plot draws each piece as a graph of p); each
// event a lettered mark on every drawn oscillator's curve. The marks drawn are counted.
bool writeContinuationFigure(const ContinueRequest& request,
                             const std::vector<FigureBranch>& branches, const std::string& xLabel,
                             const std::string& amplitude, const std::string& title,
                             std::size_t& marks, std::string& error) {
    const FigureWriters* writers = figureWriters(&error);
    if (writers == nullptr) return false;
    const std::size_t n = request.scenario.size();
    std::vector<std::size_t> drawn = request.drawn;
    if (drawn.empty()) {
        for (std::size_t i = 1; i <= n; ++i) drawn.push_back(i);
    }
    std::vector<ui::Curve> curves;
    std::vector<bool> labelled(n + 1, false);
    for (const FigureBranch& branch : branches) {
        const std::size_t count = branch.parameter.size();
        for (std::size_t i : drawn) {
            std::size_t k = 0;
            while (k + 1 < count) {
                const bool stable = branch.stable[k + 1];
                const double direction = branch.parameter[k + 1] - branch.parameter[k];
                std::size_t end = k + 1;
                while (end + 1 < count && branch.stable[end + 1] == stable &&
                       (branch.parameter[end + 1] - branch.parameter[end]) * direction >= 0) {
                    ++end;
                }
                ui::Curve curve;
                curve.oscillator = i;
                curve.n = n;
                curve.style = stable ? 0 : 1;
                if (!labelled[i]) {
                    curve.label = amplitude + std::to_string(i);
                    labelled[i] = true;
                }
                for (std::size_t m = k; m <= end; ++m) {
                    curve.x.push_back(branch.parameter[m]);
                    curve.y.push_back(branch.amplitude[m][i - 1]);
                }
                if (direction < 0) {
                    std::reverse(curve.x.begin(), curve.x.end());
                    std::reverse(curve.y.begin(), curve.y.end());
                }
                curves.push_back(std::move(curve));
                k = end;
            }
        }
    }
    marks = 0;
    for (const FigureBranch& branch : branches) {
        for (const ContinuationEvent& e : branch.events) {
            if (e.index >= branch.parameter.size()) continue;
            for (std::size_t i : drawn) {
                if (i - 1 >= branch.amplitude[e.index].size()) continue;
                ui::Curve mark;
                mark.style = ui::Curve::kMarks;
                mark.label = eventLetters(e);
                mark.x = {branch.parameter[e.index]};
                mark.y = {branch.amplitude[e.index][i - 1]};
                curves.push_back(std::move(mark));
                ++marks;
            }
        }
    }
    ui::FigureOptions figure;
    figure.width = request.png->width;
    figure.height = request.png->height;
    figure.title = title;
    return writers->writeCurvesPng(curves, xLabel, amplitude + "_i", figure, request.png->path,
                                   &error);
}
#else
bool writeContinuationFigure(const ContinueRequest&, const std::vector<FigureBranch>&,
                             const std::string&, const std::string&, const std::string&,
                             std::size_t&, std::string& error) {
    error = "PNG output needs the GUI build (CHAINLAB_BUILD_GUI=ON)";
    return false;
}
#endif

int continueSlowFlow(const Options& options, const ContinueRequest& request) {
    std::vector<Problem> problems;
    SteadyStateContinuationOptions settings;
    readSearchOptions(options, settings.search, problems);
    if (const auto step = options.number("max-step", problems)) {
        if (!(*step > 0)) {
            problems.push_back({"--max-step", "must be positive"});
        } else {
            settings.continuation.maxStep = *step;
            settings.continuation.initialStep = std::min(settings.continuation.initialStep, *step);
        }
    }
    if (const auto points = options.integer("max-points", problems)) {
        if (*points < 2 || *points > 10000000) {
            problems.push_back({"--max-points", "must be 2..1e7"});
        } else {
            settings.continuation.maxPoints = static_cast<std::size_t>(*points);
        }
    }
    if (const auto branches = options.integer("max-branches", problems)) {
        if (*branches < 1 || *branches > 1000) {
            problems.push_back({"--max-branches", "must be 1..1000"});
        } else {
            settings.maxBranches = static_cast<std::size_t>(*branches);
        }
    }
    if (options.has("one-end")) settings.fromBothEnds = false;
    for (const char* orbitOnly :
         {"periods", "segments", "tolerance", "rtol", "atol", "threads", "state"}) {
        if (options.has(orbitOnly)) {
            problems.push_back({std::string("--") + orbitOnly, "belongs to --method orbit"});
        }
    }
    if (!problems.empty()) return reportProblems(problems);
    settings.continuation.cancel = &interruptFlag();
    const auto start = std::chrono::steady_clock::now();
    const SteadyStateContinuationResult result = continueSteadyStates(
        request.scenario, request.parameter, request.from, request.to, settings);
    const double wall = seconds(start);
    if (!result.problems.empty()) return reportProblems(result.problems);
    std::string error;
    if (options.has("csv") &&
        !writeFileAtomically(options.get("csv"), steadyStateContinuationCsv(result), &error)) {
        return reportProblems({{"--csv", error}});
    }
    if (options.has("json")) {
        nlohmann::json j = steadyStateContinuationToJson(result);
        j["scenario"] = scenarioToJson(request.scenario);
        j["wall_seconds"] = wall;
        if (!writeJsonWithProvenance(options.get("json"), j, request.scenario, &error)) {
            return reportProblems({{"--json", error}});
        }
    }
    if (request.png) {
        std::vector<FigureBranch> branches;
        for (const SteadyStateBranch& b : result.branches) {
            FigureBranch f;
            for (const SteadyStateBranchPoint& point : b.points) {
                f.parameter.push_back(point.parameter);
                f.amplitude.push_back(point.a);
                f.stable.push_back(point.stable);
            }
            f.events = b.events;
            branches.push_back(std::move(f));
        }
        const std::string title =
            "Slow-flow steady states, n = " + std::to_string(request.scenario.size()) +
            " (stable solid, unstable dashed)";
        std::size_t marks = 0;
        if (!writeContinuationFigure(request, branches,
                                     continuationParameterSymbol(result.parameter), "a", title,
                                     marks, error)) {
            return reportProblems({{"--png", error}});
        }
        if (!options.has("quiet")) {
            std::printf("figure %s: %zu event marks\n", request.png->path.c_str(), marks);
        }
    }
    if (!options.has("quiet")) {
        std::printf(
            "slow-flow continuation in %s from %.6g to %.6g, n = %zu: %zu branches, %zu points, "
            "%ld Newton iterations, %.3f s\n",
            result.parameter.name.c_str(), result.from, result.to, request.scenario.size(),
            result.branches.size(), result.points(), result.newtonIterations(), wall);
        for (std::size_t k = 0; k < result.branches.size(); ++k) {
            const SteadyStateBranch& b = result.branches[k];
            std::printf("branch %zu (%s): %zu points, %.2f Newton iterations per point, %s\n",
                        k + 1, b.start.c_str(), b.points.size(), b.newtonIterationsPerPoint,
                        b.message.c_str());
            for (const ContinuationEvent& e : b.events) {
                std::printf("  %-14s %s = %.8g", e.name.c_str(), result.parameter.name.c_str(),
                            e.parameter);
                if (e.type == ContinuationEventType::Hopf)
                    std::printf("  (frequency %.6g)", e.frequency);
                std::printf("\n");
            }
        }
    }
    return result.cancelled ? 130 : kExitOk;
}

// Periodic orbits of the full equations (core orbit_continuation.hpp), continued by the same
// engine from the orbit shot at A: from --state, or from the scenario's run at A carried to a
// period start.
int continueOrbitBranch(const Options& options, const ContinueRequest& request) {
    std::vector<Problem> problems;
    OrbitContinuationSettings settings;
    settings.parameter = request.parameter;
    settings.from = request.from;
    settings.to = request.to;
    ShootingSettings& shooting = settings.shooting;
    shooting.periods = boundedOption(options, "periods", 1, 1000, shooting.periods, problems);
    shooting.segments = boundedOption(options, "segments", 1, 1000, shooting.segments, problems);
    shooting.flow.threads = boundedOption(options, "threads", 0, 1024, 0, problems);
    for (const auto& [name, target] :
         {std::pair<const char*, double*>{"tolerance", &shooting.tolerance},
          {"rtol", &shooting.flow.rtol},
          {"atol", &shooting.flow.atol}}) {
        if (const auto v = options.number(name, problems)) {
            if (*v > 0.0 && *v < 1.0) {
                *target = *v;
            } else {
                problems.push_back({std::string("--") + name, "must be between 0 and 1"});
            }
        }
    }
    if (const auto step = options.number("max-step", problems)) {
        if (!(*step > 0)) {
            problems.push_back({"--max-step", "must be positive"});
        } else {
            settings.continuation.maxStep = *step;
            settings.continuation.initialStep = std::min(settings.continuation.initialStep, *step);
        }
    }
    if (const auto points = options.integer("max-points", problems)) {
        if (*points < 2 || *points > 10000000) {
            problems.push_back({"--max-points", "must be 2..1e7"});
        } else {
            settings.continuation.maxPoints = static_cast<std::size_t>(*points);
        }
    }
    for (const char* slowFlowOnly : {"max-branches", "random-starts", "seed", "one-end"}) {
        if (options.has(slowFlowOnly)) {
            problems.push_back({std::string("--") + slowFlowOnly,
                                "belongs to --method slowflow (an orbit branch starts from one "
                                "orbit)"});
        }
    }
    std::vector<double> guess;
    const std::size_t n = request.scenario.size();
    if (options.has("state")) {
        std::stringstream text(options.get("state"));
        for (std::string item; std::getline(text, item, ',');) {
            char* end = nullptr;
            const double v = std::strtod(item.c_str(), &end);
            if (item.empty() || end == item.c_str() || *end != '\0' || !std::isfinite(v)) {
                problems.push_back({"--state", "'" + item + "' is not a number"});
                break;
            }
            guess.push_back(v);
        }
        if (problems.empty() && guess.size() != 2 * n) {
            problems.push_back({"--state", "needs 2n = " + std::to_string(2 * n) +
                                               " values X1..Xn,V1..Vn (has " +
                                               std::to_string(guess.size()) + ")"});
        }
    }
    for (const Problem& p : validateOrbitContinuation(request.scenario, settings)) {
        const std::string field = p.field == "parameter" ? "--param"
                                  : p.field == "from"    ? "--from"
                                  : p.field == "to"      ? "--to"
                                                         : p.field;
        problems.push_back({field, p.message});
    }
    if (!problems.empty()) return reportProblems(problems);
    settings.continuation.cancel = &interruptFlag();
    const auto start = std::chrono::steady_clock::now();
    const OrbitContinuationResult result = continueOrbits(request.scenario, guess, settings);
    const double wall = seconds(start);
    std::string error;
    if (options.has("csv") &&
        !writeFileAtomically(options.get("csv"), orbitContinuationCsv(result), &error)) {
        return reportProblems({{"--csv", error}});
    }
    if (options.has("json")) {
        nlohmann::json j = orbitContinuationToJson(request.scenario, result);
        if (!j.contains("scenario")) j["scenario"] = scenarioToJson(request.scenario);
        j["wall_seconds"] = wall;
        if (!writeJsonWithProvenance(options.get("json"), j, request.scenario, &error)) {
            return reportProblems({{"--json", error}});
        }
    }
    if (request.png && !result.points.empty()) {
        FigureBranch f;
        for (const OrbitBranchPoint& point : result.points) {
            f.parameter.push_back(point.parameter);
            f.amplitude.push_back(point.amplitude);
            f.stable.push_back(point.stable);
        }
        f.events = result.branch.events;
        const std::string title = "Periodic orbits, n = " + std::to_string(n) + ", period " +
                                  std::to_string(shooting.periods) +
                                  " T (stable solid, unstable dashed)";
        std::string symbol = result.parameter;
        if (const auto p = parseSweepParameter(result.parameter)) symbol = sweepParameterSymbol(*p);
        std::size_t marks = 0;
        if (!writeContinuationFigure(request, {f}, symbol, "A", title, marks, error)) {
            return reportProblems({{"--png", error}});
        }
        if (!options.has("quiet")) {
            std::printf("figure %s: %zu event marks\n", request.png->path.c_str(), marks);
        }
    }
    if (!options.has("quiet")) {
        std::printf(
            "orbit continuation in %s from %.6g to %.6g, n = %zu, period %d T, %d segment%s: "
            "%zu points, %.2f Newton iterations per point, %.3f s: %s\n",
            result.parameter.c_str(), request.from, request.to, n, shooting.periods,
            shooting.segments, shooting.segments == 1 ? "" : "s", result.points.size(),
            result.newtonIterationsPerPoint(), wall, result.message.c_str());
        for (const ContinuationEvent& e : result.branch.events) {
            std::printf("  %-16s %s = %.8g\n", e.name.c_str(), result.parameter.c_str(),
                        e.parameter);
        }
    }
    if (result.branch.status == ContinuationStatus::Cancelled) return 130;
    if (!result.ok && result.points.empty()) {
        std::cerr << "chainlab-cli: failed: " << result.message << "\n";
        return kExitSolverFailed;
    }
    return kExitOk;
}

}  // namespace

int continueCommand(const Arguments& args) {
    if (helpRequested("continue", args)) return kExitOk;
    InterruptGuard guard;
    Options options;
    std::vector<std::string> valued{"param",        "from",          "to",       "method",
                                    "csv",          "json",          "max-step", "max-points",
                                    "max-branches", "random-starts", "seed",     "oscillators"};
    // --method orbit's shooting and start
    for (const char* o : {"periods", "segments", "tolerance", "rtol", "atol", "threads", "state"}) {
        valued.push_back(o);
    }
    valued.insert(valued.end(), pngOptions().begin(), pngOptions().end());
    int code = kExitOk;
    if (!parseOrReport(options, args, withScenarioOptions(valued), {"quiet", "one-end"}, code)) {
        return code;
    }
    std::vector<Problem> problems;
    const std::optional<Scenario> scenario = loadScenario(options, problems);
    ContinueRequest request;
    if (!options.has("param")) problems.push_back({"--param", "name the continued parameter"});
    request.parameter = options.get("param");
    const std::optional<double> from = options.number("from", problems);
    const std::optional<double> to = options.number("to", problems);
    if (!options.has("from")) problems.push_back({"--from", "give the start value"});
    if (!options.has("to")) problems.push_back({"--to", "give the end value"});
    const std::string methodName = options.get("method", "slowflow");
    ContinuationMethod method = ContinuationMethod::SlowFlow;
    if (methodName == "orbit") {
        method = ContinuationMethod::Orbit;
    } else if (methodName != "slowflow") {
        problems.push_back({"--method", "must be slowflow or orbit (is \"" + methodName + "\")"});
    }
    request.png = readPngRequest(options, problems);
    if (options.has("oscillators") && !request.png) {
        problems.push_back({"--oscillators", "chooses what --png draws (the CSV has them all)"});
    }
    if (scenario && request.png)
        request.drawn = figureOscillators(options, scenario->size(), problems);
    if (!scenario || !checkWritable(options, problems) || !problems.empty()) {
        return reportProblems(problems);
    }
    request.scenario = *scenario;
    request.from = *from;
    request.to = *to;
    return method == ContinuationMethod::SlowFlow ? continueSlowFlow(options, request)
                                                  : continueOrbitBranch(options, request);
}

}  // namespace chainlab::cli
