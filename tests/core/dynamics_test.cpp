// The right-hand side against Eq. 7 written out independently, and the analytic Jacobian and
// ∂f/∂τ against central finite differences (with friction on, where the Jacobian matters).
#include <gtest/gtest.h>

#include <random>

#include "chainlab/model/dynamics.hpp"
#include "testing_support.hpp"

namespace chainlab {
namespace {

TEST(Eq7, RightHandSideMatchesTheEquationAsPrinted) {
    std::mt19937 rng(3);
    std::normal_distribution<double> g(0.0, 0.7);
    const std::size_t n = 6;
    const Chain c = testing::randomLinkChain(n, rng, 0.1, 1.5, 0.3);
    const Excitation e{0.6, 1.7, 0.3};
    const Friction f{true, 0.05, 50.0};
    const ChainDynamics dynamics(c, e, f);
    std::vector<double> y(2 * n), dydt(2 * n);
    for (double& v : y) v = g(rng);
    const double tau = 4.2;
    dynamics.rhs(y.data(), dydt.data(), tau);
    const double x0 = e.a0 * std::cos(e.Omega * tau + e.phase);
    const double v0 = -e.a0 * e.Omega * std::sin(e.Omega * tau + e.phase);
    for (std::size_t i = 0; i < n; ++i) {
        const double X = y[i], V = y[n + i];
        const double Xl = i == 0 ? x0 : y[i - 1], Vl = i == 0 ? v0 : y[n + i - 1];
        const double Xr = i + 1 < n ? y[i + 1] : 0.0, Vr = i + 1 < n ? y[n + i + 1] : 0.0;
        const double w2 = c.alphaLeft[i] + c.alphaRight[i];
        const double expected = -w2 * X + c.alphaLeft[i] * Xl + c.alphaRight[i] * Xr -
                                c.betaLeft[i] * std::pow(X - Xl, 3) +
                                c.betaRight[i] * std::pow(Xr - X, 3) - c.gammaLeft[i] * (V - Vl) +
                                c.gammaRight[i] * (Vr - V) - 2 * f.mu / M_PI * std::atan(f.eta * V);
        EXPECT_NEAR(dydt[i], V, 1e-15);
        EXPECT_NEAR(dydt[n + i], expected, 1e-12) << "oscillator " << i + 1;
    }
}

TEST(Jacobian, AgreesWithFiniteDifferences) {
    std::mt19937 rng(5);
    std::normal_distribution<double> g(0.0, 0.5);
    const std::size_t n = 5, m = 2 * n;
    const ChainDynamics dynamics(testing::randomLinkChain(n, rng, 0.1, 1.5, 0.3),
                                 Excitation{0.8, 2.1, 0.0}, Friction{true, 0.05, 20.0});
    std::vector<double> y(m), J(m * m), dfdt(m), fp(m), fm(m);
    for (double& v : y) v = g(rng);
    const double tau = 1.3;
    dynamics.jacobian(y.data(), tau, J.data(), dfdt.data());
    const double h = 1e-6;
    for (std::size_t col = 0; col < m; ++col) {
        std::vector<double> yp = y, ym = y;
        yp[col] += h;
        ym[col] -= h;
        dynamics.rhs(yp.data(), fp.data(), tau);
        dynamics.rhs(ym.data(), fm.data(), tau);
        for (std::size_t row = 0; row < m; ++row) {
            const double fd = (fp[row] - fm[row]) / (2 * h);
            EXPECT_NEAR(J[row * m + col], fd, 1e-6 * (1 + std::fabs(fd))) << row << "," << col;
        }
    }
    dynamics.rhs(y.data(), fp.data(), tau + h);
    dynamics.rhs(y.data(), fm.data(), tau - h);
    for (std::size_t row = 0; row < m; ++row) {
        EXPECT_NEAR(dfdt[row], (fp[row] - fm[row]) / (2 * h), 1e-6) << row;
    }
}

TEST(Jacobian, FrictionSlopeAtRestIsTwoMuEtaOverPi) {
    // SPEC §1: ∂f/∂X' ≈ 2μη/π ≈ 3.2e3 for μ = 0.05, η = 1e5 — why the system is stiff.
    const ChainDynamics dynamics(uniformChain(1, 1.0, 0.0, 0.0), Excitation{0.0, 1.0, 0.0},
                                 Friction{true, 0.05, 1e5});
    std::vector<double> y{0.0, 0.0}, J(4), dfdt(2);
    dynamics.jacobian(y.data(), 0.0, J.data(), dfdt.data());
    EXPECT_NEAR(-J[3], 2 * 0.05 * 1e5 / M_PI, 1e-9);
    EXPECT_NEAR(-J[3], 3183.1, 0.1);
}

}  // namespace
}  // namespace chainlab
