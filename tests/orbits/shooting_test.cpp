// Shooting for periodic orbits of the full equations and their Floquet multipliers: the linear
// chain's closed form (multipliers exp(λT) of its damped eigenvalues, the orbit its complex
// steady state), the stroboscopic fixed point of a long run, a single Duffing oscillator's
// three harmonic-balance branches inside its bistable band, and the two attractors of the
// paper's n = 3 basic set.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>

#include <Eigen/Dense>

#include "analysis/one_oscillator.hpp"
#include "chainlab/batch/batch.hpp"
#include "chainlab/model/modes.hpp"
#include "chainlab/nonlinear/periodic_orbit.hpp"
#include "orbits/harmonic_balance.hpp"

namespace chainlab {
namespace {

double maxDifference(const std::vector<double>& a, const std::vector<double>& b) {
    double d = 0.0;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
        d = std::max(d, std::abs(a[i] - b[i]));
    }
    return d;
}

TEST(Shooting, LinearChainMultipliersAreExponentialsOfItsDampedEigenvalues) {
    Scenario s = basicScenario(3);
    s.chain.beta = 0.0;
    s.chain.gamma = 0.05;
    s.excitation.Omega = 1.3;
    const PeriodicOrbit orbit = shootPeriodicOrbit(s, std::vector<double>(6, 0.0));
    ASSERT_TRUE(orbit.converged) << orbit.message;
    EXPECT_TRUE(orbit.stable);
    EXPECT_LE(orbit.iterations, 2);  // a linear map: one Newton step
    // y' = A y + forcing, A = [[0, I], [−K, −C]]: the monodromy is exp(A T).
    const Chain chain = s.buildChain();
    const Eigen::MatrixXd K = stiffnessMatrix(chain), C = dampingMatrix(chain);
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(6, 6);
    A.topRightCorner(3, 3).setIdentity();
    A.bottomLeftCorner(3, 3) = -K;
    A.bottomRightCorner(3, 3) = -C;
    const Eigen::VectorXcd lambda = Eigen::EigenSolver<Eigen::MatrixXd>(A).eigenvalues();
    std::vector<std::complex<double>> expected;
    for (Eigen::Index k = 0; k < lambda.size(); ++k) {
        expected.push_back(std::exp(lambda[k] * orbit.period));
    }
    ASSERT_EQ(orbit.multipliers.size(), expected.size());
    for (const std::complex<double>& mu : orbit.multipliers) {
        double nearest = 1e9;
        for (const std::complex<double>& e : expected)
            nearest = std::min(nearest, std::abs(mu - e));
        EXPECT_LT(nearest, 1e-8) << mu;
    }
    // The orbit is the complex steady state X_i = Re(Z_i e^{iΩτ}) at τ = 0.
    const std::vector<std::complex<double>> Z = linearResponse(chain, 0.5, 1.3);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_NEAR(orbit.state[i], Z[i].real(), 1e-9);
        EXPECT_NEAR(orbit.state[3 + i], -1.3 * Z[i].imag(), 1e-9);
    }
}

TEST(Shooting, OrbitIsTheStroboscopicFixedPointOfALongRun) {
    Scenario s = basicScenario(3);
    s.chain.gamma = 0.1;  // the slowest mode decays by e in ~60 τ
    s.excitation.Omega = 1.7;
    const double T = s.excitation.period();
    Scenario reference = s;
    reference.run.tauEnd = 800 * T;
    reference.run.rtol = 1e-12;
    reference.run.atol = 1e-14;
    const BatchResult run = runAnalysed(reference);
    ASSERT_EQ(run.outcome.status, RunStatus::Finished) << run.outcome.message;
    Scenario shortRun = s;
    shortRun.run.tauEnd = 10.5 * T;  // not at a period start: carried on to one
    const OrbitGuess guess = guessFromRun(shortRun);
    ASSERT_FALSE(guess.state.empty()) << guess.message;
    EXPECT_NEAR(guess.tau, 11 * T, 1e-9);
    const PeriodicOrbit orbit = shootPeriodicOrbit(s, guess.state);
    ASSERT_TRUE(orbit.converged) << orbit.message;
    EXPECT_TRUE(orbit.stable);
    EXPECT_LT(maxDifference(orbit.state, run.endState), 1e-8);
    // The long run has converged to it: its contraction per period is the largest |μ|.
    EXPECT_LT(std::pow(std::abs(orbit.multipliers.front()), 800), 1e-12);
    // Multiple shooting finds the same orbit and the same multipliers.
    ShootingSettings multiple;
    multiple.segments = 4;
    const PeriodicOrbit segmented = shootPeriodicOrbit(s, guess.state, multiple);
    ASSERT_TRUE(segmented.converged) << segmented.message;
    EXPECT_LT(maxDifference(segmented.state, orbit.state), 1e-9);
    for (std::size_t k = 0; k < orbit.multipliers.size(); ++k) {
        EXPECT_LT(std::abs(segmented.multipliers[k] - orbit.multipliers[k]), 1e-8);
    }
}

TEST(Shooting, LiouvilleFixesTheProductOfTheMultipliers) {
    Scenario s = basicScenario(3);
    s.excitation.Omega = 0.4;
    const OrbitGuess guess = guessFromRun([&] {
        Scenario r = s;
        r.run.tauEnd = 40 * r.excitation.period();
        return r;
    }());
    const PeriodicOrbit orbit = shootPeriodicOrbit(s, guess.state);
    ASSERT_TRUE(orbit.converged) << orbit.message;
    std::complex<double> product = 1.0;
    for (const std::complex<double>& mu : orbit.multipliers) product *= mu;
    const Chain c = s.buildChain();
    double traceJ = 0.0;
    for (std::size_t i = 0; i < 3; ++i) traceJ -= c.gammaLeft[i] + c.gammaRight[i];
    EXPECT_NEAR(product.real(), std::exp(traceJ * orbit.period), 1e-9);
    EXPECT_NEAR(product.imag(), 0.0, 1e-12);
}

TEST(Shooting, DuffingHasTwoStableOrbitsAndASaddleInsideItsBistableBand) {
    const HarmonicBalanceDuffing hb;
    const double Omega = 1.13;
    const std::vector<double> amplitudes = hb.amplitudes(Omega);
    ASSERT_EQ(amplitudes.size(), 3u);
    const Scenario s = oneOscillatorScenario(hb.alpha, hb.beta, hb.gamma, hb.a0, Omega);
    int stable = 0, saddles = 0;
    std::vector<double> found;
    for (double A : amplitudes) {
        const PeriodicOrbit orbit = shootPeriodicOrbit(s, hb.guess(s, A));
        ASSERT_TRUE(orbit.converged) << "A = " << A << ": " << orbit.message;
        const double amplitude = orbitAmplitudes(s, orbit).at(0);
        // X_1 = u + X_0: the relative amplitude u from the orbit's u = X_1 − a0 cos Ωτ.
        const double u = hb.relativeAmplitude(s, orbit);
        EXPECT_NEAR(u, A, 0.02 * A) << "A = " << A << ", |X_1| = " << amplitude;
        found.push_back(u);
        if (orbit.stable) ++stable;
        const double largest = std::abs(orbit.multipliers.front());
        if (largest > 1.0) {
            ++saddles;
            // A saddle-node pair's unstable one: one real multiplier outside the circle.
            EXPECT_GT(orbit.multipliers.front().real(), 1.0);
            EXPECT_LT(std::abs(orbit.multipliers[1]), 1.0);
        }
    }
    EXPECT_EQ(stable, 2);
    EXPECT_EQ(saddles, 1);
    std::sort(found.begin(), found.end());
    EXPECT_GT(found[1] - found[0], 0.05);
    EXPECT_GT(found[2] - found[1], 0.05);
    // The middle branch is the saddle.
}

TEST(Shooting, TheTwoAttractorsOfTheBasicSetAtTheAntiPhaseFrequencyAreStable) {
    std::vector<PeriodicOrbit> orbits;
    for (double X0 : {0.25, 0.5}) {
        Scenario s = basicScenario(3);  // Ω = 2.0736 (Eq. 35)
        ASSERT_NEAR(s.excitation.Omega, 2.0736, 1e-4);
        s.initialX = {X0};
        s.run.tauEnd = 3000;
        const OrbitGuess guess = guessFromRun(s);
        ASSERT_FALSE(guess.state.empty()) << guess.message;
        orbits.push_back(shootPeriodicOrbit(s, guess.state));
        ASSERT_TRUE(orbits.back().converged) << "X0 = " << X0 << ": " << orbits.back().message;
        EXPECT_TRUE(orbits.back().stable) << "X0 = " << X0;
    }
    EXPECT_GT(maxDifference(orbits[0].state, orbits[1].state), 0.1);
    // The small one has the paper's steady amplitudes (SPEC §8: 0.3586, 0.2738, 0.2472).
    const std::vector<double> a = orbitAmplitudes(basicScenario(3), orbits[0]);
    EXPECT_NEAR(a[0], 0.3586, 2e-3);
    EXPECT_NEAR(a[1], 0.2738, 2e-3);
    EXPECT_NEAR(a[2], 0.2472, 2e-3);
}

TEST(Shooting, WithFrictionTheOrbitIsAFixedPointOfTheSimulatorsPeriodMap) {
    // Smoothed dry friction (Eq. 43) makes the variational equations stiff: the Rosenbrock path.
    Scenario s = basicScenario(3);
    s.friction.enabled = true;
    s.friction.mu = 0.02;
    s.friction.eta = 1e3;
    s.chain.gamma = 0.1;
    s.excitation.Omega = 1.7;
    const double T = s.excitation.period();
    Scenario transient = s;
    transient.run.tauEnd = 40 * T;
    const OrbitGuess guess = guessFromRun(transient);
    ASSERT_FALSE(guess.state.empty()) << guess.message;
    ShootingSettings single;
    single.flow.rtol = 1e-10;
    single.flow.atol = 1e-12;
    const PeriodicOrbit orbit = shootPeriodicOrbit(s, guess.state, single);
    ASSERT_TRUE(orbit.converged) << orbit.message;
    EXPECT_TRUE(orbit.stable);
    // The simulator's own run (its Rosenbrock with dense output) from the orbit's state comes
    // back to it after whole periods.
    Scenario check = s;
    const std::size_t n = 3;
    check.initialX.assign(orbit.state.begin(), orbit.state.begin() + n);
    check.initialV.assign(orbit.state.begin() + n, orbit.state.end());
    check.run.tauEnd = 3 * T;
    check.run.rtol = 1e-11;
    check.run.atol = 1e-13;
    const BatchResult run = runAnalysed(check);
    ASSERT_EQ(run.outcome.status, RunStatus::Finished) << run.outcome.message;
    EXPECT_LT(maxDifference(run.endState, orbit.state), 1e-8);
    // Multiple shooting from a rougher guess: the same orbit and multipliers.
    ShootingSettings multiple = single;
    multiple.segments = 3;
    std::vector<double> rough = guess.state;
    for (double& v : rough) v *= 1.05;
    const PeriodicOrbit segmented = shootPeriodicOrbit(s, rough, multiple);
    ASSERT_TRUE(segmented.converged) << segmented.message;
    EXPECT_LT(maxDifference(segmented.state, orbit.state), 1e-8);
    EXPECT_LT(std::abs(segmented.multipliers.front() - orbit.multipliers.front()), 1e-6);
}

TEST(Shooting, ResultsDoNotDependOnTheThreadCount) {
    // n = 10: the monodromy's two column blocks and three segments run in parallel.
    Scenario s = basicScenario(10);
    s.excitation.Omega = 2.5;
    const std::vector<std::complex<double>> Z = linearResponse(s.buildChain(), 0.5, 2.5);
    std::vector<double> guess(20);
    for (std::size_t i = 0; i < 10; ++i) {
        guess[i] = Z[i].real();
        guess[10 + i] = -2.5 * Z[i].imag();
    }
    ShootingSettings one, two;
    one.segments = two.segments = 3;
    one.flow.threads = 1;
    two.flow.threads = 2;
    const PeriodicOrbit a = shootPeriodicOrbit(s, guess, one);
    const PeriodicOrbit b = shootPeriodicOrbit(s, guess, two);
    ASSERT_TRUE(a.converged) << a.message;
    EXPECT_EQ(a.state, b.state);
    EXPECT_EQ(a.multipliers, b.multipliers);
    EXPECT_EQ(a.iterations, b.iterations);
}

TEST(Shooting, BadInputIsReportedByField) {
    const Scenario s = basicScenario(3);
    ShootingSettings settings;
    settings.segments = 0;
    PeriodicOrbit orbit = shootPeriodicOrbit(s, std::vector<double>(6, 0.0), settings);
    EXPECT_FALSE(orbit.converged);
    EXPECT_NE(orbit.message.find("segments"), std::string::npos) << orbit.message;
    orbit = shootPeriodicOrbit(s, std::vector<double>(4, 0.0));
    EXPECT_FALSE(orbit.converged);
    EXPECT_NE(orbit.message.find("state"), std::string::npos) << orbit.message;
}

}  // namespace
}  // namespace chainlab
