// Session files (.chainlab): JSON {"schema": 1, "scenario": <core scenario document>,
// "view": {...}, "sweep": {...}, "bifurcation": {...}, "basins": {...}, "continuation": {...}};
// "sweep", "bifurcation", "basins" and "continuation" (optional) are the sweep/map,
// bifurcation, basins and frequency-response docks' own documents, checked by the dock when
// loaded. The scenario goes through core io (scenarioToJson / scenarioFromJson, strict), the
// view settings are checked here; files are written atomically.
#pragma once

#include <QString>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "chainlab/files/scenario_json.hpp"
#include "chainlab/model/model.hpp"

namespace chainlab::ui {

constexpr int kSessionSchema = 1;

struct ViewSettings {
    int timeWindowPeriods = 20;
    bool wholeHistory = false;
    bool logScale = false;
    int fadePeriods = 4;
    std::vector<std::size_t> chosen;  // oscillators shown, 1..n
    std::string currentPlot;          // title of the raised plot
    double speed = 0.0;               // τ per second, ≤ 0: as fast as possible
    bool runForever = false;
};

struct Session {
    Scenario scenario;
    ViewSettings view;
    nlohmann::json sweep;         // null when there is none
    nlohmann::json bifurcation;   // the bifurcation dock's document, likewise
    nlohmann::json basins;        // the basins dock's, likewise
    nlohmann::json continuation;  // the frequency-response dock's, likewise
};

nlohmann::json sessionToJson(const Session& session);
Parsed<Session> sessionFromJson(const nlohmann::json& json);
std::string sessionToText(const Session& session);
bool saveSession(const QString& path, const Session& session, QString* error);
Parsed<Session> loadSession(const QString& path);

}  // namespace chainlab::ui
