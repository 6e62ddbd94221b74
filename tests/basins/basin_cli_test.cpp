// chainlab-cli basins and multistability end to end: a bad axis named in the error and nothing
// written, the JSON read back (every class listed, fractions summing to 1, the ids of the CSV),
// the multistability map of the single Duffing oscillator, the PNGs written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "chainlab/batch/basins.hpp"
#include "cli/cli_fixture.hpp"

namespace chainlab::clitest {
namespace {

// The single Duffing oscillator of the basin tests inside its bistable band.
constexpr const char* kDuffing = R"({"schema": 1, "title": "Duffing",
  "chain": {"n": 1, "links": {"alpha_left": [1], "alpha_right": [0], "beta_left": [1],
            "beta_right": [0], "gamma_left": [0.05], "gamma_right": [0]}},
  "excitation": {"a0": 0.03, "Omega": 1.12}, "initial": {"X0": 0}})";

class BasinCli : public CliTest {
  protected:
    void SetUp() override {
        CliTest::SetUp();
        std::ofstream(path("duffing.in")) << kDuffing;
    }
    std::string scenario() const { return "--scenario " + path("duffing.in") + " "; }
};

TEST_F(BasinCli, ABadAxisIsNamedAndNothingIsWritten) {
    Result r =
        run("basins " + scenario() + "--x Omega:1:2:0.5 --y V0.1:-1:1:1 --csv " + path("b.csv"));
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--x"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("initial-state"), std::string::npos) << r.err;
    r = run("basins " + scenario() + "--x X0.1:-1:1:1 --y V0.2:-1:1:1 --csv " + path("b.csv"));
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--y"), std::string::npos) << r.err;
    r = run("basins " + scenario() + "--x X0.1:-1:1:1 --y V0.1:-1:1:1 --periods 2 --csv " +
            path("b.csv"));
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--periods"), std::string::npos) << r.err;
    r = run("multistability " + scenario() +
            "--x Omega:1:2:0.5 --y a0:0.01:0.02:0.01 --starts 0 "
            "--csv " +
            path("m.csv"));
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--starts"), std::string::npos) << r.err;
    EXPECT_EQ(files(), 0u);
}

TEST_F(BasinCli, TheJsonListsEveryClassWithFractionsSummingToOne) {
    const Result r =
        run("basins " + scenario() + "--x X0.1:-1:1:0.25 --y V0.1:-1:1:0.25 --quiet --csv " +
            path("b.csv") + " --json " + path("b.json"));
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(read("b.json"));
    EXPECT_EQ(j["kind"], "chainlab-basins");
    const auto& attractors = j["attractors"];
    ASSERT_EQ(attractors.size(), 4u);  // A1, A2, not settled, diverged
    double total = 0.0;
    std::map<int, std::size_t> cellsOf;
    for (const auto& a : attractors) {
        total += a["fraction"].get<double>();
        cellsOf[a["id"].get<int>()] = a["cells"].get<std::size_t>();
        if (a["kind"] == "periodic") {
            EXPECT_EQ(a["period"], 1);
            EXPECT_EQ(a["amplitude"].size(), 1u);
        }
    }
    EXPECT_NEAR(total, 1.0, 1e-12);
    EXPECT_EQ(attractors[2]["label"], "not settled");
    EXPECT_EQ(attractors[3]["label"], "diverged");
    // The CSV's rows carry the JSON's ids, as many of each as the table counts.
    std::istringstream csv(read("b.csv"));
    std::string line;
    std::getline(csv, line);
    EXPECT_EQ(line, "X0.1,V0.1,attractor,label,period,settled_at,boundary");
    std::map<int, std::size_t> counted;
    std::size_t rows = 0;
    const auto ids = j["cells"]["id"].get<std::vector<int>>();
    while (std::getline(csv, line)) {
        std::istringstream fields(line);
        std::string x, y, id;
        std::getline(fields, x, ',');
        std::getline(fields, y, ',');
        std::getline(fields, id, ',');
        ASSERT_LT(rows, ids.size());
        EXPECT_EQ(std::stoi(id), ids[rows]);
        ++counted[std::stoi(id)];
        ++rows;
    }
    EXPECT_EQ(rows, 81u);
    for (const auto& [id, count] : counted) EXPECT_EQ(count, cellsOf[id]) << "id " << id;
}

TEST_F(BasinCli, MultistabilityFindsTheBistableBand) {
    const Result r = run("multistability " + scenario() +
                         "--x Omega=0.9,1.12,1.3 --y a0=0.03 --starts 8 --seed 3 --box-x 1 "
                         "--box-v 1 --quiet --json " +
                         path("m.json") + " --csv " + path("m.csv"));
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(read("m.json"));
    ASSERT_EQ(j["cells"].size(), 3u);
    EXPECT_EQ(j["cells"][0]["attractors"], 1);
    EXPECT_EQ(j["cells"][1]["attractors"], 2);
    EXPECT_EQ(j["cells"][2]["attractors"], 1);
    EXPECT_EQ(j["starts"].size(), 8u);
    EXPECT_EQ(j["definition"]["seed"], 3);
    EXPECT_NE(read("m.csv").find("1.12,0.03,2,0,0,0,1 1,ok"), std::string::npos) << read("m.csv");
}

// Ctrl+C: the cells done are written, the others say "cancelled", exit 130.
TEST_F(BasinCli, AnInterruptWritesTheCellsDone) {
    const std::string command = std::string(CHAINLAB_CLI) +
                                " basins --x X0.1:-3:3:0.02 --y V0.1:-3:3:0.1 --quiet --csv " +
                                path("b.csv") +
                                " 2>/dev/null & pid=$!; sleep 0.3; kill -INT $pid; "
                                "wait $pid; echo $?";
    FILE* pipe = popen(command.c_str(), "r");
    char buffer[64] = {};
    const std::size_t got = std::fread(buffer, 1, sizeof buffer - 1, pipe);
    pclose(pipe);
    ASSERT_GT(got, 0u);
    EXPECT_EQ(std::atoi(buffer), 130);
    const std::string csv = read("b.csv");
    EXPECT_NE(csv.find(",-3,cancelled,"), std::string::npos);
    EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), 1u + 301u * 61u);
}

#ifdef CHAINLAB_TEST_FIGURES
TEST_F(BasinCli, PngsAreWritten) {
    Result r = run("basins " + scenario() + "--x X0.1:-1:1:0.5 --y V0.1:-1:1:0.5 --quiet --png " +
                   path("b.png") + " --png-size 400x300");
    ASSERT_EQ(r.code, 0) << r.err;
    r = run("multistability " + scenario() +
            "--x Omega=1.0,1.12 --y a0=0.03 --starts 4 --quiet "
            "--png " +
            path("m.png"));
    ASSERT_EQ(r.code, 0) << r.err;
    for (const char* name : {"b.png", "m.png"}) {
        const std::string png = read(name);
        ASSERT_GT(png.size(), 1000u) << name;
        EXPECT_EQ(png.substr(1, 3), "PNG") << name;
    }
}
#endif

}  // namespace
}  // namespace chainlab::clitest
