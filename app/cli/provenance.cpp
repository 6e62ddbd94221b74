#include "provenance.hpp"

#include "chainlab/files/atomic_file.hpp"
#include "chainlab/files/scenario_json.hpp"

#ifndef CHAINLAB_VERSION
#define CHAINLAB_VERSION "0.0.0"
#endif

namespace chainlab::cli {

namespace {

std::vector<std::string>& recorded() {
    static std::vector<std::string> line;
    return line;
}

}  // namespace

void recordCommandLine(int argc, char** argv) {
    recorded().assign(argv, argv + argc);
}

const std::vector<std::string>& commandLine() {
    return recorded();
}

nlohmann::json provenance(const Scenario& scenario) {
    return {{"chainlab_version", CHAINLAB_VERSION},
            {"command_line", commandLine()},
            {"scenario", scenarioToJson(scenario)}};
}

std::string withProvenance(nlohmann::json document, const Scenario& scenario, int indent) {
    document["provenance"] = provenance(scenario);
    return document.dump(indent) + "\n";
}

bool writeJsonWithProvenance(const std::string& path, nlohmann::json document,
                             const Scenario& scenario, std::string* error, int indent) {
    return writeFileAtomically(path, withProvenance(std::move(document), scenario, indent), error);
}

}  // namespace chainlab::cli
