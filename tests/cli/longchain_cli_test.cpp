// The long-chain outputs of chainlab-cli end to end: spacetime's decimated CSV grid and PNG, the
// transmission in simulate's JSON, --h5 files (read back by tests/core and python/tests), the
// modes of a long chain without their n × n shapes, and bad options named before any run.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "chainlab/analyse/transmission.hpp"
#include "chainlab/files/hdf5_output.hpp"
#include "chainlab/files/trace_csv.hpp"
#include "cli_fixture.hpp"

namespace {

using LongChainCli = chainlab::clitest::CliTest;
using chainlab::clitest::Result;

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream in(line);
    for (std::string field; std::getline(in, field, ',');) out.push_back(field);
    return out;
}

// Width and height from a PNG's IHDR chunk.
std::pair<int, int> pngSize(const std::string& bytes) {
    if (bytes.size() < 24 || bytes.compare(1, 3, "PNG") != 0) return {0, 0};
    const auto be = [&](std::size_t at) {
        int v = 0;
        for (std::size_t k = 0; k < 4; ++k)
            v = (v << 8) | static_cast<unsigned char>(bytes[at + k]);
        return v;
    };
    return {be(16), be(20)};
}

// A window that cannot fit under the limit (forced small here): simulate refuses before the
// run, names the fields to change and writes nothing; the window it advises then runs.
TEST_F(LongChainCli, SimulateRefusesAWindowAboveTheMemoryLimit) {
    // n = 1000, S = 200, K = 20: 4203 samples × 1002 doubles = 34 MB of positions.
    const std::string limit = "CHAINLAB_WINDOW_MEMORY_LIMIT=10000000 ";
    const std::string scenario = " simulate --set chain.n=1000 --set run.tau_end=70 ";
    Result r = runCommand(limit + CHAINLAB_CLI + scenario + "--json " + path("s.json"));
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("analysis.window_periods"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("34 MB"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("10 MB"), std::string::npos) << r.err;
    // (10e6 / 8016 − 2) / 200 − 1 = 5 periods of positions fit.
    EXPECT_NE(r.err.find("at most 5 "), std::string::npos) << r.err;
    EXPECT_EQ(files(), 0u);
    // With a trace the window keeps the velocities too: half the periods.
    r = runCommand(limit + CHAINLAB_CLI + scenario + "--csv " + path("t.csv"));
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("at most 2 "), std::string::npos) << r.err;
    EXPECT_EQ(files(), 0u);
    r = runCommand(limit + CHAINLAB_CLI + scenario + "--set analysis.window_periods=5 --json " +
                   path("s.json"));
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(files(), 1u);
}

TEST_F(LongChainCli, SpaceTimeCsvIsTheDecimatedGrid) {
    const Result r =
        run("spacetime --set chain.n=500 --set run.tau_end=30 --set run.samples_per_period=32 "
            "--from 10 --columns 50 --rows 40 --csv " +
            path("grid.csv"));
    ASSERT_EQ(r.code, 0) << r.err;
    std::stringstream csv(read("grid.csv"));
    std::string header;
    std::getline(csv, header);
    const std::vector<std::string> names = split(header);
    ASSERT_EQ(names.size(), 2u + 40u);
    EXPECT_EQ(names[0], "tau_from");
    EXPECT_EQ(names[2], "X1-12");  // bins of 500/40 = 12.5 oscillators: 12 or 13
    EXPECT_EQ(names.back(), "X488-500");
    std::size_t rows = 0;
    double firstTau = NAN, lastTau = NAN;
    for (std::string line; std::getline(csv, line);) {
        const std::vector<std::string> cells = split(line);
        ASSERT_EQ(cells.size(), names.size());
        if (rows == 0) firstTau = std::stod(cells[0]);
        lastTau = std::stod(cells[1]);
        ++rows;
    }
    // The window's samples, ⌈count/50⌉ to a column.
    const double h = 2 * M_PI / 2.0736 / 32;
    const auto count = std::size_t(std::floor(30 / h) - std::ceil(10 / h)) + 1;
    const std::size_t perColumn = (count + 49) / 50;
    EXPECT_EQ(rows, (count + perColumn - 1) / perColumn);
    EXPECT_LE(rows, 50u);
    EXPECT_GE(firstTau, 10.0 - 1e-9);
    EXPECT_LT(firstTau, 10.0 + h);
    EXPECT_GT(lastTau, 30.0 - h);
}

TEST_F(LongChainCli, SpaceTimePngAtTheAskedSize) {
    const Result r =
        run("spacetime --set chain.n=3000 --set run.tau_end=12 --set run.samples_per_period=16 "
            "--png " +
            path("st.png") + " --png-size 640x400 --quiet");
    if (r.code == 2 && r.err.find("--png") != std::string::npos) GTEST_SKIP() << r.err;
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(pngSize(read("st.png")), std::make_pair(640, 400));
}

TEST_F(LongChainCli, SimulateJsonHasThePenetrationDepth) {
    // Linear, above the pass band, started on the closed form's steady state (no transient):
    // the closed form's depth −1/ln|λ|.
    const std::size_t n = 16;
    const double Omega = 2.3, gamma = 0.02;
    const auto Z = chainlab::uniformChainTransmission(n, 1.0, gamma, 0.5, Omega);
    std::string X0 = "[", V0 = "[";
    for (std::size_t i = 0; i < n; ++i) {
        X0 += (i ? "," : "") + chainlab::formatDouble(Z[i].real());
        V0 += (i ? "," : "") + chainlab::formatDouble(-Omega * Z[i].imag());
    }
    const Result r =
        run("simulate --set chain.n=16 --set chain.uniform.beta=0 "
            "--set chain.uniform.gamma=0.02 --set excitation.Omega=2.3 "
            "--set excitation.a0=0.5 --set initial.X0=" +
            X0 + "] --set initial.V0=" + V0 +
            "] --set run.tau_end=82 --set run.samples_per_period=64 --json " + path("run.json") +
            " --quiet");
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(read("run.json"));
    ASSERT_TRUE(j.contains("transmission"));
    const auto& t = j["transmission"];
    ASSERT_TRUE(t["penetration_depth"].is_number());
    const double exact =
        -1.0 / std::log(std::abs(chainlab::uniformChainPropagation(1.0, gamma, Omega)));
    EXPECT_NEAR(t["penetration_depth"].get<double>(), exact, 1e-5 * exact);
    EXPECT_EQ(t["fit_oscillators"][0], 1);
    EXPECT_EQ(t["fit_oscillators"][1], 8);
    EXPECT_NEAR(t["decay_per_oscillator"].get<double>(), 1 / exact, 1e-5 / exact);
    EXPECT_TRUE(j.contains("oscillators"));  // the other fields stay
    EXPECT_TRUE(j.contains("response"));
}

TEST_F(LongChainCli, H5WrittenOrRefusedByName) {
    const Result r =
        run("simulate --set chain.n=4 --set run.tau_end=20 --h5 " + path("t.h5") + " --quiet");
    if (chainlab::hdf5Available()) {
        ASSERT_EQ(r.code, 0) << r.err;
        EXPECT_EQ(read("t.h5").compare(1, 3, "HDF"), 0);
        const Result map =
            run("map --set chain.n=2 --set run.tau_end=70 --x a0:0.1:0.2:0.1 --y Omega:1:1.5:0.5 "
                "--h5 " +
                path("m.h5"));
        ASSERT_EQ(map.code, 0) << map.err;
        EXPECT_EQ(read("m.h5").compare(1, 3, "HDF"), 0);
    } else {
        EXPECT_EQ(r.code, 2);
        EXPECT_NE(r.err.find("--h5"), std::string::npos) << r.err;
        EXPECT_EQ(files(), 0u);
    }
}

TEST_F(LongChainCli, BadSpaceTimeOptionsAreNamedAndNothingWritten) {
    Result r = run("spacetime --set chain.n=10 --from 50 --to 20 --csv " + path("a.csv"));
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--from"), std::string::npos) << r.err;
    r = run("spacetime --set chain.n=10 --columns 0 --csv " + path("a.csv"));
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--columns"), std::string::npos) << r.err;
    r = run("spacetime --set chain.n=10");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--csv or --h5"), std::string::npos) << r.err;
    EXPECT_EQ(files(), 0u);
}

TEST_F(LongChainCli, LongChainModesWithoutShapesUnlessAsked) {
    Result r = run("modes --set chain.n=3000 --json " + path("m.json"));
    ASSERT_EQ(r.code, 0) << r.err;
    auto j = nlohmann::json::parse(read("m.json"));
    EXPECT_EQ(j["frequencies"].size(), 3000u);
    EXPECT_FALSE(j.contains("shapes"));
    EXPECT_TRUE(j.contains("shapes_omitted"));
    r = run("modes --set chain.n=5 --json " + path("s.json"));
    ASSERT_EQ(r.code, 0) << r.err;
    j = nlohmann::json::parse(read("s.json"));
    EXPECT_EQ(j["shapes"].size(), 5u);
}

}  // namespace
