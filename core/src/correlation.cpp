#include "chainlab/correlation.hpp"

#include <algorithm>
#include <cmath>

namespace chainlab {

CorrelationCurve crossCorrelation(const double* xi, const double* xj, std::size_t count,
                                  std::size_t windowSamples, std::size_t lags) {
    CorrelationCurve curve;
    if (lags == 0 || windowSamples == 0 || count < windowSamples + lags - 1) return curve;
    const std::size_t first = count - windowSamples;
    curve.shift.resize(lags);
    curve.r.resize(lags);
    const double norm = 1.0 / static_cast<double>(windowSamples);
    for (std::size_t J = 0; J < lags; ++J) {
        const double* a = xi + first;
        const double* b = xj + first - J;
        double sum = 0.0;
        for (std::size_t I = 0; I < windowSamples; ++I) sum += a[I] * b[I];
        curve.shift[J] = static_cast<double>(J) / static_cast<double>(lags);
        curve.r[J] = sum * norm;
    }
    const auto best = static_cast<std::size_t>(
        std::max_element(curve.r.begin(), curve.r.end()) - curve.r.begin());
    // r is periodic in the lag over one period of a periodic steady state: refine the maximum
    // with a parabola through its cyclic neighbours.
    const double left = curve.r[(best + lags - 1) % lags];
    const double centre = curve.r[best];
    const double right = curve.r[(best + 1) % lags];
    const double curvature = left - 2.0 * centre + right;
    double offset = 0.0;
    if (lags >= 3 && curvature < 0.0) {
        offset = std::clamp(0.5 * (left - right) / curvature, -0.5, 0.5);
    }
    double shift = (static_cast<double>(best) + offset) / static_cast<double>(lags);
    shift -= std::floor(shift);
    if (shift >= 1.0) shift = 0.0;
    curve.dtauMax = shift;
    // Height of that parabola's vertex.
    curve.rMax = offset != 0.0 ? centre - 0.125 * (left - right) * (left - right) / curvature
                               : centre;
    return curve;
}

const char* regimeName(Regime regime) {
    switch (regime) {
        case Regime::InPhase: return "in-phase";
        case Regime::AntiPhase: return "anti-phase";
        case Regime::Neither: return "neither";
    }
    return "neither";
}

Regime classifyShift(double dtauMax) {
    const double fromZero = std::min(dtauMax, 1.0 - dtauMax);  // cyclic distance to 0 ≡ 1
    if (fromZero < 0.2) return Regime::InPhase;
    if (std::fabs(dtauMax - 0.5) < 0.2) return Regime::AntiPhase;
    return Regime::Neither;
}

}  // namespace chainlab
