#include "chainlab/nonlinear/steady_states.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <nlohmann/json.hpp>

#include "chainlab/model/averaging.hpp"
#include "chainlab/model/modes.hpp"

namespace chainlab {

using cplx = std::complex<double>;
using Eigen::MatrixXd;
using Eigen::VectorXd;

CartesianSlowFlow::CartesianSlowFlow(const Chain& chain, const Excitation& excitation)
    : chain_(chain), excitation_(excitation) {}

namespace {

cplx exciter(const Excitation& e) {
    return std::polar(e.a0, e.phase);
}

cplx zOf(const double* u, std::size_t i) {
    return {u[2 * i], u[2 * i + 1]};
}

// (3/8) |w|² w, the first harmonic of a cubic link force of relative amplitude w.
cplx cubicHarmonic(cplx w) {
    return 0.375 * std::norm(w) * w;
}

// ∂/∂Re w and ∂/∂Im w of (3/8) |w|² w.
void cubicHarmonicDerivatives(cplx w, cplx& dRe, cplx& dIm) {
    const double x = w.real(), y = w.imag();
    dRe = 0.375 * cplx(3 * x * x + y * y, 2 * x * y);
    dIm = 0.375 * cplx(2 * x * y, x * x + 3 * y * y);
}

}  // namespace

void CartesianSlowFlow::rhs(const double* u, double* du) const {
    const std::size_t n = chain_.size();
    const double W = excitation_.Omega;
    const cplx iW(0.0, W);
    cplx zPrev = exciter(excitation_);
    for (std::size_t i = 0; i < n; ++i) {
        const cplx z = zOf(u, i);
        const cplx zNext = i + 1 < n ? zOf(u, i + 1) : cplx(0.0, 0.0);
        const cplx wL = zPrev - z, wR = zNext - z;
        const cplx G = 0.5 * (W * W - chain_.omegaSquared(i)) * z +
                       0.5 * chain_.alphaLeft[i] * zPrev + 0.5 * chain_.alphaRight[i] * zNext +
                       chain_.betaLeft[i] * cubicHarmonic(wL) +
                       chain_.betaRight[i] * cubicHarmonic(wR) +
                       0.5 * iW * (chain_.gammaLeft[i] * wL + chain_.gammaRight[i] * wR);
        // z' = −(i/Ω) G
        du[2 * i] = G.imag() / W;
        du[2 * i + 1] = -G.real() / W;
        zPrev = z;
    }
}

void CartesianSlowFlow::jacobian(const double* u, MatrixXd& J) const {
    const std::size_t n = chain_.size();
    const Eigen::Index m = static_cast<Eigen::Index>(2 * n);
    J.setZero(m, m);
    const double W = excitation_.Omega;
    const cplx iW(0.0, W);
    // Row pair of oscillator i, column pair of oscillator j, from ∂G_i/∂p_j and ∂G_i/∂q_j.
    auto add = [&](std::size_t i, std::size_t j, cplx dGdp, cplx dGdq) {
        const Eigen::Index r = static_cast<Eigen::Index>(2 * i);
        const Eigen::Index c = static_cast<Eigen::Index>(2 * j);
        J(r, c) += dGdp.imag() / W;
        J(r, c + 1) += dGdq.imag() / W;
        J(r + 1, c) -= dGdp.real() / W;
        J(r + 1, c + 1) -= dGdq.real() / W;
    };
    // A term c·z_j is complex-linear: ∂/∂p_j = c, ∂/∂q_j = i c.
    auto addLinear = [&](std::size_t i, std::size_t j, cplx c) { add(i, j, c, cplx(0, 1) * c); };
    cplx zPrev = exciter(excitation_);
    for (std::size_t i = 0; i < n; ++i) {
        const cplx z = zOf(u, i);
        const bool hasNext = i + 1 < n;
        const cplx zNext = hasNext ? zOf(u, i + 1) : cplx(0.0, 0.0);
        const double gL = chain_.gammaLeft[i], gR = chain_.gammaRight[i];
        addLinear(i, i, 0.5 * (W * W - chain_.omegaSquared(i)) - 0.5 * iW * (gL + gR));
        if (i > 0) addLinear(i, i - 1, 0.5 * chain_.alphaLeft[i] + 0.5 * iW * gL);
        if (hasNext) addLinear(i, i + 1, 0.5 * chain_.alphaRight[i] + 0.5 * iW * gR);
        cplx dRe, dIm;
        // wL = z_{i-1} − z_i
        cubicHarmonicDerivatives(zPrev - z, dRe, dIm);
        dRe *= chain_.betaLeft[i];
        dIm *= chain_.betaLeft[i];
        add(i, i, -dRe, -dIm);
        if (i > 0) add(i, i - 1, dRe, dIm);
        if (hasNext) {
            cubicHarmonicDerivatives(zNext - z, dRe, dIm);
            dRe *= chain_.betaRight[i];
            dIm *= chain_.betaRight[i];
            add(i, i, -dRe, -dIm);
            add(i, i + 1, dRe, dIm);
        }
        zPrev = z;
    }
}

VectorXd cartesianFromPolar(const std::vector<double>& a, const std::vector<double>& phi) {
    VectorXd u(static_cast<Eigen::Index>(2 * a.size()));
    for (std::size_t i = 0; i < a.size(); ++i) {
        const double ph = i < phi.size() ? phi[i] : 0.0;
        u[static_cast<Eigen::Index>(2 * i)] = a[i] * std::cos(ph);
        u[static_cast<Eigen::Index>(2 * i + 1)] = a[i] * std::sin(ph);
    }
    return u;
}

void polarFromCartesian(const VectorXd& u, std::vector<double>& a, std::vector<double>& phi) {
    const std::size_t n = static_cast<std::size_t>(u.size()) / 2;
    a.resize(n);
    phi.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double p = u[static_cast<Eigen::Index>(2 * i)];
        const double q = u[static_cast<Eigen::Index>(2 * i + 1)];
        a[i] = std::hypot(p, q);
        phi[i] = std::atan2(q, p);
    }
}

const char* steadyStabilityName(SteadyStability stability) {
    switch (stability) {
        case SteadyStability::Stable:
            return "stable";
        case SteadyStability::Saddle:
            return "saddle";
        case SteadyStability::Unstable:
            return "unstable";
    }
    return "unknown";
}

SteadyStability classifySteadyState(const Eigen::VectorXcd& eigenvalues, double tolerance,
                                    int* unstableCount) {
    int count = 0;
    bool realUnstable = false;
    for (Eigen::Index k = 0; k < eigenvalues.size(); ++k) {
        if (eigenvalues[k].real() <= tolerance) continue;
        ++count;
        if (eigenvalues[k].imag() == 0.0) realUnstable = true;
    }
    if (unstableCount != nullptr) *unstableCount = count;
    if (count == 0) return SteadyStability::Stable;
    return realUnstable ? SteadyStability::Saddle : SteadyStability::Unstable;
}

std::vector<Problem> slowFlowSteadyStateProblems(const Scenario& scenario) {
    std::vector<Problem> problems = validate(scenario);
    if (scenario.friction.enabled) {
        problems.push_back({"friction.enabled",
                            "the averaged slow flow (Eqs. 18-19) has no friction term: its steady "
                            "states describe the chain without friction (turn friction off)"});
    }
    return problems;
}

namespace {

double infNorm(const VectorXd& v) {
    return v.size() == 0 ? 0.0 : v.lpNorm<Eigen::Infinity>();
}

bool converged(const VectorXd& F, const VectorXd& u, double tolerance) {
    return infNorm(F) <= tolerance * std::max(1.0, infNorm(u));
}

// Newton on Π_r (1/|u − r|² + 1) F(u). The deflated step is the Newton step δ of F divided by
// 1 − δ·∇ln m (Farrell et al., Eq. 3.3 with the Sherman–Morrison form of the deflated Jacobian).
bool deflatedNewton(const CartesianSlowFlow& flow, VectorXd& u, const std::vector<VectorXd>& roots,
                    const SteadyStateOptions& options, int& iterations) {
    const Eigen::Index m = u.size();
    VectorXd F(m);
    MatrixXd J(m, m);
    for (iterations = 0; iterations < options.maxNewtonIterations; ++iterations) {
        flow.rhs(u, F);
        if (!F.allFinite()) return false;
        if (converged(F, u, options.tolerance)) return true;
        flow.jacobian(u, J);
        VectorXd step = J.partialPivLu().solve(-F);
        if (!step.allFinite()) return false;
        double gradientDotStep = 0.0;  // δ·∇ln m
        for (const VectorXd& r : roots) {
            const VectorXd d = u - r;
            const double d2 = d.squaredNorm();
            if (d2 == 0.0) return false;
            const double mk = 1.0 / d2 + 1.0;
            gradientDotStep += (-2.0 / (d2 * d2)) * d.dot(step) / mk;
        }
        const double denominator = 1.0 - gradientDotStep;
        if (std::fabs(denominator) < 1e-14) return false;
        step /= denominator;
        // Far steps of a Newton method on a cubic overshoot: keep each within the state's scale.
        const double limit = 2.0 * std::max(1.0, infNorm(u));
        const double size = infNorm(step);
        if (size > limit) step *= limit / size;
        u += step;
    }
    flow.rhs(u, F);
    return F.allFinite() && converged(F, u, options.tolerance);
}

}  // namespace

bool refineSteadyState(const CartesianSlowFlow& flow, VectorXd& u,
                       const SteadyStateOptions& options, int* iterations) {
    int it = 0;
    const bool ok = deflatedNewton(flow, u, {}, options, it);
    if (ok) {
        // One step past the tolerance: quadratic convergence takes the residual to rounding.
        VectorXd F(u.size()), polished;
        MatrixXd J;
        flow.rhs(u, F);
        flow.jacobian(u, J);
        polished = u + J.partialPivLu().solve(-F);
        VectorXd Fpolished(u.size());
        flow.rhs(polished, Fpolished);
        if (Fpolished.allFinite() && infNorm(Fpolished) <= infNorm(F)) u = polished;
        ++it;
    }
    if (iterations != nullptr) *iterations = it;
    return ok;
}

SteadyState describeSteadyState(const CartesianSlowFlow& flow, const VectorXd& u,
                                double stabilityTolerance) {
    SteadyState state;
    state.cartesian = u;
    polarFromCartesian(u, state.a, state.phi);
    VectorXd F(u.size());
    flow.rhs(u, F);
    state.residual = infNorm(F);
    MatrixXd J;
    flow.jacobian(u, J);
    Eigen::EigenSolver<MatrixXd> solver(J, false);
    Eigen::VectorXcd lambda = solver.eigenvalues();
    state.stability = classifySteadyState(lambda, stabilityTolerance, &state.unstableCount);
    state.eigenvalues.assign(lambda.data(), lambda.data() + lambda.size());
    std::sort(state.eigenvalues.begin(), state.eigenvalues.end(), [](cplx x, cplx y) {
        return x.real() != y.real() ? x.real() > y.real() : x.imag() > y.imag();
    });
    return state;
}

SteadyStatesResult findSteadyStates(const Scenario& scenario, const SteadyStateOptions& options) {
    SteadyStatesResult result;
    result.problems = slowFlowSteadyStateProblems(scenario);
    if (!result.problems.empty()) return result;
    const Chain chain = scenario.buildChain();
    const std::size_t n = chain.size();
    const CartesianSlowFlow flow(chain, scenario.excitation);
    const double W = scenario.excitation.Omega, a0 = scenario.excitation.a0;

    struct Start {
        VectorXd u;
        std::string name;
    };
    std::vector<Start> starts;
    const std::vector<cplx> linear = linearResponse(chain, a0, W);
    const cplx rotation = std::polar(1.0, scenario.excitation.phase);
    VectorXd linearState(static_cast<Eigen::Index>(2 * n));
    for (std::size_t i = 0; i < n; ++i) {
        const cplx z = linear[i] * rotation;
        linearState[static_cast<Eigen::Index>(2 * i)] = z.real();
        linearState[static_cast<Eigen::Index>(2 * i + 1)] = z.imag();
    }
    starts.push_back({linearState, "linear response"});
    const std::vector<double> initial = slowFlowInitialState(scenario);
    starts.push_back({cartesianFromPolar(std::vector<double>(initial.begin(), initial.begin() + n),
                                         std::vector<double>(initial.begin() + n, initial.end())),
                      "initial state"});
    starts.push_back({VectorXd::Zero(static_cast<Eigen::Index>(2 * n)), "rest"});
    // Random starts, log-uniform in amplitude from well below the linear response to several
    // times the amplitude at which a link's cubic stiffness alone reaches Ω² ((3/4) β A² = Ω²,
    // the scale of the resonant branches bent over from the modes below Ω), random phases.
    std::mt19937 generator(options.seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int k = 0; k < options.randomStarts; ++k) {
        VectorXd u(static_cast<Eigen::Index>(2 * n));
        for (std::size_t i = 0; i < n; ++i) {
            const double beta = chain.betaLeft[i] + chain.betaRight[i];
            const double backbone = beta > 0.0 ? std::sqrt(4.0 * W * W / (3.0 * beta)) : 0.0;
            const double scale = std::max({std::abs(linear[i]), a0, 1e-3});
            const double lo = std::log(0.05 * scale),
                         hi = std::log(std::max(3 * scale, 6 * backbone));
            const double r = std::exp(lo + (hi - lo) * unit(generator));
            const double angle = 2.0 * M_PI * unit(generator);
            u[static_cast<Eigen::Index>(2 * i)] = r * std::cos(angle);
            u[static_cast<Eigen::Index>(2 * i + 1)] = r * std::sin(angle);
        }
        starts.push_back({u, "random " + std::to_string(k + 1)});
    }

    std::vector<VectorXd> roots;
    std::vector<SteadyState> states;
    auto isNew = [&](const VectorXd& u) {
        for (const VectorXd& r : roots) {
            if ((u - r).lpNorm<Eigen::Infinity>() <= 1e-7 * std::max(1.0, infNorm(r))) {
                return false;
            }
        }
        return true;
    };
    for (const Start& start : starts) {
        if (options.cancel != nullptr && options.cancel->load(std::memory_order_relaxed)) {
            result.cancelled = true;
            break;
        }
        ++result.starts;
        for (int attempt = 0; attempt <= options.deflationsPerStart; ++attempt) {
            VectorXd u = start.u;
            int iterations = 0;
            const bool found = deflatedNewton(flow, u, roots, options, iterations);
            result.newtonIterations += iterations;
            if (!found) break;
            int polish = 0;
            refineSteadyState(flow, u, options, &polish);  // the undeflated iteration's precision
            result.newtonIterations += polish;
            if (!isNew(u)) break;
            roots.push_back(u);
            SteadyState state = describeSteadyState(flow, u, options.stabilityTolerance);
            state.newtonIterations = iterations + polish;
            state.start = start.name;
            states.push_back(std::move(state));
        }
    }
    auto total = [](const SteadyState& s) {
        double sum = 0.0;
        for (double a : s.a) sum += a;
        return sum;
    };
    std::sort(states.begin(), states.end(),
              [&](const SteadyState& x, const SteadyState& y) { return total(x) < total(y); });
    result.states = std::move(states);
    return result;
}

nlohmann::json steadyStateToJson(const SteadyState& state) {
    nlohmann::json eigenvalues = nlohmann::json::array();
    for (const cplx& l : state.eigenvalues) eigenvalues.push_back({l.real(), l.imag()});
    return {{"a", state.a},
            {"phi", state.phi},
            {"stable", state.stability == SteadyStability::Stable},
            {"stability", steadyStabilityName(state.stability)},
            {"unstable_count", state.unstableCount},
            {"eigenvalues", eigenvalues},
            {"residual", state.residual},
            {"newton_iterations", state.newtonIterations},
            {"start", state.start}};
}

nlohmann::json steadyStatesToJson(const SteadyStatesResult& result) {
    nlohmann::json states = nlohmann::json::array();
    for (const SteadyState& state : result.states) states.push_back(steadyStateToJson(state));
    return {{"schema", 1},
            {"kind", "chainlab-steady-states"},
            {"model",
             "slow flow (Eqs. 18-19, SPEC 5), Cartesian amplitudes, X_i ~ a_i cos(Omega tau + "
             "phi_i); deflated Newton from many starts"},
            {"starts", result.starts},
            {"newton_iterations", result.newtonIterations},
            {"cancelled", result.cancelled},
            {"states", states}};
}

}  // namespace chainlab
