// Sweep and map results as files: CSV, one row per cell, and JSON that reads back exactly
// (definition, base scenario and every cell), written atomically.
#pragma once

#include <cstddef>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "chainlab/batch/sweep.hpp"
#include "chainlab/model/parsed.hpp"

namespace chainlab {

// CSV, one row per cell: the swept parameter name(s), then per chosen oscillator
// dtau_max_<i>, r_max_<i>, amplitude_<i>, range_<i>, regime_<i> (<i> as oscillatorLabel), the
// response class and its period (0 unless periodic), and last status ("ok", "failed: reason",
// "cancelled", "pending"). Values not computed are empty.
std::string sweepCsv(const SweepResult& result);

// JSON: {"schema": 1, "kind": "chainlab-sweep", "definition": {...}, "cells": [...]}, with the
// base scenario in scenario format; readable back without recomputing.
constexpr int kSweepSchema = 1;
nlohmann::json sweepDefinitionToJson(const SweepDefinition& definition);
Parsed<SweepDefinition> sweepDefinitionFromJson(const nlohmann::json& json);
nlohmann::json sweepResultToJson(const SweepResult& result);
// One cell as it appears in the result's "cells"; read back exactly (doubles round-trip).
nlohmann::json sweepCellToJson(const SweepCell& cell);
// Cell `index` of the definition from its JSON; problems name the field as cells[index].
Parsed<SweepCell> sweepCellFromJson(const nlohmann::json& json, const SweepDefinition& definition,
                                    std::size_t index);
Parsed<SweepResult> sweepResultFromJson(const nlohmann::json& json);
Parsed<SweepResult> loadSweepResultFile(const std::string& path);
bool saveSweepResultFile(const std::string& path, const SweepResult& result,
                         std::string* error = nullptr);

}  // namespace chainlab
