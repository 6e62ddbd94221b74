#include "SessionIO.hpp"

#include <QFile>
#include "chainlab/files/atomic_file.hpp"
#include "chainlab/files/scenario_json.hpp"

namespace chainlab::ui {

nlohmann::json sessionToJson(const Session& session) {
    const ViewSettings& v = session.view;
    nlohmann::json view = {{"time_window_periods", v.timeWindowPeriods},
                           {"whole_history", v.wholeHistory},
                           {"log_scale", v.logScale},
                           {"fade_periods", v.fadePeriods},
                           {"chosen", v.chosen},
                           {"current_plot", v.currentPlot},
                           {"speed", v.speed},
                           {"run_forever", v.runForever}};
    nlohmann::json j = {
        {"schema", kSessionSchema}, {"scenario", scenarioToJson(session.scenario)}, {"view", view}};
    if (!session.sweep.is_null()) j["sweep"] = session.sweep;
    if (!session.bifurcation.is_null()) j["bifurcation"] = session.bifurcation;
    if (!session.basins.is_null()) j["basins"] = session.basins;
    if (!session.continuation.is_null()) j["continuation"] = session.continuation;
    return j;
}

std::string sessionToText(const Session& session) {
    return sessionToJson(session).dump(2) + "\n";
}

Parsed<Session> sessionFromJson(const nlohmann::json& json) {
    Parsed<Session> result;
    auto problem = [&](const std::string& field, const std::string& message) {
        result.problems.push_back({field, message});
    };
    if (!json.is_object()) {
        problem("session", "must be a JSON object");
        return result;
    }
    if (!json.contains("schema") || !json["schema"].is_number_integer()) {
        problem("schema", "missing or not an integer");
        return result;
    }
    if (json["schema"].get<int>() != kSessionSchema) {
        problem("schema", "unsupported session schema " +
                              std::to_string(json["schema"].get<int>()) + " (this version reads " +
                              std::to_string(kSessionSchema) + ")");
        return result;
    }
    for (const auto& [key, value] : json.items()) {
        (void)value;
        if (key != "schema" && key != "scenario" && key != "view" && key != "sweep" &&
            key != "bifurcation" && key != "basins" && key != "continuation")
            problem(key, "unknown key");
    }
    if (!json.contains("scenario")) {
        problem("scenario", "missing");
        return result;
    }
    Parsed<Scenario> scenario = scenarioFromJson(json["scenario"]);
    for (Problem p : scenario.problems) {
        p.field = "scenario." + p.field;
        result.problems.push_back(p);
    }
    if (!scenario.value) return result;
    Session session;
    session.scenario = *scenario.value;
    if (json.contains("view")) {
        const nlohmann::json& view = json["view"];
        if (!view.is_object()) {
            problem("view", "must be an object");
        } else {
            ViewSettings& v = session.view;
            // Each known key with its type; a wrong type is a problem, an unknown key too.
            auto read = [&](const char* key, auto& target) {
                if (!view.contains(key)) return;
                try {
                    target = view[key].get<std::decay_t<decltype(target)>>();
                } catch (const nlohmann::json::exception&) {
                    problem(std::string("view.") + key, "has the wrong type");
                }
            };
            read("time_window_periods", v.timeWindowPeriods);
            read("whole_history", v.wholeHistory);
            read("log_scale", v.logScale);
            read("fade_periods", v.fadePeriods);
            read("chosen", v.chosen);
            read("current_plot", v.currentPlot);
            read("speed", v.speed);
            read("run_forever", v.runForever);
            static const char* known[] = {
                "time_window_periods", "whole_history", "log_scale",  "fade_periods", "chosen",
                "current_plot",        "speed",         "run_forever"};
            for (const auto& [key, value] : view.items()) {
                (void)value;
                if (std::find(std::begin(known), std::end(known), key) == std::end(known))
                    problem("view." + key, "unknown key");
            }
        }
    }
    if (json.contains("sweep")) {
        if (json["sweep"].is_object())
            session.sweep = json["sweep"];
        else
            problem("sweep", "must be an object");
    }
    if (json.contains("bifurcation")) {
        if (json["bifurcation"].is_object())
            session.bifurcation = json["bifurcation"];
        else
            problem("bifurcation", "must be an object");
    }
    if (json.contains("basins")) {
        if (json["basins"].is_object())
            session.basins = json["basins"];
        else
            problem("basins", "must be an object");
    }
    if (json.contains("continuation")) {
        if (json["continuation"].is_object())
            session.continuation = json["continuation"];
        else
            problem("continuation", "must be an object");
    }
    if (result.problems.empty()) result.value = session;
    return result;
}

bool saveSession(const QString& path, const Session& session, QString* error) {
    std::string message;
    if (!writeFileAtomically(QFile::encodeName(path).toStdString(), sessionToText(session),
                             &message)) {
        if (error) *error = QString::fromStdString(message);
        return false;
    }
    return true;
}

Parsed<Session> loadSession(const QString& path) {
    Parsed<Session> result;
    std::string error;
    const std::optional<std::string> text =
        readTextFile(QFile::encodeName(path).toStdString(), &error);
    if (!text) {
        result.problems.push_back({"file", error});
        return result;
    }
    nlohmann::json json;
    try {
        json = nlohmann::json::parse(*text);
    } catch (const nlohmann::json::exception& e) {
        // parse_error for syntax, out_of_range for numbers such as 1e999: both are bad files.
        result.problems.push_back({"file", std::string("not valid JSON: ") + e.what()});
        return result;
    }
    return sessionFromJson(json);
}

}  // namespace chainlab::ui
