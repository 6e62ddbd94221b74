// What produced a result file: every JSON the CLI writes carries a "provenance" object with
// the ChainLab version, the command line and the whole scenario, so that a file found later
// says how to make it again.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "chainlab/model/model.hpp"

namespace chainlab::cli {

// Kept from main() for provenance(); before that the command line is empty.
void recordCommandLine(int argc, char** argv);
const std::vector<std::string>& commandLine();

// {"chainlab_version", "command_line": [argv...], "scenario": <scenario document>}
nlohmann::json provenance(const Scenario& scenario);

// The document with its provenance, as text (indent as nlohmann::json::dump).
std::string withProvenance(nlohmann::json document, const Scenario& scenario, int indent = 2);

// Writes the document with its provenance to path ("-": standard output), atomically.
bool writeJsonWithProvenance(const std::string& path, nlohmann::json document,
                             const Scenario& scenario, std::string* error, int indent = 2);

}  // namespace chainlab::cli
