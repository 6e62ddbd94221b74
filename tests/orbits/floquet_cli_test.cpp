// chainlab-cli floquet end to end: the basic set's two attractors at Ω = 2.0736 from the
// scenario's run and from a given state, the JSON's fields, and bad input by option.
#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "chainlab/files/trace_csv.hpp"
#include "cli/cli_fixture.hpp"

namespace chainlab::clitest {
namespace {

using FloquetCli = CliTest;

TEST_F(FloquetCli, FromTheRunItFindsTheStableOrbitAndWritesItsMultipliers) {
    const Result r = run("floquet --set run.tau_end=600 --json " + path("orbit.json"));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("stable: yes"), std::string::npos) << r.out;
    const nlohmann::json j = nlohmann::json::parse(read("orbit.json"));
    EXPECT_TRUE(j.at("converged").get<bool>());
    EXPECT_TRUE(j.at("stable").get<bool>());
    ASSERT_EQ(j.at("multipliers").size(), 6u);
    for (const auto& mu : j["multipliers"]) {
        ASSERT_EQ(mu.size(), 2u);
        EXPECT_LT(std::hypot(mu[0].get<double>(), mu[1].get<double>()), 1.0);
    }
    EXPECT_EQ(j.at("state").at("X").size(), 3u);
    EXPECT_LE(j.at("residual").get<double>(), j.at("tolerance").get<double>());
    EXPECT_EQ(j.at("solver").at("method"), "rkf78");

    // The same orbit from its own state, by multiple shooting: converged at once.
    std::string state;
    for (const char* part : {"X", "V"}) {
        for (const auto& v : j["state"][part]) {
            state += (state.empty() ? "" : ",") + formatDouble(v.get<double>());
        }
    }
    const Result again =
        run("floquet --quiet --segments 3 --state " + state + " --json " + path("again.json"));
    ASSERT_EQ(again.code, 0) << again.err;
    const nlohmann::json k = nlohmann::json::parse(read("again.json"));
    EXPECT_EQ(k.at("segments"), 3);
    EXPECT_LE(k.at("iterations").get<int>(), 1);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_NEAR(k["state"]["X"][i].get<double>(), j["state"]["X"][i].get<double>(), 1e-9);
    }
}

TEST_F(FloquetCli, BadInputNamesTheOption) {
    Result r = run("floquet --state 1,2,3");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--state"), std::string::npos) << r.err;
    r = run("floquet --slow-flow 0.3,0.2,0.2,0,x,0");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--slow-flow"), std::string::npos) << r.err;
    r = run("floquet --segments 0");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--segments"), std::string::npos) << r.err;
    r = run("floquet --tolerance -1");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--tolerance"), std::string::npos) << r.err;
    EXPECT_EQ(files(), 0u);
}

TEST_F(FloquetCli, ANewtonThatDoesNotConvergeExitsWithThree) {
    const Result r = run("floquet --max-iterations 0 --state 3,3,3,0,0,0 --json " + path("o.json"));
    EXPECT_EQ(r.code, 3);
    const nlohmann::json j = nlohmann::json::parse(read("o.json"));
    EXPECT_FALSE(j.at("converged").get<bool>());
    EXPECT_TRUE(j.contains("message"));
}

TEST_F(FloquetCli, ContinueByOrbitsWritesTheFoldsOfTheBistableBand) {
    const Result r =
        run("continue --method orbit --param Omega --from 2.0 --to 2.15 --set "
            "run.tau_end=1500 --csv " +
            path("c.csv") + " --json " + path("c.json"));
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(read("c.json"));
    EXPECT_EQ(j.at("method"), "orbit");
    EXPECT_EQ(j.at("status"), "reached_end");
    std::size_t folds = 0;
    for (const auto& e : j.at("events")) {
        if (e.at("type") == "fold") {
            ++folds;
            EXPECT_GT(e.at("parameter").get<double>(), 2.0);
            EXPECT_LT(e.at("parameter").get<double>(), 2.15);
        }
    }
    EXPECT_EQ(folds, 2u);
    const std::string csv = read("c.csv");
    EXPECT_EQ(csv.rfind("parameter,A1,A2,A3,stable,max_modulus,newton_iterations,event\n", 0), 0u);
    EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')),
              j["branches"][0]["points"].size() + 1);
}

}  // namespace
}  // namespace chainlab::clitest
