// The slow-flow plot's curves brought up to the store frame by frame equal the curves built in
// one go from the same store: same points (the decimation depends only on how far the run got),
// a_i and θ_i from the slow-flow samples themselves, e_i = X_i − a_i cos(Ωτ + φ_i) at stored
// trace samples; and they start over when the slow flow is cut.
#include <gtest/gtest.h>

#include <cmath>

#include "chainlab/model/averaging.hpp"
#include "plots/SlowFlowCurves.hpp"

using namespace chainlab;
using namespace chainlab::ui;

namespace {

constexpr std::size_t kN = 3;
constexpr double kH = 0.05, kOmega = 1.3, kPhase0 = 0.2;

// Samples [first, first + count) of a trace X_i = 0.1·i·cos(Ωτ) + 1e-3·τ (so e_i is not zero).
TraceChunkPtr traceChunk(std::size_t first, std::size_t count) {
    auto c = std::make_shared<TraceChunk>();
    c->n = kN;
    for (std::size_t s = first; s < first + count; ++s) {
        const double tau = kH * static_cast<double>(s);
        c->tau.push_back(tau);
        c->x0.push_back(std::cos(kOmega * tau));
        for (std::size_t i = 1; i <= kN; ++i) {
            c->X.push_back(0.1 * static_cast<double>(i) * std::cos(kOmega * tau) + 1e-3 * tau);
            c->V.push_back(0.0);
        }
    }
    return c;
}

// Slow-flow samples every 4 trace steps: a_i = 0.1·i + 1e-4·τ, φ_i = −0.3·i + 0.01·τ.
SlowFlowChunkPtr slowChunk(std::size_t first, std::size_t count) {
    auto c = std::make_shared<SlowFlowChunk>();
    c->n = kN;
    for (std::size_t s = first; s < first + count; ++s) {
        const double tau = 4 * kH * static_cast<double>(s);
        c->tau.push_back(tau);
        for (std::size_t i = 1; i <= kN; ++i) {
            c->a.push_back(0.1 * static_cast<double>(i) + 1e-4 * tau);
            c->phi.push_back(-0.3 * static_cast<double>(i) + 0.01 * tau);
        }
    }
    return c;
}

void expectSame(const SlowFlowCurves& a, const SlowFlowCurves& b) {
    ASSERT_EQ(a.curves().size(), b.curves().size());
    EXPECT_EQ(a.stride(), b.stride());
    for (std::size_t k = 0; k < a.curves().size(); ++k) {
        EXPECT_EQ(a.curves()[k].t, b.curves()[k].t) << k;
        EXPECT_EQ(a.curves()[k].a, b.curves()[k].a) << k;
        EXPECT_EQ(a.curves()[k].theta, b.curves()[k].theta) << k;
    }
}

}  // namespace

TEST(SlowFlowCurves, FrameByFrameEqualsOneGoAndStaysWithinTheBudget) {
    TraceStore store;
    store.reset(kN, kH, 1000);
    const std::vector<std::size_t> chosen{1, 3};
    SlowFlowCurves live(100);
    for (std::size_t chunk = 0; chunk < 200; ++chunk) {
        store.append(traceChunk(400 * chunk, 400));
        store.appendSlowFlow(slowChunk(100 * chunk, 100));
        live.update(store, chosen, kOmega, kPhase0);
        ASSERT_LE(live.curves()[0].t.size(), 100);
        ASSERT_LE(live.curves()[0].errorT.size(), 100);
    }
    SlowFlowCurves once(100);
    once.update(store, chosen, kOmega, kPhase0);
    expectSame(live, once);
    // 20000 slow-flow samples in at most 100 points: a stride of 256 (a power of 2), the
    // samples s ≡ 0 (mod 256) themselves.
    EXPECT_EQ(live.stride(), 256u);
    const SlowFlowCurves::Curve& c = live.curves()[1];  // oscillator 3
    ASSERT_GT(c.t.size(), 50);
    for (qsizetype j = 0; j < c.t.size(); ++j) {
        const double tau = 4 * kH * 256.0 * static_cast<double>(j);
        EXPECT_DOUBLE_EQ(c.t[j], tau);
        EXPECT_DOUBLE_EQ(c.a[j], 0.3 + 1e-4 * tau);
        const double theta = std::remainder(-0.3, 2.0 * M_PI);  // φ_3 − φ_2
        EXPECT_NEAR(c.theta[j], theta, 1e-12);
    }
    // e_i at stored trace samples, increasing, from the slow flow interpolated there.
    ASSERT_GT(c.errorT.size(), 40);
    for (qsizetype j = 0; j < c.errorT.size(); ++j) {
        const double tau = c.errorT[j];
        if (j > 0) {
            EXPECT_GT(tau, c.errorT[j - 1]);
        }
        const double X = 0.3 * std::cos(kOmega * tau) + 1e-3 * tau;
        const double a = 0.3 + 1e-4 * tau, phi = -0.9 + 0.01 * tau;
        EXPECT_NEAR(c.error[j], X - reconstructedPosition(a, phi + kPhase0, kOmega, tau), 1e-9)
            << tau;
    }
}

TEST(SlowFlowCurves, StartOverWhenTheSlowFlowIsCutOrTheChoiceChanges) {
    TraceStore store;
    store.reset(kN, kH, 1000);
    SlowFlowCurves curves(100);
    for (std::size_t chunk = 0; chunk < 10; ++chunk) {
        store.append(traceChunk(400 * chunk, 400));
        store.appendSlowFlow(slowChunk(100 * chunk, 100));
    }
    curves.update(store, {2}, kOmega, kPhase0);
    const double lastBefore = curves.curves()[0].t.back();
    EXPECT_GT(lastBefore, 100.0);
    // A live edit at τ = 50 cuts the slow flow: no point after it remains.
    store.truncateSlowFlowAt(50.0);
    curves.update(store, {2}, kOmega, kPhase0);
    EXPECT_LE(curves.curves()[0].t.back(), 50.0);
    EXPECT_LE(curves.curves()[0].errorT.back(), 50.0);
    // Another choice of oscillators: the curves of those.
    curves.update(store, {1, 2}, kOmega, kPhase0);
    ASSERT_EQ(curves.curves().size(), 2u);
    SlowFlowCurves fresh(100);
    fresh.update(store, {1, 2}, kOmega, kPhase0);
    expectSame(curves, fresh);
}
