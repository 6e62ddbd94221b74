// Linear chain (β = 0, no friction): the stiffness matrix K of SPEC §4 (K_ii = ω_i²,
// K_{i,i±1} = −α_{i,i±1}), natural frequencies Ω_k = sqrt(eig K) with mode shapes, and the
// damped steady-state response to X_0 = a0 cos(Ωτ) for any n — the complex solve that
// generalises Eqs. 36–37: (K − Ω² I + iΩ G) Z = (α_{1,0} + iΩ γ_{1,0}) a0 e_1, X_i = Re(Z_i e^{iΩτ}).
#pragma once

#include <complex>
#include <vector>

#include <Eigen/Dense>

#include "chainlab/model.hpp"

namespace chainlab {

Eigen::MatrixXd stiffnessMatrix(const Chain& chain);
Eigen::MatrixXd dampingMatrix(const Chain& chain);

struct NaturalModes {
    std::vector<double> frequencies;           // ascending Ω_1 < … < Ω_n
    std::vector<std::vector<double>> shapes;   // shapes[k][i]: mode k, oscillator i; max |·| = 1
};

// K is not symmetric in general but is similar to a symmetric tridiagonal matrix whenever
// α_{i,i+1} α_{i+1,i} > 0 (every physical chain): that path is used, with a general
// eigen-solver as the fallback.
NaturalModes naturalModes(const Chain& chain);

// Complex amplitudes Z_i (i = 1..n) of the linear damped steady state at excitation Ω.
std::vector<std::complex<double>> linearResponse(const Chain& chain, double a0, double Omega);

struct ResponseCurve {
    std::vector<double> Omega;                 // excitation frequencies
    std::vector<std::vector<double>> amplitude;  // amplitude[i][k] = |Z_i(Ω_k)|
    std::vector<std::vector<double>> phase;      // arg Z_i(Ω_k) in (−π, π]
};
ResponseCurve linearResponseCurve(const Chain& chain, double a0, double OmegaFrom,
                                  double OmegaTo, int points);

}  // namespace chainlab
