// Lyapunov exponents against known results: Ueda's chaotic attractor (literature and an
// independent fixed-step computation), the damped linear oscillator (−γ/2 twice), linear chains
// (the real parts of J's eigenvalues), a periodic Duffing response (complex Floquet multipliers:
// both exponents −γ/2), and Liouville's sum rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <random>

#include <Eigen/Dense>
#include <boost/numeric/odeint.hpp>
#include <nlohmann/json.hpp>
#include <sstream>

#include "chainlab/analyse/lyapunov.hpp"
#include "chainlab/model/dynamics.hpp"
#include "integrate/steppers/tangent_rosenbrock.hpp"
#include "nonlinear/tangent_system.hpp"
#include "one_oscillator.hpp"

namespace chainlab {
namespace {

// One oscillator with only a left link: u = X_1 − X_0 obeys
// u'' + γ u' + α u + β u³ = a0 Ω² cos Ωτ.
Scenario singleOscillator(double alpha, double beta, double gamma, double a0, double Omega) {
    Scenario s = oneOscillatorScenario(alpha, beta, gamma, a0, Omega);
    s.run.rtol = 1e-10;
    s.run.atol = 1e-12;
    return s;
}

// Ueda's attractor: u'' + 0.05 u' + u³ = 7.5 cos τ.
Scenario ueda() {
    Scenario s = singleOscillator(0.0, 1.0, 0.05, 7.5, 1.0);
    s.initialX = {7.5 + 2.5};  // u(0) = 2.5, u'(0) = 0
    s.run.rtol = 1e-9;
    s.run.atol = 1e-11;
    return s;
}

// Real parts of the eigenvalues of the (constant) Jacobian of a linear chain, descending.
std::vector<double> linearExponents(const Scenario& s) {
    const ChainDynamics d(s.buildChain(), s.excitation, s.friction);
    const std::size_t m = d.stateSize();
    std::vector<double> y(m, 0.0), J(m * m), dfdt(m);
    d.jacobian(y.data(), 0.0, J.data(), dfdt.data());
    const Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> A(
        J.data(), static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(m));
    const Eigen::VectorXcd eig = Eigen::MatrixXd(A).eigenvalues();
    std::vector<double> re;
    for (Eigen::Index k = 0; k < eig.size(); ++k) re.push_back(eig[k].real());
    std::sort(re.rbegin(), re.rend());
    return re;
}

// Benettin's method written out independently for one oscillator in u = X_1 − X_0, u' = v:
// u'' = a(u, v, t), with ∂a/∂u and ∂a/∂v for the tangent vectors; fixed-step RK4 of the state
// and two tangent vectors, Gram–Schmidt after every period 2π/Ω.
struct Acceleration {
    std::function<double(double, double, double)> a, dadu, dadv;
};
std::array<double, 2> benettinByFixedStepRk4(const Acceleration& acc, double Omega, double u,
                                             double v, int transientPeriods, int periods) {
    using State = std::array<double, 6>;  // u, v, then tangent vectors (du, dv) × 2
    const auto f = [&](const State& y, double t) {
        State d{};
        d[0] = y[1];
        d[1] = acc.a(y[0], y[1], t);
        const double ku = acc.dadu(y[0], y[1], t), kv = acc.dadv(y[0], y[1], t);
        for (int j = 2; j < 6; j += 2) {
            d[j] = y[j + 1];
            d[j + 1] = ku * y[j] + kv * y[j + 1];
        }
        return d;
    };
    const int stepsPerPeriod = 500;
    const double period = 2.0 * M_PI / Omega;
    const double h = period / stepsPerPeriod;
    State y{u, v, 1.0, 0.0, 0.0, 1.0};
    double t = 0.0;
    std::array<double, 2> sum{0.0, 0.0};
    for (int p = 0; p < transientPeriods + periods; ++p) {
        for (int s = 0; s < stepsPerPeriod; ++s) {
            State k1 = f(y, t), y2, y3, y4;
            for (int j = 0; j < 6; ++j) y2[j] = y[j] + 0.5 * h * k1[j];
            State k2 = f(y2, t + 0.5 * h);
            for (int j = 0; j < 6; ++j) y3[j] = y[j] + 0.5 * h * k2[j];
            State k3 = f(y3, t + 0.5 * h);
            for (int j = 0; j < 6; ++j) y4[j] = y[j] + h * k3[j];
            State k4 = f(y4, t + h);
            for (int j = 0; j < 6; ++j) y[j] += h / 6.0 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
            t = (p * stepsPerPeriod + s + 1) * h;
        }
        const double n1 = std::hypot(y[2], y[3]);
        y[2] /= n1;
        y[3] /= n1;
        const double dot = y[2] * y[4] + y[3] * y[5];
        y[4] -= dot * y[2];
        y[5] -= dot * y[3];
        const double n2 = std::hypot(y[4], y[5]);
        y[4] /= n2;
        y[5] /= n2;
        if (p >= transientPeriods) {
            sum[0] += std::log(n1);
            sum[1] += std::log(n2);
        }
    }
    const double span = periods * period;
    return {sum[0] / span, sum[1] / span};
}

std::array<double, 2> uedaByFixedStepRk4(double u, double v, int transientPeriods, int periods) {
    const Acceleration ueda{
        [](double x, double y, double t) { return -0.05 * y - x * x * x + 7.5 * std::cos(t); },
        [](double x, double, double) { return -3.0 * x * x; },
        [](double, double, double) { return -0.05; }};
    return benettinByFixedStepRk4(ueda, 1.0, u, v, transientPeriods, periods);
}

TEST(TangentProduct, EqualsTheDenseJacobianTimesTheVector) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (bool friction : {false, true}) {
        Chain c;
        const std::size_t n = 6;
        for (std::size_t i = 0; i < n; ++i) {
            const bool last = i + 1 == n;
            c.alphaLeft.push_back(1.0 + u(rng));
            c.alphaRight.push_back(last ? 0.0 : 1.0 + u(rng));
            c.betaLeft.push_back(0.5 * u(rng));
            c.betaRight.push_back(last ? 0.0 : 0.5 * u(rng));
            c.gammaLeft.push_back(0.05 + 0.04 * u(rng));
            c.gammaRight.push_back(last ? 0.0 : 0.05 + 0.04 * u(rng));
        }
        Friction f;
        f.enabled = friction;
        f.eta = 30.0;
        const ChainDynamics d(c, Excitation{0.7, 1.3, 0.4}, f);
        const std::size_t m = d.stateSize();
        std::vector<double> y(m), dy(m), J(m * m), dfdt(m), out(m);
        for (double& v : y) v = u(rng);
        for (double& v : dy) v = u(rng);
        const double tau = 2.1;
        d.jacobian(y.data(), tau, J.data(), dfdt.data());
        tangentProduct(d, y.data(), tau, dy.data(), out.data());
        for (std::size_t r = 0; r < m; ++r) {
            double expected = 0.0;
            for (std::size_t k = 0; k < m; ++k) expected += J[r * m + k] * dy[k];
            EXPECT_NEAR(out[r], expected, 1e-13 * (1.0 + std::abs(expected)))
                << "row " << r << (friction ? " with friction" : "");
        }
    }
}

TEST(Lyapunov, UedaAttractorIsChaoticWithTheLiteratureExponent) {
    LyapunovSettings settings;
    settings.exponents = 2;
    settings.transientPeriods = 100;
    settings.periods = 3000;
    const LyapunovResult r = lyapunovExponents(ueda(), settings);
    ASSERT_TRUE(r.finished) << r.message;
    ASSERT_EQ(r.exponents.size(), 2u);
    const double l1 = r.exponents[0], l2 = r.exponents[1];
    // Sprott, Chaos and Time-Series Analysis (2003): 0.0999 (the driven phase adds the 0);
    // a finite-time estimate scatters by about ±0.005 at this length.
    ::testing::Test::RecordProperty("lambda1", std::to_string(l1));
    EXPECT_NEAR(l1, 0.100, 0.012);
    EXPECT_NEAR(l1 + l2, -0.05, 1e-7);           // trace J = −γ (Liouville)
    EXPECT_NEAR(r.traceJacobian, -0.05, 1e-12);  // ⟨trace J⟩ integrated along the orbit
    EXPECT_LT(r.convergenceBand[0], 0.01);
    EXPECT_EQ(classifyByLargestExponent(l1, r.convergenceBand[0]), LyapunovVerdict::Chaotic);
    ASSERT_EQ(r.convergence[0].size(), 3000u);
    EXPECT_DOUBLE_EQ(r.convergence[0].back(), l1);

    // An independent computation (other coordinates, integrator and orthonormalisation) on
    // its own chaotic trajectory: the same exponent within both estimates' scatter.
    const std::array<double, 2> rk4 = uedaByFixedStepRk4(2.5, 0.0, 100, 3000);
    ::testing::Test::RecordProperty("lambda1_rk4", std::to_string(rk4[0]));
    EXPECT_NEAR(rk4[0], l1, 0.012);
    EXPECT_NEAR(rk4[0] + rk4[1], -0.05, 1e-6);
}

TEST(Lyapunov, LargestExponentAloneEqualsTheFirstOfTheSpectrum) {
    LyapunovSettings one;
    one.periods = 500;
    LyapunovSettings two = one;
    two.exponents = 2;
    const LyapunovResult a = lyapunovExponents(ueda(), one);
    const LyapunovResult b = lyapunovExponents(ueda(), two);
    ASSERT_TRUE(a.finished && b.finished);
    ASSERT_EQ(a.exponents.size(), 1u);
    // The first tangent vector evolves alone in both (Gram–Schmidt does not touch it) on the
    // same trajectory, up to the integrator's steps chosen on a larger state.
    EXPECT_NEAR(a.exponents[0], b.exponents[0], 0.02);
    EXPECT_GT(a.exponents[0], 0.05);
}

TEST(Lyapunov, DampedLinearOscillatorHasBothExponentsAtMinusHalfTheDamping) {
    const double gamma = 0.1;
    Scenario s = singleOscillator(1.0, 0.0, gamma, 0.5, 0.7);
    LyapunovSettings settings;
    settings.exponents = 2;
    settings.transientPeriods = 10;
    settings.periods = 400;
    const LyapunovResult r = lyapunovExponents(s, settings);
    ASSERT_TRUE(r.finished) << r.message;
    EXPECT_NEAR(r.exponents[0], -gamma / 2, 1e-4);
    EXPECT_NEAR(r.exponents[1], -gamma / 2, 1e-4);
    EXPECT_NEAR(r.exponents[0] + r.exponents[1], -gamma, 1e-8);
    EXPECT_EQ(classifyByLargestExponent(r.exponents[0], r.convergenceBand[0]),
              LyapunovVerdict::Regular);
}

TEST(Lyapunov, LinearChainSpectrumIsTheRealPartsOfTheJacobianEigenvalues) {
    Scenario s = basicScenario(3);
    s.chain.beta = 0.0;
    s.chain.gamma = 0.05;
    s.run.rtol = 1e-10;
    s.run.atol = 1e-12;
    LyapunovSettings settings;
    settings.exponents = 6;
    settings.transientPeriods = 20;
    settings.periods = 1000;
    const LyapunovResult r = lyapunovExponents(s, settings);
    ASSERT_TRUE(r.finished) << r.message;
    const std::vector<double> expected = linearExponents(s);
    ASSERT_EQ(r.exponents.size(), expected.size());
    double sum = 0.0;
    for (std::size_t k = 0; k < expected.size(); ++k) {
        EXPECT_NEAR(r.exponents[k], expected[k], 2e-4) << "exponent " << k + 1;
        sum += r.exponents[k];
    }
    EXPECT_NEAR(sum, r.traceJacobian, 1e-8);
    // −Σ_i (γ_{i,i-1} + γ_{i,i+1}) of the uniform chain with its doubled last link.
    EXPECT_NEAR(r.traceJacobian, -(2 + 2 + 2) * 0.05, 1e-12);
}

TEST(Lyapunov, LargestExponentOfALongLinearChain) {
    // The slowest mode of a long chain is nearly degenerate with the next ones (a small gap to
    // align the tangent vector with, during the transient) and slow (its norm in X, V swings by
    // 1/Ω_1 within a period, an O(1/τ) ripple of the estimate): a long transient, and the
    // band covering the ripple.
    Scenario s = basicScenario(20);
    s.chain.beta = 0.0;
    s.chain.gamma = 0.5;
    LyapunovSettings settings;
    settings.transientPeriods = 1500;
    settings.periods = 500;
    const LyapunovResult r = lyapunovExponents(s, settings);
    ASSERT_TRUE(r.finished) << r.message;
    const double expected = linearExponents(s).front();
    EXPECT_NEAR(r.exponents[0], expected, 2e-4);
    EXPECT_LT(std::abs(r.exponents[0] - expected), r.convergenceBand[0]);
    EXPECT_LT(r.convergenceBand[0], 4e-3);
}

TEST(Lyapunov, PeriodicDuffingResponseHasBothExponentsAtMinusHalfTheDamping) {
    // A stable periodic orbit whose Floquet multipliers are a complex pair: both moduli are
    // sqrt(det) = e^{−γT/2}, so both exponents are −γ/2 although the motion is nonlinear.
    const double gamma = 0.04;
    Scenario s = singleOscillator(1.0, 0.3, gamma, 0.4, 0.6);
    LyapunovSettings settings;
    settings.exponents = 2;
    settings.transientPeriods = 200;
    settings.periods = 1000;
    const LyapunovResult r = lyapunovExponents(s, settings);
    ASSERT_TRUE(r.finished) << r.message;
    EXPECT_NEAR(r.exponents[0], -gamma / 2, 5e-4);
    EXPECT_NEAR(r.exponents[1], -gamma / 2, 5e-4);
    EXPECT_NEAR(r.exponents[0] + r.exponents[1], -gamma, 1e-8);
}

TEST(Lyapunov, BadSettingsAreProblemsNamingTheField) {
    const auto names = [](const std::vector<Problem>& problems) {
        std::string all;
        for (const Problem& p : problems) all += p.field + " ";
        return all;
    };
    Scenario s = basicScenario(2);
    LyapunovSettings settings;
    settings.exponents = 5;
    settings.transientPeriods = -1;
    settings.periods = 0;
    const std::string fields = names(validateLyapunov(s, settings));
    EXPECT_NE(fields.find("exponents"), std::string::npos) << fields;
    EXPECT_NE(fields.find("transient_periods"), std::string::npos) << fields;
    EXPECT_NE(fields.find("periods"), std::string::npos) << fields;
    LyapunovSettings all;
    all.exponents = 6000;  // the whole spectrum of n = 3000: 3.6e7 doubles of tangent vectors
    const std::vector<Problem> tooMany = validateLyapunov(basicScenario(3000), all);
    ASSERT_EQ(tooMany.size(), 1u) << names(tooMany);
    EXPECT_EQ(tooMany[0].field, "exponents");
    s.friction.enabled = true;  // runs, on the implicit path
    EXPECT_TRUE(validateLyapunov(s, LyapunovSettings{}).empty());
}

TEST(TangentSystem, JacobianEqualsFiniteDifferencesOfTheRightHandSide) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Chain c = uniformChain(4, 1.2, 0.7, 0.03);
    c.betaRight[1] = 0.2;
    const Friction f{true, 0.05, 3.0};
    const ChainDynamics d(c, Excitation{0.8, 1.1, 0.3}, f);
    const detail::TangentSystem system(d, 2);
    const std::size_t M = system.size();
    ASSERT_EQ(M, 8u * 3 + 1);
    std::vector<double> y(M), dfdt(M), plus(M), minus(M), yp, ym;
    for (double& v : y) v = u(rng);
    Eigen::MatrixXd J(M, M);
    const double tau = 0.9;
    system.jacobian(y, J, tau, dfdt);
    const double h = 1e-6;
    for (std::size_t col = 0; col <= M; ++col) {  // col = M: ∂/∂τ
        yp = y;
        ym = y;
        double tp = tau, tm = tau;
        if (col < M) {
            yp[col] += h;
            ym[col] -= h;
        } else {
            tp += h;
            tm -= h;
        }
        system(yp, plus, tp);
        system(ym, minus, tm);
        for (std::size_t r = 0; r < M; ++r) {
            const double numeric = (plus[r] - minus[r]) / (2 * h);
            const double analytic = col < M ? J(r, col) : dfdt[r];
            EXPECT_NEAR(analytic, numeric, 1e-7 * (1.0 + std::abs(numeric)))
                << "row " << r << " column " << col;
        }
    }
}

TEST(TangentSystem, TangentVectorsAreTangentProductsToTheLastBit) {
    // The system forms J's coefficients once per evaluation for all its vectors; each vector's
    // derivative is still tangentProduct's, bit for bit, with and without friction.
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Chain c = uniformChain(5, 1.1, 0.6, 0.04);
    c.betaLeft[2] = 0.3;
    c.gammaRight[3] = 0.07;
    for (const bool friction : {false, true}) {
        const ChainDynamics d(c, Excitation{0.7, 1.3, 0.2}, Friction{friction, 0.05, 3.0});
        const std::size_t m = d.stateSize(), vectors = 4;
        const detail::TangentSystem system(d, vectors);
        std::vector<double> y(system.size()), dydt(system.size()), single(m);
        for (double& v : y) v = u(rng);
        const double tau = 2.3;
        system(y, dydt, tau);
        for (std::size_t k = 1; k <= vectors; ++k) {
            tangentProduct(d, y.data(), tau, y.data() + k * m, single.data());
            for (std::size_t r = 0; r < m; ++r) {
                EXPECT_EQ(dydt[k * m + r], single[r]) << "vector " << k << " row " << r;
            }
        }
    }
}

TEST(TangentRosenbrock4, IsFourthOrderOnTheWholeSystem) {
    // One step's error against a tight dopri5 reference, at h and h/2: O(h⁵) (ratio 32; 41
    // here) with the exact Jacobian. An end-to-end run cannot see a wrong block (the step
    // control makes up for the lost order with more steps); the order shows it: without the
    // H_k blocks, their ∂/∂τ, the friction's curvature or the trace row the ratio is 3-4.
    namespace odeint = boost::numeric::odeint;
    Chain c = uniformChain(3, 1.0, 0.8, 0.03);
    const Friction f{true, 1.0, 5.0};
    const ChainDynamics d(c, Excitation{0.9, 1.2, 0.0}, f);
    const detail::TangentSystem system(d, 2);
    const detail::ChainKernel kernel(d);
    const detail::TangentRosenbrock4::System implicitSystem{&d, &kernel, &system, 2};
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<double> y0(system.size());
    for (double& v : y0) v = u(rng);
    const double tau = 0.4;
    const auto stepError = [&](double h) {
        std::vector<double> reference = y0;
        double dt = h / 50;
        odeint::integrate_adaptive(
            odeint::make_controlled(1e-14, 1e-14,
                                    odeint::runge_kutta_dopri5<std::vector<double>>()),
            system, reference, tau, tau + h, dt);
        detail::TangentRosenbrock4 stepper;
        std::vector<double> out(y0.size()), err(y0.size());
        stepper.do_step(implicitSystem, y0, tau, out, h, err);
        double worst = 0.0;
        for (std::size_t i = 6; i < y0.size(); ++i) {  // the tangent vectors and the trace
            worst = std::max(worst, std::abs(out[i] - reference[i]));
        }
        return worst;
    };
    const double coarse = stepError(0.04), fine = stepError(0.02);
    ASSERT_GT(fine, 1e-12);  // above the reference's own error
    EXPECT_GT(coarse / fine, 20.0) << coarse << " " << fine;
    EXPECT_LT(fine, 2e-6);  // 5.4e-7; 2.6e-5 or more with any block missing
}

TEST(Lyapunov, ImplicitPathForFrictionAgreesWithTheExplicitOneWhenFrictionIsZero) {
    Scenario s = singleOscillator(1.0, 0.3, 0.04, 0.4, 0.6);
    s.run.rtol = 1e-9;
    s.run.atol = 1e-11;
    LyapunovSettings settings;
    settings.exponents = 2;
    settings.transientPeriods = 50;
    settings.periods = 150;
    const LyapunovResult explicitRun = lyapunovExponents(s, settings);
    s.friction.enabled = true;
    s.friction.mu = 0.0;
    const LyapunovResult implicitRun = lyapunovExponents(s, settings);
    ASSERT_TRUE(explicitRun.finished && implicitRun.finished) << implicitRun.message;
    EXPECT_EQ(explicitRun.method, Method::Dopri5);
    EXPECT_EQ(implicitRun.method, Method::Rosenbrock4);
    for (std::size_t k = 0; k < 2; ++k) {
        EXPECT_NEAR(implicitRun.exponents[k], explicitRun.exponents[k], 1e-7) << k;
    }
}

TEST(Lyapunov, FrictionOscillatorAgreesWithAnIndependentComputation) {
    // u'' = −αu − βu³ − γu' − (2μ/π) arctan(η (u' + X_0')) + a0 Ω² cos Ωτ: the friction acts
    // on the absolute velocity X_1' = u' + X_0'. A periodic response, so both estimates are
    // deterministic; the sum of the exponents is ⟨trace J⟩, which friction makes vary.
    const double alpha = 1.0, beta = 0.3, gamma = 0.04, a0 = 0.4, Omega = 0.6;
    const double mu = 0.05, eta = 10.0;
    Scenario s = singleOscillator(alpha, beta, gamma, a0, Omega);
    s.friction = Friction{true, mu, eta};
    s.initialX = {a0};
    s.run.rtol = 1e-9;
    s.run.atol = 1e-11;
    LyapunovSettings settings;
    settings.exponents = 2;
    settings.transientPeriods = 100;
    settings.periods = 200;
    const LyapunovResult r = lyapunovExponents(s, settings);
    ASSERT_TRUE(r.finished) << r.message;
    const double c = 2.0 * mu / M_PI;
    const auto x0dot = [&](double t) { return -a0 * Omega * std::sin(Omega * t); };
    const Acceleration withFriction{
        [&](double x, double v, double t) {
            return -alpha * x - beta * x * x * x - gamma * v - c * std::atan(eta * (v + x0dot(t))) +
                   a0 * Omega * Omega * std::cos(Omega * t);
        },
        [&](double x, double, double) { return -alpha - 3.0 * beta * x * x; },
        [&](double, double v, double t) {
            const double ev = eta * (v + x0dot(t));
            return -gamma - c * eta / (1.0 + ev * ev);
        }};
    const std::array<double, 2> rk4 =
        benettinByFixedStepRk4(withFriction, Omega, 0.0, 0.0, 100, 200);
    // The multipliers are a complex pair: each finite-time estimate carries an O(1/τ) ripple
    // (5e-5 here) that depends on the tangent vectors' start; their sum has none.
    EXPECT_NEAR(r.exponents[0], rk4[0], 1e-4);
    EXPECT_NEAR(r.exponents[1], rk4[1], 1e-4);
    EXPECT_NEAR(r.exponents[0] + r.exponents[1], rk4[0] + rk4[1], 1e-7);
    EXPECT_NEAR(r.exponents[0] + r.exponents[1], r.traceJacobian, 1e-8);
    EXPECT_LT(r.traceJacobian, -gamma - 0.01);  // the friction's share of the damping
    EXPECT_LT(r.exponents[0], -gamma / 2);
}

TEST(Lyapunov, CancelStopsBeforeAccumulating) {
    std::atomic<bool> cancel{true};
    const LyapunovResult r = lyapunovExponents(ueda(), LyapunovSettings{}, &cancel);
    EXPECT_FALSE(r.finished);
    EXPECT_EQ(r.message, "cancelled");
}

TEST(Lyapunov, ProgressReportsEveryPeriodAndStopsWithACancel) {
    Scenario s = singleOscillator(1.0, 0.0, 0.1, 0.5, 0.7);
    LyapunovSettings settings;
    settings.transientPeriods = 3;
    settings.periods = 7;
    std::vector<int> done;
    const LyapunovResult r = lyapunovExponents(s, settings, nullptr, [&](int d, int total) {
        EXPECT_EQ(total, 10);
        done.push_back(d);
    });
    ASSERT_TRUE(r.finished) << r.message;
    ASSERT_EQ(done.size(), 10u);
    for (std::size_t k = 0; k < done.size(); ++k) EXPECT_EQ(done[k], int(k) + 1);
    // A cancel raised from the callback ends the run at the next period.
    std::atomic<bool> cancel{false};
    int calls = 0;
    const LyapunovResult stopped = lyapunovExponents(s, settings, &cancel, [&](int d, int) {
        ++calls;
        if (d == 5) cancel = true;
    });
    EXPECT_FALSE(stopped.finished);
    EXPECT_EQ(calls, 5);
    EXPECT_EQ(stopped.periods, 2);
}

TEST(Lyapunov, SummaryJsonAndConvergenceCsvHoldTheResult) {
    const double gamma = 0.1;
    Scenario s = singleOscillator(1.0, 0.0, gamma, 0.5, 0.7);
    LyapunovSettings settings;
    settings.exponents = 2;
    settings.transientPeriods = 4;
    settings.periods = 50;
    const LyapunovResult r = lyapunovExponents(s, settings);
    ASSERT_TRUE(r.finished) << r.message;
    const nlohmann::json j = lyapunovSummaryToJson(s, settings, r);
    EXPECT_EQ(j["lyapunov_exponents"].get<std::vector<double>>(), r.exponents);
    EXPECT_NEAR(j["sum"].get<double>(), -gamma, 1e-8);
    EXPECT_NEAR(j["trace_jacobian"].get<double>(), -gamma, 1e-12);
    EXPECT_EQ(j["verdict"], "regular");
    EXPECT_EQ(j["periods"], 50);
    EXPECT_EQ(j["transient_periods"], 4);
    EXPECT_EQ(j["convergence"].size(), 2u);
    EXPECT_EQ(j["solver"]["method"], "dopri5");
    EXPECT_FALSE(j.contains("message"));
    std::istringstream csv(lyapunovConvergenceCsv(s, settings, r));
    std::string line;
    std::getline(csv, line);
    EXPECT_EQ(line, "p,tau,lambda_1,lambda_2");
    int rows = 0;
    std::string last;
    while (std::getline(csv, line)) {
        ++rows;
        last = line;
    }
    EXPECT_EQ(rows, 50);
    double p = 0, tau = 0, l1 = 0, l2 = 0;
    char comma = 0;
    std::istringstream(last) >> p >> comma >> tau >> comma >> l1 >> comma >> l2;
    EXPECT_EQ(p, 50);
    EXPECT_NEAR(tau, 54 * 2 * M_PI / 0.7, 1e-9);
    EXPECT_DOUBLE_EQ(l1, r.exponents[0]);
    EXPECT_DOUBLE_EQ(l2, r.exponents[1]);
}

TEST(LyapunovVerdict, ThresholdAndBand) {
    EXPECT_EQ(classifyByLargestExponent(0.1), LyapunovVerdict::Chaotic);
    EXPECT_EQ(classifyByLargestExponent(-0.02), LyapunovVerdict::Regular);
    EXPECT_EQ(classifyByLargestExponent(0.0), LyapunovVerdict::Regular);
    EXPECT_EQ(classifyByLargestExponent(0.0, 0.002), LyapunovVerdict::Undecided);
    EXPECT_EQ(classifyByLargestExponent(0.004, 0.002), LyapunovVerdict::Chaotic);
    EXPECT_EQ(classifyByLargestExponent(0.002, 0.002), LyapunovVerdict::Undecided);
    EXPECT_EQ(classifyByLargestExponent(0.02, 0.0, 0.05), LyapunovVerdict::Regular);
    EXPECT_EQ(classifyByLargestExponent(std::nan("")), LyapunovVerdict::Undecided);
    EXPECT_STREQ(lyapunovVerdictName(LyapunovVerdict::Chaotic), "chaotic");
}

}  // namespace
}  // namespace chainlab
