// chainlab.lyapunov: the largest Lyapunov exponents of the equations of motion by Benettin's
// method (lyapunov.hpp), as `chainlab-cli lyapunov`.
#include <numeric>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <nlohmann/json.hpp>

#include "analysis_arguments.hpp"
#include "arrays.hpp"
#include "bindings.hpp"
#include "chainlab/analyse/lyapunov.hpp"
#include "interruptible.hpp"
#include "json_bridge.hpp"
#include "scenario_source.hpp"

namespace py = pybind11;

namespace chainlab::python {

namespace {

struct LyapunovRun {
    Scenario scenario;
    LyapunovSettings settings;
    LyapunovResult result;
};

LyapunovVerdict verdictOf(const LyapunovResult& r) {
    return r.exponents.empty() ? LyapunovVerdict::Undecided
                               : classifyByLargestExponent(r.exponents[0], r.convergenceBand[0]);
}

const char* const kLyapunovDoc = R"doc(
The ``exponents`` largest Lyapunov exponents (1 <= m <= 2n; 2n: the whole spectrum), as
``chainlab-cli lyapunov``: the state and m tangent vectors of the variational equations are
integrated together; after ``transient_periods`` forcing periods they are re-orthonormalised
(QR) once per period for ``periods`` periods and log |R_kk| accumulated. With friction the
implicit rosenbrock4 integrates (stiff tangent dynamics).

Returns a :class:`LyapunovResult`: ``exponents`` (m,) largest first in 1/tau, ``convergence``
(m, P) the running estimates after each period, ``band`` (m,) their largest distance from the
final value over the second half, ``trace`` the time average of trace J (the sum of all 2n
exponents, Liouville), ``sum``, ``verdict`` ("regular", "chaotic", "undecided"). Bad settings
raise :class:`ScenarioError` naming the argument; a solver failure :class:`SolverError` (with
the estimate so far in ``.result`` when some periods were accumulated). The GIL is released;
Ctrl+C stops the run.
)doc";

}  // namespace

void bindLyapunov(py::module_& m) {
    py::class_<LyapunovRun>(m, "LyapunovResult", "The exponents of :func:`lyapunov`.")
        .def_readonly("scenario", &LyapunovRun::scenario, "The scenario that ran.")
        .def_property_readonly(
            "exponents",
            [](const LyapunovRun& r) { return adoptVector(std::vector(r.result.exponents)); },
            "lambda_1 >= lambda_2 >= ... (1/tau), (m,).")
        .def_property_readonly(
            "convergence",
            [](const LyapunovRun& r) { return matrixFromRows(r.result.convergence); },
            "Running estimate of exponent k after p + 1 periods, (m, P).")
        .def_property_readonly(
            "band",
            [](const LyapunovRun& r) { return adoptVector(std::vector(r.result.convergenceBand)); },
            "Per exponent: max |running estimate - final| over the second half of the periods.")
        .def_property_readonly(
            "trace", [](const LyapunovRun& r) { return r.result.traceJacobian; },
            "Time average of trace J over the accumulated periods: the sum of all 2n exponents.")
        .def_property_readonly(
            "sum",
            [](const LyapunovRun& r) {
                return std::accumulate(r.result.exponents.begin(), r.result.exponents.end(), 0.0);
            },
            "Sum of the computed exponents.")
        .def_property_readonly(
            "verdict",
            [](const LyapunovRun& r) { return lyapunovVerdictName(verdictOf(r.result)); },
            "\"chaotic\" when lambda_1 exceeds 1e-3 by more than its band, \"regular\" when it is "
            "below by more, else \"undecided\".")
        .def_property_readonly(
            "periods", [](const LyapunovRun& r) { return r.result.periods; },
            "Periods accumulated.")
        .def_property_readonly(
            "finished", [](const LyapunovRun& r) { return r.result.finished; },
            "False when the integrator failed part way.")
        .def_property_readonly(
            "message", [](const LyapunovRun& r) { return r.result.message; },
            "Why the run did not finish, else empty.")
        .def(
            "to_dict",
            [](const LyapunovRun& r) {
                return toPython(lyapunovSummaryToJson(r.scenario, r.settings, r.result));
            },
            "The JSON of ``lyapunov --json`` as a dict.")
        .def("__repr__", [](const LyapunovRun& r) {
            return "<chainlab.LyapunovResult " + std::to_string(r.result.exponents.size()) +
                   " exponents, " + lyapunovVerdictName(verdictOf(r.result)) + ">";
        });

    m.def(
        "lyapunov",
        [](py::handle scenario, long long exponents, long long transientPeriods, long long periods,
           py::handle preset, py::handle set, const py::kwargs& overrides) {
            std::vector<Problem> problems;
            LyapunovRun run;
            run.settings.exponents =
                countArgument(exponents, "exponents", 1, 2LL * kMaxOscillators, problems);
            run.settings.transientPeriods = countArgument(transientPeriods, "transient_periods", 0,
                                                          kMaxPeriodsArgument, problems);
            run.settings.periods =
                countArgument(periods, "periods", 1, kMaxPeriodsArgument, problems);
            if (!problems.empty()) raiseProblems(problems);
            run.scenario = resolveScenario(scenario, preset, set, overrides);
            problems = validateLyapunov(run.scenario, run.settings);
            if (!problems.empty()) raiseProblems(problems);
            run.result = runInterruptible<LyapunovResult>([&](const std::atomic<bool>& cancel) {
                return lyapunovExponents(run.scenario, run.settings, &cancel);
            });
            if (!run.result.finished) {
                const std::string message = "solver failed: " + run.result.message;
                raiseSolverError(message, run.result.periods > 0 ? py::cast(std::move(run))
                                                                 : py::object(py::none()));
            }
            return run;
        },
        py::arg("scenario") = py::none(), py::kw_only(), py::arg("exponents") = 1,
        py::arg("transient_periods") = 100, py::arg("periods") = 500,
        py::arg("preset") = py::none(), py::arg("set") = py::none(),
        (std::string(kLyapunovDoc) + kScenarioArgumentsDoc).c_str());
}

}  // namespace chainlab::python
