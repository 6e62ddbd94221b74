// Excitation frequencies predicted by the averaged equations for the synchronous states
// (Section 3.2): in-phase Ω^(1) → 0 (Eq. 26); anti-phase per oscillator, Eq. 29:
//   Ω = sqrt(2) sqrt(α_{i,i-1} + α_{i,i+1} + 3 a0² (β_{i,i-1} + β_{i,i+1})),
// which for the uniform chain (SPEC §3) is Eq. 35: Ω^(2) = 2 sqrt(α + 3 a0² β).
#pragma once

#include <vector>

#include "chainlab/model/model.hpp"

namespace chainlab {

constexpr double kInPhasePrediction = 0.0;  // Eq. 35, Ω^(1)

double antiPhasePredictionUniform(double alpha, double beta, double a0);  // Eq. 35
std::vector<double> antiPhasePredictions(const Chain& chain, double a0);  // Eq. 29, per i

// The anti-phase prediction of a scenario: Eq. 35 for a uniform chain, otherwise the mean of
// the Eq. 29 values (they coincide only when Eq. 30 holds).
double antiPhasePrediction(const Scenario& scenario);

}  // namespace chainlab
