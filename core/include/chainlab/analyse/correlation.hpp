// Cross-correlation as a measure of synchronization (Eqs. 39–40, SPEC §7):
//   r_ij(Δτ_J) = (1/N) Σ_I X_i(τ_I) X_j(τ_I − Δτ_J),  Δτ_J = J h, 0 ≤ Δτ_J < T,
// summed over the N samples of a steady-state window of whole periods; X_j is the delayed
// signal. Normalised by N (the mean product), which the paper does not state: its printed
// r_max values are about 2/3 of these, its Δτ_max values agree. Δτ_max = argmax/T in [0, 1),
// refined by a parabola through the three samples around the maximum.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace chainlab {

struct CorrelationCurve {
    std::vector<double> shift;  // Δτ_J / T, J = 0..lags-1
    std::vector<double> r;      // r_ij(Δτ_J)
    double dtauMax = 0.0;       // in [0, 1)
    double rMax = 0.0;
};

// xi, xj: series of equal length `count` on one grid. The window is the last `windowSamples`
// samples of xi; the delayed xj needs `lags - 1` samples before it (count ≥ windowSamples +
// lags − 1). lags = samples per period.
CorrelationCurve crossCorrelation(const double* xi, const double* xj, std::size_t count,
                                  std::size_t windowSamples, std::size_t lags);

enum class Regime { InPhase, AntiPhase, Neither };
const char* regimeName(Regime regime);  // "in-phase", "anti-phase", "neither"

// In-phase when Δτ_max is within 0.2 of 0 or 1, anti-phase when within 0.2 of 0.5.
Regime classifyShift(double dtauMax);

}  // namespace chainlab
