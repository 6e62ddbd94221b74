#include "scenario_source.hpp"

#include <nlohmann/json.hpp>

#include "chainlab/files/atomic_file.hpp"
#include "chainlab/files/scenario_json.hpp"
#include "chainlab/model/presets.hpp"
#include "json_bridge.hpp"

namespace py = pybind11;
using nlohmann::json;

namespace chainlab::python {

namespace {

PyObject* scenarioErrorType = nullptr;

// Applies one override the way --set does: a str value is parsed as the CLI parses the text
// after '=' (JSON when it can be, else a bare word), any other value is converted as it is.
void applyPythonOverride(json& document, py::handle key, py::handle value,
                         std::vector<Problem>& problems) {
    if (!py::isinstance<py::str>(key)) {
        problems.push_back({"set", "keys must be strings such as \"excitation.Omega\""});
        return;
    }
    const std::string path = key.cast<std::string>();
    std::string text;
    if (py::isinstance<py::str>(value)) {
        text = value.cast<std::string>();
    } else {
        json converted;
        if (auto problem = fromPython(value, path, converted)) {
            problems.push_back(*problem);
            return;
        }
        text = converted.dump();
    }
    if (auto problem = applyOverride(document, path + "=" + text)) problems.push_back(*problem);
}

// The scenario document before overrides, and its origin for problems that name no field.
bool baseDocument(py::handle scenario, py::handle preset, json& document, std::string& origin,
                  std::vector<Problem>& problems) {
    if (!preset.is_none() && !scenario.is_none()) {
        problems.push_back({"preset", "give either preset or scenario, not both"});
        return false;
    }
    std::string text;
    if (!preset.is_none()) {
        if (!py::isinstance<py::str>(preset)) {
            problems.push_back({"preset", "must be a preset name such as \"fig6b\""});
            return false;
        }
        const std::string name = preset.cast<std::string>();
        const std::optional<std::string> path = findPreset(name);
        if (!path) {
            // loadPreset words the message with the list of known presets.
            const Parsed<Scenario> missing = loadPreset(name);
            problems.insert(problems.end(), missing.problems.begin(), missing.problems.end());
            return false;
        }
        origin = *path;
        std::string error;
        const std::optional<std::string> content = readTextFile(*path, &error);
        if (!content) {
            problems.push_back({*path, error});
            return false;
        }
        text = *content;
    } else if (scenario.is_none()) {
        document = scenarioToJson(basicScenario(3));
        origin = "(basic data set)";
        return true;
    } else if (py::isinstance<Scenario>(scenario)) {
        document = scenarioToJson(scenario.cast<const Scenario&>());
        origin = "scenario";
        return true;
    } else if (py::isinstance<py::dict>(scenario)) {
        origin = "scenario";
        if (auto problem = fromPython(scenario, "", document)) {
            if (problem->field.empty()) problem->field = "scenario";
            problems.push_back(*problem);
            return false;
        }
        return true;
    } else if (py::isinstance<py::str>(scenario)) {
        origin = "scenario";
        text = scenario.cast<std::string>();
    } else {
        problems.push_back({"scenario", "must be a chainlab.Scenario, a dict or JSON text"});
        return false;
    }
    document = json::parse(text, nullptr, false);
    if (document.is_discarded()) {
        // Let the core word the parse error with its position.
        const Parsed<Scenario> parsed = scenarioFromText(text, origin);
        problems.insert(problems.end(), parsed.problems.begin(), parsed.problems.end());
        return false;
    }
    return true;
}

}  // namespace

const char* const kScenarioArgumentsDoc = R"doc(
The scenario is ``scenario`` (a :class:`Scenario`, a dict in the scenario-file format or its
JSON text) or ``preset`` (a name from :func:`presets`), by default the basic data set
(Eqs. 33-34, n = 3). ``set`` (a dict) and further keyword arguments override fields by dotted
key, as the CLI's ``--set key.path=value`` does, e.g. ``**{"excitation.Omega": 0.4}``; a str
value is read as the CLI reads it (JSON when it parses, else a word). Bad input raises
:class:`ScenarioError` (a ValueError) with one "field: message" line per problem.)doc";

void registerScenarioError(py::module_& module) {
    static py::exception<std::runtime_error> error(module, "ScenarioError", PyExc_ValueError);
    scenarioErrorType = error.ptr();
    error.doc() =
        "Bad scenario or argument: str() lists one \"field: message\" line per problem, "
        "``problems`` holds them as (field, message) tuples. A ValueError.";
}

void raiseProblems(const std::vector<Problem>& problems) {
    std::string text;
    py::list list;
    for (const Problem& p : problems) {
        text += (text.empty() ? "" : "\n") + toString(p);
        list.append(py::make_tuple(p.field, p.message));
    }
    py::object error = py::reinterpret_borrow<py::object>(scenarioErrorType)(text);
    error.attr("problems") = list;
    PyErr_SetObject(scenarioErrorType, error.ptr());
    throw py::error_already_set();
}

Scenario resolveScenario(py::handle scenario, py::handle preset, py::handle set,
                         const py::dict& overrides) {
    std::vector<Problem> problems;
    json document;
    std::string origin;
    if (!baseDocument(scenario, preset, document, origin, problems)) raiseProblems(problems);
    if (!set.is_none()) {
        if (!py::isinstance<py::dict>(set)) {
            raiseProblems({{"set", "must be a dict of dotted keys, e.g. {\"chain.n\": 10}"}});
        }
        for (const auto item : set.cast<py::dict>()) {
            applyPythonOverride(document, item.first, item.second, problems);
        }
    }
    for (const auto item : overrides)
        applyPythonOverride(document, item.first, item.second, problems);
    if (!problems.empty()) raiseProblems(problems);
    Parsed<Scenario> parsed = scenarioFromJson(document);
    if (!parsed.ok()) {
        for (Problem& p : parsed.problems) {
            if (p.field.empty()) p.field = origin;
        }
        raiseProblems(parsed.problems);
    }
    return std::move(*parsed.value);
}

}  // namespace chainlab::python
