// Linear chain (β = 0, no friction): the stiffness matrix K of SPEC §4 (K_ii = ω_i²,
// K_{i,i±1} = −α_{i,i±1}), natural frequencies Ω_k = sqrt(eig K) with mode shapes, and the
// damped steady-state response to X_0 = a0 cos(Ωτ) for any n — the complex solve that
// generalises Eqs. 36–37: (K − Ω² I + iΩ G) Z = (α_{1,0} + iΩ γ_{1,0}) a0 e_1, X_i = Re(Z_i
// e^{iΩτ}).
#pragma once

#include <complex>
#include <vector>

#include <Eigen/Dense>

#include "chainlab/model/model.hpp"

namespace chainlab {

Eigen::MatrixXd stiffnessMatrix(const Chain& chain);
Eigen::MatrixXd dampingMatrix(const Chain& chain);

struct NaturalModes {
    std::vector<double> frequencies;          // ascending Ω_1 < … < Ω_n
    std::vector<std::vector<double>> shapes;  // shapes[k][i]: mode k, oscillator i; max |·| = 1
};

// K is not symmetric in general but is similar to a symmetric tridiagonal matrix whenever
// α_{i,i+1} α_{i+1,i} > 0 (every physical chain): that path is used, with a general
// eigen-solver as the fallback.
NaturalModes naturalModes(const Chain& chain);

// The frequencies alone, for long chains: the symmetric tridiagonal form's QR iteration without
// eigenvectors, O(n) memory (O(n²) time); ascending. The dense fallback (a link with
// α_{i,i+1} α_{i+1,i} < 0) is O(n²) in memory.
std::vector<double> naturalFrequencies(const Chain& chain);

// Ω_k, k = 1 the lowest .. n, by Sturm bisection on the symmetric tridiagonal form: O(n) memory
// and O(n) per bisection step, to the last bits. Needs α_{i,i+1} α_{i+1,i} ≥ 0 for every link
// (NaN otherwise, or for k outside 1..n).
double naturalFrequency(const Chain& chain, std::size_t k);

// Ω_1 by Sturm bisection, else (a link with a negative product) the lowest of
// naturalFrequencies; NaN for an empty chain.
double lowestNaturalFrequency(const Chain& chain);

// Up to this many oscillators the mode shapes (n × n numbers) are computed by default: the
// modes command and the Modes tab give frequencies alone beyond it unless asked.
constexpr std::size_t kDenseModeShapesLimit = 2000;

// Complex amplitudes Z_i (i = 1..n) of the linear damped steady state at excitation Ω.
std::vector<std::complex<double>> linearResponse(const Chain& chain, double a0, double Omega);

struct ResponseCurve {
    std::vector<double> Omega;                   // excitation frequencies
    std::vector<std::vector<double>> amplitude;  // amplitude[i][k] = |Z_i(Ω_k)|
    std::vector<std::vector<double>> phase;      // arg Z_i(Ω_k) in (−π, π]
};
ResponseCurve linearResponseCurve(const Chain& chain, double a0, double OmegaFrom, double OmegaTo,
                                  int points);
// The same for some oscillators only (1-based; amplitude[k] and phase[k] of oscillators[k]):
// O(points × oscillators) memory, for the curves a long chain's plot shows.
ResponseCurve linearResponseCurve(const Chain& chain, double a0, double OmegaFrom, double OmegaTo,
                                  int points, const std::vector<std::size_t>& oscillators);

}  // namespace chainlab
