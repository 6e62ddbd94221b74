// chainlab.floquet: a periodic orbit of the full equations by shooting, with its Floquet
// multipliers and stability (periodic_orbit.hpp), as `chainlab-cli floquet --json`.
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <nlohmann/json.hpp>

#include "analysis_arguments.hpp"
#include "arrays.hpp"
#include "bindings.hpp"
#include "chainlab/files/trace_csv.hpp"
#include "chainlab/nonlinear/periodic_orbit.hpp"
#include "interruptible.hpp"
#include "json_bridge.hpp"
#include "scenario_source.hpp"

namespace py = pybind11;

namespace chainlab::python {

namespace {

// A slow-flow state as 2n values a_1..a_n, phi_1..phi_n or as a dict with "a" and "phi" (a
// state of steady_states()).
std::vector<double> slowFlowGuess(const Scenario& s, py::handle given,
                                  std::vector<Problem>& problems) {
    const std::size_t n = s.size();
    std::vector<double> a, phi;
    if (py::isinstance<py::dict>(given)) {
        const py::dict d = given.cast<py::dict>();
        if (!d.contains("a") || !d.contains("phi")) {
            problems.push_back({"slow_flow", "a dict needs \"a\" and \"phi\""});
            return {};
        }
        a = numbersArgument(d["a"], "slow_flow", problems);
        phi = numbersArgument(d["phi"], "slow_flow", problems);
    } else {
        const std::vector<double> values = numbersArgument(given, "slow_flow", problems);
        if (values.size() == 2 * n) {
            a.assign(values.begin(), values.begin() + static_cast<long>(n));
            phi.assign(values.begin() + static_cast<long>(n), values.end());
        }
    }
    if (a.size() != n || phi.size() != n) {
        problems.push_back(
            {"slow_flow", "needs n = " + std::to_string(n) + " amplitudes a and n phases phi"});
        return {};
    }
    return stateFromSlowFlow(s, a, phi);
}

struct FloquetRun {
    PeriodicOrbit orbit;
    std::vector<double> guess;
    std::string origin;
    std::string failure;  // the run giving the guess failed
};

const char* const kFloquetDoc = R"doc(
A periodic orbit of the full equations of motion by shooting, with its Floquet multipliers, as
``chainlab-cli floquet --json``: Newton on the period map over ``periods`` T (T = 2 pi /
Omega; ``segments`` > 1 for multiple shooting) from ``state`` (2n values X_1..X_n, V_1..V_n at
tau = 0 mod T), from ``slow_flow`` (2n values a_1..a_n, phi_1..phi_n, or a state dict of
:func:`steady_states`) or, by default, from the scenario's run to run.tau_end carried on to a
period start. ``tolerance`` bounds the matching error relative to max(1, |x|), ``rtol`` and
``atol`` the integration, ``max_iterations`` the Newton iterations; ``threads`` integrates
the segments in parallel.

Returns a dict with the keys of the CLI's JSON: converged, ``state`` {X, V} (NumPy arrays, the
state at tau = 0 mod the period), period, periods, segments, ``multipliers`` (complex NumPy
array, by decreasing modulus), ``moduli``, ``stable`` (every modulus < 1), iterations,
residual, tolerance, solver, guess {origin, state}; and ``monodromy`` (2n, 2n). An orbit that
does not converge raises :class:`SolverError` with the dict in ``.result``. The GIL is
released; the shooting takes no cancel flag, so Ctrl+C is raised once it has ended.
)doc";

}  // namespace

void bindFloquet(py::module_& m) {
    const ShootingSettings defaults{};
    m.def(
        "floquet",
        [](py::handle scenario, py::handle state, py::handle slowFlow, long long periods,
           long long segments, long long maxIterations, double tolerance, double rtol, double atol,
           int threads, py::handle preset, py::handle set, const py::kwargs& overrides) {
            std::vector<Problem> problems;
            ShootingSettings settings;
            settings.periods = countArgument(periods, "periods", 1, 1000, problems);
            settings.segments = countArgument(segments, "segments", 1, 1000, problems);
            settings.maxIterations =
                countArgument(maxIterations, "max_iterations", 0, 10000, problems);
            settings.tolerance = tolerance;
            settings.flow.rtol = rtol;
            settings.flow.atol = atol;
            if (threads < 0 || threads > 1024) problems.push_back({"threads", "must be 0..1024"});
            settings.flow.threads = threads;
            if (problems.empty()) problems = validateShooting(settings);
            const Scenario s = resolveScenario(scenario, preset, set, overrides);
            FloquetRun run;
            if (!state.is_none() && !slowFlow.is_none()) {
                problems.push_back({"state", "give one of state and slow_flow"});
            } else if (!state.is_none()) {
                run.guess = numbersArgument(state, "state", problems);
                run.origin = "given state";
                if (run.guess.size() != 2 * s.size()) {
                    problems.push_back({"state", "needs 2n = " + std::to_string(2 * s.size()) +
                                                     " values (has " +
                                                     std::to_string(run.guess.size()) + ")"});
                }
            } else if (!slowFlow.is_none()) {
                run.guess = slowFlowGuess(s, slowFlow, problems);
                run.origin = "slow-flow state";
            }
            if (!problems.empty()) raiseProblems(problems);
            run = runInterruptible<FloquetRun>([&](const std::atomic<bool>&) {
                FloquetRun r = run;
                if (r.guess.empty()) {
                    const OrbitGuess fromRun = guessFromRun(s, settings.flow);
                    if (fromRun.state.empty()) {
                        r.failure = fromRun.message;
                        return r;
                    }
                    r.guess = fromRun.state;
                    r.origin = "the run's end state at tau = " + formatDouble(fromRun.tau);
                }
                r.orbit = shootPeriodicOrbit(s, r.guess, settings);
                return r;
            });
            if (!run.failure.empty()) {
                raiseSolverError("the run giving the guess failed: " + run.failure, py::none());
            }
            nlohmann::json j = periodicOrbitToJson(s, settings, run.orbit);
            j["guess"] = {{"origin", run.origin}, {"state", run.guess}};
            py::dict d = toPython(j).cast<py::dict>();
            const std::size_t n = s.size();
            if (run.orbit.state.size() == 2 * n) {
                py::dict orbitState;
                orbitState["X"] = adoptVector(std::vector<double>(
                    run.orbit.state.begin(), run.orbit.state.begin() + static_cast<long>(n)));
                orbitState["V"] = adoptVector(std::vector<double>(
                    run.orbit.state.begin() + static_cast<long>(n), run.orbit.state.end()));
                d["state"] = orbitState;
            }
            d["multipliers"] = complexArray(run.orbit.multipliers);
            std::vector<double> moduli;
            for (const auto& mu : run.orbit.multipliers) moduli.push_back(std::abs(mu));
            d["moduli"] = adoptVector(std::move(moduli));
            d["monodromy"] = matrixFromEigen(run.orbit.monodromy);
            if (!run.orbit.converged) {
                raiseSolverError("not converged: " + run.orbit.message, d);
            }
            return d;
        },
        py::arg("scenario") = py::none(), py::kw_only(), py::arg("state") = py::none(),
        py::arg("slow_flow") = py::none(), py::arg("periods") = defaults.periods,
        py::arg("segments") = defaults.segments, py::arg("max_iterations") = defaults.maxIterations,
        py::arg("tolerance") = defaults.tolerance, py::arg("rtol") = defaults.flow.rtol,
        py::arg("atol") = defaults.flow.atol, py::arg("threads") = 0,
        py::arg("preset") = py::none(), py::arg("set") = py::none(),
        (std::string(kFloquetDoc) + kScenarioArgumentsDoc).c_str());
}

}  // namespace chainlab::python
