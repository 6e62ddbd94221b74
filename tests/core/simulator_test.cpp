// Simulator behaviour: chunked delivery, live parameter changes, friction toggle, cancel and
// solver failure.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "chainlab/integrate/simulate.hpp"

namespace chainlab {
namespace {

struct Recorder {
    std::vector<double> tau, x0, X, V;
    ChunkSink sink() {
        return [this](TraceChunkPtr c) {
            tau.insert(tau.end(), c->tau.begin(), c->tau.end());
            x0.insert(x0.end(), c->x0.begin(), c->x0.end());
            X.insert(X.end(), c->X.begin(), c->X.end());
            V.insert(V.end(), c->V.begin(), c->V.end());
        };
    }
};

Scenario shortRun() {
    Scenario s = basicScenario(3);
    s.run.tauEnd = 200;
    return s;
}

TEST(Simulator, DeliversTheUniformGridFromZero) {
    const Scenario s = shortRun();
    Recorder r;
    Simulator sim(s, 100);
    const RunOutcome out = sim.advanceTo(s.run.tauEnd, r.sink());
    ASSERT_EQ(out.status, RunStatus::Finished);
    const double h = s.excitation.period() / 200;
    EXPECT_DOUBLE_EQ(sim.gridStep(), h);
    ASSERT_EQ(r.tau.size(), static_cast<std::size_t>(std::floor(200 / h + 1e-9)) + 1);
    for (std::size_t k = 0; k < r.tau.size(); ++k) EXPECT_NEAR(r.tau[k], k * h, 1e-9);
    EXPECT_DOUBLE_EQ(r.X[0], 0.25);  // X_i(0) = X_i0
    EXPECT_DOUBLE_EQ(r.V[0], 0.0);   // X_i'(0) = 0
    EXPECT_DOUBLE_EQ(r.x0[0], 0.5);  // X_0(0) = a0
}

TEST(Simulator, AdvancingInPiecesGivesTheSameSamples) {
    const Scenario s = shortRun();
    Recorder whole, pieces;
    Simulator a(s), b(s);
    a.advanceTo(200, whole.sink());
    for (double t : {13.0, 77.7, 150.0, 200.0}) b.advanceTo(t, pieces.sink());
    ASSERT_EQ(whole.X.size(), pieces.X.size());
    for (std::size_t k = 0; k < whole.X.size(); ++k) ASSERT_DOUBLE_EQ(whole.X[k], pieces.X[k]);
}

TEST(Simulator, ChunksOfOneSampleGiveTheSameTraceAsLongOnes) {
    // Long chunks take a step's samples at once (short chains); one-sample chunks take them one
    // by one through the engine's stateAt: the same values, bit for bit.
    for (std::size_t n : {1, 3, 4, 7}) {
        const Scenario s = [&] {
            Scenario c = basicScenario(n);
            c.run.tauEnd = 150;
            return c;
        }();
        Recorder batched, single;
        Simulator a(s, 4096), b(s, 1);
        ASSERT_EQ(a.advanceTo(s.run.tauEnd, batched.sink()).status, RunStatus::Finished);
        ASSERT_EQ(b.advanceTo(s.run.tauEnd, single.sink()).status, RunStatus::Finished);
        EXPECT_EQ(batched.tau, single.tau) << n;
        EXPECT_EQ(batched.x0, single.x0) << n;
        EXPECT_EQ(batched.X, single.X) << n;
        EXPECT_EQ(batched.V, single.V) << n;
        EXPECT_EQ(a.state(), b.state()) << n;
        EXPECT_GT(batched.tau.size(), 1000u);
    }
}

TEST(Simulator, LiveOmegaChangeKeepsTheExciterContinuousAndTakesEffect) {
    const Scenario s = shortRun();
    Recorder ref, live;
    Simulator a(s), b(s);
    a.advanceTo(200, ref.sink());
    b.advanceTo(100, live.sink());
    const std::size_t before = live.tau.size();
    const double tauSwitch = b.tau();
    b.setExcitation(0.5, 1.0);
    b.advanceTo(200, live.sink());
    ASSERT_EQ(ref.tau.size(), live.tau.size());
    for (std::size_t k = 0; k < before; ++k) ASSERT_DOUBLE_EQ(ref.X[3 * k], live.X[3 * k]);
    // X_0 continuous across the switch: the step is no larger than one sample's change.
    const double h = b.gridStep();
    EXPECT_LT(std::fabs(live.x0[before] - live.x0[before - 1]), 0.5 * 2.0736 * h * 1.01);
    // After it, X_0 = a0 cos(1.0 τ + phase) with the phase that matches at τ_switch.
    const double phase = b.excitation().phase;
    EXPECT_NEAR(std::cos(s.excitation.Omega * tauSwitch), std::cos(1.0 * tauSwitch + phase), 1e-9);
    const std::size_t k = live.tau.size() - 1;
    EXPECT_NEAR(live.x0[k], 0.5 * std::cos(live.tau[k] + phase), 1e-12);
    EXPECT_NE(ref.X[3 * k], live.X[3 * k]);
}

TEST(Simulator, FrictionToggleChangesTheTrajectoryOnlyAfterTheToggle) {
    Scenario s = shortRun();
    s.excitation.Omega = 0.4;
    Recorder off, toggled;
    Simulator a(s), b(s);
    a.advanceTo(100, off.sink());
    b.advanceTo(50, toggled.sink());
    const std::size_t before = toggled.tau.size();
    b.setFriction(Friction{true, 0.05, 1e5});
    EXPECT_EQ(b.stats().method, Method::Rosenbrock4);  // Automatic switches to implicit
    b.advanceTo(100, toggled.sink());
    ASSERT_EQ(off.X.size(), toggled.X.size());
    for (std::size_t k = 0; k < 3 * before; ++k) ASSERT_DOUBLE_EQ(off.X[k], toggled.X[k]);
    double largest = 0.0;
    for (std::size_t k = 3 * before; k < off.X.size(); ++k) {
        largest = std::max(largest, std::fabs(off.X[k] - toggled.X[k]));
    }
    EXPECT_GT(largest, 1e-2);
}

TEST(Simulator, ImplicitAndExplicitMethodsAgreeOnASmoothProblem) {
    Scenario s = shortRun();
    s.run.rtol = 1e-10;
    s.run.atol = 1e-12;
    Scenario implicit = s;
    implicit.run.method = Method::Rosenbrock4;
    Simulator a(s), b(implicit);
    a.advanceTo(200, nullptr);
    b.advanceTo(200, nullptr);
    for (std::size_t k = 0; k < 6; ++k) EXPECT_NEAR(a.state()[k], b.state()[k], 1e-6) << k;
}

TEST(Simulator, CancelStopsWithinAChunkAndKeepsAConsistentTrace) {
    const Scenario s = shortRun();
    std::atomic<bool> cancel{false};
    Recorder r;
    Simulator sim(s, 50);
    int chunks = 0;
    const RunOutcome out = sim.advanceTo(
        200,
        [&](TraceChunkPtr c) {
            r.sink()(c);
            if (++chunks == 3) cancel = true;
        },
        &cancel);
    EXPECT_EQ(out.status, RunStatus::Cancelled);
    EXPECT_LE(r.tau.size(), 3u * 50u + 50u);
    EXPECT_DOUBLE_EQ(sim.tau(), r.tau.back());
    for (std::size_t k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(sim.state()[k], r.X[r.X.size() - 3 + k]);
}

TEST(Simulator, BlowUpIsReportedAndTheDataSoFarDelivered) {
    Scenario s = shortRun();
    s.initialX = {1e120};  // (X_1 − X_0)³ overflows
    Recorder r;
    const RunOutcome out = simulate(s, r.sink());
    EXPECT_EQ(out.status, RunStatus::Failed);
    EXPECT_NE(out.message.find("non-finite"), std::string::npos) << out.message;
    EXPECT_GE(r.tau.size(), 1u);
}

TEST(Simulator, InvalidScenarioFailsWithTheProblems) {
    Scenario s = shortRun();
    s.excitation.Omega = -1;
    const RunOutcome out = simulate(s, nullptr);
    EXPECT_EQ(out.status, RunStatus::Failed);
    EXPECT_NE(out.message.find("excitation.Omega"), std::string::npos);
}

}  // namespace
}  // namespace chainlab
