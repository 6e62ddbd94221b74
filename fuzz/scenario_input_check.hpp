// The property the scenario fuzzer checks, shared with the corpus replay test
// (tests/hardening/corpus_replay_test.cpp) so that every input ever found is re-checked by ctest.
//
// An input is a scenario document, optionally followed by a NUL byte and `--set` overrides, one
// per line. A short input with '=' and no '{' is also tried as one override of the basic data
// set. For any input:
//  - parsing never throws, never crashes;
//  - a rejection carries at least one problem, each with a field and a message;
//  - an accepted scenario validates, and survives scenarioToJson -> scenarioFromJson unchanged
//    (this is what saving and reopening a session does), and its JSON can be written out.
#pragma once

#include <cstddef>
#include <cstdint>
#include <exception>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "chainlab/files/scenario_json.hpp"
#include "chainlab/model/model.hpp"

namespace chainlab::fuzzing {

// Empty when the parse result meets the contract, else what is wrong.
inline std::string checkParsed(const Parsed<Scenario>& parsed) {
    if (!parsed.ok()) {
        if (parsed.problems.empty()) return "rejected without a problem";
        for (const Problem& p : parsed.problems) {
            if (p.field.empty() || p.message.empty()) return "problem without field or message";
        }
        return {};
    }
    if (!validate(*parsed.value).empty()) return "accepted a scenario that does not validate";
    const nlohmann::json saved = scenarioToJson(*parsed.value);
    const Parsed<Scenario> reopened = scenarioFromJson(saved);
    if (!reopened.ok()) {
        return "saved scenario does not reopen: " + toString(reopened.problems.front()) + "\n" +
               saved.dump(2);
    }
    if (scenarioToJson(*reopened.value) != saved) return "saved scenario reopens changed";
    // A string that cannot be encoded (invalid UTF-8) would throw here, as in a session save.
    static_cast<void>(saved.dump());
    return {};
}

inline std::string checkScenarioInput(const std::uint8_t* data, std::size_t size) {
    const std::string input(reinterpret_cast<const char*>(data), size);
    try {
        const std::size_t nul = input.find('\0');
        const std::string text = input.substr(0, nul);
        if (std::string problem = checkParsed(scenarioFromText(text, "input")); !problem.empty()) {
            return problem;
        }
        nlohmann::json document = nlohmann::json::parse(text, nullptr, false);
        std::string overrides;
        if (nul != std::string::npos) {
            overrides = input.substr(nul + 1);
        } else if (size < 256 && input.find('=') != std::string::npos &&
                   input.find('{') == std::string::npos) {
            document = scenarioToJson(basicScenario(3));
            overrides = input;
        }
        if (overrides.empty() || document.is_discarded()) return {};
        std::istringstream lines(overrides);
        std::string line;
        while (std::getline(lines, line)) {
            if (applyOverride(document, line)) continue;  // a rejected override changes nothing
            if (std::string problem = checkParsed(scenarioFromJson(document)); !problem.empty()) {
                return "after override \"" + line + "\": " + problem;
            }
        }
    } catch (const std::exception& e) {
        return std::string("exception: ") + e.what();
    }
    return {};
}

}  // namespace chainlab::fuzzing
