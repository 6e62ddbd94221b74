// Scenario files (JSON, "schema": 1, strict: unknown keys and wrong types are errors) and the
// `--set key.path=value` overrides.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "chainlab/model/model.hpp"
#include "chainlab/model/parsed.hpp"

namespace chainlab {

constexpr int kScenarioSchema = 1;

Parsed<Scenario> scenarioFromJson(const nlohmann::json& json);
Parsed<Scenario> scenarioFromText(const std::string& text, const std::string& origin);
Parsed<Scenario> loadScenarioFile(const std::string& path);
nlohmann::json scenarioToJson(const Scenario& scenario);

// Applies "key.path=value" to a scenario document; value is parsed as JSON when it can be
// (numbers, true/false, arrays), else taken as a string. Returns a problem on a bad form.
std::optional<Problem> applyOverride(nlohmann::json& document, const std::string& assignment);

}  // namespace chainlab
