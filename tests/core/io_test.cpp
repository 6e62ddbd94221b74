// Scenario JSON (strict, versioned), overrides, presets and atomic writes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

#include <nlohmann/json.hpp>

#include "chainlab/batch/batch.hpp"
#include "chainlab/files/atomic_file.hpp"
#include "chainlab/files/run_summary_json.hpp"
#include "chainlab/files/scenario_json.hpp"
#include "chainlab/files/trace_csv.hpp"
#include "chainlab/model/presets.hpp"

namespace chainlab {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

bool names(const Parsed<Scenario>& p, const std::string& field) {
    for (const Problem& problem : p.problems) {
        if (problem.field == field) return true;
    }
    return false;
}

TEST(ScenarioJson, EveryPresetLoadsAndRoundTripsExactly) {
    const std::vector<PresetInfo> presets = listPresets();
    ASSERT_GE(presets.size(), 11u);
    for (const PresetInfo& info : presets) {
        const Parsed<Scenario> p = loadPreset(info.name);
        ASSERT_TRUE(p.ok()) << info.name << ": " << toString(p.problems.front());
        EXPECT_FALSE(p.value->title.empty()) << info.name;
        EXPECT_FALSE(p.value->note.empty()) << info.name;
        const json once = scenarioToJson(*p.value);
        const Parsed<Scenario> again = scenarioFromJson(once);
        ASSERT_TRUE(again.ok()) << info.name;
        EXPECT_EQ(scenarioToJson(*again.value), once) << info.name;
    }
}

TEST(ScenarioJson, DimensionalExcitationIsConverted) {
    const Parsed<Scenario> p = loadPreset("fig2");
    ASSERT_TRUE(p.ok());
    EXPECT_NEAR(p.value->excitation.Omega, 1.40496, 5e-6);
    EXPECT_NEAR(p.value->excitation.a0, 1.0, 1e-12);
}

json minimal() {
    return json::parse(R"({"schema": 1, "chain": {"n": 3, "uniform": {"alpha": 1, "beta": 0.1,
        "gamma": 0.02}}, "excitation": {"a0": 0.5, "Omega": 2.074}})");
}

TEST(ScenarioJson, MinimalDocumentGetsTheDefaults) {
    const Parsed<Scenario> p = scenarioFromJson(minimal());
    ASSERT_TRUE(p.ok());
    EXPECT_EQ(p.value->run.samplesPerPeriod, 200);
    EXPECT_EQ(p.value->analysis.windowPeriods, 20);
    EXPECT_EQ(p.value->initialDisplacements(), std::vector<double>(3, 0.25));
}

TEST(ScenarioJson, StrictAboutKeysTypesAndValues) {
    json j = minimal();
    j["chain"]["uniform"]["alpah"] = 1;
    EXPECT_TRUE(names(scenarioFromJson(j), "chain.uniform.alpah"));
    j = minimal();
    j["excitation"]["Omega"] = "NaN";
    EXPECT_TRUE(names(scenarioFromJson(j), "excitation.Omega"));
    j = minimal();
    j["chain"].erase("n");
    EXPECT_TRUE(names(scenarioFromJson(j), "chain.n"));
    j = minimal();
    j["chain"]["n"] = 0;
    EXPECT_TRUE(names(scenarioFromJson(j), "chain.n"));
    j = minimal();
    j["schema"] = 2;
    EXPECT_TRUE(names(scenarioFromJson(j), "schema"));
    j = minimal();
    j["initial"]["X0"] = json::array({0.1, 0.2});
    EXPECT_TRUE(names(scenarioFromJson(j), "initial.X0"));
    j = minimal();
    j["run"]["method"] = "euler";
    EXPECT_TRUE(names(scenarioFromJson(j), "run.method"));
    EXPECT_FALSE(scenarioFromText("{", "file.json").ok());
    EXPECT_EQ(scenarioFromText("", "empty.json").problems.front().field, "empty.json");
}

TEST(Overrides, SetAnyFieldByPath) {
    json j = minimal();
    EXPECT_FALSE(applyOverride(j, "excitation.Omega=0.4"));
    EXPECT_FALSE(applyOverride(j, "initial.X0=[0.1,0.2,0.3]"));
    EXPECT_FALSE(applyOverride(j, "run.method=rosenbrock4"));
    const Parsed<Scenario> p = scenarioFromJson(j);
    ASSERT_TRUE(p.ok());
    EXPECT_DOUBLE_EQ(p.value->excitation.Omega, 0.4);
    EXPECT_EQ(p.value->initialX.size(), 3u);
    EXPECT_EQ(p.value->run.method, Method::Rosenbrock4);
    EXPECT_TRUE(applyOverride(j, "no-equals-sign"));
    EXPECT_TRUE(applyOverride(j, "excitation.Omega.deeper=1"));
}

class TempDir : public ::testing::Test {
  protected:
    void SetUp() override {
        dir = fs::temp_directory_path() /
              ("chainlab-io-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
               "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    std::size_t entries() const {
        return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
    }
    fs::path dir;
};

TEST_F(TempDir, AtomicWriteReplacesTheFileAndLeavesNoTemporary) {
    const std::string path = (dir / "out.json").string();
    ASSERT_TRUE(writeFileAtomically(path, "first"));
    ASSERT_TRUE(writeFileAtomically(path, "second"));
    EXPECT_EQ(*readTextFile(path), "second");
    EXPECT_EQ(entries(), 1u);
    std::string error;
    EXPECT_FALSE(writeFileAtomically((dir / "missing" / "x.json").string(), "x", &error));
    EXPECT_NE(error.find("missing"), std::string::npos);
}

TEST_F(TempDir, CsvAppearsOnlyWhenCommitted) {
    const std::string path = (dir / "trace.csv").string();
    {
        TraceCsvWriter csv(path, 2);
        ASSERT_TRUE(csv.open());
        TraceChunk chunk;
        chunk.n = 2;
        chunk.tau = {0.0, 0.5};
        chunk.x0 = {1.0, 0.9};
        chunk.X = {0.1, 0.2, 0.3, 0.4};
        chunk.V = {0.0, 0.0, 1.5, -2.5};
        csv.write(chunk);
        EXPECT_FALSE(fs::exists(path));
        ASSERT_TRUE(csv.commit());
    }
    EXPECT_EQ(*readTextFile(path),
              "tau,X0,X1,X2,V1,V2\n0,1,0.1,0.2,0,0\n0.5,0.9,0.3,0.4,1.5,-2.5\n");
    {
        TraceCsvWriter abandoned((dir / "abandoned.csv").string(), 1);
        ASSERT_TRUE(abandoned.open());
    }
    EXPECT_EQ(entries(), 1u);  // the uncommitted file left nothing behind
}

// The streamed summary (writeRunSummaryJson) against the document it stands for, dumped.
std::string streamedSummary(const BatchResult& run, const Scenario& s, double wallTime,
                            const json& extra, int indent) {
    std::FILE* file = std::tmpfile();
    EXPECT_NE(file, nullptr);
    if (file == nullptr) return {};
    EXPECT_TRUE(writeRunSummaryJson(file, run.summary, run.outcome, s.run.tauEnd, run.endState,
                                    run.outcome.tau, wallTime, extra, indent));
    std::string text(static_cast<std::size_t>(std::ftell(file)), '\0');
    std::rewind(file);
    EXPECT_EQ(std::fread(text.data(), 1, text.size(), file), text.size());
    std::fclose(file);
    return text;
}

json summaryDocument(const BatchResult& run, const Scenario& s, double wallTime,
                     const json& extra) {
    json document = runSummaryToJson(run.summary, run.outcome, s.run.tauEnd, run.endState,
                                     run.outcome.tau, wallTime);
    for (auto member = extra.begin(); member != extra.end(); ++member) {
        document[member.key()] = member.value();
    }
    return document;
}

TEST(RunSummaryJson, StreamedTextIsTheDocumentsDumpByteForByte) {
    Scenario s = basicScenario(4);
    s.excitation.Omega = 1.3;
    s.run.tauEnd = 300;
    const BatchResult analysed = runAnalysed(s);
    ASSERT_TRUE(analysed.summary.valid);
    ASSERT_EQ(analysed.summary.oscillators.size(), 4u);
    // A run too short for the analysis (no response, no transmission) that ended with a
    // message, and a value json writes as null.
    Scenario shortRun = s;
    shortRun.run.tauEnd = 3;
    BatchResult unanalysed = runAnalysed(shortRun);
    ASSERT_FALSE(unanalysed.summary.valid);
    unanalysed.outcome.message = "stopped: \"tab\t\" and ü";
    unanalysed.endState[0] = std::numeric_limits<double>::quiet_NaN();
    json extra = json::object();
    extra["provenance"] = {{"command_line", {"chainlab-cli", "simulate"}}, {"scenario", {}}};
    extra["window_samples"] = "replaced";
    extra["\u00e9 key"] = json::array();
    for (const auto& [run, scenario] : {std::pair{&analysed, &s}, {&unanalysed, &shortRun}}) {
        const json document = summaryDocument(*run, *scenario, 0.125, extra);
        for (int indent : {2, 0, -1, 4}) {
            EXPECT_EQ(streamedSummary(*run, *scenario, 0.125, extra, indent), document.dump(indent))
                << "indent " << indent;
        }
        EXPECT_EQ(streamedSummary(*run, *scenario, 0.125, json(), 2),
                  summaryDocument(*run, *scenario, 0.125, json::object()).dump(2));
    }
}

}  // namespace
}  // namespace chainlab
