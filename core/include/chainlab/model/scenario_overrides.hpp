// A scenario as overrides of a start: the --set assignments that turn a preset (or the basic
// data set) into it, so that what is on screen can be written as a command line or a script
// (command_lines.hpp).
#pragma once

#include <string>
#include <vector>

#include "chainlab/model/model.hpp"

namespace chainlab {

struct ScenarioOverrides {
    std::string preset;                    // empty: from the basic data set
    std::vector<std::string> assignments;  // "key.path=value", as --set takes them
};

// The shortest set of overrides over every preset found and the basic data set, leaving out
// what does not change a run (title, note, figure, view). Applying them with applyOverride
// to that starting document gives the scenario's run fields exactly.
ScenarioOverrides scenarioOverrides(const Scenario& scenario);

}  // namespace chainlab
