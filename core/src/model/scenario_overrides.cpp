#include "chainlab/model/scenario_overrides.hpp"

#include <nlohmann/json.hpp>

#include "chainlab/files/scenario_json.hpp"
#include "chainlab/model/presets.hpp"

namespace chainlab {

namespace {

using nlohmann::json;

// Fields that describe a scenario but do not change its run.
bool describesOnly(const std::string& key) {
    return key == "title" || key == "note" || key == "figure" || key == "view";
}

bool sameKeys(const json& a, const json& b) {
    if (a.size() != b.size()) return false;
    for (auto it = a.begin(); it != a.end(); ++it) {
        if (!b.contains(it.key())) return false;
    }
    return true;
}

// The text after "=": a bare word when --set would read it back as that same string, else JSON.
std::string valueText(const json& value) {
    if (value.is_string()) {
        const std::string text = value.get<std::string>();
        const bool plain = !text.empty() && text.find_first_of(" \t\n\"'\\") == std::string::npos;
        if (plain && json::parse(text, nullptr, false).is_discarded()) return text;
    }
    return value.dump();
}

// Objects of the same keys are compared member by member; anything else that differs is set
// whole (a chain given by links instead of a uniform chain, an array of initial values).
void difference(const json& from, const json& to, const std::string& path,
                std::vector<std::string>& out) {
    if (from.is_object() && to.is_object() && sameKeys(from, to)) {
        for (auto it = to.begin(); it != to.end(); ++it) {
            if (path.empty() && describesOnly(it.key())) continue;
            difference(from[it.key()], it.value(), path.empty() ? it.key() : path + "." + it.key(),
                       out);
        }
        return;
    }
    if (from != to) out.push_back(path + "=" + valueText(to));
}

// The run fields of a document: what `difference` compares.
json runFields(json document) {
    for (const char* key : {"title", "note", "figure", "view"}) document.erase(key);
    return document;
}

std::vector<std::string> overridesFrom(const json& start, const json& target) {
    std::vector<std::string> out;
    const json a = runFields(start), b = runFields(target);
    if (!sameKeys(a, b)) {  // a field one of them leaves out: set every top-level field
        for (auto it = b.begin(); it != b.end(); ++it) {
            if (!a.contains(it.key()) || a[it.key()] != it.value()) {
                out.push_back(it.key() + "=" + valueText(it.value()));
            }
        }
        return out;
    }
    difference(a, b, "", out);
    return out;
}

}  // namespace

ScenarioOverrides scenarioOverrides(const Scenario& scenario) {
    const json target = scenarioToJson(scenario);
    ScenarioOverrides best;
    best.assignments = overridesFrom(scenarioToJson(basicScenario(3)), target);
    for (const PresetInfo& preset : listPresets()) {
        const Parsed<Scenario> start = loadScenarioFile(preset.path);
        if (!start.ok()) continue;
        std::vector<std::string> assignments = overridesFrom(scenarioToJson(*start.value), target);
        if (assignments.size() < best.assignments.size()) {
            best.preset = preset.name;
            best.assignments = std::move(assignments);
        }
    }
    return best;
}

}  // namespace chainlab
