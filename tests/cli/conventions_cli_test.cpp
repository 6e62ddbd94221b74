// The CLI's file conventions end to end: every JSON written says what produced it (version,
// command line, the whole scenario), "-" is standard output or input, a GUI session or a
// result file stands in for a scenario, and the bash completion offers each command's options.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "chainlab/files/atomic_file.hpp"
#include "chainlab/files/command_lines.hpp"
#include "chainlab/files/scenario_json.hpp"
#include "chainlab/files/sweep_files.hpp"
#include "cli_fixture.hpp"
#include "source_presets.hpp"

namespace {

using nlohmann::json;
using Conventions = chainlab::clitest::CliTest;
using chainlab::clitest::presetScenario;
using chainlab::clitest::Result;

// The arguments after the program, as the shell splits them (no quoting used here).
std::vector<std::string> words(const std::string& line) {
    std::vector<std::string> out;
    std::size_t at = 0;
    while ((at = line.find_first_not_of(' ', at)) != std::string::npos) {
        const std::size_t end = line.find(' ', at);
        out.push_back(line.substr(at, end - at));
        at = end;
    }
    return out;
}

// The provenance of a written document: the version --version prints, the command line word
// for word, and a scenario that reads back as the one the command ran.
void expectProvenance(const json& document, const std::string& arguments,
                      const chainlab::Scenario& ran, const std::string& version) {
    ASSERT_TRUE(document.contains("provenance")) << document.dump().substr(0, 200);
    const json& p = document["provenance"];
    EXPECT_EQ("chainlab-cli " + p["chainlab_version"].get<std::string>() + "\n", version);
    std::vector<std::string> expected{CHAINLAB_CLI};
    for (const std::string& w : words(arguments)) expected.push_back(w);
    EXPECT_EQ(p["command_line"].get<std::vector<std::string>>(), expected);
    const chainlab::Parsed<chainlab::Scenario> scenario = chainlab::scenarioFromJson(p["scenario"]);
    ASSERT_TRUE(scenario.ok()) << p["scenario"].dump();
    EXPECT_EQ(chainlab::scenarioToJson(*scenario.value), chainlab::scenarioToJson(ran));
}

TEST_F(Conventions, EveryJsonSaysWhichVersionCommandAndScenarioMadeIt) {
    const std::string version = run("--version").out;
    chainlab::Scenario short6b = presetScenario("fig6b");
    short6b.run.tauEnd = 150.0;
    const std::string sets = " --preset fig6b --set run.tau_end=150 ";
    const std::vector<std::string> commands{
        "simulate" + sets + "--quiet --json " + path("simulate.json"),
        "modes" + sets + "--json " + path("modes.json"),
        "section" + sets + "--periods 4 --transient-periods 10 --quiet --json " +
            path("section.json"),
        "spectrum" + sets + "--periods 4 --json " + path("spectrum.json"),
        "steady" + sets + "--random-starts 2 --quiet --json " + path("steady.json"),
        "lyapunov" + sets + "--transient-periods 5 --periods 5 --json " + path("lyapunov.json"),
        "sweep" + sets + "--param a0 --values 0.4,0.5 --json " + path("sweep.json"),
        "bifurcation" + sets + "--param a0 --values 0.4,0.5 --periods 4 --transient-periods 10 " +
            "--quiet --json " + path("bifurcation.json"),
        "basins" + sets +
            "--x X0.1=0.1,0.5 --y V0.1=0 --periods 40 --points 8 --max-cycle 2 --quiet --json " +
            path("basins.json"),
        "floquet" + sets + "--quiet --json " + path("floquet.json"),
    };
    for (const std::string& arguments : commands) {
        SCOPED_TRACE(arguments);
        const Result r = run(arguments);
        ASSERT_NE(r.code, 2) << r.err;  // a solver verdict is fine, a refused option is not
        const std::string file = words(arguments).back();
        expectProvenance(json::parse(chainlab::readTextFile(file).value_or("null")), arguments,
                         short6b, version);
    }
}

TEST_F(Conventions, DashIsStandardOutputAndSilencesTheTable) {
    const std::string arguments = "modes --preset fig6b --json -";
    const Result r = run(arguments);
    ASSERT_EQ(r.code, 0) << r.err;
    const json j = json::parse(r.out);  // nothing but the document
    expectProvenance(j, arguments, presetScenario("fig6b"), run("--version").out);

    const Result table = run("simulate --preset fig6b --set run.tau_end=150");
    ASSERT_EQ(table.code, 0);
    EXPECT_NE(table.out.find("chain regime"), std::string::npos);  // the table, without "-"
    const Result quiet = run("simulate --preset fig6b --set run.tau_end=150 --json -");
    ASSERT_EQ(quiet.code, 0) << quiet.err;
    const json summary = json::parse(quiet.out);
    EXPECT_EQ(summary["oscillators"].size(), 3u);

    const Result csv = run("simulate --set run.tau_end=2 --csv -");
    ASSERT_EQ(csv.code, 0) << csv.err;
    EXPECT_EQ(csv.out.rfind("tau,X0,X1,X2,X3,V1,V2,V3\n0,", 0), 0u) << csv.out.substr(0, 80);
    EXPECT_EQ(files(), 0u);  // no file named "-"
}

TEST_F(Conventions, TwoOutputsOnStandardOutputOrHdf5ThereAreRefused) {
    const Result both = run("simulate --csv - --json -");
    EXPECT_EQ(both.code, 2);
    EXPECT_NE(both.err.find("--csv and --json both write to standard output"), std::string::npos)
        << both.err;
    const Result h5 = run("simulate --h5 -");
    EXPECT_EQ(h5.code, 2);
    EXPECT_NE(h5.err.find("--h5"), std::string::npos) << h5.err;
    EXPECT_EQ(files(), 0u);
}

TEST_F(Conventions, DashIsStandardInputForTheScenario) {
    const std::string preset = std::string(CHAINLAB_PRESET_SOURCE_DIR) + "/fig6b.json";
    const Result piped = runCommand("cat " + preset + " | " + CHAINLAB_CLI + " modes --scenario -");
    const Result named = run("modes --preset fig6b");
    ASSERT_EQ(piped.code, 0) << piped.err;
    json a = json::parse(piped.out), b = json::parse(named.out);
    EXPECT_EQ(a["provenance"]["scenario"], b["provenance"]["scenario"]);
    a.erase("provenance");
    b.erase("provenance");
    EXPECT_EQ(a, b);
}

TEST_F(Conventions, ASessionOrAResultFileStandsInForTheScenario) {
    chainlab::Scenario s = presetScenario("fig7a");
    s.excitation.Omega = 1.234;  // not the preset's: the file's own scenario must be used
    const json session{{"schema", 1}, {"scenario", chainlab::scenarioToJson(s)}, {"view", json()}};
    ASSERT_TRUE(chainlab::writeFileAtomically(path("lesson.chainlab"), session.dump()));
    const Result fromSession = run("modes --scenario " + path("lesson.chainlab"));
    ASSERT_EQ(fromSession.code, 0) << fromSession.err;
    const json modes = json::parse(fromSession.out);
    EXPECT_EQ(modes["excitation"]["Omega"].get<double>(), 1.234);
    EXPECT_EQ(modes["frequencies"].size(), s.size());

    ASSERT_TRUE(chainlab::writeFileAtomically(path("modes.json"), fromSession.out));
    const Result fromResult =
        run("modes --scenario " + path("modes.json") + " --set excitation.a0=0.25");
    ASSERT_EQ(fromResult.code, 0) << fromResult.err;
    const json again = json::parse(fromResult.out);
    EXPECT_EQ(again["excitation"]["Omega"].get<double>(), 1.234);
    EXPECT_EQ(again["excitation"]["a0"].get<double>(), 0.25);  // --set still applies
}

TEST_F(Conventions, BashCompletionOffersCommandsOptionsAndPresets) {
    const Result script = run("completion bash > " + path("completion.bash"));
    ASSERT_EQ(script.code, 0) << script.err;
    // The completion function, called by bash as it would be on TAB after `line`.
    auto complete = [this](const std::string& line) {
        const std::string call = "source " + path("completion.bash") + "; COMP_WORDS=(" + line +
                                 "); COMP_CWORD=$((${#COMP_WORDS[@]} - 1)); _chainlab_cli; "
                                 "echo \"${COMPREPLY[*]}\"";
        return runCommand("bash -c '" + call + "'").out;
    };
    EXPECT_EQ(complete("chainlab-cli bifur"), "bifurcation\n");
    EXPECT_EQ(complete("chainlab-cli basins --match"), "--match-tolerance\n");
    EXPECT_EQ(complete("chainlab-cli simulate --h"), "--h5 --help\n");
    EXPECT_EQ(complete("chainlab-cli continue --max-"), "--max-branches --max-points --max-step\n");
    std::set<std::string> names;  // the source tree's presets, which the CLI finds too
    for (const auto& entry : std::filesystem::directory_iterator(CHAINLAB_PRESET_SOURCE_DIR)) {
        const std::string name = entry.path().stem().string();
        if (entry.path().extension() == ".json" && name.rfind("fig6", 0) == 0) names.insert(name);
    }
    std::string presets;
    for (const std::string& name : names) presets += (presets.empty() ? "" : " ") + name;
    EXPECT_EQ(complete("chainlab-cli simulate --preset fig6"), presets + "\n");
    EXPECT_EQ(run("completion zsh").code, 2);
}

// The program's name in a copied command line, replaced by the built program's path.
std::string runnable(const std::string& copied) {
    const std::string name = "chainlab-cli ";
    EXPECT_EQ(copied.rfind(name, 0), 0u) << copied;
    return std::string(CHAINLAB_CLI) + " " + copied.substr(name.size());
}

json runFields(json scenario) {
    for (const char* key : {"title", "note", "figure", "view"}) scenario.erase(key);
    return scenario;
}

TEST_F(Conventions, CopiedCommandLinesRunWhatWasOnScreen) {
    chainlab::Scenario s = presetScenario("fig7a");
    s.excitation.Omega = 0.987654321;
    s.friction.enabled = true;
    s.run.tauEnd = 60.0;
    const Result simulated =
        runCommand(runnable(chainlab::simulateCommandLine(s)) + " --quiet --json -");
    ASSERT_EQ(simulated.code, 0) << simulated.err;
    EXPECT_EQ(runFields(json::parse(simulated.out)["provenance"]["scenario"]),
              runFields(chainlab::scenarioToJson(s)));

    chainlab::SweepDefinition d;
    d.base = presetScenario("fig6b");
    d.base.run.tauEnd = 60.0;
    d.axes = {*chainlab::parseAxisSpec("a0:0.1:0.3:0.1").value,
              *chainlab::parseAxisSpec("Omega=1.5,2.25").value};
    d.omegaRule = chainlab::OmegaRule::Fixed;
    d.oscillators = {1, chainlab::kLastOscillator};
    const std::string line = chainlab::sweepCommandLine(d, path("map.json"));
    EXPECT_NE(line.find("--x a0:0.1:0.3:0.1"), std::string::npos) << line;
    const Result mapped = runCommand(runnable(line));
    ASSERT_EQ(mapped.code, 0) << mapped.err;
    const json map = json::parse(read("map.json"));
    EXPECT_EQ(map["definition"], chainlab::sweepResultToJson({d, {}, 0.0, 1})["definition"]);
}

#ifdef CHAINLAB_PYTHON_MODULE_DIR
// The copied script, run by Python with the built module: the same summary as the CLI's.
TEST_F(Conventions, CopiedPythonRunsWhatWasOnScreen) {
    chainlab::Scenario s = presetScenario("fig6b");
    s.excitation.Omega = 2.05;
    s.run.tauEnd = 60.0;
    ASSERT_TRUE(chainlab::writeFileAtomically(path("copied.in"), chainlab::simulatePython(s)));
    const Result python = runCommand("PYTHONPATH=" CHAINLAB_PYTHON_MODULE_DIR " /usr/bin/python3 " +
                                     path("copied.in"));
    ASSERT_EQ(python.code, 0) << python.err;
    const Result cli = runCommand(runnable(chainlab::simulateCommandLine(s)) + " --json -");
    EXPECT_EQ(python.out, json::parse(cli.out)["regime"].get<std::string>() + "\n");
}
#endif

}  // namespace
