// chainlab.Scenario: a validated scenario (model.hpp), made from a preset, a scenario document
// or overrides, and written back in the scenario-file format (files/scenario_json.hpp).
#include <string>

#include <pybind11/stl.h>
#include <nlohmann/json.hpp>

#include "bindings.hpp"
#include "chainlab/files/scenario_json.hpp"
#include "chainlab/model/predictions.hpp"
#include "chainlab/model/presets.hpp"
#include "json_bridge.hpp"
#include "scenario_source.hpp"

namespace py = pybind11;

namespace chainlab::python {

namespace {

std::string withScenarioDoc(const char* text) {
    return std::string(text) + "\n" + kScenarioArgumentsDoc;
}

std::string scenarioRepr(const Scenario& s) {
    std::string text = "<chainlab.Scenario";
    if (!s.title.empty()) text += " '" + s.title + "'";
    char numbers[160];
    std::snprintf(numbers, sizeof numbers, " n=%zu a0=%g Omega=%g tau_end=%g%s>", s.size(),
                  s.excitation.a0, s.excitation.Omega, s.run.tauEnd,
                  s.friction.enabled ? " friction" : "");
    return text + numbers;
}

}  // namespace

void bindScenario(py::module_& m) {
    py::class_<Scenario> cls(m, "Scenario", R"doc(
A validated scenario: the chain (Eq. 7 coefficients, uniform, per link or dimensional), the
excitation X_0 = a0 cos(Omega tau), dry friction (Eq. 43), the initial displacements, the run
settings and the steady-state analysis window. Immutable from Python: :meth:`updated` returns a
changed copy. Made by :func:`scenario`, :meth:`preset`, :meth:`from_json` or :meth:`basic`.)doc");
    cls.def(py::init([](py::handle scenario, py::handle preset, py::handle set,
                        const py::kwargs& overrides) {
                return resolveScenario(scenario, preset, set, overrides);
            }),
            py::arg("scenario") = py::none(), py::kw_only(), py::arg("preset") = py::none(),
            py::arg("set") = py::none(), withScenarioDoc("The same as :func:`scenario`.").c_str())
        .def(
            "__eq__",
            [](const Scenario& a, const Scenario& b) {
                return scenarioToJson(a) == scenarioToJson(b);
            },
            py::is_operator(), "Equal when their scenario files are equal.")
        .def_static(
            "preset",
            [](const std::string& name, py::handle set, const py::kwargs& overrides) {
                return resolveScenario(py::none(), py::str(name), set, overrides);
            },
            py::arg("name"), py::arg("set") = py::none(),
            "The preset `name` (e.g. \"fig6b\"; see :func:`presets`), with optional dotted-key "
            "overrides in ``set`` or as keyword arguments. Raises ScenarioError (a ValueError) "
            "for an unknown name or a bad override.")
        .def_static(
            "from_json",
            [](py::handle document) {
                return resolveScenario(document, py::none(), py::none(), py::dict());
            },
            py::arg("document"),
            "A scenario from a dict in the scenario-file format (\"schema\": 1) or its JSON "
            "text. Unknown keys and wrong types are errors, as in scenario files: raises "
            "ScenarioError (a ValueError) naming each field.")
        .def_static(
            "basic",
            [](std::size_t n) {
                const Scenario s = basicScenario(n);
                const std::vector<Problem> problems = validate(s);
                if (!problems.empty()) raiseProblems(problems);
                return s;
            },
            py::arg("n") = 3,
            "The paper's basic data set (Eqs. 33-34): a uniform chain of n oscillators, alpha = "
            "1, beta = 0.1, gamma = 0.02, a0 = 0.5, with Omega at the anti-phase prediction of "
            "Eq. 35.")
        .def(
            "updated",
            [](const Scenario& s, py::handle set, const py::kwargs& overrides) {
                return resolveScenario(py::cast(s), py::none(), set, overrides);
            },
            py::arg("set") = py::none(),
            "A copy with dotted-key overrides from ``set`` and keyword arguments, e.g. "
            "``s.updated(**{\"chain.n\": 10})``, validated again.")
        .def(
            "to_dict", [](const Scenario& s) { return toPython(scenarioToJson(s)); },
            "The scenario as a dict in the scenario-file format (reloadable by from_json).")
        .def(
            "to_json",
            [](const Scenario& s, int indent) { return scenarioToJson(s).dump(indent) + "\n"; },
            py::arg("indent") = 2, "The scenario as scenario-file JSON text.")
        .def_property_readonly(
            "n", [](const Scenario& s) { return s.size(); }, "Number of oscillators.")
        .def_readonly("title", &Scenario::title, "Title (presets: what the figure shows).")
        .def_readonly("note", &Scenario::note, "Note on the scenario.")
        .def_readonly("figure", &Scenario::figure, "The paper's figure reproduced, e.g. \"6b\".")
        .def_property_readonly(
            "a0", [](const Scenario& s) { return s.excitation.a0; },
            "Excitation amplitude a0 (non-dimensional).")
        .def_property_readonly(
            "Omega", [](const Scenario& s) { return s.excitation.Omega; },
            "Excitation frequency Omega (non-dimensional).")
        .def_property_readonly(
            "period", [](const Scenario& s) { return s.excitation.period(); },
            "Excitation period T = 2 pi / Omega.")
        .def_property_readonly(
            "tau_end", [](const Scenario& s) { return s.run.tauEnd; }, "End of the run, tau.")
        .def_property_readonly(
            "samples_per_period", [](const Scenario& s) { return s.run.samplesPerPeriod; },
            "Grid samples per period: the grid step is h = T / samples_per_period.")
        .def_property_readonly(
            "friction", [](const Scenario& s) { return s.friction.enabled; },
            "Whether dry friction (Eq. 43) is on.")
        .def_property_readonly(
            "method", [](const Scenario& s) { return std::string(methodName(s.resolvedMethod())); },
            "The integration method the run uses (\"auto\" resolved by friction).")
        .def_property_readonly(
            "initial_displacements", [](const Scenario& s) { return s.initialDisplacements(); },
            "X_i0 for i = 1..n.")
        .def_property_readonly(
            "anti_phase_prediction", [](const Scenario& s) { return antiPhasePrediction(s); },
            "Omega of the anti-phase state predicted by the averaged equations: Eq. 35 for a "
            "uniform chain, the mean of Eq. 29 otherwise.")
        .def("__repr__", &scenarioRepr);

    m.def(
        "scenario",
        [](py::handle scenario, py::handle preset, py::handle set, const py::kwargs& overrides) {
            return resolveScenario(scenario, preset, set, overrides);
        },
        py::arg("scenario") = py::none(), py::kw_only(), py::arg("preset") = py::none(),
        py::arg("set") = py::none(),
        withScenarioDoc("A validated :class:`Scenario`, e.g. ``chainlab.scenario(preset=\"fig6b\", "
                        "**{\"excitation.Omega\": 0.4})``.")
            .c_str());

    m.def(
        "presets",
        [] {
            py::list list;
            for (const PresetInfo& p : listPresets()) {
                py::dict d;
                d["name"] = p.name;
                d["title"] = p.title;
                d["note"] = p.note;
                d["path"] = p.path;
                list.append(d);
            }
            return list;
        },
        "The presets (the paper's figures and the teaching demos) as dicts with name, title, "
        "note and path, sorted by name. Searched as by the CLI: $CHAINLAB_PRESET_DIR, "
        "../share/chainlab/presets beside the interpreter, the install prefix, the source tree.");
}

}  // namespace chainlab::python
