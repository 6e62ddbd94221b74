// chainlab-cli end to end: presets, the JSON/CSV outputs other tools read, bad input, exit codes.
// Every file a command writes is read back and compared with the core's own numbers (the same
// scenario run in-process, value for value) or with closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "chainlab/batch/batch.hpp"
#include "chainlab/files/atomic_file.hpp"
#include "chainlab/files/scenario_json.hpp"
#include "chainlab/model/averaging.hpp"
#include "cli_fixture.hpp"
#include "readback.hpp"
#include "source_presets.hpp"

namespace {

namespace fs = std::filesystem;
namespace readback = chainlab::readback;
using nlohmann::json;

using Cli = chainlab::clitest::CliTest;
using chainlab::clitest::presetScenario;
using chainlab::clitest::Result;

json readJson(const std::string& file) {
    return json::parse(chainlab::readTextFile(file).value_or("null"));
}

TEST_F(Cli, SimulatePresetWritesTheDocumentedJsonAndCsv) {
    const Result r =
        run("simulate --preset fig6b --json " + path("s.json") + " --csv " + path("t.csv"));
    ASSERT_EQ(r.code, 0) << r.err;
    const chainlab::Scenario s = presetScenario("fig6b");
    const readback::CoreRun core = readback::runCore(s);
    const json j = readJson(path("s.json"));
    readback::expectSummaryMatches(j, core);
    EXPECT_EQ(j["window_samples"], 20 * 200);
    EXPECT_EQ(j["regime"], "anti-phase");
    EXPECT_EQ(j["response"]["class"], chainlab::responseLabel(core.summary.response));
    EXPECT_EQ(j["response"]["period"], core.summary.response.period);
    // X3 as in the paper test (independent reference 0.2472149893, Δτ_max 0.424460450).
    EXPECT_NEAR(j["oscillators"][2]["harmonic_amplitude"].get<double>(), 0.2472149893, 1e-8);
    EXPECT_NEAR(j["oscillators"][2]["dtau_max"].get<double>(), 0.424460450, 1e-6);
    EXPECT_GE(j["wall_time_s"].get<double>(), 0.0);

    const readback::Csv csv = readback::readCsv(path("t.csv"));
    EXPECT_EQ(csv.header, "tau,X0,X1,X2,X3,V1,V2,V3");
    EXPECT_EQ(csv.badFields, 0u);
    readback::expectSameRows(csv.rows, core.rows);
    // Every grid sample τ_I = I h, h = T/200, up to τ_end, with X0 = a0 cos Ωτ; row 0 the
    // initial state.
    const double Omega = 2.074, h = 2.0 * M_PI / Omega / 200.0;
    ASSERT_EQ(csv.rows.size(), static_cast<std::size_t>(std::floor(3000.0 / h)) + 1);
    double worstTau = 0.0, worstX0 = 0.0;
    for (std::size_t I = 0; I < csv.rows.size(); ++I) {
        const double tau = csv.rows[I][0];
        worstTau = std::max(worstTau, std::fabs(tau - static_cast<double>(I) * h));
        worstX0 = std::max(worstX0, std::fabs(csv.rows[I][1] - 0.5 * std::cos(Omega * tau)));
    }
    EXPECT_LT(worstTau, 1e-9);
    EXPECT_LT(worstX0, 1e-11);  // to the rounding of Ωτ up to 6.2e3 (its ulp: 9e-13)
    EXPECT_EQ(csv.rows.front(), (std::vector<double>{0, 0.5, 0.25, 0.25, 0.25, 0, 0, 0}));
    // The final state is at τ_end (dense output), after the trace's last grid sample.
    const double lastTau = csv.rows.back()[0];
    EXPECT_EQ(j["tau_end"].get<double>(), 3000.0);
    EXPECT_EQ(j["final"]["tau"].get<double>(), 3000.0);
    EXPECT_LE(lastTau, 3000.0);
    EXPECT_GT(lastTau + h, 3000.0);
    // The summary is the analysis of the trace's last 20 periods.
    const chainlab::SteadyStateSummary fromFile =
        chainlab::analyseSteadyState(readback::windowOfTrace(csv, s, h), 200, 20, Omega);
    readback::CoreRun fromTrace = core;
    fromTrace.summary = fromFile;
    readback::expectSummaryMatches(j, fromTrace);
}

TEST_F(Cli, OverridesReachTheRun) {
    const Result r =
        run("simulate --preset fig6b --set excitation.Omega=0.4 --set run.tau_end=2500"
            " --set analysis.window_periods=10 --quiet --json " +
            path("s.json"));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out, "");  // --quiet
    chainlab::Scenario s = presetScenario("fig6b");
    s.excitation.Omega = 0.4;
    s.run.tauEnd = 2500.0;
    s.analysis.windowPeriods = 10;
    const json j = readJson(path("s.json"));
    readback::expectSummaryMatches(j, readback::runCore(s), readback::CliPath::WindowOnly);
    EXPECT_EQ(j["window_samples"], 10 * 200);
    // The final state is at τ_end itself, not at the last grid sample before it.
    EXPECT_EQ(j["final"]["tau"].get<double>(), 2500.0);
    EXPECT_EQ(j["regime"], "in-phase");
}

TEST_F(Cli, ScenarioFileRoundTrip) {
    // A preset written back as a scenario file gives the same run.
    const Result a = run("simulate --preset fig6a --quiet --json " + path("a.json"));
    const chainlab::Scenario s = presetScenario("fig6a");
    std::ofstream(path("scenario.json")) << chainlab::scenarioToJson(s).dump(2);
    const Result b =
        run("simulate --scenario " + path("scenario.json") + " --quiet --json " + path("b.json"));
    ASSERT_EQ(a.code, 0) << a.err;
    ASSERT_EQ(b.code, 0) << b.err;
    const json ja = readJson(path("a.json"));
    const json jb = readJson(path("b.json"));
    const readback::CoreRun core = readback::runCore(s);
    readback::expectSummaryMatches(ja, core, readback::CliPath::WindowOnly);
    readback::expectSummaryMatches(jb, core, readback::CliPath::WindowOnly);
    for (const char* key : {"oscillators", "regime", "solver", "final", "status"}) {
        EXPECT_EQ(ja[key], jb[key]) << key;
    }
}

// Ω_k = 2 sqrt(α) sin((2k − 1)π/(4n)) and X_i ∝ sin(i θ_k), θ_k = (2k − 1)π/(2n): the uniform
// chain of SPEC §3 (last link doubled) is the fixed–free lattice.
TEST_F(Cli, ModesJsonHasFrequenciesShapesAndPredictions) {
    const Result r = run("modes --set chain.n=10 --json " + path("m.json"));
    ASSERT_EQ(r.code, 0) << r.err;
    const Result printed = run("modes --set chain.n=10");
    ASSERT_EQ(printed.code, 0) << printed.err;
    const json j = readJson(path("m.json"));
    json same = json::parse(printed.out);
    same["provenance"].erase("command_line");  // the one without --json
    json withoutLine = j;
    withoutLine["provenance"].erase("command_line");
    EXPECT_EQ(same, withoutLine);
    const int n = 10;
    ASSERT_EQ(j["frequencies"].size(), 10u);
    ASSERT_EQ(j["shapes"].size(), 10u);
    for (int k = 1; k <= n; ++k) {
        const double theta = (2 * k - 1) * M_PI / (2 * n);
        EXPECT_NEAR(j["frequencies"][k - 1].get<double>(), 2.0 * std::sin(theta / 2), 1e-12)
            << "Ω_" << k;
        const json& shape = j["shapes"][k - 1];
        ASSERT_EQ(shape.size(), 10u);
        double peak = 0.0;
        for (int i = 1; i <= n; ++i) peak = std::max(peak, std::fabs(std::sin(i * theta)));
        // max |·| = 1, sign free: compare with the sign of the largest component.
        const double sign = shape[n - 1].get<double>() * std::sin(n * theta) > 0 ? 1.0 : -1.0;
        for (int i = 1; i <= n; ++i) {
            EXPECT_NEAR(shape[i - 1].get<double>(), sign * std::sin(i * theta) / peak, 1e-10)
                << "mode " << k << ", X" << i;
        }
    }
    // Eq. 35 and, for each oscillator of the uniform chain, Eq. 29: 2 sqrt(α + 3 a0² β).
    const double antiPhase = 2.0 * std::sqrt(1.0 + 3.0 * 0.25 * 0.1);
    EXPECT_NEAR(j["predictions"]["anti_phase"].get<double>(), antiPhase, 1e-14);
    EXPECT_EQ(j["predictions"]["in_phase"].get<double>(), 0.0);
    ASSERT_EQ(j["predictions"]["per_oscillator"].size(), 10u);
    for (const json& prediction : j["predictions"]["per_oscillator"]) {
        EXPECT_NEAR(prediction.get<double>(), antiPhase, 1e-14);
    }
    EXPECT_EQ(j["excitation"]["a0"].get<double>(), 0.5);
}

// The linear damped steady state (β = 0), solved here by elimination along the chain:
// (ω_i² − Ω² + iΩ(γ_L + γ_R)) Z_i − (α_L + iΩγ_L) Z_{i−1} − (α_R + iΩγ_R) Z_{i+1} = 0, Z_0 = a0.
std::vector<std::complex<double>> uniformLinearResponse(int n, double a0, double Omega) {
    using C = std::complex<double>;
    const double alpha = 1.0, gamma = 0.02;
    std::vector<C> lower(n), diagonal(n), upper(n), rhs(n, 0.0);
    for (int i = 0; i < n; ++i) {
        const bool last = i + 1 == n;
        const double aL = last ? 2 * alpha : alpha, gL = last ? 2 * gamma : gamma;
        const double aR = last ? 0.0 : alpha, gR = last ? 0.0 : gamma;
        diagonal[i] = C(aL + aR - Omega * Omega, Omega * (gL + gR));
        lower[i] = -C(aL, Omega * gL);
        upper[i] = -C(aR, Omega * gR);
    }
    rhs[0] = -lower[0] * a0;
    for (int i = 1; i < n; ++i) {  // forward elimination
        const C m = lower[i] / diagonal[i - 1];
        diagonal[i] -= m * upper[i - 1];
        rhs[i] -= m * rhs[i - 1];
    }
    std::vector<C> Z(n);
    Z[n - 1] = rhs[n - 1] / diagonal[n - 1];
    for (int i = n - 2; i >= 0; --i) Z[i] = (rhs[i] - upper[i] * Z[i + 1]) / diagonal[i];
    return Z;
}

TEST_F(Cli, ResponseCsvIsTheLinearSteadyStateAndPeaksAtTheNaturalFrequencies) {
    const Result r =
        run("response --set chain.uniform.beta=0 --from 0.3 --to 0.7 --points 401"
            " --csv " +
            path("r.csv"));
    ASSERT_EQ(r.code, 0) << r.err;
    const readback::Csv csv = readback::readCsv(path("r.csv"));
    EXPECT_EQ(csv.header, "Omega,amplitude1,amplitude2,amplitude3,phase1,phase2,phase3");
    EXPECT_EQ(csv.badFields, 0u);
    ASSERT_EQ(csv.rows.size(), 401u);
    double bestOmega = 0, best = 0, worstAmplitude = 0, worstPhase = 0;
    for (std::size_t k = 0; k < csv.rows.size(); ++k) {
        const std::vector<double>& row = csv.rows[k];
        ASSERT_EQ(row.size(), 7u);
        EXPECT_NEAR(row[0], 0.3 + 0.001 * static_cast<double>(k), 1e-14);
        const auto Z = uniformLinearResponse(3, 0.5, row[0]);
        for (int i = 0; i < 3; ++i) {
            worstAmplitude = std::max(worstAmplitude, std::fabs(row[1 + i] / std::abs(Z[i]) - 1));
            const double phaseError = std::arg(std::polar(1.0, row[4 + i] - std::arg(Z[i])));
            worstPhase = std::max(worstPhase, std::fabs(phaseError));
        }
        if (row[1] > best) best = row[1], bestOmega = row[0];
    }
    EXPECT_LT(worstAmplitude, 1e-12);
    EXPECT_LT(worstPhase, 1e-12);
    // The first natural frequency, 2 sin(π/12) (Eq. 38), to the grid step.
    EXPECT_NEAR(bestOmega, 2.0 * std::sin(M_PI / 12.0), 0.001);
}

TEST_F(Cli, SlowFlowWritesAmplitudesPhasesAndTheAveragingError) {
    const Result r =
        run("slowflow --preset fig2 --csv " + path("a.csv") + " --error-csv " + path("e.csv"));
    ASSERT_EQ(r.code, 0) << r.err;
    const readback::Csv slow = readback::readCsv(path("a.csv"));
    const readback::Csv error = readback::readCsv(path("e.csv"));
    EXPECT_EQ(slow.header, "tau,a1,a2,a3,phi1,phi2,phi3");
    EXPECT_EQ(error.header, "tau,e1,e2,e3");
    EXPECT_EQ(slow.badFields + error.badFields, 0u);
    // The slow flow as the core integrates it.
    const chainlab::Scenario s = presetScenario("fig2");
    std::vector<std::vector<double>> core;
    chainlab::simulateSlowFlow(s, [&](chainlab::SlowFlowChunkPtr chunk) {
        const std::size_t n = chunk->n;
        for (std::size_t k = 0; k < chunk->samples(); ++k) {
            std::vector<double> row{chunk->tau[k]};
            row.insert(row.end(), chunk->a.begin() + long(k * n),
                       chunk->a.begin() + long(k * n + n));
            row.insert(row.end(), chunk->phi.begin() + long(k * n),
                       chunk->phi.begin() + long(k * n + n));
            core.push_back(std::move(row));
        }
    });
    readback::expectSameRows(slow.rows, core);
    // Eq. 21 on the same grid: e_i = X_i(full) − a_i cos(Ωτ + φ_i), from the core's full run and
    // the slow-flow file.
    const readback::CoreRun full = readback::runCore(s);
    ASSERT_EQ(error.rows.size(), slow.rows.size());
    ASSERT_EQ(full.rows.size(), slow.rows.size());
    const double Omega = s.excitation.Omega;
    double worst = 0.0, largest = 0.0;
    for (std::size_t k = 0; k < error.rows.size(); ++k) {
        ASSERT_EQ(error.rows[k][0], slow.rows[k][0]) << "row " << k;
        ASSERT_EQ(error.rows[k][0], full.rows[k][0]) << "row " << k;
        for (std::size_t i = 0; i < 3; ++i) {
            const double approx =
                slow.rows[k][1 + i] * std::cos(Omega * slow.rows[k][0] + slow.rows[k][4 + i]);
            const double e = full.rows[k][2 + i] - approx;
            worst = std::max(worst, std::fabs(error.rows[k][1 + i] - e));
            largest = std::max(largest, std::fabs(e));
        }
    }
    EXPECT_LT(worst, 1e-13);
    EXPECT_GT(largest, 1e-2);  // first-order averaging of an O(1) coupling (SPEC §5)
    // Both start from X_i0 = a_i(0) = 0.5, φ_i(0) = 0.
    EXPECT_EQ(error.rows.front(), (std::vector<double>{0, 0, 0, 0}));
    EXPECT_EQ(slow.rows.front(), (std::vector<double>{0, 0.5, 0.5, 0.5, 0, 0, 0}));
}

// A sweep's rows (no quoted fields): the fields of each line as text.
std::vector<std::vector<std::string>> csvFields(const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        std::vector<std::string> fields;
        std::istringstream fieldStream(line);
        std::string field;
        while (std::getline(fieldStream, field, ',')) fields.push_back(field);
        if (!line.empty() && line.back() == ',') fields.emplace_back();
        rows.push_back(std::move(fields));
    }
    return rows;
}

TEST_F(Cli, SweepCsvCellsAreTheRunsOfTheirScenarios) {
    const Result r =
        run("sweep --preset fig6b --param a0 --from 0.3 --to 0.5 --step 0.1 --omega-from prediction"
            " --oscillators 2,3 --set run.tau_end=600 --threads 2 --csv " +
            path("s.csv"));
    ASSERT_EQ(r.code, 0) << r.err;
    const auto rows = csvFields(chainlab::readTextFile(path("s.csv")).value_or(""));
    ASSERT_EQ(rows.size(), 4u);
    EXPECT_EQ(rows[0],
              (std::vector<std::string>{"a0", "dtau_max_2", "r_max_2", "amplitude_2", "range_2",
                                        "regime_2", "dtau_max_3", "r_max_3", "amplitude_3",
                                        "range_3", "regime_3", "response", "period", "status"}));
    for (std::size_t k = 1; k < rows.size(); ++k) {
        const std::vector<std::string>& row = rows[k];
        ASSERT_EQ(row.size(), 14u) << "cell " << k;
        const double a0 = 0.3 + 0.1 * static_cast<double>(k - 1);
        EXPECT_NEAR(std::stod(row[0]), a0, 1e-15);
        EXPECT_EQ(row[13], "ok");
        // The cell is the preset at that a0, Ω from Eq. 35, run to τ = 600 and analysed.
        chainlab::Scenario s = presetScenario("fig6b");
        s.excitation.a0 = std::stod(row[0]);
        s.excitation.Omega = 2.0 * std::sqrt(1.0 + 3.0 * a0 * a0 * 0.1);
        s.run.tauEnd = 600.0;
        const readback::CoreRun core = readback::runCore(s);
        ASSERT_TRUE(core.summary.valid);
        for (std::size_t c = 0; c < 2; ++c) {
            const chainlab::OscillatorSummary& o = core.summary.oscillators[1 + c];
            const std::string* f = &row[1 + 5 * c];
            // The sweep may step several cells together (SIMD lanes): the same method to
            // rounding, not bit for bit.
            EXPECT_NEAR(std::stod(f[0]), o.dtauMax, 1e-9) << "a0 " << a0 << " X" << o.i;
            EXPECT_NEAR(std::stod(f[1]), o.rMax, 1e-10) << "a0 " << a0 << " X" << o.i;
            EXPECT_NEAR(std::stod(f[2]), o.amplitude, 1e-10) << "a0 " << a0 << " X" << o.i;
            EXPECT_NEAR(std::stod(f[3]), o.range, 1e-10) << "a0 " << a0 << " X" << o.i;
            EXPECT_EQ(f[4], chainlab::regimeName(o.regimeVsExciter)) << "a0 " << a0;
        }
        EXPECT_EQ(row[11], chainlab::responseLabel(core.summary.response)) << "a0 " << a0;
        EXPECT_EQ(row[12], std::to_string(core.summary.response.period)) << "a0 " << a0;
    }
}

TEST_F(Cli, BadInputExitsWithTwoNamingTheFieldAndWritesNothing) {
    struct Case {
        std::string args, field;
    };
    const std::vector<Case> cases{
        {"simulate --set chain.n=0 --csv " + path("x.csv"), "chain.n"},
        {"simulate --set excitation.Omega=0 --csv " + path("x.csv"), "excitation.Omega"},
        {"simulate --set run.tau_end=0", "run.tau_end"},
        {"simulate --set chain.uniform.alpah=1", "chain.uniform.alpah"},
        {"simulate --preset no-such-preset", "no preset named"},
        {"simulate --csv " + path("missing/dir/x.csv"), "--csv"},
        {"simulate --bogus", "unknown option"},
        {"nonsense", "unknown command"},
    };
    for (const Case& c : cases) {
        const Result r = run(c.args);
        EXPECT_EQ(r.code, 2) << c.args;
        EXPECT_NE(r.err.find(c.field), std::string::npos) << c.args << " → " << r.err;
    }
    EXPECT_EQ(files(), 0u);
}

TEST_F(Cli, SolverFailureExitsWithThreeAndKeepsTheDataSoFar) {
    const Result r =
        run("simulate --set initial.X0=1e120 --csv " + path("x.csv") + " --json " + path("x.json"));
    EXPECT_EQ(r.code, 3);
    EXPECT_NE(r.err.find("solver failed"), std::string::npos) << r.err;
    chainlab::Scenario s = chainlab::basicScenario(3);
    s.initialX = {1e120};
    const readback::CoreRun core = readback::runCore(s);
    ASSERT_EQ(core.outcome.status, chainlab::RunStatus::Failed);
    const json j = readJson(path("x.json"));
    EXPECT_EQ(j["status"], "failed");
    EXPECT_EQ(j["message"], core.outcome.message);
    EXPECT_NE(r.err.find(core.outcome.message), std::string::npos) << r.err;
    readback::expectSummaryMatches(j, core);
    const readback::Csv csv = readback::readCsv(path("x.csv"));
    EXPECT_EQ(csv.badFields, 0u);
    ASSERT_FALSE(csv.rows.empty());
    EXPECT_EQ(csv.rows.front(), (std::vector<double>{0, 0.5, 1e120, 1e120, 1e120, 0, 0, 0}));
    readback::expectSameRows(csv.rows, core.rows);
    EXPECT_LE(csv.rows.back()[0], j["final"]["tau"].get<double>());
}

TEST_F(Cli, SimulateReportsTheStateAtTauEndOnBothPaths) {
    // τ_end off the sampling grid: the final state is the dense output at τ_end, the same with
    // and without the trace (--csv), and the core's runAnalysed of the same scenario.
    const std::string settings = "simulate --preset fig6b --set run.tau_end=300.5 --quiet";
    ASSERT_EQ(run(settings + " --json " + path("window.json")).code, 0);
    const Result traced =
        run(settings + " --json " + path("traced.json") + " --csv " + path("t.csv"));
    ASSERT_EQ(traced.code, 0) << traced.err;
    const json window = json::parse(*chainlab::readTextFile(path("window.json")));
    const json trace = json::parse(*chainlab::readTextFile(path("traced.json")));
    EXPECT_EQ(window["tau_end"].get<double>(), 300.5);
    EXPECT_EQ(window["final"]["tau"].get<double>(), 300.5);
    EXPECT_EQ(window["final"], trace["final"]);
    EXPECT_EQ(window["oscillators"], trace["oscillators"]);
    EXPECT_EQ(window["solver"]["steps"], trace["solver"]["steps"]);

    auto scenario = chainlab::scenarioFromText(
        *chainlab::readTextFile(std::string(CHAINLAB_PRESET_SOURCE_DIR) + "/fig6b.json"), "fig6b");
    ASSERT_TRUE(scenario.ok());
    scenario.value->run.tauEnd = 300.5;
    const chainlab::BatchResult core = chainlab::runAnalysed(*scenario.value);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(window["final"]["X"][i].get<double>(), core.endState[i]) << i;
        EXPECT_EQ(window["final"]["V"][i].get<double>(), core.endState[3 + i]) << i;
    }
    // The trace ends at the last grid sample before τ_end.
    std::ifstream csv(path("t.csv"));
    std::string line, last;
    while (std::getline(csv, line)) last = line;
    const double lastTau = std::stod(last.substr(0, last.find(',')));
    EXPECT_LT(lastTau, 300.5);
    EXPECT_GT(lastTau, 300.5 - 2.0 * M_PI / 2.074 / 200);
}

}  // namespace
