// What is on screen as text a user can run: a scenario, or a sweep or map definition, as a
// chainlab-cli command line or a call of the Python module (the GUI's "Copy as command line"
// and "Copy as Python").
#pragma once

#include <string>
#include <vector>

#include "chainlab/batch/sweep.hpp"
#include "chainlab/model/scenario_overrides.hpp"

namespace chainlab {

// One argument for a POSIX shell: as it is when it is safe, else in single quotes.
std::string shellQuoted(const std::string& argument);

// "chainlab-cli COMMAND --preset P --set k=v ... EXTRA" (each argument shell-quoted; extra
// arguments are appended as given).
std::string cliCommandLine(const std::string& command, const ScenarioOverrides& overrides,
                           const std::vector<std::string>& extra = {});

// The overrides as keyword arguments of the Python module: `preset="fig6b", set={...}` (values
// as Python literals), empty when there are none.
std::string pythonScenarioArguments(const ScenarioOverrides& overrides);

// `chainlab-cli simulate ...` for the scenario.
std::string simulateCommandLine(const Scenario& scenario);
// A Python script that runs the scenario with the module and prints its regime.
std::string simulatePython(const Scenario& scenario);

// `chainlab-cli sweep|map ... --json FILE` for the definition: the axes as ranges when their
// values are one, else as lists; the Ω rule, oscillators and chaos test when not the defaults.
std::string sweepCommandLine(const SweepDefinition& definition, const std::string& jsonFile);
// A Python script that runs the definition with chainlab.sweep / chainlab.map.
std::string sweepPython(const SweepDefinition& definition);

}  // namespace chainlab
