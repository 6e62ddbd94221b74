#include "chainlab/nonlinear/attractor_orbits.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "chainlab/nonlinear/periodic_orbit.hpp"

namespace chainlab {

void shootAttractorOrbits(std::vector<Attractor>& attractors, const Scenario& scenario,
                          double matchTolerance, int threads) {
    const std::size_t n = scenario.size();
    const double Omega = scenario.excitation.Omega;
    for (Attractor& a : attractors) {
        if (a.kind != AttractorKind::Periodic || a.period < 1 || a.cycle.size() < 2 * n) continue;
        const std::vector<double> guess(a.cycle.begin(),
                                        a.cycle.begin() + static_cast<std::ptrdiff_t>(2 * n));
        ShootingSettings settings;
        settings.periods = a.period;
        settings.flow.threads = threads;
        const PeriodicOrbit shot = shootPeriodicOrbit(scenario, guess, settings);
        AttractorOrbit& orbit = a.orbit;
        orbit = AttractorOrbit();
        orbit.converged = shot.converged;
        orbit.message = shot.message;
        orbit.state = shot.state;
        orbit.multipliers = shot.multipliers;
        orbit.stable = shot.stable;
        orbit.residual = shot.residual;
        orbit.iterations = shot.iterations;
        const auto width = static_cast<Eigen::Index>(2 * n);
        if (shot.monodromy.rows() == width && shot.monodromy.cols() == width) {
            for (Eigen::Index i = 0; i < width; ++i) {
                for (Eigen::Index j = 0; j < width; ++j) {
                    orbit.monodromy.push_back(shot.monodromy(i, j));
                }
            }
        }
        if (shot.state.size() != 2 * n) continue;
        double d = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            d = std::max(d, std::fabs(shot.state[i] - guess[i]));
            d = std::max(d, std::fabs(shot.state[n + i] - guess[n + i]) / Omega);
        }
        orbit.distance = d / std::max(a.scale, 1e-300);
        orbit.matched = shot.converged && orbit.distance <= matchTolerance;
    }
}

nlohmann::json attractorOrbitToJson(const AttractorOrbit& orbit, std::size_t n) {
    nlohmann::json j;
    j["converged"] = orbit.converged;
    if (!orbit.converged) j["message"] = orbit.message;
    j["matched"] = orbit.matched;
    j["distance"] = orbit.distance;
    if (orbit.state.size() == 2 * n) {
        const auto half = orbit.state.begin() + static_cast<std::ptrdiff_t>(n);
        j["state"] = {{"X", std::vector<double>(orbit.state.begin(), half)},
                      {"V", std::vector<double>(half, orbit.state.end())}};
    }
    nlohmann::json multipliers = nlohmann::json::array(), moduli = nlohmann::json::array();
    for (const std::complex<double>& mu : orbit.multipliers) {
        multipliers.push_back({mu.real(), mu.imag()});
        moduli.push_back(std::abs(mu));
    }
    j["multipliers"] = multipliers;
    j["moduli"] = moduli;
    j["stable"] = orbit.stable;
    j["residual"] = orbit.residual;
    j["iterations"] = orbit.iterations;
    return j;
}

}  // namespace chainlab
