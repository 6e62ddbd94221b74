#include "chainlab/model/averaging.hpp"

#include <cmath>

#include <boost/numeric/odeint.hpp>

#include "integrate/dense_engine.hpp"
#include "integrate/grid_sampler.hpp"

namespace chainlab {

namespace odeint = boost::numeric::odeint;

SlowFlow::SlowFlow(const Chain& chain, const Excitation& excitation)
    : chain_(chain), excitation_(excitation) {}

void SlowFlow::rhs(const double* s, double* ds) const {
    const std::size_t n = chain_.size();
    const double* a = s;
    const double* phi = s + n;
    double* da = ds;
    double* dphi = ds + n;
    const double W = excitation_.Omega;
    const double inv2W = 1.0 / (2.0 * W);
    const double c38W = 3.0 / (8.0 * W);
    // Left-link quantities of oscillator i are those of the right link of i-1: carry them, so
    // one sine and cosine per link (cos 2θ from them) instead of six libm calls per oscillator
    // (at n = 100 the slow flow competed with the GUI for a core).
    if (n == 0) return;
    double aPrev = excitation_.a0;
    const double theta1 = phi[0] - excitation_.phase;  // φ_0 is zero unless Ω was changed live
    double SL = std::sin(theta1), CL = std::cos(theta1);
    for (std::size_t i = 0; i < n; ++i) {
        const double ai = a[i];
        const bool last = i + 1 == n;
        const double aNext = last ? 0.0 : a[i + 1];
        const double thetaR = last ? 0.0 : phi[i + 1] - phi[i];
        const double SR = last ? 0.0 : std::sin(thetaR), CR = last ? 1.0 : std::cos(thetaR);
        const double C2L = (CL - SL) * (CL + SL), C2R = (CR - SR) * (CR + SR);
        const double aL = chain_.alphaLeft[i], aR = chain_.alphaRight[i];
        const double bL = chain_.betaLeft[i], bR = chain_.betaRight[i];
        const double gL = chain_.gammaLeft[i], gR = chain_.gammaRight[i];

        // Eq. 18
        da[i] = -aL * inv2W * aPrev * SL + aR * inv2W * aNext * SR -
                bL * c38W * aPrev * SL * (aPrev * aPrev + ai * ai - 2 * aPrev * ai * CL) +
                bR * c38W * aNext * SR * (aNext * aNext + ai * ai - 2 * aNext * ai * CR) -
                0.5 * gL * (ai - aPrev * CL) - 0.5 * gR * (ai - aNext * CR);

        // Eq. 19 with the amplitude factors a_{i±1} on the linear terms (SPEC §5).
        const double delta = (chain_.omegaSquared(i) - W * W) * inv2W;
        const double cubicL = 2 * aPrev * aPrev * ai + ai * ai * ai - aPrev * aPrev * aPrev * CL -
                              3 * aPrev * ai * ai * CL + aPrev * aPrev * ai * C2L;
        const double cubicR = 2 * aNext * aNext * ai + ai * ai * ai - aNext * aNext * aNext * CR -
                              3 * aNext * ai * ai * CR + aNext * aNext * ai * C2R;
        dphi[i] = delta + (-aL * inv2W * aPrev * CL - aR * inv2W * aNext * CR + bL * c38W * cubicL +
                           bR * c38W * cubicR - 0.5 * gL * aPrev * SL + 0.5 * gR * aNext * SR) /
                              ai;
        aPrev = ai;
        SL = SR;
        CL = CR;
    }
}

namespace {
struct SlowFlowSystem {
    const SlowFlow* flow;
    void operator()(const std::vector<double>& s, std::vector<double>& ds, double) const {
        flow->rhs(s.data(), ds.data());
    }
};
}  // namespace

std::vector<double> slowFlowInitialState(const Scenario& scenario) {
    const std::size_t n = scenario.size();
    const std::vector<double> x0 = scenario.initialDisplacements();
    const std::vector<double> v0 = scenario.initialVelocities();
    const double Omega = scenario.excitation.Omega;
    std::vector<double> s(2 * n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        if (v0[i] == 0.0) {
            s[i] = x0[i];  // exactly the paper's a_i(0) = X_i0, φ_i(0) = 0
            continue;
        }
        const double sign = x0[i] < 0.0 ? -1.0 : 1.0;
        const double q = v0[i] / Omega;  // = −a_i sin φ_i
        s[i] = sign * std::hypot(x0[i], q);
        s[n + i] = std::atan2(-sign * q, sign * x0[i]);
    }
    return s;
}

RunOutcome simulateSlowFlow(const Scenario& scenario, const SlowFlowSink& sink,
                            const std::atomic<bool>* cancel, std::size_t chunkSamples) {
    RunOutcome outcome;
    outcome.stats.method = Method::Dopri5;
    const std::vector<Problem> problems = validate(scenario);
    if (!problems.empty()) {
        outcome.status = RunStatus::Failed;
        outcome.message = "invalid scenario: " + toString(problems.front());
        return outcome;
    }
    const Chain chain = scenario.buildChain();
    const std::size_t n = chain.size();
    const SlowFlow flow(chain, scenario.excitation);
    std::vector<double> s = slowFlowInitialState(scenario);

    const double period = scenario.excitation.period();
    auto stepper = odeint::make_dense_output(scenario.run.atol, scenario.run.rtol, period,
                                             odeint::runge_kutta_dopri5<std::vector<double>>());
    detail::OdeintDenseEngine<decltype(stepper), std::vector<double>, SlowFlowSystem> engine(
        stepper, SlowFlowSystem{&flow}, 2 * n);
    detail::GridPosition grid;
    grid.h = period / scenario.run.samplesPerPeriod;

    chunkSamples = std::max<std::size_t>(1, chunkSamples);
    auto chunk = std::make_shared<SlowFlowChunk>();
    auto flush = [&] {
        if (chunk->samples() > 0 && sink) sink(chunk);
        chunk = std::make_shared<SlowFlowChunk>();
        chunk->n = n;
    };
    chunk->n = n;
    auto deliver = [&](double tau, const double* y) {
        chunk->tau.push_back(tau);
        chunk->a.insert(chunk->a.end(), y, y + n);
        chunk->phi.insert(chunk->phi.end(), y + n, y + 2 * n);
        outcome.tau = tau;
        if (chunk->samples() >= chunkSamples) flush();
    };
    deliver(0.0, s.data());
    grid.nextSample = 1;
    engine.initialize(s.data(), 0.0, grid.h / 16.0);
    std::vector<double> scratch;
    const detail::GridResult result =
        detail::sampleOnGrid(engine, grid, scenario.run.tauEnd, deliver, cancel, scratch);
    flush();
    outcome.status = result.status;
    outcome.message = result.message;
    outcome.stats.steps = result.steps;
    return outcome;
}

}  // namespace chainlab
