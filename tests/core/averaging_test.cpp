// The slow flow (Eqs. 18–19) against a numerical average of the full right-hand side over one
// period, at random states of random non-uniform chains. With X_i = a_i cos ψ_i,
// X_i' = −a_i Ω sin ψ_i (Eqs. 11–13) the exact amplitude/phase equations are
//   a_i' = −G_i sin ψ_i / Ω,  φ_i' = −G_i cos ψ_i / (Ω a_i),  G_i = X_i''(full) + Ω² X_i,
// and averaging them over τ ∈ [0, T) with a, φ frozen is Eq. 17. This is the check that shows
// the misprint of Eq. 19 (SPEC §5).
#include <gtest/gtest.h>

#include <random>

#include "chainlab/model/averaging.hpp"
#include "chainlab/model/dynamics.hpp"
#include "testing_support.hpp"

namespace chainlab {
namespace {

struct Averages {
    std::vector<double> da, dphi;
};

Averages numericalAverage(const Chain& c, const Excitation& e, const std::vector<double>& a,
                          const std::vector<double>& phi) {
    const std::size_t n = c.size();
    const ChainDynamics dynamics(c, e, Friction{});
    const int M = 256;  // the trapezoid rule is exact here for trigonometric degree < M
    Averages avg{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
    std::vector<double> X(n), V(n), acc(n);
    const double T = e.period();
    for (int k = 0; k < M; ++k) {
        const double tau = T * k / M;
        for (std::size_t i = 0; i < n; ++i) {
            const double psi = e.Omega * tau + phi[i];
            X[i] = a[i] * std::cos(psi);
            V[i] = -a[i] * e.Omega * std::sin(psi);
        }
        dynamics.accelerations(X.data(), V.data(), tau, acc.data());
        for (std::size_t i = 0; i < n; ++i) {
            const double psi = e.Omega * tau + phi[i];
            const double G = acc[i] + e.Omega * e.Omega * X[i];
            avg.da[i] += -G * std::sin(psi) / e.Omega / M;
            avg.dphi[i] += -G * std::cos(psi) / (e.Omega * a[i]) / M;
        }
    }
    return avg;
}

TEST(Eqs18And19, SlowFlowEqualsThePeriodAverageOfTheFullEquations) {
    std::mt19937 rng(2017);
    std::uniform_real_distribution<double> amp(0.1, 1.2), ang(-M_PI, M_PI), w(0.5, 3.0);
    for (int trial = 0; trial < 20; ++trial) {
        const std::size_t n = 2 + trial % 5;
        const Chain c = testing::randomLinkChain(n, rng, 0.2, 2.0, 0.2);
        const Excitation e{amp(rng), w(rng), 0.0};
        std::vector<double> s(2 * n), ds(2 * n);
        for (std::size_t i = 0; i < n; ++i) {
            s[i] = amp(rng);
            s[n + i] = ang(rng);
        }
        const std::vector<double> a(s.begin(), s.begin() + long(n));
        const std::vector<double> phi(s.begin() + long(n), s.end());
        SlowFlow(c, e).rhs(s.data(), ds.data());
        const Averages ref = numericalAverage(c, e, a, phi);
        for (std::size_t i = 0; i < n; ++i) {
            EXPECT_NEAR(ds[i], ref.da[i], 1e-12) << "a'_" << i + 1 << " trial " << trial;
            EXPECT_NEAR(ds[n + i], ref.dphi[i], 1e-11) << "φ'_" << i + 1 << " trial " << trial;
        }
    }
}

TEST(Eq19Misprint, PrintedLinearTermsWithoutAmplitudesDisagreeWithTheAverage) {
    // As printed: −α_{i,i-1} C_i/(2Ω a_i) − α_{i,i+1} C_{i+1}/(2Ω a_i), no a_{i±1}.
    std::mt19937 rng(31);
    const Chain c = testing::randomLinkChain(3, rng, 0.2, 2.0, 0.2);
    const Excitation e{0.7, 1.9, 0.0};
    const std::vector<double> a{0.4, 0.9, 0.3}, phi{0.5, -1.0, 2.0};
    std::vector<double> s{0.4, 0.9, 0.3, 0.5, -1.0, 2.0}, ds(6);
    SlowFlow(c, e).rhs(s.data(), ds.data());
    const Averages ref = numericalAverage(c, e, a, phi);
    double worst = 0.0;
    for (std::size_t i = 0; i < 3; ++i) {
        const double aPrev = i == 0 ? e.a0 : a[i - 1];
        const double aNext = i + 1 < 3 ? a[i + 1] : 0.0;
        const double CL = std::cos(phi[i] - (i == 0 ? 0.0 : phi[i - 1]));
        const double CR = i + 1 < 3 ? std::cos(phi[i + 1] - phi[i]) : 0.0;
        const double printed = ds[3 + i] +
                               c.alphaLeft[i] * (aPrev - 1.0) * CL / (2 * e.Omega * a[i]) +
                               c.alphaRight[i] * (aNext - 1.0) * CR / (2 * e.Omega * a[i]);
        worst = std::max(worst, std::fabs(printed - ref.dphi[i]));
    }
    EXPECT_GT(worst, 1e-2);
}

TEST(SlowFlowSteadyState, FixedPointMatchesTheFullSteadyStateForTheBasicSet) {
    // SPEC §5: the slow-flow fixed point matches the full steady state to about 4 digits.
    Scenario s = basicScenario(3);
    s.excitation.Omega = 2.074;
    s.run.tauEnd = 3000;
    std::vector<double> a(3), phi(3);
    const RunOutcome slow = simulateSlowFlow(s, [&](SlowFlowChunkPtr chunk) {
        const std::size_t last = chunk->samples() - 1;
        for (std::size_t i = 0; i < 3; ++i) {
            a[i] = chunk->a[last * 3 + i];
            phi[i] = chunk->phi[last * 3 + i];
        }
    });
    ASSERT_EQ(slow.status, RunStatus::Finished) << slow.message;
    const auto full = testing::runAndAnalyse(s);
    for (std::size_t i = 0; i < 3; ++i) {
        const auto& o = full.summary.oscillators[i];
        EXPECT_NEAR(std::fabs(a[i]), o.harmonicAmplitude, 2e-3 * o.harmonicAmplitude) << i + 1;
        // Same phase relative to X_0 (a negative a_i is a phase of π).
        const double phase = phi[i] + (a[i] < 0 ? M_PI : 0.0);
        EXPECT_NEAR(std::remainder(phase - o.harmonicPhase, 2 * M_PI), 0.0, 2e-3) << i + 1;
    }
}

}  // namespace
}  // namespace chainlab
