#include "chainlab/analyse/lyapunov.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <sstream>

#include <Eigen/Dense>
#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/stepper/rosenbrock4_controller.hpp>
#include <nlohmann/json.hpp>

#include "integrate/steppers/tangent_rosenbrock.hpp"
#include "nonlinear/tangent_system.hpp"

namespace chainlab {

namespace odeint = boost::numeric::odeint;

namespace {

using StateVector = std::vector<double>;

// The tangent vectors' storage (80 MB), and QR's work on them per period, bounded.
constexpr double kMaxTangentDoubles = 1e7;
// Replaces the tangent vectors by an orthonormal basis of their span (the QR factor Q) and
// adds log|R_kk| to growth[k]. False when the vectors became dependent or non-finite.
bool orthonormalise(double* y, std::size_t stateSize, std::size_t vectors,
                    std::vector<double>* growth) {
    Eigen::Map<Eigen::MatrixXd> basis(y + stateSize, static_cast<Eigen::Index>(stateSize),
                                      static_cast<Eigen::Index>(vectors));
    if (!basis.allFinite()) return false;
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(basis);
    const auto& r = qr.matrixQR();
    for (std::size_t k = 0; k < vectors; ++k) {
        const double rkk = std::abs(r(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(k)));
        if (!(rkk > 0.0) || !std::isfinite(rkk)) return false;
        if (growth != nullptr) (*growth)[k] += std::log(rkk);
    }
    basis = qr.householderQ() * Eigen::MatrixXd::Identity(basis.rows(), basis.cols());
    return true;
}

}  // namespace

void tangentProduct(const ChainDynamics& dynamics, const double* y, double tau, const double* dy,
                    double* out) {
    const Chain& c = dynamics.chain();
    const Friction& friction = dynamics.friction();
    const std::size_t n = c.size();
    const double* X = y;
    const double* V = y + n;
    const double* dX = dy;
    const double* dV = dy + n;
    std::copy(dV, dV + n, out);
    double* dA = out + n;
    double xPrev = dynamics.exciterPosition(tau);
    double dxPrev = 0.0, dvPrev = 0.0;  // the exciter is prescribed
    for (std::size_t i = 0; i < n; ++i) {
        const bool last = i + 1 == n;
        const double dl = X[i] - xPrev;
        const double dr = last ? 0.0 : X[i + 1] - X[i];
        // Link stiffnesses ∂(α s + β s³)/∂s at the links' stretches s.
        const double kl = c.alphaLeft[i] + 3.0 * c.betaLeft[i] * dl * dl;
        const double kr = c.alphaRight[i] + 3.0 * c.betaRight[i] * dr * dr;
        const double dxNext = last ? dX[i] : dX[i + 1];
        const double dvNext = last ? dV[i] : dV[i + 1];
        dA[i] = -kl * (dX[i] - dxPrev) + kr * (dxNext - dX[i]) - c.gammaLeft[i] * (dV[i] - dvPrev) +
                c.gammaRight[i] * (dvNext - dV[i]);
        if (friction.enabled) {
            const double ev = friction.eta * V[i];
            dA[i] -= (2.0 * friction.mu / M_PI) * friction.eta / (1.0 + ev * ev) * dV[i];
        }
        xPrev = X[i];
        dxPrev = dX[i];
        dvPrev = dV[i];
    }
}

std::vector<Problem> validateLyapunov(const Scenario& scenario, const LyapunovSettings& settings) {
    std::vector<Problem> problems = validate(scenario);
    const long stateSize = 2 * static_cast<long>(scenario.size());
    if (settings.exponents < 1 || settings.exponents > stateSize) {
        problems.push_back({"exponents", "must be between 1 and 2n = " + std::to_string(stateSize) +
                                             " (is " + std::to_string(settings.exponents) + ")"});
    }
    if (settings.transientPeriods < 0) {
        problems.push_back({"transient_periods", "must not be negative"});
    }
    if (settings.periods < 1) problems.push_back({"periods", "must be at least 1"});
    if (double(stateSize) * std::max(settings.exponents, 1) > kMaxTangentDoubles) {
        problems.push_back({"exponents", "2n · exponents must be at most 1e7 (is " +
                                             std::to_string(stateSize * settings.exponents) +
                                             "): ask for fewer exponents"});
    }
    return problems;
}

LyapunovResult lyapunovExponents(const Scenario& scenario, const LyapunovSettings& settings,
                                 const std::atomic<bool>* cancel,
                                 const LyapunovProgress& onPeriod) {
    LyapunovResult result;
    const std::vector<Problem> problems = validateLyapunov(scenario, settings);
    if (!problems.empty()) {
        for (const Problem& p : problems) {
            result.message += (result.message.empty() ? "" : "; ") + toString(p);
        }
        return result;
    }
    const ChainDynamics dynamics(scenario.buildChain(), scenario.excitation, scenario.friction);
    const std::size_t m = dynamics.stateSize();
    const auto vectors = static_cast<std::size_t>(settings.exponents);
    const detail::TangentSystem system(dynamics, vectors);
    // A fixed pseudo-random start: reproducible, and almost surely not orthogonal to the most
    // expanding directions (unit vectors can be, e.g. for a chain's symmetric modes).
    std::vector<double> start(system.size(), 0.0);
    const std::vector<double> x0 = scenario.initialDisplacements();
    std::copy(x0.begin(), x0.end(), start.begin());
    std::mt19937_64 random(20170314);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    for (std::size_t j = m; j + 1 < start.size(); ++j) start[j] = uniform(random);
    orthonormalise(start.data(), m, vectors, nullptr);

    std::vector<double> growth(vectors, 0.0);
    std::vector<std::vector<double>> running(vectors);
    for (auto& series : running) series.reserve(static_cast<std::size_t>(settings.periods));
    const double period = scenario.excitation.period();
    double traceAtStart = 0.0;
    double tau = 0.0;
    // One forcing period at a time by advance(y, from, to) (returns the accepted steps).
    const auto accumulate = [&](auto& y, auto&& advance) {
        double dt = period / 100.0;
        const int total = settings.transientPeriods + settings.periods;
        for (int p = 0; p < total; ++p) {
            if (cancel != nullptr && cancel->load()) {
                result.message = "cancelled";
                return;
            }
            const double next = (p + 1) * period;
            try {
                result.steps += advance(y, tau, next, dt);
            } catch (const std::exception& e) {
                result.message = std::string("integrator failed: ") + e.what();
                return;
            }
            tau = next;
            double* data = &y[0];
            if (!std::all_of(data, data + m, [](double v) { return std::isfinite(v); })) {
                result.message = "the state became non-finite at τ = " + std::to_string(tau);
                return;
            }
            if (p + 1 == settings.transientPeriods) traceAtStart = data[system.size() - 1];
            const bool accumulating = p >= settings.transientPeriods;
            if (!orthonormalise(data, m, vectors, accumulating ? &growth : nullptr)) {
                result.message = "the tangent vectors became non-finite or dependent at τ = " +
                                 std::to_string(tau);
                return;
            }
            if (accumulating) {
                const double span = (p + 1 - settings.transientPeriods) * period;
                for (std::size_t k = 0; k < vectors; ++k) running[k].push_back(growth[k] / span);
                result.traceJacobian = (data[system.size() - 1] - traceAtStart) / span;
            }
            if (onPeriod) onPeriod(p + 1, total);
        }
    };
    if (!scenario.friction.enabled) {
        result.method = Method::Dopri5;
        StateVector y(start);
        auto stepper = odeint::make_controlled(scenario.run.atol, scenario.run.rtol,
                                               odeint::runge_kutta_dopri5<StateVector>());
        accumulate(y, [&](StateVector& state, double from, double to, double& dt) {
            return odeint::integrate_adaptive(stepper, system, state, from, to, dt);
        });
    } else {
        // Friction's tangent dynamics is stiff (∂f/∂X' ≈ 2μη/π): linearly implicit Rosenbrock
        // with the exact Jacobian of the whole system, solved block by block.
        result.method = Method::Rosenbrock4;
        StateVector y(start);
        const detail::ChainKernel kernel(dynamics);
        const detail::TangentRosenbrock4::System implicitSystem{&dynamics, &kernel, &system,
                                                                vectors};
        odeint::rosenbrock4_controller<detail::TangentRosenbrock4> stepper(scenario.run.atol,
                                                                           scenario.run.rtol);
        accumulate(y, [&](StateVector& state, double from, double to, double& dt) {
            return odeint::integrate_adaptive(stepper, implicitSystem, state, from, to, dt);
        });
    }
    result.tau = tau;
    result.rhsEvaluations = dynamics.rhsEvaluations();
    result.periods = static_cast<int>(running[0].size());
    if (result.periods == 0) return result;
    result.finished = result.message.empty();

    // QR keeps the exponents in decreasing order up to the estimates' noise; sorted anyway.
    std::vector<std::size_t> order(vectors);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return running[a].back() > running[b].back();
    });
    for (std::size_t k : order) {
        const std::vector<double>& series = running[k];
        const double final = series.back();
        double band = 0.0;
        for (std::size_t p = series.size() / 2; p < series.size(); ++p) {
            band = std::max(band, std::abs(series[p] - final));
        }
        result.exponents.push_back(final);
        result.convergenceBand.push_back(band);
        result.convergence.push_back(series);
    }
    return result;
}

const char* lyapunovVerdictName(LyapunovVerdict verdict) {
    switch (verdict) {
        case LyapunovVerdict::Regular:
            return "regular";
        case LyapunovVerdict::Chaotic:
            return "chaotic";
        case LyapunovVerdict::Undecided:
            break;
    }
    return "undecided";
}

LyapunovVerdict classifyByLargestExponent(double largestExponent, double convergenceBand,
                                          double threshold) {
    if (!std::isfinite(largestExponent)) return LyapunovVerdict::Undecided;
    const double band = std::abs(convergenceBand);
    if (largestExponent - band > threshold) return LyapunovVerdict::Chaotic;
    if (largestExponent + band < threshold) return LyapunovVerdict::Regular;
    return LyapunovVerdict::Undecided;
}

nlohmann::json lyapunovSummaryToJson(const Scenario& scenario, const LyapunovSettings& settings,
                                     const LyapunovResult& r) {
    nlohmann::json j;
    j["lyapunov_exponents"] = r.exponents;
    j["convergence"] = r.convergence;
    j["convergence_band"] = r.convergenceBand;
    j["sum"] = std::accumulate(r.exponents.begin(), r.exponents.end(), 0.0);
    j["trace_jacobian"] = r.traceJacobian;
    const LyapunovVerdict verdict =
        r.exponents.empty() ? LyapunovVerdict::Undecided
                            : classifyByLargestExponent(r.exponents[0], r.convergenceBand[0]);
    j["verdict"] = lyapunovVerdictName(verdict);
    j["chaos_threshold"] = kChaosThreshold;
    j["finished"] = r.finished;
    if (!r.finished) j["message"] = r.message;
    j["periods"] = r.periods;
    j["transient_periods"] = settings.transientPeriods;
    j["period"] = scenario.excitation.period();
    j["tau_end"] = r.tau;
    j["solver"] = {{"method", methodName(r.method)},
                   {"rtol", scenario.run.rtol},
                   {"atol", scenario.run.atol},
                   {"steps", r.steps},
                   {"rhs_evaluations", r.rhsEvaluations}};
    return j;
}

std::string lyapunovConvergenceCsv(const Scenario& scenario, const LyapunovSettings& settings,
                                   const LyapunovResult& r) {
    std::ostringstream out;
    out.precision(17);
    out << "p,tau";
    for (std::size_t k = 0; k < r.convergence.size(); ++k) out << ",lambda_" << k + 1;
    out << "\n";
    const double period = scenario.excitation.period();
    for (int p = 0; p < r.periods; ++p) {
        out << p + 1 << ',' << (settings.transientPeriods + p + 1) * period;
        for (const std::vector<double>& series : r.convergence) {
            out << ',' << series[static_cast<std::size_t>(p)];
        }
        out << "\n";
    }
    return out.str();
}

}  // namespace chainlab
