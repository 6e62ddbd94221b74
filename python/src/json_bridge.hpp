// Conversion between nlohmann::json (the core's scenario and summary documents) and Python
// objects, generic over the document: numbers, strings, booleans, null, lists and dicts.
#pragma once

#include <optional>
#include <string>

#include <pybind11/pybind11.h>
#include <nlohmann/json.hpp>

#include "chainlab/model/model.hpp"

namespace chainlab::python {

pybind11::object toPython(const nlohmann::json& value);

// Python value to JSON: bool, int, float (NumPy scalars too), str, None, dict with str keys,
// list, tuple and NumPy arrays (by tolist()). Anything else is a problem naming `field`.
std::optional<Problem> fromPython(pybind11::handle value, const std::string& field,
                                  nlohmann::json& out);

}  // namespace chainlab::python
