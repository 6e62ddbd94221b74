// The numbers the paper reports (SPEC §8), reproduced by single production runs of the full
// equations of motion and checked against an independent reference (independent_reference.hpp:
// the equations written again from SPEC, odeint's Runge–Kutta–Fehlberg 7(8) at rtol = atol =
// 1e-12, the analysis's definitions written out), computed here at test time (except for the
// stiff friction runs, and n = 10 in the sanitizer builds). The reference's values are also
// pinned (its result at 1e-13, which moves < 1e-9 between 1e-11 and 1e-13), so that neither
// side can drift unnoticed, and compared with the paper's and SPEC's rounded digits.
//
// Tolerances, production (rtol 1e-8) against reference: amplitudes 1e-8 (the two agree to 1e-9);
// Δτ_max 1e-6 of a period and r_max 1e-7 relative (ChainLab refines the grid maximum by a
// parabola, the reference takes the continuous maximum: they differ by < 1e-7 and < 2e-8).
#include <gtest/gtest.h>

#include <cmath>

#include "chainlab/model/model.hpp"
#include "chainlab/model/predictions.hpp"
#include "independent_reference.hpp"
#include "testing_support.hpp"

namespace chainlab {
namespace {

using testing::runAndAnalyse;

constexpr double kAmplitudeTolerance = 1e-8;
constexpr double kShiftTolerance = 1e-6;
constexpr double kRMaxRelativeTolerance = 1e-7;
constexpr double kPinnedAmplitude = 1e-9;  // the pinned reference digits
constexpr double kPinnedShift = 1e-8;

Scenario basicN3(double Omega) {
    Scenario s = basicScenario(3);
    s.excitation.Omega = Omega;
    s.run.tauEnd = 3000.0;
    return s;
}

// The basic set of SPEC §3 for the reference (its defaults), with n, Ω, a0 and X_i0 given.
reference::UniformChainProblem basicProblem(std::size_t n, double Omega, double a0 = 0.5,
                                            double X0 = 0.25) {
    reference::UniformChainProblem p;
    p.n = n;
    p.Omega = Omega;
    p.a0 = a0;
    p.X0 = X0;
    return p;
}

std::vector<reference::OscillatorReference> referenceOf(const reference::UniformChainProblem& p,
                                                        const Scenario& s) {
    return reference::steadyState(p, s.run.tauEnd, s.analysis.windowPeriods);
}

// Every oscillator's harmonic amplitude, Δτ_max against X_0 and against X_{i-1}, and r_max.
void expectMatchesReference(const SteadyStateSummary& summary,
                            const std::vector<reference::OscillatorReference>& ref) {
    ASSERT_TRUE(summary.valid);
    ASSERT_EQ(summary.oscillators.size(), ref.size());
    for (std::size_t i = 0; i < ref.size(); ++i) {
        const OscillatorSummary& o = summary.oscillators[i];
        EXPECT_NEAR(o.harmonicAmplitude, ref[i].harmonicAmplitude, kAmplitudeTolerance)
            << "X" << i + 1;
        EXPECT_NEAR(o.dtauMax, ref[i].dtauMax, kShiftTolerance) << "X" << i + 1;
        EXPECT_NEAR(o.dtauMaxNeighbour, ref[i].dtauMaxNeighbour, kShiftTolerance) << "X" << i + 1;
        EXPECT_NEAR(o.rMax, ref[i].rMax, kRMaxRelativeTolerance * ref[i].rMax) << "X" << i + 1;
    }
}

TEST(Fig6b, AntiPhaseN3_X2LeadsNear092AndX3LagsNear043) {
    const Scenario s = basicN3(2.074);
    const auto run = runAndAnalyse(s);
    ASSERT_EQ(run.outcome.status, RunStatus::Finished) << run.outcome.message;
    const auto ref = referenceOf(basicProblem(3, 2.074), s);
    expectMatchesReference(run.summary, ref);
    // Pinned reference. Paper Fig. 8: Δτ_max 0.92 and 0.43; SPEC's check 0.937, 0.424, amplitudes
    // 0.3586 (the reference gives 0.35855), 0.2738, 0.2472.
    const double harmonic[] = {0.3585494703, 0.2738360888, 0.2472149893};
    const double dtau[] = {0.465821997, 0.936763811, 0.424460450};
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(ref[i].harmonicAmplitude, harmonic[i], kPinnedAmplitude) << "X" << i + 1;
        EXPECT_NEAR(ref[i].dtauMax, dtau[i], kPinnedShift) << "X" << i + 1;
    }
    EXPECT_NEAR(ref[1].dtauMax, 0.937, 5e-4);
    EXPECT_NEAR(ref[2].dtauMax, 0.424, 5e-4);
    EXPECT_NEAR(ref[2].harmonicAmplitude, 0.2472, 5e-5);
    for (const auto& oscillator : run.summary.oscillators) {
        EXPECT_EQ(oscillator.regime, Regime::AntiPhase);
    }
    EXPECT_EQ(run.summary.chainRegime, Regime::AntiPhase);
}

TEST(Fig8, RMaxWithMeanNormalisationIsAboutThreeHalvesOfThePaper) {
    // The paper prints r_max ≈ 0.045 (X2) and 0.041 (X3) without stating its normalisation;
    // normalised by the number of terms they are ~3/2 of that (SPEC §7): 1.52 and 1.51, where
    // the paper's rounding alone moves the ratio by up to ±0.018.
    const Scenario s = basicN3(2.074);
    const auto run = runAndAnalyse(s);
    const auto& o = run.summary.oscillators;
    EXPECT_NEAR(o[1].rMax / 0.045, 1.5, 0.04);
    EXPECT_NEAR(o[2].rMax / 0.041, 1.5, 0.04);
    // Against a pure harmonic exciter r_max = a_i a0 / 2 (the reference's r_max), to the
    // parabola's refinement of the grid maximum.
    const auto ref = referenceOf(basicProblem(3, 2.074), s);
    for (int i = 0; i < 3; ++i) {
        const double closedForm = 0.5 * 0.5 * ref[i].harmonicAmplitude;
        EXPECT_NEAR(o[i].rMax, closedForm, kRMaxRelativeTolerance * closedForm) << "X" << i + 1;
        const double ownHarmonic = 0.5 * 0.5 * o[i].harmonicAmplitude;
        EXPECT_NEAR(o[i].rMax, ownHarmonic, kRMaxRelativeTolerance * ownHarmonic) << "X" << i + 1;
    }
    EXPECT_NEAR(ref[1].rMax, 0.0684590222, kPinnedAmplitude);
    EXPECT_NEAR(ref[2].rMax, 0.0618037473, kPinnedAmplitude);
}

TEST(Fig6b, BistableLargerInitialDisplacementGivesAnotherSteadyState) {
    Scenario s = basicN3(2.074);
    s.initialX = {0.5};
    const auto run = runAndAnalyse(s);
    ASSERT_EQ(run.outcome.status, RunStatus::Finished);
    const auto ref = referenceOf(basicProblem(3, 2.074, 0.5, 0.5), s);
    expectMatchesReference(run.summary, ref);
    // "X_i0 = 0.5 leads to a different, larger steady state" (SPEC §8): X3 at 0.968 instead of
    // 0.247, with Δτ_max 0.164 instead of 0.424.
    const double harmonic[] = {0.3344460468, 0.7392269381, 0.9682830236};
    const double dtau[] = {0.272558875, 0.676288893, 0.163807776};
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(ref[i].harmonicAmplitude, harmonic[i], kPinnedAmplitude) << "X" << i + 1;
        EXPECT_NEAR(ref[i].dtauMax, dtau[i], kPinnedShift) << "X" << i + 1;
    }
}

TEST(Fig6a, InPhaseN3AtOmega04_AllInPhaseWithAmplitudesAboveA0) {
    const Scenario s = basicN3(0.4);
    const auto run = runAndAnalyse(s);
    ASSERT_EQ(run.outcome.status, RunStatus::Finished) << run.outcome.message;
    const auto ref = referenceOf(basicProblem(3, 0.4), s);
    expectMatchesReference(run.summary, ref);
    // Pinned reference; SPEC's check 0.961, 1.273 (the reference gives 1.2725), 1.383.
    const double harmonic[] = {0.9605672723, 1.2724909478, 1.3830223589};
    const double dtau[] = {0.001442494, 0.001865861, 0.001976463};
    const auto& o = run.summary.oscillators;
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(ref[i].harmonicAmplitude, harmonic[i], kPinnedAmplitude) << "X" << i + 1;
        EXPECT_NEAR(ref[i].dtauMax, dtau[i], kPinnedShift) << "X" << i + 1;
        EXPECT_GT(o[i].harmonicAmplitude, 0.5);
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

// Instrumented at -O1, the n = 10 reference takes ~15 times longer (seconds a run): in the
// sanitizer builds the pinned reference values stand in for it.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kReferenceAffordable = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kReferenceAffordable = false;
#else
constexpr bool kReferenceAffordable = true;
#endif
#else
constexpr bool kReferenceAffordable = true;
#endif

TEST(Fig7b, AntiPhaseN10_TailTwoOrdersBelowExciterAndX10Near076) {
    const Scenario s = basicN10(0.5);
    const auto run = runAndAnalyse(s);
    ASSERT_EQ(run.outcome.status, RunStatus::Finished) << run.outcome.message;
    // X8–X10 "two orders of magnitude smaller than X0" (a0 = 0.5): 1.5e-2, 1.0e-2, 8.9e-3 of
    // a0; Δτ_max(X10) 0.757 (SPEC's check 0.76); neighbours in anti-phase.
    const double harmonic[] = {0.0073864218, 0.0050784740, 0.0044300158};
    const double neighbour[] = {0.471901981, 0.471266304, 0.488574103};
    const double dtauX10 = 0.757478671;
    const auto& o = run.summary.oscillators;
    for (int i = 7; i < 10; ++i) {
        EXPECT_NEAR(o[i].harmonicAmplitude, harmonic[i - 7], kAmplitudeTolerance) << "X" << i + 1;
        EXPECT_NEAR(o[i].dtauMaxNeighbour, neighbour[i - 7], kShiftTolerance) << "X" << i + 1;
        EXPECT_EQ(o[i].regime, Regime::AntiPhase) << "X" << i + 1;
    }
    EXPECT_NEAR(o[9].dtauMax, dtauX10, kShiftTolerance);
    if (!kReferenceAffordable) return;
    const auto ref = referenceOf(basicProblem(10, 2.074), s);
    expectMatchesReference(run.summary, ref);
    for (int i = 7; i < 10; ++i) {
        EXPECT_NEAR(ref[i].harmonicAmplitude, harmonic[i - 7], kPinnedAmplitude) << "X" << i + 1;
        EXPECT_NEAR(ref[i].dtauMaxNeighbour, neighbour[i - 7], kPinnedShift) << "X" << i + 1;
    }
    EXPECT_NEAR(ref[9].dtauMax, dtauX10, kPinnedShift);
}

TEST(Fig12, StrongerExcitationN10_TailAnotherOrderSmaller) {
    const Scenario weakScenario = basicN10(0.5), strongScenario = basicN10(0.8);
    const auto weak = runAndAnalyse(weakScenario);
    const auto strong = runAndAnalyse(strongScenario);
    ASSERT_EQ(strong.outcome.status, RunStatus::Finished) << strong.outcome.message;
    // Eq. 35: Ω = 2 sqrt(α + 3 a0² β).
    const double Omega = 2.0 * std::sqrt(1.0 + 3.0 * 0.8 * 0.8 * 0.1);
    EXPECT_NEAR(strongScenario.excitation.Omega, Omega, 1e-12);
    // "An order of magnitude smaller": X8–X10 at 0.159, 0.093, 0.104 of their a0 = 0.5 values.
    // The tail amplitudes are ~5e-4: 1e-8 on each is ~2e-5 of the ratio.
    const double pinned[] = {0.1587748, 0.0933144, 0.1040882};
    std::vector<double> ratio;
    for (int i = 7; i < 10; ++i) {
        ratio.push_back(strong.summary.oscillators[i].harmonicAmplitude /
                        weak.summary.oscillators[i].harmonicAmplitude);
        EXPECT_NEAR(ratio.back(), pinned[i - 7], 2e-5 * pinned[i - 7]) << "X" << i + 1;
    }
    if (!kReferenceAffordable) return;
    const auto weakRef = referenceOf(basicProblem(10, 2.074), weakScenario);
    const auto strongRef = referenceOf(basicProblem(10, Omega, 0.8), strongScenario);
    expectMatchesReference(strong.summary, strongRef);
    for (int i = 7; i < 10; ++i) {
        const double ratioRef = strongRef[i].harmonicAmplitude / weakRef[i].harmonicAmplitude;
        EXPECT_NEAR(ratio[i - 7], ratioRef, 2e-5 * ratioRef) << "X" << i + 1;
        EXPECT_NEAR(ratioRef, pinned[i - 7], 1e-7) << "X" << i + 1;
    }
}

// Fig. 16's runs: μ = 0.05, η = 1e5, Ω = 0.1, X_i0 = 0, the last 3 of 48 periods analysed (the
// range still falls by 5e-5 a period there).
Scenario frictionN10(double a0) {
    Scenario s = basicScenario(10);
    s.excitation = {a0, 0.1, 0.0};
    s.initialX = {0.0};
    s.friction = {true, 0.05, 1e5};
    s.run.tauEnd = 48.0 * s.excitation.period();
    s.analysis.windowPeriods = 3;
    return s;
}

// The reference ΔX_10 of the Fig. 16 runs. The stiff friction law holds the explicit reference to
// millions of steps, so it is not computed at test time: these are its values at rtol 1e-12
// (1e-10 gives the same to 2e-8), confirmed by CVODE's BDF at rtol 1e-11 (0.020536197,
// 4.153249426). DISABLED_Fig16.ReferenceRanges recomputes them:
//   paper_tests --gtest_also_run_disabled_tests --gtest_filter='Fig16.*'
constexpr double kFig16RangeAt2 = 0.020536196;
constexpr double kFig16RangeAt25 = 4.153249420;

TEST(Fig16, FrictionN10_WholeChainMovesOnlyAboveA0Of2) {
    auto rangeOfLast = [](double a0) {
        const auto run = runAndAnalyse(frictionN10(a0));
        EXPECT_EQ(run.outcome.status, RunStatus::Finished) << run.outcome.message;
        EXPECT_EQ(run.outcome.stats.method, Method::Rosenbrock4);
        EXPECT_EQ(run.summary.windowSamples, 600u);
        return run.summary.oscillators.back().range;
    };
    const double at2 = rangeOfLast(2.0);
    const double at25 = rangeOfLast(2.5);
    // SPEC's check: 0.021 and 4.153. The production runs agree with the reference to 1e-7;
    // 1e-5 (1e-6 at a0 = 2) still passes at a 100 times looser rtol and fails for a window
    // one period earlier or later.
    EXPECT_NEAR(at2, kFig16RangeAt2, 1e-6);
    EXPECT_NEAR(at25, kFig16RangeAt25, 1e-5);
    EXPECT_GT(at25 / at2, 100.0);
}

TEST(Fig16, DISABLED_ReferenceRanges) {
    for (const auto& [a0, expected] : {std::pair{2.0, kFig16RangeAt2}, {2.5, kFig16RangeAt25}}) {
        reference::UniformChainProblem p = basicProblem(10, 0.1, a0, 0.0);
        p.friction = true;
        p.mu = 0.05;
        p.eta = 1e5;
        const auto ref = reference::steadyState(p, 48.0 * 2.0 * M_PI / 0.1, 3, 1e-10);
        EXPECT_NEAR(ref.back().range, expected, 5e-8) << "a0 = " << a0;
    }
}

}  // namespace
}  // namespace chainlab
