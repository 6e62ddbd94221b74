// Where a scenario comes from in a Python call, resolved as the CLI's --preset / --scenario /
// --set do (app/cli/cli_common.cpp): a preset or a scenario (a Scenario, a dict or JSON text;
// default the basic data set of Eqs. 33–34), then dotted-key overrides from a `set` dict and
// from keyword arguments, then the core's strict parser and validate(). Every problem is
// raised together as chainlab.ScenarioError (a ValueError) with "field: message" lines.
#pragma once

#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "chainlab/model/model.hpp"

namespace chainlab::python {

// Creates chainlab.ScenarioError in the module; call once, before raiseProblems.
void registerScenarioError(pybind11::module_& module);

// Raises ScenarioError: str() is one "field: message" line per problem, `.problems` a list of
// (field, message) tuples.
[[noreturn]] void raiseProblems(const std::vector<Problem>& problems);

// scenario: None, a chainlab.Scenario, a dict or a JSON string; preset: None or a name;
// set: None or a dict of dotted keys; overrides: more dotted keys (keyword arguments).
Scenario resolveScenario(pybind11::handle scenario, pybind11::handle preset, pybind11::handle set,
                         const pybind11::dict& overrides);

// The docstring paragraph on the scenario arguments that every function taking them shares.
extern const char* const kScenarioArgumentsDoc;

}  // namespace chainlab::python
