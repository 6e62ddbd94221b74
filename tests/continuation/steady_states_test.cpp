// Slow-flow steady states in Cartesian amplitudes: the flow equals Eqs. 18–19 (averaging.hpp)
// rotated into p, q; the analytic Jacobian equals finite differences; a linear chain has one
// steady state, the linear response; the single Duffing oscillator's states are its
// harmonic-balance amplitudes with the middle one a saddle; the n = 3 basic set at the
// anti-phase frequency is bistable.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analysis/one_oscillator.hpp"
#include "chainlab/model/averaging.hpp"
#include "chainlab/model/modes.hpp"
#include "chainlab/nonlinear/steady_states.hpp"

namespace chainlab {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

Scenario unevenChain() {
    Scenario s = basicScenario(4);
    s.chain.kind = ChainKind::Links;
    s.chain.links.alphaLeft = {1.0, 0.7, 1.3, 2.0};
    s.chain.links.alphaRight = {0.8, 1.1, 0.9, 0.0};
    s.chain.links.betaLeft = {0.1, 0.3, 0.05, 0.2};
    s.chain.links.betaRight = {0.2, 0.04, 0.1, 0.0};
    s.chain.links.gammaLeft = {0.02, 0.05, 0.01, 0.03};
    s.chain.links.gammaRight = {0.01, 0.02, 0.04, 0.0};
    s.excitation.a0 = 0.6;
    s.excitation.Omega = 1.37;
    s.excitation.phase = 0.3;
    return s;
}

VectorXd randomState(std::size_t n, unsigned seed) {
    std::mt19937 g(seed);
    std::uniform_real_distribution<double> d(-1.2, 1.2);
    VectorXd u(static_cast<Eigen::Index>(2 * n));
    for (Eigen::Index k = 0; k < u.size(); ++k) u[k] = d(g);
    return u;
}

TEST(SteadyStates, CartesianFlowIsEqs18And19RotatedIntoPQ) {
    const Scenario s = unevenChain();
    const Chain chain = s.buildChain();
    const CartesianSlowFlow cartesian(chain, s.excitation);
    const SlowFlow polar(chain, s.excitation);
    for (unsigned seed = 1; seed <= 5; ++seed) {
        const VectorXd u = randomState(4, seed);
        std::vector<double> a, phi;
        polarFromCartesian(u, a, phi);
        std::vector<double> state(a), ds(8);
        state.insert(state.end(), phi.begin(), phi.end());
        polar.rhs(state.data(), ds.data());
        VectorXd du(8);
        cartesian.rhs(u, du);
        for (std::size_t i = 0; i < 4; ++i) {
            // p = a cos φ, q = a sin φ: p' = a' cos φ − a φ' sin φ, q' = a' sin φ + a φ' cos φ
            const double da = ds[i], dphi = ds[4 + i];
            const double dp = da * std::cos(phi[i]) - a[i] * dphi * std::sin(phi[i]);
            const double dq = da * std::sin(phi[i]) + a[i] * dphi * std::cos(phi[i]);
            EXPECT_NEAR(du[static_cast<Eigen::Index>(2 * i)], dp, 1e-12) << i;
            EXPECT_NEAR(du[static_cast<Eigen::Index>(2 * i + 1)], dq, 1e-12) << i;
        }
    }
}

TEST(SteadyStates, AnalyticJacobianEqualsCentralDifferences) {
    const Scenario s = unevenChain();
    const CartesianSlowFlow flow(s.buildChain(), s.excitation);
    for (unsigned seed = 1; seed <= 5; ++seed) {
        VectorXd u = randomState(4, seed);
        MatrixXd J;
        flow.jacobian(u, J);
        const double h = 1e-6;
        double worst = 0.0;
        for (Eigen::Index c = 0; c < u.size(); ++c) {
            VectorXd plus = u, minus = u, Fp(8), Fm(8);
            plus[c] += h;
            minus[c] -= h;
            flow.rhs(plus, Fp);
            flow.rhs(minus, Fm);
            const VectorXd column = (Fp - Fm) / (2 * h);
            worst = std::max(worst, (column - J.col(c)).lpNorm<Eigen::Infinity>());
        }
        EXPECT_LT(worst, 1e-8 * std::max(1.0, J.lpNorm<Eigen::Infinity>())) << seed;
    }
}

// Averaging a linear chain is exact at its fixed point: the averaged steady state solves the
// same complex linear system as the harmonic response, so they agree to rounding.
TEST(SteadyStates, LinearChainHasOneStateTheLinearResponse) {
    for (double Omega : {0.4, 1.2, 2.0736}) {
        Scenario s = basicScenario(5);
        s.chain.beta = 0.0;
        s.excitation.Omega = Omega;
        const SteadyStatesResult r = findSteadyStates(s);
        ASSERT_TRUE(r.problems.empty());
        ASSERT_EQ(r.states.size(), 1u) << Omega;
        const auto Z = linearResponse(s.buildChain(), s.excitation.a0, Omega);
        for (std::size_t i = 0; i < 5; ++i) {
            EXPECT_NEAR(r.states[0].a[i], std::abs(Z[i]), 1e-10 * std::abs(Z[i])) << i;
            EXPECT_NEAR(r.states[0].phi[i], std::arg(Z[i]), 1e-9) << i;
        }
        EXPECT_EQ(r.states[0].stability, SteadyStability::Stable);
        EXPECT_EQ(r.states[0].eigenvalues.size(), 10u);
    }
}

// u = X_1 − X_0 with u ≈ A cos(Ωτ − θ): [(α − Ω² + ¾βA²)² + (γΩ)²] A² = (a0Ω²)².
double harmonicBalanceResidual(double A, double alpha, double beta, double gamma, double a0,
                               double Omega) {
    const double d = alpha - Omega * Omega + 0.75 * beta * A * A;
    return (d * d + std::pow(gamma * Omega, 2)) * A * A - std::pow(a0 * Omega * Omega, 2);
}

TEST(SteadyStates, SingleDuffingStatesAreTheHarmonicBalanceAmplitudes) {
    const double alpha = 1.0, beta = 1.0, gamma = 0.05, a0 = 0.03;
    for (double Omega : {0.9, 1.12, 1.15, 1.3}) {
        const Scenario s = oneOscillatorScenario(alpha, beta, gamma, a0, Omega);
        const SteadyStatesResult r = findSteadyStates(s);
        ASSERT_TRUE(r.problems.empty());
        const bool bistable = Omega > 1.0844 && Omega < 1.1703;
        ASSERT_EQ(r.states.size(), bistable ? 3u : 1u) << Omega;
        for (const SteadyState& state : r.states) {
            const double A =
                std::abs(std::complex<double>(state.cartesian[0] - a0, state.cartesian[1]));
            EXPECT_NEAR(harmonicBalanceResidual(A, alpha, beta, gamma, a0, Omega) /
                            std::pow(a0 * Omega * Omega, 2),
                        0.0, 1e-9);
        }
        if (bistable) {  // small and large stable, the middle a saddle
            EXPECT_EQ(r.states[0].stability, SteadyStability::Stable);
            EXPECT_EQ(r.states[1].stability, SteadyStability::Saddle);
            EXPECT_EQ(r.states[1].unstableCount, 1);
            EXPECT_EQ(r.states[2].stability, SteadyStability::Stable);
        } else {
            EXPECT_EQ(r.states[0].stability, SteadyStability::Stable);
        }
    }
}

// Fig. 6b's two attractors (SPEC §8): the full equations settle from X_i0 = 0.25 on harmonic
// amplitudes 0.3586, 0.2738, 0.2472 and from X_i0 = 0.5 on 0.3344, 0.7392, 0.9683 (the paper
// tests' independent integration, Ω = 2.074). At Ω = 2.074 and at Eq. 35's 2.0736 both are stable
// fixed points of the slow flow, within its averaging error (0.3-0.7 % here). The hardening chain
// has more: the resonant branches of the two lower modes bent up to Ω (amplitudes ~4 and ~40), with
// saddles between.
TEST(SteadyStates, BasicSetN3AtTheAntiPhaseFrequencyHasBothAttractors) {
    for (double Omega : {2.0736, 2.074}) {  // Eq. 35's value and the paper's
        Scenario s = basicScenario(3);
        s.excitation.Omega = Omega;
        const SteadyStatesResult r = findSteadyStates(s);
        ASSERT_TRUE(r.problems.empty());
        const std::vector<std::vector<double>> attractors{{0.3586, 0.2738, 0.2472},
                                                          {0.3344, 0.7392, 0.9683}};
        for (const auto& full : attractors) {
            const SteadyState* match = nullptr;
            for (const SteadyState& state : r.states) {
                bool close = true;
                for (int i = 0; i < 3; ++i)
                    close &= std::fabs(state.a[i] - full[i]) < 0.01 * full[i];
                if (close) match = &state;
            }
            ASSERT_NE(match, nullptr) << "X3 " << full[2] << " at " << Omega;
            EXPECT_EQ(match->stability, SteadyStability::Stable);
            EXPECT_LT(match->residual, 1e-12);
            // The weakly damped anti-phase mode: the slowest decay rate is small (γ = 0.02).
            EXPECT_LT(match->eigenvalues[0].real(), 0.0);
            EXPECT_GT(match->eigenvalues[0].real(), -0.02);
        }
        bool saddle = false;
        for (const SteadyState& state : r.states)
            saddle |= state.stability == SteadyStability::Saddle;
        EXPECT_TRUE(saddle);  // between the attractors' basins
        // Distinct: no two states within 1e-6.
        for (std::size_t k = 0; k < r.states.size(); ++k) {
            for (std::size_t l = k + 1; l < r.states.size(); ++l) {
                EXPECT_GT((r.states[k].cartesian - r.states[l].cartesian).norm(), 1e-6);
            }
        }
    }
}

TEST(SteadyStates, FrictionHasNoSlowFlowAndIsNamed) {
    Scenario s = basicScenario(3);
    s.friction.enabled = true;
    const SteadyStatesResult r = findSteadyStates(s);
    ASSERT_EQ(r.problems.size(), 1u);
    EXPECT_EQ(r.problems[0].field, "friction.enabled");
    EXPECT_NE(r.problems[0].message.find("no friction term"), std::string::npos);
    EXPECT_TRUE(r.states.empty());
    s.friction.enabled = false;
    s.excitation.Omega = -1.0;
    EXPECT_FALSE(findSteadyStates(s).problems.empty());
}

TEST(SteadyStates, PolarCartesianRoundTripAtZeroAmplitude) {
    const VectorXd u = cartesianFromPolar({0.0, 0.5}, {1.0, -2.0});
    std::vector<double> a, phi;
    polarFromCartesian(u, a, phi);
    EXPECT_EQ(a[0], 0.0);
    EXPECT_NEAR(a[1], 0.5, 1e-15);
    EXPECT_NEAR(phi[1], -2.0, 1e-15);
}

}  // namespace
}  // namespace chainlab
