// Transmission along the chain: the uniform linear chain's exact steady state (transmission.hpp,
// the mirror at the doubled last link), the evanescent decay above the pass band, and the
// penetration depth of a simulated run against the closed form.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>

#include "chainlab/analyse/transmission.hpp"
#include "chainlab/batch/batch.hpp"
#include "chainlab/model/modes.hpp"

namespace chainlab {
namespace {

TEST(Transmission, UndampedAbovePassBandDecaysByAcosh) {
    // Ω > 2√α: λ = −e^{−κ}, cosh κ = Ω²/(2α) − 1.
    for (const double Omega : {2.05, 2.3, 3.0}) {
        const double alpha = 1.0;
        const std::complex<double> lambda = uniformChainPropagation(alpha, 0.0, Omega);
        const double kappa = std::acosh(Omega * Omega / (2 * alpha) - 1);
        EXPECT_NEAR(lambda.real(), -std::exp(-kappa), 1e-14) << Omega;
        EXPECT_NEAR(lambda.imag(), 0.0, 1e-14) << Omega;
    }
}

TEST(Transmission, ClosedFormEqualsTheTridiagonalSolve) {
    // Two independent computations of the damped linear steady state (modes.hpp's Thomas
    // algorithm on the chain's equations, the closed form of the mirrored chain).
    for (const double Omega : {0.7, 1.9, 2.1, 2.6}) {
        const std::size_t n = 17;
        const auto closed = uniformChainTransmission(n, 1.3, 0.03, 0.4, Omega);
        const auto solved = linearResponse(uniformChain(n, 1.3, 0.0, 0.03), 0.4, Omega);
        for (std::size_t i = 0; i < n; ++i) {
            EXPECT_NEAR(std::abs(closed[i] - solved[i]), 0.0, 1e-12 * std::abs(solved[0]))
                << "Omega " << Omega << " i " << i + 1;
        }
    }
}

TEST(Transmission, FitOfAnExactExponentialIsItsLength) {
    std::vector<double> amplitude;
    for (int i = 1; i <= 40; ++i) amplitude.push_back(0.3 * std::exp(-i / 2.5));
    const Transmission t = transmissionAlongChain(amplitude);
    ASSERT_TRUE(t.penetrationDepth);
    EXPECT_NEAR(*t.penetrationDepth, 2.5, 1e-12);
    EXPECT_EQ(t.fitFirst, 1u);
    EXPECT_EQ(t.fitLast, 20u);  // the first half of the chain
}

TEST(Transmission, FitStopsAtTheFloorAndNeedsThreePoints) {
    std::vector<double> amplitude;
    for (int i = 1; i <= 60; ++i) amplitude.push_back(std::exp(-i * 1.0));
    const Transmission t = transmissionAlongChain(amplitude);
    // A_i ≥ 1e-6 · A_1 for i − 1 ≤ 13.8: i = 1..14.
    EXPECT_EQ(t.fitLast, 14u);
    ASSERT_TRUE(t.penetrationDepth);
    EXPECT_NEAR(*t.penetrationDepth, 1.0, 1e-12);
    EXPECT_FALSE(transmissionAlongChain(std::vector<double>{1.0, 0.5}).penetrationDepth);
    // Growing along the chain: no decay to fit.
    const Transmission growing = transmissionAlongChain(std::vector<double>{1, 2, 4, 8, 16, 32});
    EXPECT_FALSE(growing.penetrationDepth);
    EXPECT_EQ(growing.fitLast, 0u);
}

TEST(Transmission, FitEndsWhereTheProfileStopsFalling) {
    // An evanescent decay e^{−i/1.5} up to i = 8, then a standing wave rising from its node
    // (or a transient's remains): the fit takes the decay only.
    std::vector<double> amplitude;
    for (int i = 1; i <= 60; ++i) {
        amplitude.push_back(i <= 8 ? std::exp(-i / 1.5) : 1e-2 * (1.2 + std::sin(0.3 * i)));
    }
    const Transmission t = transmissionAlongChain(amplitude);
    ASSERT_TRUE(t.penetrationDepth);
    EXPECT_EQ(t.fitLast, 8u);
    EXPECT_NEAR(*t.penetrationDepth, 1.5, 1e-12);
}

// A linear uniform chain started on its steady state (no transient to wait for), above the
// pass band: the run's first-harmonic amplitudes are the closed form's, and its penetration
// depth is −1/ln|λ|.
TEST(Transmission, LinearChainRunDecaysAsTheClosedForm) {
    const std::size_t n = 24;
    const double alpha = 1.0, gamma = 0.02, a0 = 0.5, Omega = 2.1;
    Scenario s = basicScenario(n);
    s.chain.alpha = alpha;
    s.chain.beta = 0.0;
    s.chain.gamma = gamma;
    s.excitation.a0 = a0;
    s.excitation.Omega = Omega;
    s.run.samplesPerPeriod = 64;
    s.analysis.windowPeriods = 4;
    s.run.tauEnd = 8 * s.excitation.period();
    const auto Z = uniformChainTransmission(n, alpha, gamma, a0, Omega);
    s.initialX.clear();
    s.initialV.clear();
    for (const auto& z : Z) {
        s.initialX.push_back(z.real());                                     // Re Z
        s.initialV.push_back((std::complex<double>(0, Omega) * z).real());  // Re iΩZ
    }
    const BatchResult run = runAnalysed(s);
    ASSERT_EQ(run.outcome.status, RunStatus::Finished) << run.outcome.message;
    ASSERT_TRUE(run.summary.valid);
    for (std::size_t i = 0; i < n / 2; ++i) {
        EXPECT_NEAR(run.summary.oscillators[i].harmonicAmplitude, std::abs(Z[i]),
                    1e-6 * std::abs(Z[i]) + 1e-10)
            << "i " << i + 1;
    }
    const Transmission t = transmissionAlongChain(run.summary);
    ASSERT_TRUE(t.penetrationDepth);
    EXPECT_EQ(t.fitLast, n / 2);
    const double exact = -1.0 / std::log(std::abs(uniformChainPropagation(alpha, gamma, Omega)));
    EXPECT_NEAR(*t.penetrationDepth, exact, 1e-5 * exact);
    // Within 2 % of the undamped e-folding length 1/acosh(Ω²/2 − 1) = 1.588 (1.561 here).
    const double undamped = 1.0 / std::acosh(Omega * Omega / 2 - 1);
    EXPECT_NEAR(*t.penetrationDepth, undamped, 0.02 * undamped);
}

}  // namespace
}  // namespace chainlab
