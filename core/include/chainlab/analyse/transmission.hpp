// Transmission of the excitation along the chain (the paper's Fig. 14, X_n against n): the
// steady-state amplitude A_i of X_i at the excitation frequency (the first harmonic of the
// analysis window, the wave that the drive sends along the chain; exact for a linear chain,
// free of the grid's peak sampling error) against i, and its penetration depth, the e-folding
// length in oscillators ℓ of a least-squares fit ln A_i ≈ c − i/ℓ.
//
// The closed form it is checked against: for the uniform linear chain of SPEC §3 (β = 0, every
// link α, γ; the last link doubled) the steady state is exactly
//   Z_i = a0 (λ^i + λ^{2n−i}) / (1 + λ^{2n}),  λ + 1/λ = 2 − Ω²/(α + iΩγ), |λ| < 1,
// since the doubled last link mirrors the chain about i = n and X_0 = a0 closes the first
// equation. Undamped and above the pass band (Ω > 2√α), λ = −e^{−κ} with κ = acosh(Ω²/(2α) − 1):
// evanescent decay, ℓ = 1/κ.
#pragma once

#include <complex>
#include <cstddef>
#include <optional>
#include <vector>

#include "chainlab/analyse/analysis.hpp"

namespace chainlab {

struct Transmission {
    std::vector<double> amplitude;  // A_i, i = 1..n at index i−1 (first harmonic at Ω)
    // ℓ, when the fitted amplitude decays along the chain; nullopt when it does not (in the pass
    // band without damping) or too few oscillators are above the floor.
    std::optional<double> penetrationDepth;
    double decayPerOscillator = 0.0;        // −slope of the fit: ln A_{i+1} − ln A_i on average
    std::size_t fitFirst = 0, fitLast = 0;  // the oscillators fitted (1-based; 0 when no fit)
};

// The fit's range: from i = 1 while the amplitude falls, within the first half of the chain (the
// free end's reflection bends the profile near i = n), stopping before the first amplitude under
// kTransmissionFloor times the largest (below it the amplitudes are the integration's noise). At
// least three oscillators.
constexpr double kTransmissionFloor = 1e-6;

Transmission transmissionAlongChain(const std::vector<double>& amplitude);
Transmission transmissionAlongChain(const SteadyStateSummary& summary);

// λ of the uniform chain (|λ| ≤ 1) and its exact steady-state amplitudes Z_i, i = 1..n.
std::complex<double> uniformChainPropagation(double alpha, double gamma, double Omega);
std::vector<std::complex<double>> uniformChainTransmission(std::size_t n, double alpha,
                                                           double gamma, double a0, double Omega);

}  // namespace chainlab
