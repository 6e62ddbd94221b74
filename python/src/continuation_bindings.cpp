// chainlab.continuation: branches of slow-flow steady states (steady_state_continuation.hpp) or
// of periodic orbits of the full equations (orbit_continuation.hpp) continued in one scenario
// parameter, as `chainlab-cli continue --json`, with the per-branch arrays a plot needs.
#include <algorithm>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <nlohmann/json.hpp>

#include "analysis_arguments.hpp"
#include "arrays.hpp"
#include "bindings.hpp"
#include "chainlab/files/scenario_json.hpp"
#include "chainlab/nonlinear/orbit_continuation.hpp"
#include "chainlab/nonlinear/steady_state_continuation.hpp"
#include "interruptible.hpp"
#include "json_bridge.hpp"
#include "scenario_source.hpp"

namespace py = pybind11;

namespace chainlab::python {

namespace {

py::array_t<bool> boolArray(const std::vector<bool>& values) {
    py::array_t<bool> array(static_cast<py::ssize_t>(values.size()));
    bool* out = array.mutable_data();
    for (std::size_t k = 0; k < values.size(); ++k) out[k] = values[k];
    return array;
}

// The arrays of one branch: parameter (points), amplitudes (points, n), stable (points).
void branchArrays(const std::vector<double>& parameter,
                  const std::vector<std::vector<double>>& amplitudes,
                  const std::vector<bool>& stable, py::dict& branch) {
    branch["parameter"] = adoptVector(std::vector(parameter));
    branch["amplitudes"] = matrixFromRows(amplitudes);
    branch["stable"] = boolArray(stable);
}

// The core's field names as this function's arguments.
Problem asContinuationArgument(Problem p) {
    if (p.field == "--param" || p.field == "parameter") p.field = "param";
    if (p.field == "--from" || p.field == "from") p.field = "start";
    if (p.field == "--to" || p.field == "to") p.field = "end";
    if (p.field == "--from/--to") p.field = "start/end";
    return p;
}

struct ContinuationArguments {
    std::optional<double> maxStep;
    std::optional<long long> maxPoints;
};

void stepArguments(const ContinuationArguments& args, ContinuationOptions& c,
                   std::vector<Problem>& problems) {
    if (args.maxStep) {
        if (!(*args.maxStep > 0)) {
            problems.push_back({"max_step", "must be positive"});
        } else {
            c.maxStep = *args.maxStep;
            c.initialStep = std::min(c.initialStep, *args.maxStep);
        }
    }
    if (args.maxPoints) {
        c.maxPoints = static_cast<std::size_t>(
            countArgument(*args.maxPoints, "max_points", 2, 10000000, problems));
    }
}

py::dict slowFlowContinuation(const Scenario& s, const std::string& param, double start, double end,
                              const ContinuationArguments& args,
                              std::optional<long long> maxBranches, long long randomStarts,
                              long long seed, bool bothEnds) {
    std::vector<Problem> problems;
    SteadyStateContinuationOptions settings;
    steadySearchArguments(randomStarts, seed, settings.search, problems);
    stepArguments(args, settings.continuation, problems);
    if (maxBranches) {
        settings.maxBranches = static_cast<std::size_t>(
            countArgument(*maxBranches, "max_branches", 1, 1000, problems));
    }
    settings.fromBothEnds = bothEnds;
    if (!problems.empty()) raiseProblems(problems);
    const SteadyStateContinuationResult result =
        runInterruptible<SteadyStateContinuationResult>([&](const std::atomic<bool>& cancel) {
            SteadyStateContinuationOptions withCancel = settings;
            withCancel.continuation.cancel = &cancel;
            return continueSteadyStates(s, param, start, end, withCancel);
        });
    if (!result.problems.empty()) {
        for (const Problem& p : result.problems) problems.push_back(asContinuationArgument(p));
        raiseProblems(problems);
    }
    nlohmann::json j = steadyStateContinuationToJson(result);
    j["scenario"] = scenarioToJson(s);
    py::dict d = toPython(j).cast<py::dict>();
    py::list branches = d["branches"].cast<py::list>();
    for (std::size_t k = 0; k < result.branches.size(); ++k) {
        std::vector<double> parameter;
        std::vector<std::vector<double>> amplitudes, phases;
        std::vector<bool> stable;
        for (const SteadyStateBranchPoint& point : result.branches[k].points) {
            parameter.push_back(point.parameter);
            amplitudes.push_back(point.a);
            phases.push_back(point.phi);
            stable.push_back(point.stable);
        }
        py::dict branch = branches[k].cast<py::dict>();
        branchArrays(parameter, amplitudes, stable, branch);
        branch["phi"] = matrixFromRows(phases);
    }
    return d;
}

py::dict orbitContinuation(const Scenario& s, const std::string& param, double start, double end,
                           const ContinuationArguments& args, long long periods, long long segments,
                           std::optional<double> tolerance, std::optional<double> rtol,
                           std::optional<double> atol, int threads, py::handle state) {
    std::vector<Problem> problems;
    OrbitContinuationSettings settings;
    settings.parameter = param;
    settings.from = start;
    settings.to = end;
    ShootingSettings& shooting = settings.shooting;
    shooting.periods = countArgument(periods, "periods", 1, 1000, problems);
    shooting.segments = countArgument(segments, "segments", 1, 1000, problems);
    if (threads < 0 || threads > 1024) problems.push_back({"threads", "must be 0..1024"});
    shooting.flow.threads = threads;
    if (tolerance) shooting.tolerance = *tolerance;
    if (rtol) shooting.flow.rtol = *rtol;
    if (atol) shooting.flow.atol = *atol;
    stepArguments(args, settings.continuation, problems);
    std::vector<double> guess;
    if (!state.is_none()) {
        guess = numbersArgument(state, "state", problems);
        if (guess.size() != 2 * s.size()) {
            problems.push_back({"state", "needs 2n = " + std::to_string(2 * s.size()) +
                                             " values X1..Xn,V1..Vn (has " +
                                             std::to_string(guess.size()) + ")"});
        }
    }
    if (problems.empty()) {
        for (const Problem& p : validateOrbitContinuation(s, settings)) {
            problems.push_back(asContinuationArgument(p));
        }
    }
    if (!problems.empty()) raiseProblems(problems);
    const OrbitContinuationResult result =
        runInterruptible<OrbitContinuationResult>([&](const std::atomic<bool>& cancel) {
            OrbitContinuationSettings withCancel = settings;
            withCancel.continuation.cancel = &cancel;
            return continueOrbits(s, guess, withCancel);
        });
    nlohmann::json j = orbitContinuationToJson(s, result);
    if (!j.contains("scenario")) j["scenario"] = scenarioToJson(s);
    py::dict d = toPython(j).cast<py::dict>();
    std::vector<double> parameter;
    std::vector<std::vector<double>> amplitudes;
    std::vector<bool> stable;
    for (const OrbitBranchPoint& point : result.points) {
        parameter.push_back(point.parameter);
        amplitudes.push_back(point.amplitude);
        stable.push_back(point.stable);
    }
    py::list branches = d["branches"].cast<py::list>();
    if (branches.size() == 1) {
        py::dict branch = branches[0].cast<py::dict>();
        branchArrays(parameter, amplitudes, stable, branch);
    }
    if (!result.ok && result.points.empty()) {
        raiseSolverError("orbit continuation failed: " + result.message, d);
    }
    return d;
}

const char* const kContinuationDoc = R"doc(
Continues steady states in one scenario parameter, as ``chainlab-cli continue --json``:
``param`` (a0, Omega, alpha, beta, gamma, mu, eta, or a link coefficient such as
"beta_right.2") from ``start`` to ``end`` by pseudo-arclength continuation, with its folds
(where up and down sweeps jump), Hopf, period-doubling, Neimark-Sacker and branch points.

``method="slowflow"``: every steady state of the slow flow (:func:`steady_states`, with
``random_starts`` and ``seed``) at ``start`` (and, unless ``both_ends=False``, at ``end``)
continued across the interval, at most ``max_branches`` branches. ``method="orbit"``: the
periodic orbit of the full equations of period ``periods`` T shot (``segments``,
``tolerance``, ``rtol``, ``atol``, ``threads`` as in :func:`floquet`) from ``state`` (2n values
X_1..X_n, V_1..V_n at tau = 0 mod T) or from the scenario's run at ``start``, and its branch.
``max_step`` (arclength) and ``max_points`` bound the steps. Options of the other method raise
:class:`ScenarioError`, as the CLI refuses them.

Returns a dict with the keys of the CLI's JSON (method, parameter, branches, events, ...); each
branch also holds NumPy arrays ``parameter`` (points), ``amplitudes`` (points, n: a_i of the
slow flow, or half the range of X_i over the orbit), ``stable`` (points, bool) and for the slow
flow ``phi``. ``events`` are dicts with ``type`` ("fold", "hopf", ...) and ``parameter``. An
orbit that does not converge at ``start`` raises :class:`SolverError` with the dict in
``.result``. The GIL is released; Ctrl+C cancels (KeyboardInterrupt).
)doc";

}  // namespace

void bindContinuation(py::module_& m) {
    m.def(
        "continuation",
        [](py::handle scenario, const std::string& param, std::optional<double> start,
           std::optional<double> end, const std::string& method, std::optional<double> maxStep,
           std::optional<long long> maxPoints, std::optional<long long> maxBranches,
           std::optional<long long> randomStarts, std::optional<long long> seed,
           std::optional<bool> bothEnds, std::optional<long long> periods,
           std::optional<long long> segments, std::optional<double> tolerance,
           std::optional<double> rtol, std::optional<double> atol, std::optional<int> threads,
           py::handle state, py::handle preset, py::handle set, const py::kwargs& overrides) {
            std::vector<Problem> problems;
            if (!start) problems.push_back({"start", "give the start value"});
            if (!end) problems.push_back({"end", "give the end value"});
            const bool orbit = method == "orbit";
            if (!orbit && method != "slowflow") {
                problems.push_back(
                    {"method", "must be \"slowflow\" or \"orbit\" (is \"" + method + "\")"});
            }
            // As the CLI: each method's own options only.
            const std::vector<std::pair<const char*, bool>> orbitOnly = {
                {"periods", periods.has_value()},     {"segments", segments.has_value()},
                {"tolerance", tolerance.has_value()}, {"rtol", rtol.has_value()},
                {"atol", atol.has_value()},           {"threads", threads.has_value()},
                {"state", !state.is_none()}};
            const std::vector<std::pair<const char*, bool>> slowFlowOnly = {
                {"max_branches", maxBranches.has_value()},
                {"random_starts", randomStarts.has_value()},
                {"seed", seed.has_value()},
                {"both_ends", bothEnds.has_value()}};
            for (const auto& [name, given] : orbit ? slowFlowOnly : orbitOnly) {
                if (given) {
                    problems.push_back({name, orbit ? "belongs to method=\"slowflow\" (an orbit "
                                                      "branch starts from one orbit)"
                                                    : "belongs to method=\"orbit\""});
                }
            }
            const Scenario s = resolveScenario(scenario, preset, set, overrides);
            if (!problems.empty()) raiseProblems(problems);
            const ContinuationArguments args{maxStep, maxPoints};
            if (!orbit) {
                const SteadyStateOptions search{};
                return slowFlowContinuation(s, param, *start, *end, args, maxBranches,
                                            randomStarts.value_or(search.randomStarts),
                                            seed.value_or(search.seed), bothEnds.value_or(true));
            }
            const ShootingSettings shooting{};
            return orbitContinuation(s, param, *start, *end, args,
                                     periods.value_or(shooting.periods),
                                     segments.value_or(shooting.segments), tolerance, rtol, atol,
                                     threads.value_or(0), state);
        },
        py::arg("scenario") = py::none(), py::arg("param") = "Omega", py::arg("start") = py::none(),
        py::arg("end") = py::none(), py::kw_only(), py::arg("method") = "slowflow",
        py::arg("max_step") = py::none(), py::arg("max_points") = py::none(),
        py::arg("max_branches") = py::none(), py::arg("random_starts") = py::none(),
        py::arg("seed") = py::none(), py::arg("both_ends") = py::none(),
        py::arg("periods") = py::none(), py::arg("segments") = py::none(),
        py::arg("tolerance") = py::none(), py::arg("rtol") = py::none(),
        py::arg("atol") = py::none(), py::arg("threads") = py::none(),
        py::arg("state") = py::none(), py::arg("preset") = py::none(), py::arg("set") = py::none(),
        (std::string(kContinuationDoc) + kScenarioArgumentsDoc).c_str());
}

}  // namespace chainlab::python
