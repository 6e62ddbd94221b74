// A scenario as --set overrides: applied to the start they name (a preset or the basic data
// set), they give back every run field of the scenario; the shortest start is chosen; the
// shell quoting survives a real shell.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "chainlab/files/command_lines.hpp"
#include "chainlab/files/scenario_json.hpp"
#include "chainlab/model/presets.hpp"

namespace {

using namespace chainlab;
using nlohmann::json;

json runFields(json document) {
    for (const char* key : {"title", "note", "figure", "view"}) document.erase(key);
    return document;
}

// The document --preset/--set would build from the overrides, through the CLI's own path.
json rebuilt(const ScenarioOverrides& o) {
    json document = scenarioToJson(basicScenario(3));
    if (!o.preset.empty()) {
        const Parsed<Scenario> preset = loadPreset(o.preset);
        EXPECT_TRUE(preset.ok()) << o.preset;
        document = scenarioToJson(*preset.value);
    }
    for (const std::string& a : o.assignments) {
        const std::optional<Problem> problem = applyOverride(document, a);
        EXPECT_FALSE(problem) << a << ": " << (problem ? problem->message : "");
    }
    const Parsed<Scenario> parsed = scenarioFromJson(document);
    EXPECT_TRUE(parsed.ok()) << document.dump();
    return parsed.ok() ? runFields(scenarioToJson(*parsed.value)) : json();
}

Scenario preset(const std::string& name) {
    const Parsed<Scenario> p = loadPreset(name);
    EXPECT_TRUE(p.ok()) << name;
    return p.value.value_or(basicScenario(3));
}

TEST(ScenarioOverrides, APresetAsItIsNeedsNoOverride) {
    ASSERT_FALSE(listPresets().empty());
    for (const PresetInfo& info : listPresets()) {
        const ScenarioOverrides o = scenarioOverrides(preset(info.name));
        EXPECT_TRUE(o.assignments.empty()) << info.name << ": " << o.assignments.front();
        EXPECT_EQ(rebuilt(o), runFields(scenarioToJson(preset(info.name)))) << info.name;
    }
    EXPECT_TRUE(scenarioOverrides(basicScenario(3)).assignments.empty());
}

TEST(ScenarioOverrides, EditedScenariosComeBackFieldForField) {
    std::vector<Scenario> edited;
    Scenario a = preset("fig6b");
    a.excitation.Omega = 2.0123456789012345;  // every digit must survive
    a.initialX = {0.375};
    edited.push_back(a);
    Scenario b = preset("fig7a");
    b.friction.enabled = !b.friction.enabled;
    b.friction.mu = 0.125;
    b.run.tauEnd = 1234.5;
    edited.push_back(b);
    Scenario c = basicScenario(10);  // a uniform chain of another length
    c.title = "my lesson";           // not a run field: no override for it
    c.excitation.a0 = 0.3;
    edited.push_back(c);
    for (const Scenario& s : edited) {
        const ScenarioOverrides o = scenarioOverrides(s);
        SCOPED_TRACE(cliCommandLine("simulate", o));
        EXPECT_FALSE(o.assignments.empty());
        EXPECT_EQ(rebuilt(o), runFields(scenarioToJson(s)));
        for (const std::string& assignment : o.assignments) {
            EXPECT_EQ(assignment.rfind("title=", 0), std::string::npos);
        }
    }
    // The smallest start: one override from the preset, not many from the basic data set.
    Scenario d = preset("fig16");
    d.excitation.Omega = 2.1;
    const ScenarioOverrides o = scenarioOverrides(d);
    EXPECT_EQ(o.preset, "fig16");
    EXPECT_EQ(o.assignments, std::vector<std::string>{"excitation.Omega=2.1"});
}

TEST(ScenarioOverrides, ShellQuotingSurvivesTheShell) {
    const std::vector<std::string> words{"plain", "chain={\"n\": 2}", "it's", "a b", "$HOME", ""};
    std::string command = "printf '%s\\n'";
    for (const std::string& w : words) command += " " + shellQuoted(w);
    FILE* pipe = popen(command.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string out;
    char buffer[256];
    while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) out += buffer;
    pclose(pipe);
    std::string expected;
    for (const std::string& w : words) expected += w + "\n";
    EXPECT_EQ(out, expected);
    EXPECT_EQ(shellQuoted("excitation.Omega=2.1"), "excitation.Omega=2.1");
}

TEST(ScenarioOverrides, PythonArgumentsAreLiterals) {
    ScenarioOverrides o{"fig6b",
                        {"excitation.Omega=2.1", "friction.enabled=true", "run.method=rosenbrock4",
                         "initial.X0=[0.25,0.5]"}};
    EXPECT_EQ(pythonScenarioArguments(o),
              "preset=\"fig6b\", set={\"excitation.Omega\": 2.1, \"friction.enabled\": True, "
              "\"run.method\": \"rosenbrock4\", \"initial.X0\": [0.25, 0.5]}");
    EXPECT_EQ(pythonScenarioArguments({}), "");
}

}  // namespace
