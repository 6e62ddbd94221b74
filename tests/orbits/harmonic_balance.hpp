// Harmonic balance of the single Duffing oscillator of the analysis tests (one_oscillator.hpp):
// u = X_1 − X_0 obeys u'' + γu' + αu + βu³ = F cos Ωτ with F = a0 Ω², and u ≈ A cos(Ωτ − θ)
// gives (α − Ω² + ¾βA²) A = F cos θ, γΩ A = F sin θ, so s = A² solves the cubic
// b² s³ + 2db s² + (d² + γ²Ω²) s − F² = 0 (b = ¾β, d = α − Ω²). Three real roots inside the
// bistable band, whose edges (the folds) are the zeros of the cubic's discriminant.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "chainlab/integrate/flow_map.hpp"
#include "chainlab/nonlinear/periodic_orbit.hpp"

namespace chainlab {

struct HarmonicBalanceDuffing {
    double alpha = 1.0, beta = 1.0, gamma = 0.05, a0 = 0.03;  // bifurcation_test.cpp's case

    double cubic(double s, double Omega) const {
        const double b = 0.75 * beta, d = alpha - Omega * Omega, F = a0 * Omega * Omega;
        return ((b * b * s + 2 * d * b) * s + d * d + gamma * gamma * Omega * Omega) * s - F * F;
    }

    double discriminant(double Omega) const {
        const double b = 0.75 * beta, d = alpha - Omega * Omega;
        const double c3 = b * b, c2 = 2 * d * b, c1 = d * d + std::pow(gamma * Omega, 2);
        const double c0 = -std::pow(a0 * Omega * Omega, 2);
        return 18 * c3 * c2 * c1 * c0 - 4 * std::pow(c2, 3) * c0 + c2 * c2 * c1 * c1 -
               4 * c3 * std::pow(c1, 3) - 27 * c3 * c3 * c0 * c0;
    }

    // The band's edges above Ω = sqrt(α): the lower and the upper fold.
    std::vector<double> folds() const {
        std::vector<double> edges;
        const double step = 1e-4;
        for (double W = std::sqrt(alpha) + step; W < 2.0 * std::sqrt(alpha); W += step) {
            if ((discriminant(W - step) > 0) != (discriminant(W) > 0)) {
                double lo = W - step, hi = W;
                for (int k = 0; k < 60; ++k) {
                    const double mid = (lo + hi) / 2;
                    ((discriminant(mid) > 0) == (discriminant(lo) > 0) ? lo : hi) = mid;
                }
                edges.push_back(lo);
            }
        }
        return edges;
    }

    // The real amplitudes A at Ω, ascending (sign changes of the cubic on a fine grid, bisected).
    std::vector<double> amplitudes(double Omega) const {
        std::vector<double> roots;
        const double top = 4.0, step = 1e-5;
        for (double s = step; s < top; s += step) {
            if ((cubic(s - step, Omega) > 0) != (cubic(s, Omega) > 0)) {
                double lo = s - step, hi = s;
                for (int k = 0; k < 60; ++k) {
                    const double mid = (lo + hi) / 2;
                    ((cubic(mid, Omega) > 0) == (cubic(lo, Omega) > 0) ? lo : hi) = mid;
                }
                roots.push_back(std::sqrt(lo));
            }
        }
        return roots;
    }

    // The state [X_1, V_1] at τ = 0 of the harmonic u = A cos(Ωτ − θ) plus X_0 = a0 cos Ωτ.
    std::vector<double> guess(const Scenario& s, double A) const {
        const double Omega = s.excitation.Omega;
        const double theta =
            std::atan2(gamma * Omega * A, (alpha - Omega * Omega + 0.75 * beta * A * A) * A);
        return {A * std::cos(theta) + a0, A * Omega * std::sin(theta)};
    }

    // Half the range of u = X_1 − X_0 over the orbit.
    double relativeAmplitude(const Scenario& s, const PeriodicOrbit& orbit) const {
        const ChainDynamics dynamics(s.buildChain(), s.excitation, s.friction);
        const int samples = 256;
        const double h = orbit.period / samples;
        std::vector<double> y = orbit.state;
        double lo = y[0] - dynamics.exciterPosition(0.0), hi = lo;
        for (int k = 1; k < samples; ++k) {
            y = flowMap(dynamics, y, (k - 1) * h, k * h, false).state;
            const double u = y.at(0) - dynamics.exciterPosition(k * h);
            lo = std::min(lo, u);
            hi = std::max(hi, u);
        }
        return 0.5 * (hi - lo);
    }
};

}  // namespace chainlab
