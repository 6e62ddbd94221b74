// chainlab-cli section and bifurcation end to end: the CSV and JSON read back against the core.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "chainlab/analyse/section.hpp"
#include "chainlab/batch/bifurcation.hpp"
#include "chainlab/files/trace_csv.hpp"
#include "cli_fixture.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using SectionCli = chainlab::clitest::CliTest;
using chainlab::clitest::Result;

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

TEST_F(SectionCli, SectionCsvAndJsonAreTheCoreSection) {
    const Result r =
        run("section --set initial.V0=[0.2,0,-0.1] --transient-periods 100 "
            "--periods 6 --phase 0.25 --csv " +
            path("s.csv") + " --json " + path("s.json"));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("response: "), std::string::npos) << r.out;
    chainlab::Scenario s = chainlab::basicScenario(3);
    s.initialV = {0.2, 0.0, -0.1};
    chainlab::SectionSettings settings;
    settings.transientPeriods = 100;
    settings.periods = 6;
    settings.phase = 0.25;
    const chainlab::StroboscopicSection section = chainlab::stroboscopicSection(s, settings);
    const std::vector<std::string> csv = lines(read("s.csv"));
    ASSERT_EQ(csv.size(), 7u);
    EXPECT_EQ(csv[0], "k,tau,X1,X2,X3,V1,V2,V3");
    for (std::size_t k = 0; k < 6; ++k) {
        std::string expected = std::to_string(k) + "," + chainlab::formatDouble(section.tau[k]);
        for (std::size_t i = 0; i < 3; ++i)
            expected += "," + chainlab::formatDouble(section.X(k, i));
        for (std::size_t i = 0; i < 3; ++i)
            expected += "," + chainlab::formatDouble(section.V(k, i));
        EXPECT_EQ(csv[k + 1], expected);
    }
    const json j = json::parse(read("s.json"));
    const chainlab::ResponseClassification c = chainlab::classifyResponse(section);
    EXPECT_EQ(j["classification"]["class"], chainlab::responseLabel(c));
    EXPECT_EQ(j["classification"]["mismatch"].get<double>(), c.mismatch);
    EXPECT_EQ(j["settings"]["periods"], 6);
    EXPECT_EQ(j["points"].size(), 6u);
    EXPECT_EQ(j["points"][5]["V"][2].get<double>(), section.V(5, 2));
    EXPECT_EQ(j["scenario"]["initial"]["V0"], json::array({0.2, 0.0, -0.1}));
    EXPECT_EQ(j["solver"]["status"], "finished");
    // From rest the points are elsewhere: V0 reached the run.
    ASSERT_EQ(run("section --transient-periods 100 --periods 6 --phase 0.25 --csv " +
                  path("rest.csv") + " --quiet")
                  .code,
              0);
    EXPECT_NE(lines(read("rest.csv"))[1], csv[1]);
}

// Ueda's chaotic attractor, u'' + 0.05u' + u³ = 7.5 cos τ, as a one-oscillator links chain.
constexpr const char* kUeda =
    "--set 'chain={\"n\":1,\"links\":{\"alpha_left\":[0],\"alpha_right\":[0],"
    "\"beta_left\":[1],\"beta_right\":[0],\"gamma_left\":[0.05],\"gamma_right\":[0]}}' "
    "--set excitation.Omega=1 --set excitation.a0=7.5 --set initial.X0=10 "
    "--set run.rtol=1e-9 --set run.atol=1e-11";

TEST_F(SectionCli, LyapunovPeriodsTellChaosFromQuasiPeriodicity) {
    const Result r = run(std::string("section ") + kUeda +
                         " --transient-periods 100 --periods 40 --lyapunov-periods 800 --json " +
                         path("u.json") + " --quiet");
    ASSERT_EQ(r.code, 0) << r.err;
    const json c = json::parse(read("u.json"))["classification"];
    EXPECT_EQ(c["class"], "chaotic");
    // Sprott (2003): 0.0999; a finite-time estimate scatters by about ±0.01.
    EXPECT_NEAR(c["largest_lyapunov"].get<double>(), 0.10, 0.02);
    // Without the exponent the same points are only "not periodic".
    ASSERT_EQ(run(std::string("section ") + kUeda +
                  " --transient-periods 100 --periods 40 --json " + path("v.json") + " --quiet")
                  .code,
              0);
    const json plain = json::parse(read("v.json"))["classification"];
    EXPECT_NE(plain["class"], "chaotic");
    EXPECT_TRUE(plain["largest_lyapunov"].is_null());
    // Sweep cells: the 1/2 subharmonic at B = 5 needs no exponent, B = 7.5 is chaotic.
    ASSERT_EQ(run(std::string("sweep ") + kUeda +
                  " --set run.tau_end=1900 --param a0 --values 5,7.5 --oscillators 1"
                  " --lyapunov-periods 800 --csv " +
                  path("s.csv"))
                  .code,
              0);
    const std::vector<std::string> rows = lines(read("s.csv"));
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_NE(rows[1].find(",period-2,2,ok"), std::string::npos) << rows[1];
    EXPECT_NE(rows[2].find(",chaotic,0,ok"), std::string::npos) << rows[2];
    const Result bad =
        run("sweep --param a0 --values 1 --lyapunov-periods -1 --csv " + path("b.csv"));
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find("--lyapunov-periods"), std::string::npos) << bad.err;
    EXPECT_FALSE(fs::exists(path("b.csv")));
}

TEST_F(SectionCli, BifurcationCsvAndJsonAreTheCoreDiagram) {
    const Result r =
        run("bifurcation --param Omega --from 2.0 --to 2.1 --step 0.05 --direction both "
            "--oscillators 1,3 --transient-periods 20 --periods 4 --quiet --csv " +
            path("b.csv") + " --json " + path("b.json"));
    ASSERT_EQ(r.code, 0) << r.err;
    chainlab::BifurcationDefinition d;
    d.base = chainlab::basicScenario(3);
    d.values = {2.0, 2.05, 2.1};
    d.oscillators = {1, 3};
    d.section.transientPeriods = 20;
    d.section.periods = 4;
    const chainlab::BifurcationResult expected = chainlab::runBifurcation(d);
    const std::string csv = read("b.csv");
    EXPECT_EQ(csv, chainlab::bifurcationCsv(expected));
    EXPECT_EQ(lines(csv).size(), 1u + 3 * 2 * 2 * 4);
    EXPECT_EQ(lines(csv)[0], "parameter,direction,oscillator,X,V");
    EXPECT_EQ(lines(csv)[1].rfind("2,up,1,", 0), 0u) << lines(csv)[1];
    const json j = json::parse(read("b.json"));
    EXPECT_EQ(j["definition"]["parameter"], "Omega");
    EXPECT_EQ(j["definition"]["direction"], "both");
    ASSERT_EQ(j["cells"].size(), 6u);
    EXPECT_EQ(j["cells"][3]["value"].get<double>(), 2.1);  // down starts at the top
    EXPECT_EQ(j["cells"][3]["continued"], false);
    EXPECT_EQ(j["cells"][4]["continued"], true);
    EXPECT_EQ(j["cells"][4]["status"], "ok");
    EXPECT_EQ(j["cells"][4]["points"][1]["oscillator"], 3);
    EXPECT_EQ(j["cells"][4]["points"][1]["X"][0].get<double>(), expected.downCells[1].X[1][0]);
}

TEST_F(SectionCli, BadOptionsExitWithTwoNamingTheOptionAndWriteNothing) {
    struct Case {
        std::string args, field;
    };
    const std::string csv = " --csv " + path("x.csv");
    const std::vector<Case> cases{
        {"section --phase 1.5" + csv, "--phase"},
        {"section --periods 0" + csv, "--periods"},
        {"section --transient-periods -3" + csv, "--transient-periods"},
        {"section --set initial.V0=[1,2]" + csv, "initial.V0"},
        {"section --tolerance 0" + csv, "--tolerance"},
        {"bifurcation --param Omega --from 1 --to 2 --step 0.5 --direction sideways" + csv,
         "--direction"},
        {"bifurcation --param n --from 1 --to 2 --step 1" + csv, "--param"},
        {"bifurcation --param Omega --from 1 --to 2 --step 0.5 --oscillators 5" + csv,
         "--oscillators"},
        {"bifurcation --param Omega --from 1 --to 2" + csv, "--step"},
        {"bifurcation --param Omega --from 1 --to 2 --step 0.5", "--csv"},
    };
    for (const Case& c : cases) {
        const Result r = run(c.args);
        EXPECT_EQ(r.code, 2) << c.args;
        EXPECT_NE(r.err.find(c.field), std::string::npos) << c.args << " → " << r.err;
    }
    EXPECT_EQ(files(), 0u);
}

}  // namespace
