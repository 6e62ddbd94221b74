// chainlab-cli lyapunov and spectrum end to end: the JSON and CSV read back against known
// results, bad input (exit 2, the field named, nothing written).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "chainlab/files/atomic_file.hpp"
#include "chainlab/model/modes.hpp"
#include "cli_fixture.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using chainlab::clitest::Result;

class AnalysisCli : public chainlab::clitest::CliTest {
  protected:
    // One oscillator with only a left link (u = X_1 − X_0: u'' + γu' + αu + βu³ = a0Ω² cos Ωτ),
    // written as a scenario file (extension .in: not counted as output).
    std::string singleOscillator(double alpha, double beta, double gamma, double a0, double Omega,
                                 double X0) const {
        const json j = {
            {"schema", 1},
            {"chain",
             {{"n", 1},
              {"links",
               {{"alpha_left", {alpha}},
                {"alpha_right", {0}},
                {"beta_left", {beta}},
                {"beta_right", {0}},
                {"gamma_left", {gamma}},
                {"gamma_right", {0}}}}}},
            {"excitation", {{"a0", a0}, {"Omega", Omega}}},
            {"initial", {{"X0", X0}}},
            {"run",
             {{"tau_end", 1000}, {"samples_per_period", 128}, {"rtol", 1e-9}, {"atol", 1e-11}}}};
        const std::string file = path("scenario.in");
        std::ofstream(file) << j.dump(2);
        return file;
    }
};

std::vector<std::vector<double>> readCsv(const std::string& text, std::string& header) {
    std::istringstream in(text);
    std::getline(in, header);
    std::vector<std::vector<double>> rows;
    std::string line;
    while (std::getline(in, line)) {
        std::vector<double> row;
        std::istringstream cells(line);
        std::string cell;
        while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
        rows.push_back(row);
    }
    return rows;
}

TEST_F(AnalysisCli, LyapunovOfUedasAttractorIsPositiveAndSumsToTheTrace) {
    // Ueda: u'' + 0.05u' + u³ = 7.5 cos τ, λ1 ≈ 0.10 (Sprott 0.0999).
    const std::string scenario = singleOscillator(0.0, 1.0, 0.05, 7.5, 1.0, 10.0);
    const Result r =
        run("lyapunov --scenario " + scenario +
            " --exponents 2 --transient-periods 50 --periods 1500 --json " + path("l.json"));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(r.out.empty());
    const json j = json::parse(*chainlab::readTextFile(path("l.json")));
    const std::vector<double> l = j["lyapunov_exponents"];
    ASSERT_EQ(l.size(), 2u);
    EXPECT_NEAR(l[0], 0.10, 0.015);
    EXPECT_GT(l[0], l[1]);
    EXPECT_NEAR(l[0] + l[1], -0.05, 1e-7);
    EXPECT_NEAR(j["sum"].get<double>(), j["trace_jacobian"].get<double>(), 1e-7);
    ASSERT_EQ(j["convergence"].size(), 2u);
    ASSERT_EQ(j["convergence"][0].size(), 1500u);
    EXPECT_DOUBLE_EQ(j["convergence"][0].back().get<double>(), l[0]);
    EXPECT_LT(j["convergence_band"][0].get<double>(), 0.01);
    EXPECT_EQ(j["verdict"], "chaotic");
    EXPECT_EQ(j["periods"], 1500);
    EXPECT_EQ(j["transient_periods"], 50);
    EXPECT_GT(j["solver"]["steps"].get<long>(), 0);
}

TEST_F(AnalysisCli, LyapunovOfTheDampedLinearOscillatorOnStdout) {
    const std::string scenario = singleOscillator(1.0, 0.0, 0.1, 0.5, 0.7, 0.0);
    const Result r = run("lyapunov --scenario " + scenario + " --exponents 2 --periods 300");
    ASSERT_EQ(r.code, 0) << r.err;
    const json j = json::parse(r.out);
    const std::vector<double> l = j["lyapunov_exponents"];
    ASSERT_EQ(l.size(), 2u);
    EXPECT_NEAR(l[0], -0.05, 1e-4);  // −γ/2, both
    EXPECT_NEAR(l[1], -0.05, 1e-4);
    EXPECT_EQ(j["verdict"], "regular");
    EXPECT_EQ(files(), 0u);
}

TEST_F(AnalysisCli, LyapunovWithFrictionRunsImplicitlyAndSumsToTheMeanTrace) {
    std::string scenario = singleOscillator(1.0, 0.3, 0.04, 0.4, 0.6, 0.4);
    const Result r =
        run("lyapunov --scenario " + scenario +
            " --set friction.enabled=true --set friction.mu=0.05 "
            "--set friction.eta=10 --exponents 2 --transient-periods 50 --periods 100");
    ASSERT_EQ(r.code, 0) << r.err;
    const json j = json::parse(r.out);
    EXPECT_EQ(j["solver"]["method"], "rosenbrock4");
    const std::vector<double> l = j["lyapunov_exponents"];
    ASSERT_EQ(l.size(), 2u);
    // Friction adds (2μη/π)/(1 + (ηV)²) to the damping: the mean trace is below −γ.
    EXPECT_LT(j["trace_jacobian"].get<double>(), -0.05);
    EXPECT_NEAR(l[0] + l[1], j["trace_jacobian"].get<double>(), 1e-7);
    EXPECT_NEAR(l[0], -0.0617, 5e-4);  // the independent RK4 of the core test: −0.06172 mean
    EXPECT_EQ(j["verdict"], "regular");
}

TEST_F(AnalysisCli, LyapunovBadInputNamesTheFieldAndWritesNothing) {
    Result r = run("lyapunov --exponents 7 --periods 0 --json " + path("l.json"));
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--exponents"), std::string::npos) << r.err;  // n = 3: at most 6
    EXPECT_NE(r.err.find("--periods"), std::string::npos) << r.err;
    r = run("lyapunov --transient-periods -3 --json " + path("l.json"));
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--transient-periods"), std::string::npos) << r.err;
    r = run("lyapunov --set chain.n=3000 --exponents 6000 --json " + path("l.json"));
    EXPECT_EQ(r.code, 2);  // 2n · M = 3.6e7 doubles of tangent vectors: too many
    EXPECT_NE(r.err.find("--exponents"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
    EXPECT_EQ(files(), 0u);
}

TEST_F(AnalysisCli, SpectrumOfALinearChainIsOneLineAtOmega) {
    // Uniform n = 3 chain, β = 0, γ = 0.1: after 400 periods the free oscillation is below
    // 1e-9; the line at Ω has the amplitudes of the linear response.
    const Result r =
        run("spectrum --set chain.uniform.beta=0 --set chain.uniform.gamma=0.1 "
            "--set excitation.Omega=1.3 --set excitation.a0=0.5 --set run.rtol=1e-11 "
            "--set run.atol=1e-13 --set run.samples_per_period=64 --transient-periods 400 "
            "--periods 8 --csv " +
            path("s.csv"));
    ASSERT_EQ(r.code, 0) << r.err;
    std::string header;
    const auto rows = readCsv(*chainlab::readTextFile(path("s.csv")), header);
    EXPECT_EQ(header, "omega,X1,X2,X3");
    ASSERT_EQ(rows.size(), 64u * 8 / 2 + 1);
    EXPECT_NEAR(rows[8][0], 1.3, 1e-12);
    const std::vector<std::complex<double>> Z =
        chainlab::linearResponse(chainlab::uniformChain(3, 1.0, 0.0, 0.1), 0.5, 1.3);
    for (std::size_t k = 0; k < rows.size(); ++k) {
        for (std::size_t i = 0; i < 3; ++i) {
            if (k == 8) {
                EXPECT_NEAR(rows[k][i + 1], std::abs(Z[i]), 1e-8) << "X" << i + 1;
            } else {
                EXPECT_LT(rows[k][i + 1], 1e-8) << "X" << i + 1 << " bin " << k;
            }
        }
    }
}

TEST_F(AnalysisCli, SpectrumJsonListsTheThirdHarmonicOfADuffingOscillator) {
    const std::string scenario = singleOscillator(1.0, 0.02, 0.05, 3.0, 0.5, 3.0);
    const Result r = run("spectrum --scenario " + scenario +
                         " --transient-periods 150 --periods 10 --harmonics 5 --json " +
                         path("s.json") + " --csv " + path("s.csv"));
    ASSERT_EQ(r.code, 0) << r.err;
    const json j = json::parse(*chainlab::readTextFile(path("s.json")));
    EXPECT_DOUBLE_EQ(j["Omega"].get<double>(), 0.5);
    EXPECT_DOUBLE_EQ(j["bin_width"].get<double>(), 0.05);
    ASSERT_EQ(j["oscillators"].size(), 1u);
    const json& o = j["oscillators"][0];
    const std::vector<double> h = o["harmonics"];
    ASSERT_EQ(h.size(), 6u);
    // First-order harmonic balance for β = 0.02: A ≈ 0.98, βA³/(4|α − 9Ω² + 3iγΩ|) ≈ 0.00376.
    EXPECT_NEAR(h[3], 0.00376, 0.0002);
    EXPECT_LT(h[2], 1e-8);
    bool foundThird = false;
    for (const json& p : o["peaks"]) {
        if (p["harmonic"].get<double>() == 3.0) {
            foundThird = true;
            EXPECT_TRUE(p["is_harmonic"].get<bool>());
            EXPECT_DOUBLE_EQ(p["amplitude"].get<double>(), h[3]);
            EXPECT_DOUBLE_EQ(p["omega"].get<double>(), 1.5);
        }
    }
    EXPECT_TRUE(foundThird) << o["peaks"].dump();
    EXPECT_DOUBLE_EQ(o["peaks"][0]["harmonic"].get<double>(), 1.0);
    std::string header;
    const auto rows = readCsv(*chainlab::readTextFile(path("s.csv")), header);
    EXPECT_EQ(header, "omega,X1");
    ASSERT_GT(rows.size(), 30u);
    EXPECT_DOUBLE_EQ(rows[30][1], h[3]);  // bin 3P
}

TEST_F(AnalysisCli, SpectrumBadInputNamesTheFieldAndWritesNothing) {
    Result r = run("spectrum --periods 0 --transient-periods x --csv " + path("s.csv"));
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--periods"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--transient-periods"), std::string::npos) << r.err;
    r = run("spectrum --harmonics 0 --peak-floor 2 --json " + path("s.json"));
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--harmonics"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--peak-floor"), std::string::npos) << r.err;
    r = run("spectrum --csv " + path("no/such/dir/s.csv"));
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--csv"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
    EXPECT_EQ(files(), 0u);
}

}  // namespace
