// A period doubling of Ueda's oscillator u'' + k u' + u³ = B cos τ (k = 0.1): following the
// harmonic orbit in B by shooting, a real Floquet multiplier passes through −1; a long run
// checks it independently, period 1 before and period 2 beyond, and the period-2 orbit found by
// shooting over 2T from the long run's end is stable while the harmonic one is not.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Dense>

#include "analysis/one_oscillator.hpp"
#include "chainlab/analyse/response.hpp"
#include "chainlab/batch/batch.hpp"
#include "chainlab/nonlinear/periodic_orbit.hpp"

namespace chainlab {
namespace {

constexpr double kDamping = 0.1;

// Ω = 1, so a0 = B; X_1 = u + X_0.
Scenario ueda(double B) {
    Scenario s = oneOscillatorScenario(0.0, 1.0, kDamping, B, 1.0);
    s.initialX = {2.5 + B};
    s.run.rtol = 1e-10;
    s.run.atol = 1e-12;
    return s;
}

// The harmonic orbit at B from one at B − dB: u(0) kept, X_1(0) = u(0) + B.
PeriodicOrbit harmonicOrbit(double B, const PeriodicOrbit& near, double nearB) {
    std::vector<double> guess = near.state;
    guess[0] += B - nearB;
    return shootPeriodicOrbit(ueda(B), guess);
}

// det(M + I) = Π (μ_k + 1): changes sign where a real multiplier passes −1.
double periodDoublingTest(const PeriodicOrbit& orbit) {
    return (orbit.monodromy + Eigen::MatrixXd::Identity(2, 2)).determinant();
}

std::string longRunLabel(double B, std::vector<double>* endState) {
    Scenario s = ueda(B);
    s.run.tauEnd = 600 * s.excitation.period();
    s.analysis.windowPeriods = 32;
    const BatchResult r = runAnalysed(s);
    if (endState != nullptr) *endState = r.endState;
    return r.outcome.status == RunStatus::Finished ? responseLabel(r.summary.response) : "failed";
}

TEST(PeriodDoubling, UedaHarmonicOrbitLosesStabilityThroughMinusOne) {
    // The harmonic orbit at B = 4.5 from a run, then along B in steps.
    Scenario start = ueda(4.5);
    start.run.tauEnd = 300 * start.excitation.period();
    const OrbitGuess guess = guessFromRun(start);
    ASSERT_FALSE(guess.state.empty()) << guess.message;
    PeriodicOrbit previous = shootPeriodicOrbit(ueda(4.5), guess.state);
    ASSERT_TRUE(previous.converged) << previous.message;
    EXPECT_TRUE(previous.stable);
    double before = 4.5, after = NAN;
    PeriodicOrbit lo = previous, hi;
    for (double B = 4.55; B < 5.3; B += 0.05) {
        const PeriodicOrbit orbit = harmonicOrbit(B, previous, B - 0.05);
        ASSERT_TRUE(orbit.converged) << "B = " << B << ": " << orbit.message;
        if (periodDoublingTest(orbit) < 0) {
            after = B;
            hi = orbit;
            break;
        }
        before = B;
        lo = previous = orbit;
    }
    ASSERT_TRUE(std::isfinite(after)) << "no multiplier through −1 up to B = 5.3";
    // Bisection on the sign of det(M + I).
    while (after - before > 1e-5) {
        const double mid = 0.5 * (before + after);
        const PeriodicOrbit orbit = harmonicOrbit(mid, lo, before);
        ASSERT_TRUE(orbit.converged) << orbit.message;
        (periodDoublingTest(orbit) < 0 ? after : before) = mid;
        (periodDoublingTest(orbit) < 0 ? hi : lo) = orbit;
    }
    const double criticalB = 0.5 * (before + after);
    // At the crossing the multipliers are real, the critical one at −1 and the other fixed by
    // Liouville: μ1 μ2 = exp(−kT).
    ASSERT_NEAR(hi.multipliers.front().real(), -1.0, 1e-3);
    EXPECT_EQ(hi.multipliers.front().imag(), 0.0);
    EXPECT_NEAR(hi.multipliers.front().real() * hi.multipliers.back().real(),
                std::exp(-kDamping * 2 * M_PI), 1e-8);
    EXPECT_TRUE(lo.stable);
    EXPECT_GT(criticalB, 4.75);
    EXPECT_LT(criticalB, 5.0);

    // Independently: a long run from u = 2.5 settles on period 1 before, period 2 beyond.
    EXPECT_EQ(longRunLabel(criticalB - 0.1, nullptr), "period-1");
    std::vector<double> end;
    const double beyond = criticalB + 0.1;
    EXPECT_EQ(longRunLabel(beyond, &end), "period-2");

    // Beyond it the harmonic orbit is a saddle with μ < −1 and the period-2 orbit is stable.
    PeriodicOrbit harmonic = harmonicOrbit(beyond, hi, after);
    ASSERT_TRUE(harmonic.converged) << harmonic.message;
    EXPECT_FALSE(harmonic.stable);
    EXPECT_LT(harmonic.multipliers.front().real(), -1.0);
    ShootingSettings twoPeriods;
    twoPeriods.periods = 2;
    const PeriodicOrbit subharmonic = shootPeriodicOrbit(ueda(beyond), end, twoPeriods);
    ASSERT_TRUE(subharmonic.converged) << subharmonic.message;
    EXPECT_TRUE(subharmonic.stable);
    EXPECT_GT(std::hypot(subharmonic.state[0] - harmonic.state[0],
                         subharmonic.state[1] - harmonic.state[1]),
              0.05);
    // The harmonic orbit seen over 2T has the squares of its multipliers.
    const PeriodicOrbit doubled = shootPeriodicOrbit(ueda(beyond), harmonic.state, twoPeriods);
    ASSERT_TRUE(doubled.converged) << doubled.message;
    EXPECT_NEAR(doubled.multipliers.front().real(),
                std::pow(harmonic.multipliers.front().real(), 2), 1e-7);
}

}  // namespace
}  // namespace chainlab
