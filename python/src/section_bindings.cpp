// chainlab.section: the stroboscopic (Poincaré) section of the full equations of motion and its
// response class (section.hpp), as `chainlab-cli section`.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <nlohmann/json.hpp>

#include "analysis_arguments.hpp"
#include "arrays.hpp"
#include "bindings.hpp"
#include "chainlab/analyse/section.hpp"
#include "interruptible.hpp"
#include "json_bridge.hpp"
#include "scenario_source.hpp"

namespace py = pybind11;

namespace chainlab::python {

namespace {

struct SectionResult {
    Scenario scenario;
    StroboscopicSection section;
    SectionSettings settings;
    ResponseClassification classification;
};

// Points × oscillators of X (velocity = false) or V, C order.
py::array_t<double> pointsOf(const StroboscopicSection& s, bool velocity) {
    std::vector<double> data;
    data.reserve(s.points() * s.n);
    for (std::size_t k = 0; k < s.points(); ++k) {
        for (std::size_t i = 0; i < s.n; ++i) data.push_back(velocity ? s.V(k, i) : s.X(k, i));
    }
    return adoptVector(std::move(data),
                       {static_cast<py::ssize_t>(s.points()), static_cast<py::ssize_t>(s.n)});
}

const char* const kSectionDoc = R"doc(
The stroboscopic (Poincare) section, as ``chainlab-cli section``: the state of the full
equations of motion at tau_k = (transient_periods + k + phase) T, T = 2 pi / Omega,
k = 0..periods-1, after a transient of ``transient_periods`` periods (run.tau_end is not used),
and the response class from the points: "period-p" (p <= 16) when every point returns to within
``tolerance`` (relative to the orbit's amplitude scale) after p periods, else "quasi-periodic"
or "not settled". Chaos needs the largest Lyapunov exponent (:func:`lyapunov`): given as
``largest_lyapunov``, a response that is not periodic is "chaotic" above 1e-3 per unit tau.

Returns a :class:`SectionResult`: ``tau`` (K,), ``X`` and ``V`` (K, n) NumPy arrays,
``classification`` (a dict: label, kind, period, mismatch, tolerance, amplitude_scale,
contraction) with ``label``, ``period`` and ``kind`` as attributes too. Bad settings raise
:class:`ScenarioError` naming the argument; a solver failure :class:`SolverError` with the
points so far in ``.result``. The GIL is released; Ctrl+C stops the run.
)doc";

}  // namespace

void bindSection(py::module_& m) {
    py::class_<SectionResult>(m, "SectionResult", "The points and class of :func:`section`.")
        .def_readonly("scenario", &SectionResult::scenario, "The scenario that ran.")
        .def_property_readonly(
            "tau", [](const SectionResult& r) { return adoptVector(std::vector(r.section.tau)); },
            "The section times tau_k, (K,).")
        .def_property_readonly(
            "X", [](const SectionResult& r) { return pointsOf(r.section, false); },
            "Displacements X_i at the points, (K, n).")
        .def_property_readonly(
            "V", [](const SectionResult& r) { return pointsOf(r.section, true); },
            "Velocities dX_i/dtau at the points, (K, n).")
        .def_property_readonly(
            "end_state",
            [](const SectionResult& r) { return adoptVector(std::vector(r.section.endState)); },
            "[X_1..X_n, V_1..V_n] at (transient_periods + periods) T.")
        .def_property_readonly(
            "classification",
            [](const SectionResult& r) { return classificationToPython(r.classification); },
            "The response class as a dict (label, kind, period, mismatch, ...).")
        .def_property_readonly(
            "label", [](const SectionResult& r) { return responseLabel(r.classification); },
            "\"period-1\", \"period-3\", \"quasi-periodic\", \"chaotic\", \"not settled\".")
        .def_property_readonly(
            "period", [](const SectionResult& r) { return r.classification.period; },
            "p of a period-p response, else 0.")
        .def_property_readonly(
            "kind", [](const SectionResult& r) { return responseKindName(r.classification.kind); },
            "\"periodic\", \"quasi-periodic\", \"chaotic\" or \"not settled\".")
        .def_property_readonly(
            "status",
            [](const SectionResult& r) { return runStatusName(r.section.outcome.status); },
            "\"finished\", \"failed\" or \"cancelled\".")
        .def(
            "to_dict",
            [](const SectionResult& r) {
                return toPython(sectionSummaryToJson(r.section, r.settings, r.classification));
            },
            "The JSON of ``section --json`` (settings, classification, points, solver) as a "
            "dict.")
        .def("__repr__", [](const SectionResult& r) {
            return "<chainlab.SectionResult " + std::to_string(r.section.points()) + " points, " +
                   responseLabel(r.classification) + ">";
        });

    m.def(
        "section",
        [](py::handle scenario, long long transientPeriods, long long periods, double phase,
           double tolerance, std::optional<double> largestLyapunov, py::handle preset,
           py::handle set, const py::kwargs& overrides) {
            std::vector<Problem> problems;
            SectionSettings settings;
            settings.transientPeriods = countArgument(transientPeriods, "transient_periods", 0,
                                                      kMaxPeriodsArgument, problems);
            settings.periods = countArgument(periods, "periods", 1, kMaxPeriodsArgument, problems);
            settings.phase = phase;
            if (!(phase >= 0.0 && phase < 1.0)) {
                problems.push_back({"phase", "must be a fraction of the period in [0, 1)"});
            }
            ClassificationSettings classification;
            classification.tolerance = tolerance;
            if (!(tolerance > 0.0)) problems.push_back({"tolerance", "must be positive"});
            if (largestLyapunov && !std::isfinite(*largestLyapunov)) {
                problems.push_back({"largest_lyapunov", "must be a finite number or None"});
            }
            if (!problems.empty()) raiseProblems(problems);
            SectionResult result;
            result.scenario = resolveScenario(scenario, preset, set, overrides);
            result.settings = settings;
            result.section =
                runInterruptible<StroboscopicSection>([&](const std::atomic<bool>& cancel) {
                    return stroboscopicSection(result.scenario, settings, &cancel);
                });
            result.classification =
                classifyResponse(result.section, classification, largestLyapunov);
            if (result.section.outcome.status == RunStatus::Failed) {
                const std::string message = "solver failed: " + result.section.outcome.message;
                raiseSolverError(message, py::cast(std::move(result)));
            }
            return result;
        },
        py::arg("scenario") = py::none(), py::kw_only(), py::arg("transient_periods") = 200,
        py::arg("periods") = 64, py::arg("phase") = 0.0, py::arg("tolerance") = 1e-4,
        py::arg("largest_lyapunov") = py::none(), py::arg("preset") = py::none(),
        py::arg("set") = py::none(), (std::string(kSectionDoc) + kScenarioArgumentsDoc).c_str());
}

}  // namespace chainlab::python
