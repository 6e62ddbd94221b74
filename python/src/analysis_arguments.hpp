// What the bindings of the analyses share: a count argument checked against its range by name
// (Python ints are wider than the core's), the axis argument of maps, the oscillators argument
// of sweeps and bifurcation diagrams, a list of numbers, a steady-state search's starts and
// seed, and a response class as a dict.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>
#include <nlohmann/json.hpp>

#include "chainlab/analyse/response.hpp"
#include "chainlab/batch/sweep.hpp"
#include "chainlab/files/trace_csv.hpp"
#include "chainlab/model/parsed.hpp"
#include "chainlab/nonlinear/steady_states.hpp"
#include "json_bridge.hpp"

namespace chainlab::python {

// value as an int when min ≤ value ≤ max, else a problem naming `field` (and min).
inline int countArgument(long long value, const char* field, long long min, long long max,
                         std::vector<Problem>& problems) {
    if (value < min || value > max) {
        problems.push_back({field, "must be between " + std::to_string(min) + " and " +
                                       std::to_string(max) + " (is " + std::to_string(value) +
                                       ")"});
        return static_cast<int>(min);
    }
    return static_cast<int>(value);
}

// An axis given as "name:from:to:step", "name=v1,v2" or (name, values): parsed by the core's
// parseAxisSpec in every form, so that the checks and messages are those of the CLI.
inline std::optional<SweepAxis> axisArgument(pybind11::handle given, const std::string& field,
                                             std::vector<Problem>& problems) {
    namespace py = pybind11;
    std::string spec;
    if (py::isinstance<py::str>(given)) {
        spec = given.cast<std::string>();
    } else if (py::isinstance<py::tuple>(given) && py::len(given) == 2 &&
               py::isinstance<py::str>(given[py::int_(0)])) {
        spec = given[py::int_(0)].cast<std::string>() + "=";
        nlohmann::json values;
        if (auto problem = fromPython(given[py::int_(1)], field, values)) {
            problems.push_back(*problem);
            return std::nullopt;
        }
        if (!values.is_array()) values = nlohmann::json::array({values});
        for (std::size_t k = 0; k < values.size(); ++k) {
            if (!values[k].is_number()) {
                problems.push_back({field, "values must be numbers"});
                return std::nullopt;
            }
            spec += (k ? "," : "") + formatDouble(values[k].get<double>());
        }
    } else {
        problems.push_back({field,
                            "must be \"NAME:FROM:TO:STEP\", \"NAME=V1,V2\" or "
                            "(NAME, values)"});
        return std::nullopt;
    }
    const Parsed<SweepAxis> axis = parseAxisSpec(spec);
    for (const Problem& p : axis.problems) problems.push_back({field, p.message});
    if (!axis.ok()) return std::nullopt;
    return *axis.value;
}

// A sequence of numbers (a list, tuple or NumPy array; a number alone is one); problems name
// `field`.
inline std::vector<double> numbersArgument(pybind11::handle given, const std::string& field,
                                           std::vector<Problem>& problems) {
    std::vector<double> values;
    nlohmann::json json;
    if (auto problem = fromPython(given, field, json)) {
        problems.push_back(*problem);
        return values;
    }
    if (!json.is_array()) json = nlohmann::json::array({json});
    for (const nlohmann::json& v : json) {
        if (!v.is_number()) {
            problems.push_back({field, "must be numbers"});
            return {};
        }
        values.push_back(v.get<double>());
    }
    return values;
}

// "1,2,last", 3 or [1, 2, "last"] as the core's oscillator list; problems name "oscillators".
inline std::optional<std::vector<std::size_t>> oscillatorsArgument(pybind11::handle given,
                                                                   std::vector<Problem>& problems) {
    std::string text;
    if (pybind11::isinstance<pybind11::str>(given) || pybind11::isinstance<pybind11::int_>(given)) {
        text = pybind11::str(given).cast<std::string>();
    } else {
        for (const pybind11::handle item : given) {
            text += (text.empty() ? "" : ",") + pybind11::str(item).cast<std::string>();
        }
    }
    const auto list = parseOscillatorList(text);
    for (const Problem& p : list.problems) problems.push_back({"oscillators", p.message});
    return list.ok() ? list.value : std::nullopt;
}

// A response class (classificationToJson: class, period, mismatch, tolerance, amplitude_scale,
// contraction, largest_lyapunov) with "label" (= class) and "kind" (responseKindName).
inline pybind11::dict classificationToPython(const ResponseClassification& c) {
    pybind11::dict d = toPython(classificationToJson(c));
    d["label"] = responseLabel(c);
    d["kind"] = responseKindName(c.kind);
    return d;
}

// random_starts and seed of a steady-state search, by the CLI's bounds.
inline void steadySearchArguments(long long randomStarts, long long seed,
                                  SteadyStateOptions& search, std::vector<Problem>& problems) {
    search.randomStarts = countArgument(randomStarts, "random_starts", 0, 100000, problems);
    if (seed < 0 || seed > 4294967295LL) {
        problems.push_back({"seed", "must be 0..4294967295"});
    } else {
        search.seed = static_cast<unsigned>(seed);
    }
}

// The periods arguments' upper bound (the core's and the CLI's).
constexpr long long kMaxPeriodsArgument = 10000000;

}  // namespace chainlab::python
