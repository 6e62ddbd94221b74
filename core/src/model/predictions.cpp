#include "chainlab/model/predictions.hpp"

#include <cmath>
#include <numeric>

namespace chainlab {

double antiPhasePredictionUniform(double alpha, double beta, double a0) {
    return 2.0 * std::sqrt(alpha + 3.0 * a0 * a0 * beta);
}

std::vector<double> antiPhasePredictions(const Chain& c, double a0) {
    std::vector<double> omega(c.size());
    for (std::size_t i = 0; i < c.size(); ++i) {
        const double alphaSum = c.alphaLeft[i] + c.alphaRight[i];
        const double betaSum = c.betaLeft[i] + c.betaRight[i];
        omega[i] = std::sqrt(2.0) * std::sqrt(alphaSum + 3.0 * a0 * a0 * betaSum);
    }
    return omega;
}

double antiPhasePrediction(const Scenario& s) {
    if (s.chain.kind == ChainKind::Uniform) {
        return antiPhasePredictionUniform(s.chain.alpha, s.chain.beta, s.excitation.a0);
    }
    const std::vector<double> omega = antiPhasePredictions(s.buildChain(), s.excitation.a0);
    if (omega.empty()) return 0.0;
    return std::accumulate(omega.begin(), omega.end(), 0.0) / static_cast<double>(omega.size());
}

}  // namespace chainlab
