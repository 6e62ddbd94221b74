// chainlab.modes (natural frequencies and mode shapes of the linear chain, SPEC §4, with the
// in-phase / anti-phase predictions of Eqs. 29 and 35) and chainlab.response (the linear damped
// steady state for any n, modes.hpp), as `chainlab-cli modes` and `chainlab-cli response`.
#include <cmath>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "chainlab/model/modes.hpp"
#include "chainlab/model/predictions.hpp"
#include "scenario_source.hpp"

namespace py = pybind11;

namespace chainlab::python {

namespace {

const char* const kModesDoc = R"doc(
The linear chain's natural frequencies and modes (beta = 0, no friction; SPEC 4) and the
predictions of the averaged equations, as ``chainlab-cli modes`` prints them: a dict with
``frequencies`` (ascending Omega_k, array of n), ``shapes`` (n x n array, row k the shape of
mode k, max |.| = 1), ``predictions`` (``in_phase`` Omega^(1) = 0 of Eq. 35, ``anti_phase``
Eq. 35 or the mean of Eq. 29, ``per_oscillator`` Eq. 29 per i) and ``excitation`` (a0, Omega).
)doc";

const char* const kResponseDoc = R"doc(
The linear damped steady state X_i = Re(Z_i e^{i Omega tau}) for ``points`` excitation
frequencies from ``Omega_from`` to ``Omega_to`` (the complex solve of modes.hpp, which
generalises Eqs. 36-37 to any n; beta and friction ignored), as ``chainlab-cli response``: a
dict with ``Omega`` (points), ``amplitude`` and ``phase`` (n x points: row i-1 is |Z_i| and
arg Z_i in (-pi, pi] of oscillator i).
)doc";

}  // namespace

void bindLinear(py::module_& m) {
    m.def(
        "modes",
        [](py::handle scenario, py::handle preset, py::handle set, const py::kwargs& overrides) {
            const Scenario s = resolveScenario(scenario, preset, set, overrides);
            const Chain chain = s.buildChain();
            NaturalModes modes = naturalModes(chain);
            py::dict result, predictions, excitation;
            result["frequencies"] = adoptVector(std::move(modes.frequencies));
            result["shapes"] = matrixFromRows(modes.shapes);
            predictions["in_phase"] = kInPhasePrediction;
            predictions["anti_phase"] = antiPhasePrediction(s);
            predictions["per_oscillator"] =
                adoptVector(antiPhasePredictions(chain, s.excitation.a0));
            result["predictions"] = predictions;
            excitation["a0"] = s.excitation.a0;
            excitation["Omega"] = s.excitation.Omega;
            result["excitation"] = excitation;
            return result;
        },
        py::arg("scenario") = py::none(), py::kw_only(), py::arg("preset") = py::none(),
        py::arg("set") = py::none(), (std::string(kModesDoc) + kScenarioArgumentsDoc).c_str());

    m.def(
        "response",
        [](py::handle scenario, py::handle preset, py::handle set, double from, double to,
           long points, const py::kwargs& overrides) {
            std::vector<Problem> problems;
            if (!(from > 0) || !std::isfinite(from)) {
                problems.push_back({"Omega_from", "must be positive"});
            }
            if (!(to > from) || !std::isfinite(to)) {
                problems.push_back({"Omega_to", "must be larger than Omega_from"});
            }
            if (points < 2 || points > 10000000) problems.push_back({"points", "must be 2..1e7"});
            if (!problems.empty()) raiseProblems(problems);
            const Scenario s = resolveScenario(scenario, preset, set, overrides);
            const Chain chain = s.buildChain();
            ResponseCurve curve =
                linearResponseCurve(chain, s.excitation.a0, from, to, static_cast<int>(points));
            py::dict result;
            result["Omega"] = adoptVector(std::move(curve.Omega));
            result["amplitude"] = matrixFromRows(curve.amplitude);
            result["phase"] = matrixFromRows(curve.phase);
            return result;
        },
        py::arg("scenario") = py::none(), py::kw_only(), py::arg("preset") = py::none(),
        py::arg("set") = py::none(), py::arg("Omega_from") = 0.01, py::arg("Omega_to") = 3.0,
        py::arg("points") = 600, (std::string(kResponseDoc) + kScenarioArgumentsDoc).c_str());
}

}  // namespace chainlab::python
