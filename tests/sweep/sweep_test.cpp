// Sweeps and maps (core sweep.hpp): the machinery (parameters, CSV/JSON, failed cells, cancel,
// determinism across thread counts) and coarse versions of the paper's sweeps checked against
// SPEC §8 and the trends the paper states for Figs. 9, 13, 14 and 16.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>

#include <nlohmann/json.hpp>

#include "chainlab/batch/sweep.hpp"
#include "chainlab/files/sweep_files.hpp"
#include "chainlab/model/predictions.hpp"
#include "chainlab/model/presets.hpp"

namespace chainlab {
namespace {

SweepDefinition basicSweep(const std::string& parameter, std::vector<double> values,
                           OmegaRule rule = OmegaRule::AntiPhasePrediction,
                           double tauEnd = 3000.0) {
    SweepDefinition d;
    d.base = basicScenario(3);
    d.base.run.tauEnd = tauEnd;
    d.axes = {{parameter, std::move(values)}};
    d.omegaRule = rule;
    d.oscillators = {1, 2, 3};
    return d;
}

const CellOscillator& at(const SweepResult& r, std::size_t cell, std::size_t slot) {
    return r.cells.at(cell).oscillators.at(slot);
}

// ---- definitions ------------------------------------------------------------------------------

TEST(SweepParameters, RangesCountTheEndpointAndHaveNoBinaryNoise) {
    const std::vector<double> a0 = rangeValues(0.05, 2.0, 0.01);  // Fig. 9a
    ASSERT_EQ(a0.size(), 196u);
    EXPECT_EQ(a0.back(), 2.0);
    EXPECT_EQ(a0[2], 0.07);
    EXPECT_EQ(rangeValues(0.1, 3.0, 0.02).size(), 146u);
    EXPECT_TRUE(rangeValues(1.0, 0.0, 0.1).empty());
    EXPECT_TRUE(rangeValues(0.0, 1.0, 0.0).empty());
}

TEST(SweepParameters, AxisSpecsParseRangesAndLists) {
    const auto range = parseAxisSpec("alpha:0.1:3:0.05");
    ASSERT_TRUE(range.ok());
    EXPECT_EQ(range.value->parameter, "alpha");
    EXPECT_EQ(range.value->values.size(), 59u);
    const auto list = parseAxisSpec("omega=0.2,2.0736");
    ASSERT_TRUE(list.ok());
    EXPECT_EQ(list.value->parameter, "Omega");
    EXPECT_EQ(list.value->values, (std::vector<double>{0.2, 2.0736}));
    EXPECT_FALSE(parseAxisSpec("alpha:0.1:3").ok());
    EXPECT_FALSE(parseAxisSpec("kappa:0:1:0.1").ok());
    const auto oscillators = parseOscillatorList("8,9,last");
    ASSERT_TRUE(oscillators.ok());
    EXPECT_EQ(*oscillators.value, (std::vector<std::size_t>{8, 9, kLastOscillator}));
    EXPECT_FALSE(parseOscillatorList("0").ok());
}

TEST(SweepParameters, AlphaOnANonUniformChainIsRejectedNamingTheField) {
    SweepDefinition d = basicSweep("alpha", {0.5, 1.0});
    d.base.chain.kind = ChainKind::Links;
    d.base.chain.links = d.base.buildChain();
    const std::vector<Problem> problems = validateSweep(d);
    ASSERT_FALSE(problems.empty());
    EXPECT_EQ(problems.front().field, "chain.uniform.alpha");
}

TEST(SweepParameters, OmegaSweptAndPredictedIsRejected) {
    const SweepDefinition d = basicSweep("Omega", {1.0, 2.0});
    ASSERT_FALSE(validateSweep(d).empty());
}

TEST(SweepParameters, CellScenarioAppliesValuesAndTheEq35Prediction) {
    SweepDefinition d = basicSweep("a0", {0.8});
    Parsed<Scenario> s = cellScenario(d, 0);
    ASSERT_TRUE(s.ok());
    EXPECT_NEAR(s.value->excitation.Omega, 2.1836, 1e-4);  // SPEC §6, a0 = 0.8
    d = basicSweep("X0.2", {0.5}, OmegaRule::Fixed);
    s = cellScenario(d, 0);
    ASSERT_TRUE(s.ok());
    EXPECT_EQ(s.value->initialDisplacements(), (std::vector<double>{0.25, 0.5, 0.25}));
    d = basicSweep("mu", {0.03}, OmegaRule::Fixed);
    s = cellScenario(d, 0);
    ASSERT_TRUE(s.ok());
    EXPECT_TRUE(s.value->friction.enabled);
    EXPECT_EQ(s.value->friction.mu, 0.03);
}

TEST(SweepParameters, MapCellsRunRowByRowWithXFastest) {
    SweepDefinition d = basicSweep("alpha", {0.5, 1.0, 1.5}, OmegaRule::Fixed);
    d.axes.push_back({"Omega", {0.3, 2.0}});
    ASSERT_TRUE(d.isMap());
    ASSERT_EQ(d.cellCount(), 6u);
    EXPECT_EQ(cellValues(d, 4), (std::vector<double>{1.0, 2.0}));
}

// ---- the machinery ----------------------------------------------------------------------------

TEST(SweepRun, NumbersDoNotDependOnTheThreadCount) {
    const SweepDefinition d = basicSweep("a0", {0.3, 0.5, 0.7, 0.9, 1.1}, OmegaRule::Fixed, 800);
    SweepOptions one, two;
    one.threads = 1;
    two.threads = 2;
    const SweepResult a = runSweep(d, one);
    const SweepResult b = runSweep(d, two);
    ASSERT_EQ(a.count(CellStatus::Ok), 5u);
    EXPECT_EQ(sweepCsv(a), sweepCsv(b));  // full-precision text: bit-identical numbers
}

TEST(SweepRun, LaneBatchedCellsEqualSingleSimulatorRunsBitForBit) {
    // runSweep integrates short frictionless cells several at a time in SIMD lanes; each cell
    // must be exactly what a Simulator run of that cell alone gives (runSweepCell).
    SweepDefinition d = basicSweep("alpha", {0.5, 1.0, 1.7}, OmegaRule::Fixed, 600);
    d.axes.push_back({"Omega", {0.4, 2.0736}});
    d.base.chain.n = 3;
    SweepOptions options;
    options.threads = 2;
    const SweepResult r = runSweep(d, options);
    ASSERT_EQ(r.cells.size(), 6u);
    for (std::size_t k = 0; k < r.cells.size(); ++k) {
        const SweepCell single = runSweepCell(d, k);
        ASSERT_EQ(r.cells[k].status, CellStatus::Ok) << k;
        ASSERT_EQ(single.status, CellStatus::Ok) << k;
        EXPECT_EQ(r.cells[k].Omega, single.Omega);
        for (std::size_t o = 0; o < 3; ++o) {
            const CellOscillator &a = r.cells[k].oscillators[o], &b = single.oscillators[o];
            EXPECT_EQ(a.dtauMax, b.dtauMax) << k << " " << o;
            EXPECT_EQ(a.rMax, b.rMax) << k << " " << o;
            EXPECT_EQ(a.amplitude, b.amplitude) << k << " " << o;
            EXPECT_EQ(a.harmonicAmplitude, b.harmonicAmplitude) << k << " " << o;
            EXPECT_EQ(a.range, b.range) << k << " " << o;
        }
    }
}

TEST(SweepRun, AFailedCellIsRecordedAndTheOthersFinish) {
    // a0 = 1e300 overflows the cubic coupling (non-finite state); α = −1 is invalid.
    SweepDefinition d = basicSweep("a0", {0.5, 1e300, 0.7}, OmegaRule::Fixed, 500);
    SweepResult r = runSweep(d);
    ASSERT_EQ(r.cells.size(), 3u);
    EXPECT_EQ(r.cells[0].status, CellStatus::Ok);
    EXPECT_EQ(r.cells[1].status, CellStatus::Failed);
    EXPECT_FALSE(r.cells[1].message.empty());
    EXPECT_EQ(r.cells[2].status, CellStatus::Ok);
    d = basicSweep("alpha", {-1.0, 1.0}, OmegaRule::Fixed, 500);
    r = runSweep(d);
    EXPECT_EQ(r.cells[0].status, CellStatus::Failed);
    EXPECT_NE(r.cells[0].message.find("chain.uniform.alpha"), std::string::npos);
    EXPECT_EQ(r.cells[1].status, CellStatus::Ok);
    const std::string csv = sweepCsv(r);
    EXPECT_NE(csv.find(",failed: chain.uniform.alpha"), std::string::npos);
}

TEST(SweepRun, CancelStopsEveryThreadWithinItsCurrentCell) {
    const int threads = 2;
    std::vector<double> values;
    for (int k = 0; k < 40; ++k) values.push_back(0.3 + 0.01 * k);
    const SweepDefinition d = basicSweep("a0", values, OmegaRule::Fixed, 3000);
    std::atomic<bool> cancel{false};
    SweepOptions options;
    options.threads = threads;
    options.cancel = &cancel;
    options.onCell = [&](std::size_t, const SweepCell&, const SweepProgress&) { cancel = true; };
    const SweepResult r = runSweep(d, options);
    // Only cells already running when the first one finished may still complete.
    EXPECT_LE(r.count(CellStatus::Ok), static_cast<std::size_t>(threads));
    EXPECT_GE(r.count(CellStatus::Cancelled), values.size() - threads);
    EXPECT_EQ(r.count(CellStatus::Pending), 0u);
}

TEST(SweepRun, CancelInterruptsARunningCell) {
    SweepDefinition d = basicSweep("a0", {0.5}, OmegaRule::Fixed, 1e9);  // would take hours
    std::atomic<bool> cancel{false};
    SweepOptions options;
    options.cancel = &cancel;
    std::thread stopper([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        cancel = true;
    });
    const SweepResult r = runSweep(d, options);
    stopper.join();
    EXPECT_EQ(r.cells[0].status, CellStatus::Cancelled);
}

TEST(SweepFiles, CsvHeaderAndJsonRoundTrip) {
    SweepDefinition d = basicSweep("n", {2, 3}, OmegaRule::Fixed, 400);
    d.oscillators = {1, kLastOscillator};
    const SweepResult r = runSweep(d);
    const std::string csv = sweepCsv(r);
    EXPECT_EQ(csv.substr(0, csv.find('\n')),
              "n,dtau_max_1,r_max_1,amplitude_1,range_1,regime_1,dtau_max_last,r_max_last,"
              "amplitude_last,range_last,regime_last,response,period,status");
    EXPECT_EQ(at(r, 1, 1).i, 3u);  // "last" follows n
    const Parsed<SweepResult> back = sweepResultFromJson(sweepResultToJson(r));
    ASSERT_TRUE(back.ok()) << toString(back.problems.front());
    EXPECT_EQ(sweepCsv(*back.value), csv);
    EXPECT_EQ(back.value->definition.base.size(), 3u);
    EXPECT_EQ(back.value->cells[1].Omega, r.cells[1].Omega);
    ASSERT_TRUE(back.value->cells[1].response.has_value());
    EXPECT_EQ(back.value->cells[1].response->kind, r.cells[1].response->kind);
    EXPECT_EQ(back.value->cells[1].response->mismatch, r.cells[1].response->mismatch);
}

TEST(SweepFiles, ForeignJsonIsRejected) {
    EXPECT_FALSE(sweepResultFromJson(nlohmann::json{{"schema", 1}}).ok());
    nlohmann::json j = sweepResultToJson(runSweep(basicSweep("a0", {0.5}, OmegaRule::Fixed, 300)));
    j["cells"] = nlohmann::json::array();
    EXPECT_FALSE(sweepResultFromJson(j).ok());
}

// ---- the paper --------------------------------------------------------------------------------

TEST(Fig9, LargerA0AndBetaImproveTheAdjustmentLargerGammaSpoilsIt) {
    // Fig. 9a/c: Δτ_max of X3 moves towards 0.5 (anti-phase) and of X2 towards 1 with a0, β.
    SweepResult r = runSweep(basicSweep("a0", {0.1, 0.5, 1.0, 2.0}));
    for (std::size_t k = 1; k < 4; ++k) {
        EXPECT_GT(at(r, k, 2).dtauMax, at(r, k - 1, 2).dtauMax) << "a0 cell " << k;
        EXPECT_GT(at(r, k, 1).dtauMax, at(r, k - 1, 1).dtauMax) << "a0 cell " << k;
    }
    EXPECT_NEAR(at(r, 1, 1).dtauMax, 0.937, 0.01);  // the basic set (SPEC §8)
    EXPECT_NEAR(at(r, 1, 2).dtauMax, 0.424, 0.01);
    r = runSweep(basicSweep("beta", {0.0, 0.2, 0.5}));
    EXPECT_LT(at(r, 0, 2).dtauMax, at(r, 1, 2).dtauMax);
    EXPECT_LT(at(r, 1, 2).dtauMax, at(r, 2, 2).dtauMax);
    // Fig. 9d: γ hurts, most for i > 1.
    r = runSweep(basicSweep("gamma", {0.02, 0.1, 0.2}, OmegaRule::Fixed));
    EXPECT_GT(at(r, 0, 2).dtauMax, at(r, 1, 2).dtauMax);
    EXPECT_GT(at(r, 1, 2).dtauMax, at(r, 2, 2).dtauMax);
    EXPECT_GT(at(r, 0, 2).dtauMax - at(r, 2, 2).dtauMax, at(r, 0, 0).dtauMax - at(r, 2, 0).dtauMax);
}

TEST(Fig9, SharpFallOfTheAdjustmentNearAlpha14) {
    // Fig. 9b: "almost insensitive to α", but "a sharp fall in Δτ_max at α ≈ 1.4".
    const SweepResult r = runSweep(basicSweep("alpha", {0.8, 1.2, 1.6}));
    EXPECT_NEAR(at(r, 0, 2).dtauMax, at(r, 1, 2).dtauMax, 0.01);
    EXPECT_LT(at(r, 2, 2).dtauMax, at(r, 1, 2).dtauMax - 0.2);
}

TEST(Fig13, AntiPhaseOnTheEq35CurveInPhaseAtLowOmega) {
    SweepDefinition d = basicSweep("alpha", {0.5, 1.0}, OmegaRule::Fixed);
    const double curve05 = antiPhasePredictionUniform(0.5, 0.1, 0.5);
    const double curve10 = antiPhasePredictionUniform(1.0, 0.1, 0.5);
    d.axes.push_back({"Omega", {0.2, 0.3, curve05, curve10}});
    d.oscillators = {3};
    const SweepResult r = runSweep(d);
    ASSERT_EQ(r.count(CellStatus::Ok), 8u);
    for (std::size_t cell : {0u, 1u, 2u, 3u}) {  // Ω = 0.2, 0.3 for both α
        EXPECT_EQ(at(r, cell, 0).regime, Regime::InPhase) << "cell " << cell;
    }
    EXPECT_EQ(at(r, 4, 0).regime, Regime::AntiPhase);  // α = 0.5 on its curve
    EXPECT_EQ(at(r, 7, 0).regime, Regime::AntiPhase);  // α = 1 on its curve
}

TEST(Fig14, AdjustmentOfXnFallsQuasiLinearlyWithEvenN) {
    SweepDefinition d = basicSweep("n", {4, 8, 14}, OmegaRule::Fixed, 2e4);
    d.base.excitation.Omega = 2.074;
    d.oscillators = {kLastOscillator};
    const SweepResult r = runSweep(d);
    ASSERT_EQ(r.count(CellStatus::Ok), 3u);
    const double d4 = at(r, 0, 0).dtauMax, d8 = at(r, 1, 0).dtauMax, d14 = at(r, 2, 0).dtauMax;
    EXPECT_GT(d4, d8);
    EXPECT_GT(d8, d14);
    // Acceptable (Δτ_max > 0.75 for even n) below n = 14, not at 14.
    EXPECT_GT(d8, 0.75);
    EXPECT_LT(d14, 0.75);
    // Quasi-linear: n = 8 lies near the line through n = 4 and n = 14.
    EXPECT_NEAR(d8, d4 + (d14 - d4) * 0.4, 0.05);
    // The amplitude of the last element declines fast with n.
    EXPECT_GT(at(r, 0, 0).rMax, 10 * at(r, 2, 0).rMax);
}

TEST(Fig16, WholeChainMovesOnlyAboveA0Of2) {
    // n = 10, μ = 0.05, η = 1e5, Ω = 0.1, X_i0 = 0. τ_end = 1000 already gives the steady
    // ranges (ΔX10 = 0.0205 at a0 = 2 as at τ = 3000; 4.26 vs 4.15 at 2.5; SPEC: 0.021, 4.39).
    const Parsed<Scenario> preset = loadPreset("fig16");
    ASSERT_TRUE(preset.ok());
    SweepDefinition d;
    d.base = *preset.value;
    d.base.run.tauEnd = 1000.0;
    d.axes = {{"a0", {2.0, 2.5}}};
    d.oscillators = {10};
    const SweepResult r = runSweep(d);
    ASSERT_EQ(r.count(CellStatus::Ok), 2u) << r.cells[0].message;
    EXPECT_NEAR(at(r, 0, 0).range, 0.021, 0.005);
    EXPECT_GT(at(r, 1, 0).range, 3.5);
}

}  // namespace
}  // namespace chainlab
