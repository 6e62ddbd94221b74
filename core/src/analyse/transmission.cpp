#include "chainlab/analyse/transmission.hpp"

#include <algorithm>
#include <cmath>

namespace chainlab {

Transmission transmissionAlongChain(const std::vector<double>& amplitude) {
    Transmission t;
    t.amplitude = amplitude;
    const std::size_t n = amplitude.size();
    if (n == 0) return t;
    const double largest = *std::max_element(amplitude.begin(), amplitude.end());
    if (!(largest > 0.0) || !std::isfinite(largest)) return t;
    const std::size_t half = (n + 1) / 2;
    std::size_t count = 0;
    // The decay next to the drive: up to where the profile stops falling (beyond it a standing
    // wave, the free end's reflection or what is left of a transient sets the amplitude).
    while (count < half && amplitude[count] >= kTransmissionFloor * largest &&
           (count == 0 || amplitude[count] < amplitude[count - 1])) {
        ++count;
    }
    if (count < 3) return t;
    // Least squares of y = ln A_i against x = i, centred for accuracy.
    const double meanX = 0.5 * static_cast<double>(count + 1);
    double meanY = 0.0;
    for (std::size_t k = 0; k < count; ++k) meanY += std::log(amplitude[k]);
    meanY /= static_cast<double>(count);
    double sxy = 0.0, sxx = 0.0;
    for (std::size_t k = 0; k < count; ++k) {
        const double dx = static_cast<double>(k + 1) - meanX;
        sxy += dx * (std::log(amplitude[k]) - meanY);
        sxx += dx * dx;
    }
    const double slope = sxy / sxx;
    t.decayPerOscillator = -slope;
    t.fitFirst = 1;
    t.fitLast = count;
    if (slope < 0.0) t.penetrationDepth = -1.0 / slope;
    return t;
}

Transmission transmissionAlongChain(const SteadyStateSummary& summary) {
    std::vector<double> amplitude;
    amplitude.reserve(summary.oscillators.size());
    for (const OscillatorSummary& o : summary.oscillators) amplitude.push_back(o.harmonicAmplitude);
    return transmissionAlongChain(amplitude);
}

std::complex<double> uniformChainPropagation(double alpha, double gamma, double Omega) {
    using cd = std::complex<double>;
    const cd link(alpha, Omega * gamma);
    const cd half = 1.0 - Omega * Omega / (2.0 * link);  // λ + 1/λ = 2·half
    const cd root = std::sqrt(half * half - 1.0);
    const cd a = half + root, b = half - root;  // a·b = 1
    return std::abs(a) <= std::abs(b) ? a : b;
}

std::vector<std::complex<double>> uniformChainTransmission(std::size_t n, double alpha,
                                                           double gamma, double a0, double Omega) {
    using cd = std::complex<double>;
    const cd lambda = uniformChainPropagation(alpha, gamma, Omega);
    const auto N = static_cast<double>(n);
    const cd denominator = 1.0 + std::pow(lambda, 2.0 * N);
    std::vector<cd> Z(n);
    for (std::size_t i = 1; i <= n; ++i) {
        const auto k = static_cast<double>(i);
        Z[i - 1] = a0 * (std::pow(lambda, k) + std::pow(lambda, 2.0 * N - k)) / denominator;
    }
    return Z;
}

}  // namespace chainlab
