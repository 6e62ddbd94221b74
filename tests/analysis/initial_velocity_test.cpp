// Initial velocities V_i0 = X_i'(0) beside X_i0: scenario files, overrides, sweeps, every
// integration path, and the slow flow's initial amplitude and phase.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "chainlab/batch/batch.hpp"
#include "chainlab/batch/sweep.hpp"
#include "chainlab/files/scenario_json.hpp"
#include "chainlab/integrate/simulate.hpp"
#include "chainlab/model/averaging.hpp"

namespace chainlab {
namespace {

using nlohmann::json;

bool names(const std::vector<Problem>& problems, const std::string& field) {
    for (const Problem& p : problems) {
        if (p.field == field) return true;
    }
    return false;
}

Scenario movingStart() {
    Scenario s = basicScenario(3);
    s.initialX = {0.1, 0.2, -0.1};
    s.initialV = {0.3, -0.2, 0.15};
    return s;
}

TEST(InitialVelocities, DefaultIsRestAndFilesAtRestReadAsBefore) {
    const Scenario s = basicScenario(3);
    EXPECT_EQ(s.initialVelocities(), std::vector<double>(3, 0.0));
    const json j = scenarioToJson(s);
    EXPECT_FALSE(j["initial"].contains("V0"));  // unchanged documents for the paper's case
    const Parsed<Scenario> back = scenarioFromJson(j);
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back.value->initialVelocities(), std::vector<double>(3, 0.0));
}

TEST(InitialVelocities, RoundTripThroughScenarioJsonAsNumberOrArray) {
    Scenario s = movingStart();
    Parsed<Scenario> back = scenarioFromJson(scenarioToJson(s));
    ASSERT_TRUE(back.ok()) << toString(back.problems.front());
    EXPECT_EQ(back.value->initialV, s.initialV);
    EXPECT_EQ(back.value->initialState(), s.initialState());
    s.initialV = {-0.4};
    const json j = scenarioToJson(s);
    EXPECT_TRUE(j["initial"]["V0"].is_number());
    back = scenarioFromJson(j);
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back.value->initialVelocities(), std::vector<double>(3, -0.4));
}

TEST(InitialVelocities, StrictAsX0WithTheFieldNamed) {
    json j = scenarioToJson(basicScenario(3));
    j["initial"]["V0"] = {0.1, 0.2};
    EXPECT_TRUE(names(scenarioFromJson(j).problems, "initial.V0"));
    j["initial"]["V0"] = "fast";
    EXPECT_TRUE(names(scenarioFromJson(j).problems, "initial.V0"));
    j["initial"]["V0"] = json::array({0.1, "x", 0.3});
    EXPECT_TRUE(names(scenarioFromJson(j).problems, "initial.V0[1]"));
    j["initial"]["V0"] = 0.1;
    j["initial"]["W0"] = 0.1;
    EXPECT_TRUE(names(scenarioFromJson(j).problems, "initial.W0"));
    Scenario s = basicScenario(3);
    s.initialV = {0.0, NAN, 0.0};
    EXPECT_TRUE(names(validate(s), "initial.V0[1]"));
}

TEST(InitialVelocities, OverrideSetsThem) {
    json j = scenarioToJson(basicScenario(3));
    ASSERT_FALSE(applyOverride(j, "initial.V0=[0.5,0,-0.5]").has_value());
    const Parsed<Scenario> p = scenarioFromJson(j);
    ASSERT_TRUE(p.ok());
    EXPECT_EQ(p.value->initialVelocities(), (std::vector<double>{0.5, 0.0, -0.5}));
}

TEST(InitialVelocities, SweepParametersV0AndV0i) {
    std::string error;
    const auto all = parseSweepParameter("V0", &error);
    ASSERT_TRUE(all.has_value()) << error;
    EXPECT_EQ(all->kind, SweepParameter::Kind::V0All);
    const auto one = parseSweepParameter("V0.2");
    ASSERT_TRUE(one.has_value());
    EXPECT_EQ(one->kind, SweepParameter::Kind::V0One);
    EXPECT_EQ(one->index, 2u);
    EXPECT_EQ(one->name, "V0.2");
    EXPECT_FALSE(parseSweepParameter("V0.x").has_value());
    Scenario s = basicScenario(3);
    s.initialV = {0.1};
    ASSERT_FALSE(applySweepParameter(s, *one, -0.7).has_value());
    EXPECT_EQ(s.initialVelocities(), (std::vector<double>{0.1, -0.7, 0.1}));
    EXPECT_EQ(s.initialDisplacements(), std::vector<double>(3, 0.25));  // X0 untouched
    ASSERT_FALSE(applySweepParameter(s, *all, 0.3).has_value());
    EXPECT_EQ(s.initialVelocities(), std::vector<double>(3, 0.3));
    const std::optional<Problem> beyond = applySweepParameter(s, *parseSweepParameter("V0.4"), 1);
    ASSERT_TRUE(beyond.has_value());
    EXPECT_EQ(beyond->field, "initial.V0");
}

// Eq. 7 integrated with the classical fourth-order Runge–Kutta at a fixed small step, written
// from SPEC §1 without the core's right-hand side or steppers.
std::vector<double> rk4Reference(const Scenario& s, double tauEnd, int steps) {
    const Chain c = s.buildChain();
    const std::size_t n = c.size();
    const double a0 = s.excitation.a0, W = s.excitation.Omega;
    auto f = [&](double t, const std::vector<double>& y) {
        std::vector<double> d(2 * n);
        for (std::size_t i = 0; i < n; ++i) {
            const double xPrev = i == 0 ? a0 * std::cos(W * t) : y[i - 1];
            const double vPrev = i == 0 ? -a0 * W * std::sin(W * t) : y[n + i - 1];
            const double xNext = i + 1 < n ? y[i + 1] : 0.0;
            const double vNext = i + 1 < n ? y[n + i + 1] : 0.0;
            const double x = y[i], v = y[n + i];
            d[i] = v;
            d[n + i] = -c.alphaLeft[i] * (x - xPrev) - c.betaLeft[i] * std::pow(x - xPrev, 3) -
                       c.gammaLeft[i] * (v - vPrev) + c.alphaRight[i] * (xNext - x) +
                       c.betaRight[i] * std::pow(xNext - x, 3) + c.gammaRight[i] * (vNext - v);
        }
        return d;
    };
    std::vector<double> y = s.initialState();
    const double h = tauEnd / steps;
    for (int k = 0; k < steps; ++k) {
        const double t = k * h;
        auto shifted = [&](const std::vector<double>& d, double by) {
            std::vector<double> z = y;
            for (std::size_t i = 0; i < z.size(); ++i) z[i] += by * d[i];
            return z;
        };
        const auto k1 = f(t, y);
        const auto k2 = f(t + h / 2, shifted(k1, h / 2));
        const auto k3 = f(t + h / 2, shifted(k2, h / 2));
        const auto k4 = f(t + h, shifted(k3, h));
        for (std::size_t i = 0; i < y.size(); ++i) {
            y[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
        }
    }
    return y;
}

double maxDifference(const std::vector<double>& a, const std::vector<double>& b) {
    double d = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::fabs(a[i] - b[i]));
    return d;
}

TEST(InitialVelocities, NonzeroV0ChangesTheRunAsAnIndependentIntegrationPredicts) {
    Scenario s = movingStart();
    s.run.rtol = 1e-11;
    s.run.atol = 1e-13;
    const double tauEnd = 10.0;
    const std::vector<double> reference = rk4Reference(s, tauEnd, 20000);
    for (Method method : {Method::Dop853, Method::Dopri5, Method::Rosenbrock4}) {
        s.run.method = method;
        Simulator simulator(s);
        std::vector<double> y;
        ASSERT_EQ(simulator.skipTo(tauEnd, y).status, RunStatus::Finished);
        EXPECT_LT(maxDifference(y, reference), method == Method::Rosenbrock4 ? 1e-6 : 1e-8)
            << methodName(method);
    }
    Scenario rest = s;
    rest.initialV = {0.0};
    EXPECT_GT(maxDifference(rk4Reference(rest, tauEnd, 20000), reference), 0.05);
}

TEST(InitialVelocities, ZeroV0GivesBitForBitTheRunFromRest) {
    Scenario implicitRest = basicScenario(3);
    implicitRest.run.tauEnd = 200;
    Scenario explicitRest = implicitRest;
    explicitRest.initialV = {0.0, 0.0, 0.0};
    const BatchResult a = runAnalysed(implicitRest), b = runAnalysed(explicitRest);
    EXPECT_EQ(a.endState, b.endState);
    EXPECT_EQ(a.outcome.stats.steps, b.outcome.stats.steps);
}

TEST(InitialVelocities, BatchLanesWindowedAndTracedRunsAllStartFromThem) {
    // Several lane-eligible cells: runBatch takes the SIMD lanes, which must agree with the
    // scalar windowed run and the traced Simulator run of each cell, and differ from rest.
    std::vector<Scenario> cells;
    for (int k = 0; k < 4; ++k) {
        Scenario s = movingStart();
        s.run.tauEnd = 100;
        s.initialV = {0.1 * k, -0.2, 0.05 * k};
        cells.push_back(s);
    }
    const std::vector<BatchResult> batch = runBatch(cells, 1);
    ASSERT_EQ(batch.size(), cells.size());
    for (std::size_t k = 0; k < cells.size(); ++k) {
        const BatchResult windowed = runAnalysed(cells[k]);
        const BatchResult traced = runAnalysedTrace(cells[k]);
        ASSERT_EQ(batch[k].endState.size(), 6u);
        EXPECT_LT(maxDifference(batch[k].endState, windowed.endState), 1e-12) << k;
        EXPECT_LT(maxDifference(traced.endState, windowed.endState), 1e-12) << k;
    }
    EXPECT_GT(maxDifference(batch[1].endState, batch[2].endState), 1e-3);
}

TEST(SlowFlowStart, AmplitudeAndPhaseReproduceX0AndV0) {
    Scenario s = movingStart();
    s.initialX = {0.1, -0.2, 0.0};
    const std::size_t n = s.size();
    const std::vector<double> start = slowFlowInitialState(s);
    const double W = s.excitation.Omega;
    for (std::size_t i = 0; i < n; ++i) {
        const double a = start[i], phi = start[n + i];
        EXPECT_NEAR(a * std::cos(phi), s.initialX[i], 1e-15) << i;
        EXPECT_NEAR(-W * a * std::sin(phi), s.initialV[i], 1e-15) << i;
        EXPECT_LT(std::fabs(phi), M_PI / 2 + 1e-15) << i;  // the sign of X_i0 stays in a_i
    }
    // At rest exactly the paper's start a_i = X_i0, φ_i = 0, negative X_i0 included.
    s.initialV = {0.0};
    const std::vector<double> rest = slowFlowInitialState(s);
    for (std::size_t i = 0; i < n; ++i) {
        EXPECT_EQ(rest[i], s.initialX[i]);
        EXPECT_EQ(rest[n + i], 0.0);
    }
}

// max |X_i(full) − a_i cos(Ωτ + φ_i)| over the first periods of the run (Eq. 21's error).
double earlyAveragingError(const Scenario& s, const std::vector<double>* forcedStart) {
    const std::size_t n = s.size();
    std::vector<double> slowTau, slowA, slowPhi;
    Scenario slow = s;
    if (forcedStart != nullptr) {
        // The slow flow from a chosen start: the same equations through a scenario whose
        // initial state maps onto it.
        slow.initialX.assign(forcedStart->begin(), forcedStart->begin() + long(n));
        slow.initialV = {0.0};
    }
    simulateSlowFlow(slow, [&](SlowFlowChunkPtr c) {
        slowTau.insert(slowTau.end(), c->tau.begin(), c->tau.end());
        slowA.insert(slowA.end(), c->a.begin(), c->a.end());
        slowPhi.insert(slowPhi.end(), c->phi.begin(), c->phi.end());
    });
    double worst = 0.0;
    std::size_t k = 0;
    simulate(s, [&](TraceChunkPtr c) {
        for (std::size_t j = 0; j < c->samples() && k < slowTau.size(); ++j, ++k) {
            for (std::size_t i = 0; i < n; ++i) {
                const double approx = reconstructedPosition(slowA[k * n + i], slowPhi[k * n + i],
                                                            s.excitation.Omega, c->tau[j]);
                worst = std::max(worst, std::fabs(c->position(j, i) - approx));
            }
        }
    });
    return worst;
}

TEST(SlowFlowStart, WithV0TheAveragedMotionFollowsTheFullOneFromTheStart) {
    // Near resonance and weakly nonlinear, where averaging holds from the start: one
    // oscillator on a left link driven close to its natural frequency.
    Scenario s = basicScenario(1);
    s.chain.kind = ChainKind::Links;
    s.chain.links.alphaLeft = {1.0};
    s.chain.links.betaLeft = {0.05};
    s.chain.links.gammaLeft = {0.01};
    s.chain.links.alphaRight = s.chain.links.betaRight = s.chain.links.gammaRight = {0.0};
    s.excitation.a0 = 0.02;
    s.excitation.Omega = 1.02;
    s.initialX = {0.3};
    s.initialV = {0.2};
    s.run.tauEnd = 10 * s.excitation.period();
    const double matched = earlyAveragingError(s, nullptr);
    // Ignoring V_i0 (a_i = X_i0, φ_i = 0) starts the averaged motion on another orbit.
    const std::vector<double> ignoring{0.3, 0.0};
    const double ignored = earlyAveragingError(s, &ignoring);
    EXPECT_LT(matched, 0.1 * ignored) << matched << " vs " << ignored;
    EXPECT_GT(ignored, 0.1);
}

}  // namespace
}  // namespace chainlab
