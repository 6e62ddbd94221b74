// A value read from text or JSON, or the problems, by field, that prevented it.
#pragma once

#include <optional>
#include <vector>

#include "chainlab/model/model.hpp"

namespace chainlab {

// A value or the list of problems that prevented it.
template <class T>
struct Parsed {
    std::optional<T> value;
    std::vector<Problem> problems;
    bool ok() const { return value.has_value() && problems.empty(); }
};

}  // namespace chainlab
