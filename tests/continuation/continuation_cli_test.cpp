// chainlab-cli steady and continue end to end: the JSON and CSV read back against the core,
// bad input named with exit code 2 and nothing written.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "analysis/one_oscillator.hpp"
#include "chainlab/files/atomic_file.hpp"
#include "chainlab/files/scenario_json.hpp"
#include "chainlab/files/trace_csv.hpp"
#include "chainlab/nonlinear/steady_state_continuation.hpp"
#include "chainlab/nonlinear/steady_states.hpp"
#include "cli_fixture.hpp"

namespace {

using nlohmann::json;
using SteadyCli = chainlab::clitest::CliTest;
using ContinueCli = chainlab::clitest::CliTest;
using chainlab::clitest::Result;

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

TEST_F(SteadyCli, JsonListsTheCoreStatesWithEigenvaluesAsPairs) {
    const Result r = run("steady --set excitation.Omega=2.074 --json " + path("s.json"));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("stable"), std::string::npos);
    EXPECT_NE(r.out.find("saddle"), std::string::npos);
    chainlab::Scenario s = chainlab::basicScenario(3);
    s.excitation.Omega = 2.074;
    const chainlab::SteadyStatesResult core = chainlab::findSteadyStates(s);
    const json j = json::parse(read("s.json"));
    EXPECT_EQ(j["kind"], "chainlab-steady-states");
    ASSERT_EQ(j["states"].size(), core.states.size());
    for (std::size_t k = 0; k < core.states.size(); ++k) {
        const json& state = j["states"][k];
        EXPECT_EQ(state["a"].get<std::vector<double>>(), core.states[k].a);
        EXPECT_EQ(state["phi"].get<std::vector<double>>(), core.states[k].phi);
        EXPECT_EQ(state["stable"].get<bool>(),
                  core.states[k].stability == chainlab::SteadyStability::Stable);
        ASSERT_EQ(state["eigenvalues"].size(), 6u);
        for (std::size_t e = 0; e < 6; ++e) {
            EXPECT_EQ(state["eigenvalues"][e][0].get<double>(),
                      core.states[k].eigenvalues[e].real());
            EXPECT_EQ(state["eigenvalues"][e][1].get<double>(),
                      core.states[k].eigenvalues[e].imag());
        }
    }
    EXPECT_EQ(j["scenario"]["excitation"]["Omega"].get<double>(), 2.074);
}

TEST_F(SteadyCli, FrictionAndBadOptionsAreNamed) {
    Result r = run("steady --set friction.enabled=true --json " + path("s.json"));
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("friction.enabled"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("no friction term"), std::string::npos) << r.err;
    r = run("steady --random-starts -3");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--random-starts"), std::string::npos) << r.err;
    r = run("steady --json " + path("missing/dir/s.json"));
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--json"), std::string::npos) << r.err;
    EXPECT_EQ(files(), 0u);
}

TEST_F(ContinueCli, CsvAndJsonAreTheCoreBranchesWithLocatedFolds) {
    const chainlab::Scenario duffing = chainlab::oneOscillatorScenario(1.0, 1.0, 0.05, 0.03, 1.0);
    ASSERT_TRUE(chainlab::writeFileAtomically(path("duffing.in"),
                                              chainlab::scenarioToJson(duffing).dump()));
    const std::string scenario = "--scenario " + path("duffing.in");
    const Result r = run("continue " + scenario + " --param Omega --from 0.5 --to 1.5 --csv " +
                         path("c.csv") + " --json " + path("c.json"));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("fold"), std::string::npos) << r.out;
    const json j = json::parse(read("c.json"));
    EXPECT_EQ(j["method"], "slowflow");
    EXPECT_EQ(j["parameter"], "Omega");
    ASSERT_EQ(j["events"].size(), 2u);
    EXPECT_EQ(j["events"][0]["type"], "fold");
    EXPECT_NEAR(j["events"][0]["parameter"].get<double>(), 1.1718, 1e-4);
    EXPECT_NEAR(j["events"][1]["parameter"].get<double>(), 1.0823, 1e-4);
    ASSERT_EQ(j["branches"].size(), 1u);
    const json& points = j["branches"][0]["points"];
    const std::vector<std::string> csv = lines(read("c.csv"));
    ASSERT_EQ(csv.size(), points.size() + 1);
    EXPECT_EQ(csv[0], "branch,parameter,a1,stable,stability,newton_iterations,event");
    std::size_t folds = 0;
    for (std::size_t k = 0; k < points.size(); ++k) {
        const json& p = points[k];
        const std::string expected =
            "1," + chainlab::formatDouble(p["parameter"].get<double>()) + "," +
            chainlab::formatDouble(p["a"][0].get<double>()) + "," +
            (p["stable"].get<bool>() ? "1" : "0") + "," + p["stability"].get<std::string>() + "," +
            std::to_string(p["newton_iterations"].get<int>()) + "," + p["event"].get<std::string>();
        EXPECT_EQ(csv[k + 1], expected);
        folds += p["event"] == "fold";
    }
    EXPECT_EQ(folds, 2u);
    EXPECT_EQ(j["events"][0]["index"].get<std::size_t>() < points.size(), true);
}

TEST_F(ContinueCli, BadInputIsNamedAndNothingWritten) {
    struct Case {
        std::string arguments, field;
    };
    const std::vector<Case> cases{
        {"--from 1 --to 2", "--param"},
        {"--param Omega --to 2", "--from"},
        {"--param Omega --from 1 --to x", "--to"},
        {"--param Omegaa --from 1 --to 2", "unknown continuation parameter"},
        {"--param mu --from 0 --to 0.1", "no friction term"},
        {"--param n --from 1 --to 4", "not a parameter"},
        {"--param Omega --from 1 --to 2 --method shooting", "--method"},
        {"--param n --from 1 --to 4 --method orbit", "--param"},
        {"--param Omega --from 1 --to 2 --method orbit --one-end", "belongs to --method slowflow"},
        {"--param Omega --from 1 --to 2 --method orbit --segments 0", "--segments"},
        {"--param Omega --from 1 --to 2 --method orbit --state 1,2", "needs 2n = 6"},
        {"--param Omega --from 1 --to 2 --periods 2", "belongs to --method orbit"},
        {"--param Omega --from 1 --to 2 --max-step 0", "--max-step"},
        {"--param Omega --from -1 --to 2", "excitation.Omega"},
        {"--param Omega --from 1 --to 2 --set friction.enabled=true", "friction.enabled"},
        {"--param beta_left.9 --from 0 --to 1", "oscillators 1..3"},
    };
    for (const Case& c : cases) {
        const Result r = run("continue " + c.arguments + " --csv " + path("c.csv"));
        EXPECT_EQ(r.code, 2) << c.arguments;
        EXPECT_NE(r.err.find(c.field), std::string::npos) << c.arguments << ": " << r.err;
    }
    EXPECT_EQ(files(), 0u);
}

// --method orbit: the Duffing oscillator's periodic orbits shot and continued over its
// bistable band; the folds within 2 % of the harmonic-balance ones (the slow flow's, to 1e-7),
// the CSV one row a point of the JSON.
TEST_F(ContinueCli, OrbitMethodFindsTheDuffingFoldsNearTheHarmonicBalance) {
    chainlab::Scenario duffing = chainlab::oneOscillatorScenario(1.0, 1.0, 0.05, 0.03, 1.0);
    duffing.initialX = {0.0};
    duffing.run.tauEnd = 600;  // the run at Ω = 1 only guesses the first orbit
    ASSERT_TRUE(chainlab::writeFileAtomically(path("duffing.in"),
                                              chainlab::scenarioToJson(duffing).dump()));
    const Result r = run("continue --scenario " + path("duffing.in") +
                         " --method orbit --param Omega --from 1.0 --to 1.25 --csv " +
                         path("o.csv") + " --json " + path("o.json"));
    ASSERT_EQ(r.code, 0) << r.err;
    const json j = json::parse(read("o.json"));
    EXPECT_EQ(j["method"], "orbit");
    ASSERT_EQ(j["events"].size(), 2u);
    EXPECT_EQ(j["events"][0]["type"], "fold");
    EXPECT_NEAR(j["events"][0]["parameter"].get<double>(), 1.1718, 0.02 * 1.1718);
    EXPECT_NEAR(j["events"][1]["parameter"].get<double>(), 1.0823, 0.02 * 1.0823);
    ASSERT_EQ(j["branches"].size(), 1u);
    EXPECT_EQ(lines(read("o.csv")).size(), j["branches"][0]["points"].size() + 1);
    EXPECT_EQ(j["scenario"]["run"]["tau_end"].get<double>(), 600.0);
}

TEST_F(ContinueCli, HelpNamesTheMethodsAndOutputs) {
    const Result r = run("continue --help");
    EXPECT_EQ(r.code, 0);
    EXPECT_NE(r.out.find("--method slowflow"), std::string::npos);
    EXPECT_NE(r.out.find("--method orbit"), std::string::npos);
    EXPECT_NE(r.out.find("--png"), std::string::npos);
    EXPECT_NE(run("steady --help").out.find("eigenvalues"), std::string::npos);
}

}  // namespace
