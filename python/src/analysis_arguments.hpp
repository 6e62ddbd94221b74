// What the bindings of the analyses share: a count argument checked against its range by name
// (Python ints are wider than the core's), the oscillators argument of sweeps and bifurcation
// diagrams, and a response class as a dict.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "chainlab/response.hpp"
#include "chainlab/sweep.hpp"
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

// The periods arguments' upper bound (the core's and the CLI's).
constexpr long long kMaxPeriodsArgument = 10000000;

}  // namespace chainlab::python
