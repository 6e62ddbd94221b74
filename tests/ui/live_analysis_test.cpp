// The live analysis on QuietLanes: a quiet job runs in the idle scheduling class and delivers
// the analysis of the store's latest window; a quiet job held past the patience is given up,
// the ordinary lane delivers instead and the given-up result is never shown; without the quiet
// lane every job runs on the ordinary one.
#include <gtest/gtest.h>
#include <sched.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QSemaphore>
#include <QThread>
#include <atomic>
#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include "BackgroundPriority.hpp"
#include "live/LiveAnalysis.hpp"
#include "live/TraceStore.hpp"

using namespace chainlab;
using namespace chainlab::ui;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kOmega = 1.0, kA0 = 0.5, kA1 = 0.3, kA2 = 0.7;
constexpr int kLags = 64;  // samples per period
constexpr int kWindowPeriods = 4;
const double kH = 2.0 * kPi / kOmega / kLags;

QCoreApplication& application() {
    static int argc = 1;
    static char name[] = "live_analysis_test";
    static char* argv[] = {name, nullptr};
    static QCoreApplication app(argc, argv);
    return app;
}

// X_0 = a0 cos Ωτ, X_1 in phase with it, X_2 in anti-phase with X_1.
TraceChunkPtr periods(std::size_t firstSample, int count) {
    auto c = std::make_shared<TraceChunk>();
    c->n = 2;
    for (std::size_t s = firstSample; s < firstSample + static_cast<std::size_t>(count) * kLags;
         ++s) {
        const double tau = kH * static_cast<double>(s);
        const double phase = kOmega * tau;
        c->tau.push_back(tau);
        c->x0.push_back(kA0 * std::cos(phase));
        c->X.push_back(kA1 * std::cos(phase));
        c->X.push_back(-kA2 * std::cos(phase));
        c->V.push_back(-kA1 * kOmega * std::sin(phase));
        c->V.push_back(kA2 * kOmega * std::sin(phase));
    }
    return c;
}

struct LiveRun {
    TraceStore store;
    std::size_t samples = 0;
    LiveRun() { store.reset(2, kH, 100000); }
    void addPeriods(int count) {
        store.append(periods(samples, count));
        samples += static_cast<std::size_t>(count) * kLags;
    }
};

Excitation excitation() {
    Excitation e;
    e.a0 = kA0;
    e.Omega = kOmega;
    return e;
}

bool request(LiveAnalysis& analysis, const LiveRun& run, quint64 generation) {
    return analysis.request(run.store, excitation(), kWindowPeriods, {1, 2}, generation);
}

// Runs the event loop until `done` or 20 s have passed.
bool waitUntil(const std::function<bool()>& done) {
    QElapsedTimer timer;
    timer.start();
    while (!done()) {
        if (timer.elapsed() > 20000) return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        QThread::msleep(1);
    }
    return true;
}

void expectTheChainsAnalysis(const AnalysisResult& result, const LiveRun& run) {
    EXPECT_DOUBLE_EQ(result.tauTo, run.store.lastTau());
    ASSERT_TRUE(result.summary.valid);
    ASSERT_EQ(result.summary.oscillators.size(), 2u);
    EXPECT_NEAR(result.summary.oscillators[0].harmonicAmplitude, kA1, 1e-12);
    EXPECT_NEAR(result.summary.oscillators[1].harmonicAmplitude, kA2, 1e-12);
    EXPECT_NEAR(result.summary.oscillators[1].range, 2.0 * kA2, 1e-12);
    EXPECT_EQ(result.summary.oscillators[0].regimeVsExciter, Regime::InPhase);
    EXPECT_EQ(result.summary.oscillators[1].regime, Regime::AntiPhase);
    ASSERT_EQ(result.curves.size(), 2u);
}

TEST(LiveAnalysis, AQuietJobRunsInTheIdleClassAndDeliversTheWindowsAnalysis) {
    application();
    if (!mayUseSeveralCores()) GTEST_SKIP() << "one core: the quiet lane is not used";
    std::atomic<int> policy{-1};
    QuietLanes::Policy lanes;
    lanes.onQuietJobStart = [&] { policy = ::sched_getscheduler(0); };
    LiveAnalysis analysis(lanes);
    ASSERT_TRUE(analysis.quietLaneInUse());
    LiveRun run;
    run.addPeriods(10);
    ASSERT_TRUE(request(analysis, run, 7));
    EXPECT_TRUE(analysis.busy());
    EXPECT_FALSE(request(analysis, run, 8));  // one job at a time
    ASSERT_TRUE(waitUntil([&] { return analysis.latest() != nullptr; }));
    EXPECT_EQ(policy.load(), SCHED_IDLE);
    EXPECT_EQ(analysis.latest()->generation, 7u);
    expectTheChainsAnalysis(*analysis.latest(), run);
    EXPECT_FALSE(analysis.busy());
}

TEST(LiveAnalysis, AQuietJobHeldPastThePatienceIsGivenUpAndTheOrdinaryLaneDelivers) {
    application();
    if (!mayUseSeveralCores()) GTEST_SKIP() << "one core: the quiet lane is not used";
    QSemaphore release;
    std::atomic<int> quietStarts{0};
    QuietLanes::Policy lanes;
    lanes.patienceMs = 400;
    lanes.onQuietJobStart = [&] {
        if (++quietStarts == 1) release.acquire();  // the first quiet job starves
    };
    LiveAnalysis analysis(lanes);
    std::vector<quint64> shown;
    QObject::connect(&analysis, &LiveAnalysis::resultReady,
                     [&] { shown.push_back(analysis.latest()->generation); });
    LiveRun run;
    run.addPeriods(10);
    QElapsedTimer sinceFirst;
    sinceFirst.start();
    ASSERT_TRUE(request(analysis, run, 1));
    ASSERT_TRUE(waitUntil([&] { return quietStarts == 1; }));
    if (sinceFirst.elapsed() < lanes.patienceMs) {
        EXPECT_TRUE(analysis.busy());
        EXPECT_FALSE(request(analysis, run, 2));  // still waiting for the quiet job
    }
    ASSERT_TRUE(waitUntil([&] { return sinceFirst.elapsed() > lanes.patienceMs; }));
    run.addPeriods(3);
    ASSERT_TRUE(request(analysis, run, 3));  // gives the quiet job up: on the ordinary lane
    ASSERT_TRUE(waitUntil([&] { return !shown.empty(); }));
    EXPECT_EQ(shown, std::vector<quint64>{3});
    expectTheChainsAnalysis(*analysis.latest(), run);
    // While the given-up job holds the quiet lane, jobs stay on the ordinary one.
    run.addPeriods(1);
    ASSERT_TRUE(request(analysis, run, 4));
    ASSERT_TRUE(waitUntil([&] { return shown.back() == 4; }));
    EXPECT_EQ(quietStarts.load(), 1);

    release.release();
    // Once the given-up job has let its lane go, the next job runs quiet again.
    run.addPeriods(2);
    ASSERT_TRUE(waitUntil([&] {
        if (!analysis.busy()) request(analysis, run, 5);
        return quietStarts == 2;
    }));
    ASSERT_TRUE(waitUntil([&] { return !analysis.busy() && shown.back() == 5; }));
    for (quint64 g : shown) EXPECT_NE(g, 1u) << "the given-up job's result was shown";
    expectTheChainsAnalysis(*analysis.latest(), run);
}

TEST(LiveAnalysis, WithoutTheQuietLaneEveryJobRunsOnTheOrdinaryOne) {
    application();
    std::atomic<int> quietStarts{0};
    QuietLanes::Policy lanes;
    lanes.quietLane = false;
    lanes.onQuietJobStart = [&] { ++quietStarts; };
    LiveAnalysis analysis(lanes);
    EXPECT_FALSE(analysis.quietLaneInUse());
    LiveRun run;
    run.addPeriods(10);
    for (quint64 generation = 1; generation <= 3; ++generation) {
        ASSERT_TRUE(request(analysis, run, generation));
        ASSERT_TRUE(waitUntil([&] { return !analysis.busy(); }));
        ASSERT_NE(analysis.latest(), nullptr);
        EXPECT_EQ(analysis.latest()->generation, generation);
        expectTheChainsAnalysis(*analysis.latest(), run);
        run.addPeriods(1);
    }
    EXPECT_EQ(quietStarts.load(), 0);
}

}  // namespace
