#include <cmath>

#include "chainlab/analyse/lyapunov.hpp"

namespace chainlab {

namespace {

// Periods integrated before accumulating: the random tangent vector turns into the most
// unstable direction at the rate of the gap between the leading exponents.
constexpr int kAlignmentPeriods = 10;

}  // namespace

Scenario continuedScenario(const Scenario& scenario, const std::vector<double>& state, double tau) {
    Scenario continued = scenario;
    const std::size_t n = scenario.size();
    continued.initialX.assign(state.begin(), state.begin() + static_cast<long>(n));
    continued.initialV.assign(state.begin() + static_cast<long>(n), state.end());
    // X_0 = a0 cos(Ω(τ' + τ) + φ) with the clock τ' restarted at 0.
    continued.excitation.phase =
        std::remainder(scenario.excitation.Omega * tau + scenario.excitation.phase, 2.0 * M_PI);
    return continued;
}

double largestExponentFrom(const Scenario& scenario, const std::vector<double>& state, double tau,
                           int periods, const std::atomic<bool>* cancel) {
    if (state.size() != 2 * scenario.size()) return NAN;
    LyapunovSettings settings;
    settings.exponents = 1;
    settings.transientPeriods = kAlignmentPeriods;
    settings.periods = periods;
    const LyapunovResult result =
        lyapunovExponents(continuedScenario(scenario, state, tau), settings, cancel);
    return result.finished && !result.exponents.empty() ? result.exponents.front() : NAN;
}

}  // namespace chainlab
