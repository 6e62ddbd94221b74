#include "chainlab/nonlinear/periodic_orbit.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "chainlab/batch/batch.hpp"
#include "nonlinear/shooting_segments.hpp"

namespace chainlab {

namespace {

// Halvings of a Newton step before the iteration is declared stalled.
constexpr int kLineSearchHalvings = 10;

double maxNorm(const std::vector<double>& v) {
    double largest = 0.0;
    for (double x : v) largest = std::max(largest, std::abs(x));
    return largest;
}

// The Newton step of the matching conditions: rows of segment j hold G_j δx_j − δx_{j+1} =
// −(Φ_j(x_j) − x_{j+1}); for M = 1 that is (M_P − I) δx = −(P(x) − x).
std::vector<Eigen::VectorXd> newtonStep(const detail::SegmentEvaluation& e) {
    const std::size_t segments = e.maps.size();
    const auto m = static_cast<Eigen::Index>(e.mismatch.front().size());
    Eigen::VectorXd rhs(m * static_cast<Eigen::Index>(segments));
    for (std::size_t j = 0; j < segments; ++j) {
        rhs.segment(m * static_cast<Eigen::Index>(j), m) =
            -Eigen::Map<const Eigen::VectorXd>(e.mismatch[j].data(), m);
    }
    const Eigen::VectorXd delta = detail::matchingJacobian(e).partialPivLu().solve(rhs);
    std::vector<Eigen::VectorXd> steps;
    for (std::size_t j = 0; j < segments; ++j) {
        steps.push_back(delta.segment(m * static_cast<Eigen::Index>(j), m));
    }
    return steps;
}

const char* integratorName(const Scenario& scenario) {
    return scenario.friction.enabled ? "rosenbrock4" : "rkf78";
}

}  // namespace

std::vector<Problem> validateShooting(const ShootingSettings& s) {
    std::vector<Problem> problems;
    if (s.periods < 1 || s.periods > 1000) {
        problems.push_back(
            {"periods", "must be between 1 and 1000 (is " + std::to_string(s.periods) + ")"});
    }
    if (s.segments < 1 || s.segments > 1000) {
        problems.push_back(
            {"segments", "must be between 1 and 1000 (is " + std::to_string(s.segments) + ")"});
    }
    if (s.maxIterations < 0) problems.push_back({"max_iterations", "must not be negative"});
    if (!(s.tolerance > 0.0) || !std::isfinite(s.tolerance)) {
        problems.push_back({"tolerance", "must be positive"});
    }
    if (!(s.flow.rtol > 0.0) || !std::isfinite(s.flow.rtol)) {
        problems.push_back({"rtol", "must be positive"});
    }
    if (!(s.flow.atol > 0.0) || !std::isfinite(s.flow.atol)) {
        problems.push_back({"atol", "must be positive"});
    }
    return problems;
}

std::vector<std::complex<double>> floquetMultipliers(const Eigen::MatrixXd& monodromy) {
    std::vector<std::complex<double>> mu;
    if (monodromy.size() == 0 || !monodromy.allFinite()) return mu;
    const Eigen::EigenSolver<Eigen::MatrixXd> solver(monodromy, false);
    if (solver.info() != Eigen::Success) return mu;
    const Eigen::VectorXcd values = solver.eigenvalues();
    mu.assign(values.data(), values.data() + values.size());
    std::sort(mu.begin(), mu.end(),
              [](const std::complex<double>& a, const std::complex<double>& b) {
                  const double ma = std::abs(a), mb = std::abs(b);
                  if (ma != mb) return ma > mb;
                  return std::arg(a) > std::arg(b);
              });
    return mu;
}

bool multipliersStable(const std::vector<std::complex<double>>& multipliers) {
    return !multipliers.empty() &&
           std::all_of(multipliers.begin(), multipliers.end(),
                       [](const std::complex<double>& mu) { return std::abs(mu) < 1.0; });
}

PeriodicOrbit shootPeriodicOrbit(const Scenario& scenario, const std::vector<double>& guess,
                                 const ShootingSettings& settings) {
    PeriodicOrbit orbit;
    orbit.periods = settings.periods;
    orbit.segments = settings.segments;
    std::vector<Problem> problems = validate(scenario);
    for (const Problem& p : validateShooting(settings)) problems.push_back(p);
    const std::size_t m = 2 * scenario.size();
    if (problems.empty() && guess.size() != m) {
        problems.push_back({"state", "has " + std::to_string(guess.size()) +
                                         " values, the chain needs 2n = " + std::to_string(m)});
    }
    if (problems.empty() &&
        !std::all_of(guess.begin(), guess.end(), [](double v) { return std::isfinite(v); })) {
        problems.push_back({"state", "must be finite"});
    }
    if (!problems.empty()) {
        for (const Problem& p : problems) {
            orbit.message += (orbit.message.empty() ? "" : "; ") + toString(p);
        }
        return orbit;
    }
    const ChainDynamics dynamics(scenario.buildChain(), scenario.excitation, scenario.friction);
    const auto segments = static_cast<std::size_t>(settings.segments);
    orbit.period = settings.periods * scenario.excitation.period();
    const double length = orbit.period / static_cast<double>(segments);

    // The segments' starts from the one guessed state.
    std::vector<std::vector<double>> x(segments);
    x[0] = guess;
    for (std::size_t j = 1; j < segments; ++j) {
        const FlowMap f = flowMap(dynamics, x[j - 1], static_cast<double>(j - 1) * length,
                                  static_cast<double>(j) * length, false, settings.flow);
        orbit.steps += f.steps;
        if (!f.ok) {
            orbit.state = guess;
            orbit.message = "the guess's segments: " + f.message;
            return orbit;
        }
        x[j] = f.state;
    }
    const auto scaleOf = [](const std::vector<std::vector<double>>& states) {
        double s = 1.0;
        for (const auto& v : states) s = std::max(s, maxNorm(v));
        return s;
    };

    detail::SegmentEvaluation current =
        detail::evaluateSegments(dynamics, x, orbit.period, settings.flow);
    orbit.steps += current.steps;
    orbit.state = x[0];
    if (!current.ok) {
        orbit.message = "the period map from the guess: " + current.message;
        return orbit;
    }
    for (;;) {
        orbit.residual = current.error;
        orbit.tolerance = settings.tolerance * scaleOf(x);
        if (current.error <= orbit.tolerance) {
            orbit.converged = true;
            break;
        }
        if (orbit.iterations >= settings.maxIterations) {
            orbit.message = "Newton did not converge in " + std::to_string(settings.maxIterations) +
                            " iterations (matching error " + std::to_string(current.error) + ")";
            break;
        }
        const std::vector<Eigen::VectorXd> delta = newtonStep(current);
        if (!std::all_of(delta.begin(), delta.end(),
                         [](const Eigen::VectorXd& d) { return d.allFinite(); })) {
            orbit.message = "the Newton matrix is singular (a fold or a multiplier at 1)";
            break;
        }
        double lambda = 1.0;
        bool accepted = false;
        for (int halving = 0; halving <= kLineSearchHalvings && !accepted; ++halving) {
            std::vector<std::vector<double>> trial = x;
            for (std::size_t j = 0; j < segments; ++j) {
                for (std::size_t i = 0; i < m; ++i) {
                    trial[j][i] += lambda * delta[j][static_cast<Eigen::Index>(i)];
                }
            }
            detail::SegmentEvaluation next =
                detail::evaluateSegments(dynamics, trial, orbit.period, settings.flow);
            orbit.steps += next.steps;
            if (next.ok && next.error < current.error) {
                x = std::move(trial);
                current = std::move(next);
                accepted = true;
            } else {
                lambda *= 0.5;
            }
        }
        ++orbit.iterations;
        orbit.state = x[0];
        if (!accepted) {
            orbit.message =
                "Newton stalled: no step along the Newton direction decreases the "
                "matching error " +
                std::to_string(current.error);
            break;
        }
    }
    const auto size = static_cast<Eigen::Index>(m);
    orbit.monodromy = Eigen::MatrixXd::Identity(size, size);
    for (const FlowMap& map : current.maps) orbit.monodromy = map.jacobian * orbit.monodromy;
    orbit.multipliers = floquetMultipliers(orbit.monodromy);
    orbit.stable = orbit.converged && multipliersStable(orbit.multipliers);
    return orbit;
}

std::vector<double> stateAtPeriodStart(const Scenario& scenario, const std::vector<double>& state,
                                       double tau, const FlowSettings& flow) {
    const double period = scenario.excitation.period();
    const double next = std::ceil(tau / period - 1e-9) * period;
    if (std::abs(next - tau) <= 1e-9 * period) return state;
    const ChainDynamics dynamics(scenario.buildChain(), scenario.excitation, scenario.friction);
    const FlowMap f = flowMap(dynamics, state, tau, next, false, flow);
    return f.ok ? f.state : std::vector<double>{};
}

OrbitGuess guessFromRun(const Scenario& scenario, const FlowSettings& flow) {
    OrbitGuess guess;
    const BatchResult run = runAnalysed(scenario);
    if (run.outcome.status != RunStatus::Finished) {
        guess.message = "the scenario's run did not finish: " + run.outcome.message;
        return guess;
    }
    const double tau = scenario.run.tauEnd;
    const double period = scenario.excitation.period();
    guess.tau = std::ceil(tau / period - 1e-9) * period;
    guess.state = stateAtPeriodStart(scenario, run.endState, tau, flow);
    if (guess.state.empty())
        guess.message = "the run's end state could not be carried to τ = 0 mod T";
    return guess;
}

std::vector<double> stateFromSlowFlow(const Scenario& scenario, const std::vector<double>& a,
                                      const std::vector<double>& phi) {
    const std::size_t n = std::min(a.size(), phi.size());
    const double Omega = scenario.excitation.Omega, phase = scenario.excitation.phase;
    std::vector<double> y(2 * n);
    for (std::size_t i = 0; i < n; ++i) {
        y[i] = a[i] * std::cos(phase + phi[i]);
        y[n + i] = -Omega * a[i] * std::sin(phase + phi[i]);
    }
    return y;
}

std::vector<double> orbitAmplitudes(const Scenario& scenario, const PeriodicOrbit& orbit,
                                    int samples) {
    const std::size_t n = scenario.size();
    if (orbit.state.size() != 2 * n || samples < 2 || !(orbit.period > 0)) return {};
    const ChainDynamics dynamics(scenario.buildChain(), scenario.excitation, scenario.friction);
    FlowSettings flow;
    flow.rtol = 1e-9;
    flow.atol = 1e-11;
    std::vector<double> times(static_cast<std::size_t>(samples));
    for (int s = 0; s < samples; ++s)
        times[static_cast<std::size_t>(s)] = s * orbit.period / samples;
    const std::vector<std::vector<double>> y = sampledFlow(dynamics, orbit.state, times, flow);
    if (y.empty()) return {};
    std::vector<double> lo(y[0].begin(), y[0].begin() + static_cast<long>(n));
    std::vector<double> hi = lo;
    for (const std::vector<double>& sample : y) {
        for (std::size_t i = 0; i < n; ++i) {
            lo[i] = std::min(lo[i], sample[i]);
            hi[i] = std::max(hi[i], sample[i]);
        }
    }
    std::vector<double> amplitude(n);
    for (std::size_t i = 0; i < n; ++i) amplitude[i] = 0.5 * (hi[i] - lo[i]);
    return amplitude;
}

nlohmann::json periodicOrbitToJson(const Scenario& scenario, const ShootingSettings& settings,
                                   const PeriodicOrbit& orbit) {
    nlohmann::json j;
    j["converged"] = orbit.converged;
    if (!orbit.converged) j["message"] = orbit.message;
    const std::size_t n = scenario.size();
    if (orbit.state.size() == 2 * n) {
        j["state"] = {{"X", std::vector<double>(orbit.state.begin(),
                                                orbit.state.begin() + static_cast<long>(n))},
                      {"V", std::vector<double>(orbit.state.begin() + static_cast<long>(n),
                                                orbit.state.end())}};
    }
    j["period"] = orbit.period;
    j["periods"] = orbit.periods;
    j["segments"] = orbit.segments;
    nlohmann::json multipliers = nlohmann::json::array(), moduli = nlohmann::json::array();
    for (const std::complex<double>& mu : orbit.multipliers) {
        multipliers.push_back({mu.real(), mu.imag()});
        moduli.push_back(std::abs(mu));
    }
    j["multipliers"] = multipliers;
    j["moduli"] = moduli;
    j["stable"] = orbit.stable;
    j["iterations"] = orbit.iterations;
    j["residual"] = orbit.residual;
    j["tolerance"] = orbit.tolerance;
    j["relative_tolerance"] = settings.tolerance;
    j["solver"] = {{"method", integratorName(scenario)},
                   {"rtol", settings.flow.rtol},
                   {"atol", settings.flow.atol},
                   {"steps", orbit.steps}};
    return j;
}

}  // namespace chainlab
