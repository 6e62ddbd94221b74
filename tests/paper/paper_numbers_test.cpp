// The numbers the paper reports (SPEC §8), reproduced by single runs of the full equations of
// motion. Tolerances: Δτ_max is resolved to 1/200 of a period by the grid and refined by a
// parabola, so ±0.01 around SPEC's independent checks; amplitudes to the 4 digits given.
#include <gtest/gtest.h>

#include <cmath>

#include "chainlab/model.hpp"
#include "chainlab/predictions.hpp"
#include "testing_support.hpp"

namespace chainlab {
namespace {

using testing::runAndAnalyse;

Scenario basicN3(double Omega) {
    Scenario s = basicScenario(3);
    s.excitation.Omega = Omega;
    s.run.tauEnd = 3000.0;
    return s;
}

TEST(Fig6b, AntiPhaseN3_X2LeadsNear092AndX3LagsNear043) {
    const auto run = runAndAnalyse(basicN3(2.074));
    ASSERT_EQ(run.outcome.status, RunStatus::Finished) << run.outcome.message;
    ASSERT_TRUE(run.summary.valid);
    const auto& o = run.summary.oscillators;
    // Paper Fig. 8: 0.92 and 0.43; SPEC's independent check: 0.937 and 0.424.
    EXPECT_NEAR(o[1].dtauMax, 0.937, 0.01);
    EXPECT_NEAR(o[2].dtauMax, 0.424, 0.01);
    // Steady amplitudes (first harmonic): 0.3586, 0.2738, 0.2472.
    EXPECT_NEAR(o[0].harmonicAmplitude, 0.3586, 5e-4);
    EXPECT_NEAR(o[1].harmonicAmplitude, 0.2738, 5e-4);
    EXPECT_NEAR(o[2].harmonicAmplitude, 0.2472, 5e-4);
    for (const auto& oscillator : o) EXPECT_EQ(oscillator.regime, Regime::AntiPhase);
    EXPECT_EQ(run.summary.chainRegime, Regime::AntiPhase);
}

TEST(Fig8, RMaxWithMeanNormalisationIsAboutThreeHalvesOfThePaper) {
    // The paper prints r_max ≈ 0.045 (X2) and 0.041 (X3) without stating its normalisation;
    // normalised by the number of terms they are ~3/2 of that (SPEC §7).
    const auto run = runAndAnalyse(basicN3(2.074));
    const auto& o = run.summary.oscillators;
    EXPECT_NEAR(o[1].rMax / 0.045, 1.5, 0.1);
    EXPECT_NEAR(o[2].rMax / 0.041, 1.5, 0.1);
    // Independent closed form for a pure harmonic: r_max = a_i a0 / 2.
    EXPECT_NEAR(o[1].rMax, 0.5 * o[1].harmonicAmplitude * 0.5, 2e-3);
}

TEST(Fig6b, BistableLargerInitialDisplacementGivesAnotherSteadyState) {
    Scenario s = basicN3(2.074);
    s.initialX = {0.5};
    const auto run = runAndAnalyse(s);
    ASSERT_EQ(run.outcome.status, RunStatus::Finished);
    // "X_i0 = 0.5 leads to a different, larger steady state" (SPEC §8): here X3 settles at
    // about 0.97 instead of 0.247, with a different phase pattern.
    EXPECT_GT(run.summary.oscillators[2].harmonicAmplitude, 2.0 * 0.2472);
    EXPECT_GT(std::fabs(run.summary.oscillators[2].dtauMax - 0.424), 0.1);
}

TEST(Fig6a, InPhaseN3AtOmega04_AllInPhaseWithAmplitudesAboveA0) {
    const auto run = runAndAnalyse(basicN3(0.4));
    ASSERT_EQ(run.outcome.status, RunStatus::Finished) << run.outcome.message;
    const auto& o = run.summary.oscillators;
    const double expected[] = {0.961, 1.273, 1.383};
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(o[i].harmonicAmplitude, expected[i], 2e-3) << "X" << i + 1;
        EXPECT_GT(o[i].harmonicAmplitude, 0.5);
        const double fromZero = std::min(o[i].dtauMax, 1.0 - o[i].dtauMax);
        EXPECT_LT(fromZero, 0.01) << "X" << i + 1 << " vs X0";
        EXPECT_EQ(o[i].regimeVsExciter, Regime::InPhase);
    }
    EXPECT_EQ(run.summary.chainRegime, Regime::InPhase);
}

Scenario basicN10(double a0) {
    Scenario s = basicScenario(10);
    s.excitation.a0 = a0;
    s.excitation.Omega = a0 == 0.5 ? 2.074 : antiPhasePredictionUniform(1.0, 0.1, a0);
    s.run.tauEnd = 2e4;
    return s;
}

TEST(Fig7b, AntiPhaseN10_TailTwoOrdersBelowExciterAndX10Near076) {
    const auto run = runAndAnalyse(basicN10(0.5));
    ASSERT_EQ(run.outcome.status, RunStatus::Finished) << run.outcome.message;
    const auto& o = run.summary.oscillators;
    EXPECT_NEAR(o[9].dtauMax, 0.76, 0.01);
    for (int i = 7; i < 10; ++i) {
        // "two orders of magnitude smaller than X0" (a0 = 0.5): between 1e-3 and 3e-2.
        EXPECT_LT(o[i].harmonicAmplitude, 0.5 * 3e-2) << "X" << i + 1;
        EXPECT_GT(o[i].harmonicAmplitude, 0.5 * 3e-3) << "X" << i + 1;
        // Neighbours stay in anti-phase (0.44 < Δτ_max < 0.56 in the paper's sweeps).
        EXPECT_NEAR(o[i].dtauMaxNeighbour, 0.5, 0.06) << "X" << i + 1;
    }
}

TEST(Fig12, StrongerExcitationN10_TailAnotherOrderSmaller) {
    const auto weak = runAndAnalyse(basicN10(0.5));
    const auto strong = runAndAnalyse(basicN10(0.8));
    ASSERT_EQ(strong.outcome.status, RunStatus::Finished) << strong.outcome.message;
    EXPECT_NEAR(basicN10(0.8).excitation.Omega, 2.1836, 1e-4);
    for (int i = 7; i < 10; ++i) {
        const double ratio = strong.summary.oscillators[i].harmonicAmplitude /
                             weak.summary.oscillators[i].harmonicAmplitude;
        EXPECT_LT(ratio, 0.2) << "X" << i + 1;  // "an order of magnitude smaller"
        EXPECT_GT(ratio, 0.03) << "X" << i + 1;
    }
}

TEST(Fig16, FrictionN10_WholeChainMovesOnlyAboveA0Of2) {
    // μ = 0.05, η = 1e5, Ω = 0.1, X_i0 = 0; ΔX_10 = 0.021 at a0 = 2 and 4.39 at a0 = 2.5
    // (SPEC's check). Three periods at τ = 3000 are the analysis window.
    auto rangeOfLast = [](double a0) {
        Scenario s = basicScenario(10);
        s.excitation = {a0, 0.1, 0.0};
        s.initialX = {0.0};
        s.friction = {true, 0.05, 1e5};
        s.run.tauEnd = 3000.0;
        s.analysis.windowPeriods = 3;
        const auto run = runAndAnalyse(s);
        EXPECT_EQ(run.outcome.status, RunStatus::Finished) << run.outcome.message;
        EXPECT_EQ(run.outcome.stats.method, Method::Rosenbrock4);
        return run.summary.oscillators.back().range;
    };
    const double at2 = rangeOfLast(2.0);
    const double at25 = rangeOfLast(2.5);
    EXPECT_NEAR(at2, 0.021, 0.003);
    // 4.15 here: the transient at Ω = 0.1 (T = 62.8) is not fully gone by τ = 3000.
    EXPECT_NEAR(at25, 4.39, 0.3);
    EXPECT_GT(at25 / at2, 100.0);
}

}  // namespace
}  // namespace chainlab
