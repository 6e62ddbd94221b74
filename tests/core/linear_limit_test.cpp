// Independent checks of the integrated solution: the linear limit (β = 0, no friction) against
// the complex steady-state solve, and the energy balance E(τ2) − E(τ1) = ∫ (P_exciter − D) dτ.
#include <gtest/gtest.h>

#include "chainlab/integrate/simulate.hpp"
#include "chainlab/model/modes.hpp"
#include "testing_support.hpp"

namespace chainlab {
namespace {

TEST(LinearLimit, SteadyAmplitudesAndPhasesMatchTheComplexSolve) {
    for (double W : {0.4, 1.2, 2.3}) {
        Scenario s = basicScenario(3);
        s.chain.beta = 0.0;
        s.chain.gamma = 0.05;  // faster decay of the free modes: e-folding ≤ 160 at Ω_1
        s.excitation.Omega = W;
        s.run.tauEnd = 4000;
        s.run.rtol = 1e-10;
        s.run.atol = 1e-12;
        const auto run = testing::runAndAnalyse(s);
        ASSERT_EQ(run.outcome.status, RunStatus::Finished);
        const auto Z = linearResponse(s.buildChain(), s.excitation.a0, W);
        for (std::size_t i = 0; i < 3; ++i) {
            const auto& o = run.summary.oscillators[i];
            EXPECT_NEAR(o.harmonicAmplitude, std::abs(Z[i]), 1e-6 * (1 + std::abs(Z[i])))
                << "Ω = " << W << ", X" << i + 1;
            EXPECT_NEAR(std::remainder(o.harmonicPhase - std::arg(Z[i]), 2 * M_PI), 0.0, 1e-5)
                << "Ω = " << W << ", X" << i + 1;
        }
    }
}

// Relative masses of a chain whose coefficients come from masses and springs:
// μ_1 = 1, μ_{i+1} = μ_i α_{i,i+1}/α_{i+1,i}; link i has stiffness μ_i α_{i,i-1}, cubic
// stiffness μ_i β_{i,i-1} and damping μ_i γ_{i,i-1}.
struct EnergyModel {
    explicit EnergyModel(const Chain& c) : chain(c), mu(c.size(), 1.0) {
        for (std::size_t i = 1; i < c.size(); ++i) {
            mu[i] = mu[i - 1] * c.alphaRight[i - 1] / c.alphaLeft[i];
        }
    }
    double energy(const TraceChunk& t, std::size_t s) const {
        double e = 0.0;
        for (std::size_t i = 0; i < chain.size(); ++i) {
            const double d = t.position(s, i) - (i == 0 ? t.x0[s] : t.position(s, i - 1));
            e += 0.5 * mu[i] * t.velocity(s, i) * t.velocity(s, i) +
                 mu[i] *
                     (0.5 * chain.alphaLeft[i] * d * d + 0.25 * chain.betaLeft[i] * d * d * d * d);
        }
        return e;
    }
    // Power dissipated by the dampers at sample s; v0 is X_0'.
    double dissipation(const TraceChunk& t, std::size_t s, double v0) const {
        double d = 0.0;
        for (std::size_t i = 0; i < chain.size(); ++i) {
            const double dv = t.velocity(s, i) - (i == 0 ? v0 : t.velocity(s, i - 1));
            d += mu[i] * chain.gammaLeft[i] * dv * dv;
        }
        return d;
    }
    // Power the exciter puts in through the first link minus the dissipation.
    double netPower(const TraceChunk& t, std::size_t s, double v0) const {
        const double d1 = t.position(s, 0) - t.x0[s];
        const double force1 = mu[0] * (chain.alphaLeft[0] * d1 + chain.betaLeft[0] * d1 * d1 * d1 +
                                       chain.gammaLeft[0] * (t.velocity(s, 0) - v0));
        return -force1 * v0 - dissipation(t, s, v0);
    }
    Chain chain;
    std::vector<double> mu;
};

double exciterVelocity(const Scenario& s, double tau) {
    return -s.excitation.a0 * s.excitation.Omega * std::sin(s.excitation.Omega * tau);
}

TraceChunk runWhole(const Scenario& s) {
    TraceChunk all;
    all.n = s.size();
    simulate(s, [&](TraceChunkPtr c) {
        all.tau.insert(all.tau.end(), c->tau.begin(), c->tau.end());
        all.x0.insert(all.x0.end(), c->x0.begin(), c->x0.end());
        all.X.insert(all.X.end(), c->X.begin(), c->X.end());
        all.V.insert(all.V.end(), c->V.begin(), c->V.end());
    });
    return all;
}

// Composite Simpson over samples [from, to] (an even number of intervals).
double simpson(const std::vector<double>& f, std::size_t from, std::size_t to, double h) {
    double sum = f[from] + f[to];
    for (std::size_t k = from + 1; k < to; ++k) sum += ((k - from) % 2 ? 4.0 : 2.0) * f[k];
    return sum * h / 3.0;
}

Scenario energyScenario() {
    // A non-uniform chain from masses and springs, so the masses differ.
    Scenario s = basicScenario(4);
    s.chain.kind = ChainKind::Dimensional;
    s.chain.dimensional.m = {1.0, 2.0, 0.7, 1.5};
    s.chain.dimensional.k = {20, 35, 15, 30};
    s.chain.dimensional.kp = {10, 30, 5, 20};
    s.chain.dimensional.c = {1.2, 0.8, 1.6, 0.6};
    s.excitation = {0.9, 1.3, 0.0};
    s.initialX = {0.3};
    s.run.samplesPerPeriod = 2000;
    s.run.rtol = 1e-11;
    s.run.atol = 1e-13;
    return s;
}

TEST(EnergyBalance, ChangeOfEnergyEqualsExciterWorkMinusDissipationDuringTheTransient) {
    Scenario s = energyScenario();
    s.run.tauEnd = 60;
    const TraceChunk t = runWhole(s);
    const EnergyModel model(s.buildChain());
    std::vector<double> power(t.samples());
    for (std::size_t k = 0; k < t.samples(); ++k) {
        power[k] = model.netPower(t, k, exciterVelocity(s, t.tau[k]));
    }
    const std::size_t last = (t.samples() - 1) / 2 * 2;
    const double h = t.tau[1] - t.tau[0];
    const double work = simpson(power, 0, last, h);
    const double change = model.energy(t, last) - model.energy(t, 0);
    EXPECT_NEAR(change, work, 1e-7 * (std::fabs(change) + 1.0));
    EXPECT_GT(std::fabs(change), 1e-2);  // the transient does change the energy
}

TEST(EnergyBalance, OverOneSteadyPeriodExciterWorkEqualsDissipation) {
    Scenario s = energyScenario();
    s.run.tauEnd = 30 * s.excitation.period() * 20;
    s.run.samplesPerPeriod = 400;
    // Keep only the last period.
    TraceChunk t;
    t.n = 4;
    const double from = s.run.tauEnd - s.excitation.period() * 1.001;
    simulate(s, [&](TraceChunkPtr c) {
        for (std::size_t k = 0; k < c->samples(); ++k) {
            if (c->tau[k] < from) continue;
            t.tau.push_back(c->tau[k]);
            t.x0.push_back(c->x0[k]);
            t.X.insert(t.X.end(), c->X.begin() + long(4 * k), c->X.begin() + long(4 * k + 4));
            t.V.insert(t.V.end(), c->V.begin() + long(4 * k), c->V.begin() + long(4 * k + 4));
        }
    });
    const EnergyModel model(s.buildChain());
    std::vector<double> net(t.samples()), dissipated(t.samples());
    for (std::size_t k = 0; k < t.samples(); ++k) {
        net[k] = model.netPower(t, k, exciterVelocity(s, t.tau[k]));
        dissipated[k] = model.dissipation(t, k, exciterVelocity(s, t.tau[k]));
    }
    // ∮ (P − D) dτ = 0 over a steady period, while ∮ D dτ itself is finite.
    const std::size_t last = 400;
    ASSERT_GE(t.samples(), last + 1);
    const double h = t.tau[1] - t.tau[0];
    const double dissipation = simpson(dissipated, 0, last, h);
    const double balance = simpson(net, 0, last, h);
    EXPECT_GT(dissipation, 1e-3);
    EXPECT_NEAR(balance / dissipation, 0.0, 1e-6);
}

}  // namespace
}  // namespace chainlab
