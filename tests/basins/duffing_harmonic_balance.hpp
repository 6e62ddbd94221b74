// The single Duffing oscillator of the basin tests (tests/analysis/one_oscillator.hpp) and its
// harmonic balance: u = X_1 − X_0 ≈ A cos(Ωτ − θ) in u'' + γu' + αu + βu³ = a0 Ω² cos Ωτ gives
//   [(α − Ω² + ¾βA²)² + (γΩ)²] A² = (a0 Ω²)²,
// a cubic in s = A²: b² s³ + 2db s² + (d² + γ²Ω²) s − a0²Ω⁴ = 0 with b = ¾β, d = α − Ω². Inside
// the bistable band (folds Ω ≈ 1.0823 and 1.1718 for the values below) it has three positive
// roots: the largest and smallest are the stable branches, the middle one the saddle.
#pragma once

#include <cmath>
#include <vector>

#include "analysis/one_oscillator.hpp"
#include "chainlab/analyse/attractor.hpp"

namespace chainlab::testing {

constexpr double kDuffingAlpha = 1.0, kDuffingBeta = 1.0, kDuffingGamma = 0.05, kDuffingA0 = 0.03;

inline Scenario duffingOscillator(double Omega) {
    return oneOscillatorScenario(kDuffingAlpha, kDuffingBeta, kDuffingGamma, kDuffingA0, Omega);
}

inline double harmonicBalanceCubic(double Omega, double s) {
    const double b = 0.75 * kDuffingBeta, d = kDuffingAlpha - Omega * Omega;
    const double g = kDuffingGamma * Omega, f = kDuffingA0 * Omega * Omega;
    return ((b * s + d) * (b * s + d) + g * g) * s - f * f;
}

// The harmonic-balance amplitudes A, ascending: one outside the band, three inside.
inline std::vector<double> harmonicBalanceAmplitudes(double Omega) {
    std::vector<double> amplitudes;
    const double top = 4.0, step = 1e-5;  // s = A² up to 4: far above the resonance's peak
    for (double s = step; s < top; s += step) {
        const double lo = harmonicBalanceCubic(Omega, s - step);
        const double hi = harmonicBalanceCubic(Omega, s);
        if ((lo > 0) == (hi > 0)) continue;
        double a = s - step, b = s;
        for (int k = 0; k < 80; ++k) {
            const double mid = 0.5 * (a + b);
            ((harmonicBalanceCubic(Omega, mid) > 0) == (lo > 0) ? a : b) = mid;
        }
        amplitudes.push_back(std::sqrt(0.5 * (a + b)));
    }
    return amplitudes;
}

// The amplitude of u on a period-1 attractor from its section point at τ = kT, where the
// exciter X_0 = a0 cos Ωτ is at a0 with X_0' = 0: A = sqrt(u² + (u'/Ω)²) for a harmonic u.
inline double sectionAmplitude(const Attractor& attractor, double Omega) {
    const double u = attractor.cycle.at(0) - kDuffingA0, du = attractor.cycle.at(1);
    return std::hypot(u, du / Omega);
}

}  // namespace chainlab::testing
