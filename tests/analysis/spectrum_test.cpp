// Amplitude spectra: exact amplitudes of synthetic harmonics, a linear chain's single line at Ω
// against the linear response of modes.hpp, and a Duffing oscillator's third harmonic against
// first-order harmonic balance.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>

#include <Eigen/Dense>

#include "chainlab/analyse/spectrum.hpp"
#include "chainlab/model/dynamics.hpp"
#include "chainlab/model/modes.hpp"
#include "one_oscillator.hpp"

namespace chainlab {
namespace {

SeriesWindow syntheticWindow(int samplesPerPeriod, int periods, double Omega,
                             const std::vector<std::function<double(double)>>& signals) {
    SeriesWindow w;
    const double h = 2.0 * M_PI / Omega / samplesPerPeriod;
    w.h = h;
    const int N = samplesPerPeriod * periods + 7;  // extra leading samples are skipped
    w.X.assign(signals.size() + 1, {});
    for (int k = -7; k < N - 7; ++k) {
        const double tau = k * h;
        w.tau.push_back(tau);
        w.X[0].push_back(std::cos(Omega * tau));
        for (std::size_t i = 0; i < signals.size(); ++i) w.X[i + 1].push_back(signals[i](tau));
    }
    return w;
}

TEST(AmplitudeSpectrum, BinFrequencyComponentsGiveTheirAmplitudesExactly) {
    const double W = 1.7;
    const int S = 64, P = 8;
    const SeriesWindow w = syntheticWindow(
        S, P, W,
        {[&](double t) { return 0.3 + 1.25 * std::cos(W * t + 0.4) + 0.05 * std::sin(3 * W * t); },
         [&](double t) {
             return 0.7 * std::cos(W * t / 2 - 1.0) + 0.2 * std::cos(S * W / 2 * t);
         }});
    const AmplitudeSpectrum s = amplitudeSpectrum(w, S, P, W);
    ASSERT_EQ(s.bins(), std::size_t(S * P / 2 + 1));
    EXPECT_DOUBLE_EQ(s.omega[P], W);
    EXPECT_NEAR(s.omega[1], W / P, 1e-15);
    EXPECT_NEAR(s.harmonic(0, 0), 0.3, 1e-13);
    EXPECT_NEAR(s.harmonic(0, 1), 1.25, 1e-13);
    EXPECT_NEAR(s.harmonic(0, 3), 0.05, 1e-13);
    EXPECT_NEAR(s.amplitude[1][P / 2], 0.7, 1e-13);  // the subharmonic Ω/2
    EXPECT_NEAR(s.amplitude[1].back(), 0.2, 1e-13);  // Nyquist, unpaired
    EXPECT_EQ(s.harmonic(0, S), 0.0);                // above Nyquist
    for (std::size_t k = 0; k < s.bins(); ++k) {
        if (k == 0 || k == std::size_t(P) || k == std::size_t(3 * P)) continue;
        EXPECT_LT(s.amplitude[0][k], 1e-13) << "bin " << k;
    }
    const std::vector<SpectralPeak> peaks = spectralPeaks(s, 0);
    ASSERT_EQ(peaks.size(), 2u);  // DC is not a peak
    EXPECT_DOUBLE_EQ(peaks[0].harmonic, 1.0);
    EXPECT_TRUE(peaks[0].isHarmonic);
    EXPECT_DOUBLE_EQ(peaks[1].harmonic, 3.0);
    const std::vector<SpectralPeak> sub = spectralPeaks(s, 1);
    ASSERT_FALSE(sub.empty());
    EXPECT_DOUBLE_EQ(sub[0].harmonic, 0.5);
    EXPECT_FALSE(sub[0].isHarmonic);
}

TEST(AmplitudeSpectrum, TooShortAWindowGivesNoBins) {
    const SeriesWindow w = syntheticWindow(16, 2, 1.0, {[](double t) { return std::cos(t); }});
    EXPECT_EQ(amplitudeSpectrum(w, 16, 3, 1.0).bins(), 0u);
    EXPECT_EQ(amplitudeSpectrum(w, 16, 0, 1.0).bins(), 0u);
}

TEST(SpectrumRun, LinearChainIsOneLineAtOmegaWithTheLinearResponseAmplitude) {
    Scenario s = basicScenario(3);
    s.chain.beta = 0.0;
    s.chain.gamma = 0.1;
    s.excitation.a0 = 0.5;
    s.excitation.Omega = 1.3;
    s.run.samplesPerPeriod = 64;
    s.run.rtol = 1e-11;
    s.run.atol = 1e-13;
    s.run.method = Method::Dop853;
    // Long enough for the free oscillation to decay below 1e-12 of its start, at the slowest
    // decay rate: minus the largest real part of J's eigenvalues.
    const Chain chain = s.buildChain();
    const ChainDynamics d(chain, s.excitation, s.friction);
    std::vector<double> y(6, 0.0), J(36), dfdt(6);
    d.jacobian(y.data(), 0.0, J.data(), dfdt.data());
    const Eigen::Map<Eigen::Matrix<double, 6, 6, Eigen::RowMajor>> A(J.data());
    const double slowestDecay = -Eigen::Matrix<double, 6, 6>(A).eigenvalues().real().maxCoeff();
    ASSERT_GT(slowestDecay, 0.01);
    SpectrumSettings settings;
    settings.periods = 16;
    settings.transientPeriods =
        static_cast<int>(std::ceil(std::log(1e12) / slowestDecay / s.excitation.period()));
    const SpectrumRun run = runSpectrum(s, settings);
    ASSERT_TRUE(run.finished) << run.message;
    const std::vector<std::complex<double>> Z = linearResponse(chain, 0.5, 1.3);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_NEAR(run.spectrum.harmonic(i, 1), std::abs(Z[i]), 1e-9) << "X" << i + 1;
        for (std::size_t k = 0; k < run.spectrum.bins(); ++k) {
            if (k == std::size_t(settings.periods)) continue;
            EXPECT_LT(run.spectrum.amplitude[i][k], 1e-9) << "X" << i + 1 << " bin " << k;
        }
    }
}

TEST(SpectrumRun, DuffingOscillatorShowsItsThirdHarmonic) {
    // u = X_1 − X_0 obeys u'' + γu' + αu + βu³ = a0 Ω² cos Ωτ. To first order in β, the
    // fundamental u ≈ A cos(Ωτ + φ) drives the third harmonic through βA³/4 cos 3(Ωτ + φ):
    // amplitude βA³ / (4 |α − 9Ω² + 3iγΩ|). X_0 has no 3Ω part, so X_1's 3Ω line is u's.
    const double alpha = 1.0, beta = 0.005, gamma = 0.05, a0 = 3.0, Omega = 0.5;
    Scenario s = oneOscillatorScenario(alpha, beta, gamma, a0, Omega);
    s.initialX = {a0};
    s.run.samplesPerPeriod = 128;
    s.run.rtol = 1e-11;
    s.run.atol = 1e-13;
    SpectrumSettings settings;
    settings.transientPeriods = 150;  // e^{−γτ/2} over 150 periods: 1e-13
    settings.periods = 10;
    const SpectrumRun run = runSpectrum(s, settings);
    ASSERT_TRUE(run.finished) << run.message;
    const AmplitudeSpectrum& sp = run.spectrum;
    // u's fundamental amplitude A from first-order harmonic balance:
    // |α − Ω² + (3/4)βA² + iγΩ| A = a0 Ω², by fixed-point iteration.
    double A = a0 * Omega * Omega / (alpha - Omega * Omega);
    for (int it = 0; it < 100; ++it) {
        A = a0 * Omega * Omega /
            std::abs(
                std::complex<double>(alpha - Omega * Omega + 0.75 * beta * A * A, gamma * Omega));
    }
    const double third =
        beta * A * A * A /
        (4.0 * std::abs(std::complex<double>(alpha - 9 * Omega * Omega, 3 * gamma * Omega)));
    // The estimate's relative error is O(βA²): 2.3 % at β = 0.02, 0.6 % here.
    EXPECT_NEAR(sp.harmonic(0, 3), third, 0.015 * third);
    EXPECT_GT(sp.harmonic(0, 3), 5e-4);
    // The cubic is odd: no even harmonics, and the fifth is of order β² below.
    EXPECT_LT(sp.harmonic(0, 2), 1e-9);
    EXPECT_LT(sp.harmonic(0, 4), 1e-9);
    EXPECT_LT(sp.harmonic(0, 5), 0.01 * sp.harmonic(0, 3));
    const std::vector<SpectralPeak> peaks = spectralPeaks(sp, 0, 1e-4);
    ASSERT_GE(peaks.size(), 2u);
    EXPECT_DOUBLE_EQ(peaks[0].harmonic, 1.0);
    EXPECT_DOUBLE_EQ(peaks[1].harmonic, 3.0);
    EXPECT_TRUE(peaks[1].isHarmonic);
}

TEST(SpectrumRun, BadSettingsNameTheField) {
    SpectrumSettings settings;
    settings.periods = 0;
    settings.transientPeriods = -2;
    const SpectrumRun run = runSpectrum(basicScenario(2), settings);
    EXPECT_FALSE(run.finished);
    EXPECT_NE(run.message.find("periods"), std::string::npos);
    EXPECT_NE(run.message.find("transient_periods"), std::string::npos);
}

}  // namespace
}  // namespace chainlab
