// The live session's parts: the frame scheduler (dirty views on screen drawn, hidden ones kept
// dirty, the pacing computed from the refresh rate, the steps' costs), a live plot's refresh,
// the worker's stop reasons, and a loaded preset or session shown by every control from the
// session's one scenario.
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QGuiApplication>
#include <QScreen>
#include <QSemaphore>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QThread>
#include <QtTest>
#include <atomic>
#include <cmath>
#include <ctime>
#include <limits>

#include "BackgroundPriority.hpp"
#include "MainWindow.hpp"
#include "ParameterPanel.hpp"
#include "chainlab/model/averaging.hpp"
#include "chainlab/model/presets.hpp"
#include "chainview/ChainScene.hpp"
#include "chainview/ChainView.hpp"
#include "live/FrameScheduler.hpp"
#include "live/SimulationWorker.hpp"
#include "plots/PlotBase.hpp"
#include "plots/SlowFlowPlot.hpp"
#include "ui_test_support.hpp"

using namespace chainlab;
using namespace chainlab::ui;

namespace {

// A view that counts its updates and draws and is shown or hidden at will.
struct CountingView {
    bool shown = true;
    bool pending = false;
    int updates = 0, draws = 0;
    FrameScheduler::View view(const QString& name) {
        FrameScheduler::View v;
        v.name = name;
        v.onScreen = [this] { return shown; };
        v.update = [this] { ++updates; };
        v.draw = [this] {
            ++draws;
            pending = false;
        };
        v.drawPending = [this] { return pending; };
        return v;
    }
};

MainWindow::Options quietOptions() {
    MainWindow::Options o;
    o.autosave = false;
    o.restoreLayout = false;
    o.confirmations = false;
    return o;
}

double threadCpuMs() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) / 1e6;
}

// A live plot whose own part of the refresh is counted and says whether it changed anything.
class CountingPlot : public PlotBase {
  public:
    CountingPlot() : PlotBase(QStringLiteral("counting")) {}
    using PlotBase::limitChosen;
    using PlotBase::skipUnchangedTrace;
    using PlotBase::TraceChange;
    bool hasData() const override { return true; }
    int updates = 0;
    bool changes = true;
    std::vector<std::size_t> chosen;
    TraceChange change = TraceChange::None;

  protected:
    bool updateFrom(const Refresh& refresh) override {
        ++updates;
        chosen = refresh.chosen;
        change = refresh.change;
        return changes;
    }
};

bool sameFriction(const Friction& a, const Friction& b) {
    return a.enabled == b.enabled && a.mu == b.mu && a.eta == b.eta;
}

}  // namespace

class LiveSessionTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { testing::isolate(); }

    void dirtyViewsOnScreenAreDrawnHiddenOnesWait() {
        FrameScheduler frames;
        CountingView a, b, hidden;
        hidden.shown = false;
        const auto ia = frames.addView(a.view("a"));
        const auto ib = frames.addView(b.view("b"));
        const auto ih = frames.addView(hidden.view("hidden"));
        int starts = 0;
        frames.setFrameStartHook([&] { ++starts; });
        // Every view starts dirty: the first frame draws those on screen.
        QVERIFY(frames.drawFrameNow());
        QCOMPARE(a.updates, 1);
        QCOMPARE(b.updates, 1);
        QCOMPARE(hidden.updates, 0);
        QCOMPARE(hidden.draws, 0);
        QCOMPARE(starts, 1);
        QCOMPARE(frames.framesDrawn(), quint64(1));
        QVERIFY(!frames.isDirty(ia));
        QVERIFY(frames.isDirty(ih));
        // Nothing new: no frame at all.
        QVERIFY(!frames.drawFrameNow());
        QCOMPARE(frames.framesDrawn(), quint64(1));
        // Only b is dirty: only b is updated and drawn.
        frames.markDirty(ib);
        QVERIFY(frames.drawFrameNow());
        QCOMPARE(a.updates, 1);
        QCOMPARE(b.updates, 2);
        QCOMPARE(a.draws, 1);
        QCOMPARE(b.draws, 2);
        // A draw wanted without new data (a zoom) draws without an update, and no frame start.
        a.pending = true;
        QVERIFY(frames.drawFrameNow());
        QCOMPARE(a.updates, 1);
        QCOMPARE(a.draws, 2);
        QCOMPARE(starts, 2);
        // The hidden view, shown, catches up on the next frame without being marked again.
        hidden.shown = true;
        QVERIFY(frames.drawFrameNow());
        QCOMPARE(hidden.updates, 1);
        QCOMPARE(hidden.draws, 1);
        QCOMPARE(a.updates, 1);
        // New data mark every view; a hidden one keeps its mark until shown.
        b.shown = false;
        frames.markAllDirty();
        QVERIFY(frames.drawFrameNow());
        QCOMPARE(a.updates, 2);
        QCOMPARE(hidden.updates, 2);
        QCOMPARE(b.updates, 2);
        QVERIFY(frames.isDirty(ib));
    }

    void aFramesStepsYieldWhenTheBudgetIsSpent() {
        FrameScheduler frames;
        CountingView a, b;
        frames.addView(a.view("a"));
        frames.addView(b.view("b"));
        // No budget: one step per pass of the event loop (update a, update b, draw a, draw b,
        // the frame's end).
        frames.setStepBudgetMs(0.0);
        QVERIFY(frames.tick());
        QCOMPARE(a.updates, 1);
        QCOMPARE(b.updates, 0);
        QVERIFY(frames.frameInProgress());
        // A tick while a frame is in progress plans nothing new: the frame finishes first.
        QVERIFY(!frames.tick());
        QCOMPARE(b.updates, 0);
        QTRY_COMPARE(frames.framesDrawn(), quint64(1));
        QCOMPARE(b.updates, 1);
        QCOMPARE(a.draws, 1);
        QCOMPARE(b.draws, 1);
        // An unlimited budget draws a whole frame in one tick.
        frames.setStepBudgetMs(std::numeric_limits<double>::infinity());
        frames.markAllDirty();
        QVERIFY(frames.tick());
        QVERIFY(!frames.frameInProgress());
        QCOMPARE(frames.framesDrawn(), quint64(2));
    }

    void stepsCountTheirWallAndCpuTime() {
        FrameScheduler frames;
        FrameScheduler::View busy;
        busy.name = QStringLiteral("busy");
        // Computes for 3 ms of CPU time, then sleeps 20 ms (wall time only).
        busy.update = [] {
            const double start = threadCpuMs();
            while (threadCpuMs() - start < 3.0) {
            }
        };
        busy.draw = [] { QThread::msleep(20); };
        frames.addView(std::move(busy));
        QVERIFY(frames.drawFrameNow());
        const std::vector<FrameScheduler::StepStats> stats = frames.stepStats();
        const auto named = [&](const QString& name) {
            for (const auto& s : stats)
                if (s.name == name) return s;
            return FrameScheduler::StepStats{};
        };
        const FrameScheduler::StepStats update = named(QStringLiteral("busy update"));
        const FrameScheduler::StepStats draw = named(QStringLiteral("busy draw"));
        QCOMPARE(update.count, std::size_t(1));
        QCOMPARE(draw.count, std::size_t(1));
        QVERIFY(update.cpuLongestMs >= 3.0);
        QVERIFY(update.longestMs >= update.cpuLongestMs);
        QVERIFY(draw.longestMs >= 20.0);
        QVERIFY(draw.cpuLongestMs < 10.0);
        QCOMPARE(draw.cpuTotalMs, draw.cpuLongestMs);
        frames.resetStepStats();
        for (const auto& s : frames.stepStats()) QCOMPARE(s.cpuTotalMs, 0.0);
    }

    void aPlotsRefreshRunsItsOwnPartThenTheReplotItAsksFor() {
        TraceStore store;
        store.reset(3, 0.01, 64);
        PlotContext context;
        context.store = &store;
        context.chosen = {1, 2, 3};
        CountingPlot plot;
        plot.setStagedReplot(true);
        plot.limitChosen(2);
        plot.refresh(context);
        QCOMPARE(plot.updates, 1);
        QCOMPARE(plot.chosen, (std::vector<std::size_t>{1, 2}));
        QVERIFY(plot.change == CountingPlot::TraceChange::Chosen);
        QVERIFY(plot.replotPending());
        plot.replot();
        QVERIFY(!plot.replotPending());
        // Nothing new in the store: the plot's own part still runs (it may draw from other
        // sources); one that changed nothing asks for no replot.
        plot.changes = false;
        plot.refresh(context);
        QCOMPARE(plot.updates, 2);
        QVERIFY(plot.change == CountingPlot::TraceChange::None);
        QVERIFY(!plot.replotPending());
        // A plot drawn from the trace alone is skipped until the store or the choice changes.
        plot.changes = true;
        plot.skipUnchangedTrace();
        plot.refresh(context);
        QCOMPARE(plot.updates, 2);
        QVERIFY(!plot.replotPending());
        store.resetSlowFlow();  // a new revision
        plot.refresh(context);
        QCOMPARE(plot.updates, 3);
        QVERIFY(plot.change == CountingPlot::TraceChange::Data);
        QVERIFY(plot.replotPending());
        // A third oscillator chosen beyond the limit changes nothing the plot is handed.
        context.chosen = {1, 2, 5};
        plot.refresh(context);
        QCOMPARE(plot.updates, 3);
        context.chosen = {2};
        plot.refresh(context);
        QCOMPARE(plot.updates, 4);
        QVERIFY(plot.change == CountingPlot::TraceChange::Chosen);
        QCOMPARE(plot.chosen, (std::vector<std::size_t>{2}));
    }

    void pacingFollowsTheRefreshRate() {
        QCOMPARE(FrameScheduler::frameIntervalMs(60.0), 1000.0 / 60.0);
        QCOMPARE(FrameScheduler::frameIntervalMs(144.0), 1000.0 / 144.0);
        // No rate or nonsense: the 60 Hz default.
        QCOMPARE(FrameScheduler::frameIntervalMs(0.0), 1000.0 / 60.0);
        QCOMPARE(FrameScheduler::frameIntervalMs(std::nan("")), 1000.0 / 60.0);
        QCOMPARE(FrameScheduler::refreshRateOf(nullptr), 60.0);
        if (QGuiApplication::platformName() == QLatin1String("offscreen"))
            QCOMPARE(FrameScheduler::refreshRateOf(QGuiApplication::primaryScreen()), 60.0);
        FrameScheduler frames;
        QCOMPARE(frames.refreshRate(), 60.0);
        frames.setRefreshRate(75.0);
        QCOMPARE(frames.frameIntervalMs(), 1000.0 / 75.0);
        frames.setRefreshRate(-1.0);
        QCOMPARE(frames.refreshRate(), 60.0);
        const double h = 1000.0 / 60.0;
        // On time or early: one interval after the last due time, whenever the tick ran.
        QCOMPARE(FrameScheduler::nextDueMs(100.0, 101.0, h), 100.0 + h);
        QCOMPARE(FrameScheduler::nextDueMs(100.0, 115.0, h), 100.0 + h);
        // Late by less than an interval: due at once, the phase kept (60 ticks a second).
        QCOMPARE(FrameScheduler::nextDueMs(100.0, 125.0, h), 100.0 + h);
        // More than an interval behind: the missed ticks are dropped.
        QCOMPARE(FrameScheduler::nextDueMs(100.0, 200.0, h), 200.0);
        // Sixty ticks on time span one second.
        double due = 0.0;
        for (int k = 0; k < 60; ++k) due = FrameScheduler::nextDueMs(due, due, h);
        QVERIFY(std::abs(due - 1000.0) < 1e-9);
    }

    // The slow flow's quiet pass held past the patience (as an idle-class thread is while other
    // work fills the cores): it is integrated again on the ordinary lane, the store gets the
    // whole curve, and what the held pass delivers once let go is dropped.
    void aStarvedSlowFlowIsIntegratedAgainOnTheOrdinaryLane() {
        if (!mayUseSeveralCores()) QSKIP("one core: every pass runs on the ordinary lane");
        QSemaphore release;
        std::atomic<int> quietStarts{0};
        QuietLanes::Policy lanes;
        lanes.patienceMs = 200;
        lanes.onQuietJobStart = [&] {
            if (++quietStarts == 1) release.acquire();
        };
        SimulationController controller(nullptr, lanes);
        Scenario s = basicScenario(3);
        s.run.tauEnd = 200.0;
        controller.load(s);
        const TraceStore& store = controller.store();
        QTRY_COMPARE_WITH_TIMEOUT(quietStarts.load(), 1, 20000);
        const double end = s.run.tauEnd - s.excitation.period() / 8.0;
        QTRY_VERIFY_WITH_TIMEOUT(
            store.slowSamples() > 0 && store.slowTau(store.slowSamples() - 1) >= end - 1e-9, 20000);
        release.release();
        QTest::qWait(300);  // the held pass stops at its first step and delivers its τ = 0 chunk

        // The same curve as the slow flow integrated here, sample for sample.
        Scenario slow = s;
        slow.run.samplesPerPeriod = 8;
        std::vector<SlowFlowChunkPtr> expected;
        simulateSlowFlow(slow, [&](SlowFlowChunkPtr chunk) { expected.push_back(chunk); });
        std::size_t k = 0;
        for (const SlowFlowChunkPtr& chunk : expected)
            for (std::size_t j = 0; j < chunk->samples(); ++j, ++k) {
                QVERIFY(k < store.slowSamples());
                QCOMPARE(store.slowTau(k), chunk->tau[j]);
                for (std::size_t i = 1; i <= 3; ++i) {
                    QCOMPARE(store.slowA(k, i), chunk->a[j * 3 + i - 1]);
                    QCOMPARE(store.slowPhi(k, i), chunk->phi[j * 3 + i - 1]);
                }
            }
        QCOMPARE(store.slowSamples(), k);
        QCOMPARE(quietStarts.load(), 1);
    }

    void workerReportsWhyItStopped() {
        qRegisterMetaType<chainlab::ui::StopReason>("chainlab::ui::StopReason");
        QThread thread;
        auto* worker = new SimulationWorker;
        worker->moveToThread(&thread);
        connect(&thread, &QThread::finished, worker, &QObject::deleteLater);
        // The GUI's side of the back-pressure: every chunk is consumed at once.
        connect(
            worker, &SimulationWorker::chunkReady, worker, [worker] { worker->chunkConsumed(); },
            Qt::DirectConnection);
        QSignalSpy stopped(worker, &SimulationWorker::stopped);
        thread.start();
        Scenario s = basicScenario(3);
        s.run.tauEnd = 50.0;
        auto setup = [&](quint64 generation) {
            worker->supersede(generation);
            QMetaObject::invokeMethod(
                worker, [worker, s, generation] { worker->setup(s, generation, 1u << 16); });
        };
        auto run = [&](double target, quint64 generation, quint64 runId) {
            QMetaObject::invokeMethod(worker, [worker, target, generation, runId] {
                worker->run(target, generation, runId);
            });
        };
        auto reasonOf = [&](int k) { return stopped.at(k).at(0).value<StopReason>(); };
        // Run to a target: finished there.
        setup(1);
        run(10.0, 1, 1);
        QTRY_COMPARE(stopped.count(), 1);
        QCOMPARE(reasonOf(0), StopReason::Finished);
        QVERIFY(stopped.at(0).at(2).toDouble() >= 10.0 - s.excitation.period() / 64);
        // Run forever, then pause: paused.
        run(std::numeric_limits<double>::infinity(), 1, 2);
        QTest::qWait(50);
        worker->requestPause(2);
        QTRY_COMPARE(stopped.count(), 2);
        QCOMPARE(reasonOf(1), StopReason::Paused);
        // Run forever, then a newer run supersedes it: restarted.
        run(std::numeric_limits<double>::infinity(), 1, 3);
        QTest::qWait(50);
        setup(2);
        QTRY_COMPARE(stopped.count(), 3);
        QCOMPARE(reasonOf(2), StopReason::Restarted);
        QCOMPARE(stopped.at(2).at(3).toULongLong(), 1ull);  // the superseded generation
        // A paced run (slower than it could) waits between slices; a cancel ends that wait.
        worker->setSpeed(1.0);
        run(std::numeric_limits<double>::infinity(), 2, 4);
        QTest::qWait(50);
        worker->supersede(3, StopReason::Cancelled);
        QTRY_COMPARE(stopped.count(), 4);
        QCOMPARE(reasonOf(3), StopReason::Cancelled);
        thread.quit();
        thread.wait();
        QCOMPARE(stopReasonText(StopReason::Restarted), QStringLiteral("restarted"));
    }

    // A run the solver cannot continue ((X_1 − X_0)³ overflows at once): failed, with the
    // solver's reason, and the samples up to the failure delivered.
    void workerReportsASolverFailure() {
        qRegisterMetaType<chainlab::ui::StopReason>("chainlab::ui::StopReason");
        QThread thread;
        auto* worker = new SimulationWorker;
        worker->moveToThread(&thread);
        connect(&thread, &QThread::finished, worker, &QObject::deleteLater);
        std::atomic<int> chunks{0};
        connect(
            worker, &SimulationWorker::chunkReady, worker,
            [worker, &chunks] {
                ++chunks;
                worker->chunkConsumed();
            },
            Qt::DirectConnection);
        QSignalSpy stopped(worker, &SimulationWorker::stopped);
        thread.start();
        Scenario s = basicScenario(3);
        s.run.tauEnd = 50.0;
        s.initialX = {1e120};
        worker->supersede(1);
        QMetaObject::invokeMethod(worker, [worker, s] {
            worker->setup(s, 1, 1u << 16);
            worker->run(10.0, 1, 1);
        });
        QTRY_COMPARE(stopped.count(), 1);
        thread.quit();
        thread.wait();
        QCOMPARE(stopped.at(0).at(0).value<StopReason>(), StopReason::Failed);
        const QString message = stopped.at(0).at(1).toString();
        QVERIFY2(message.contains(QStringLiteral("non-finite")), qPrintable(message));
        QVERIFY(stopped.at(0).at(2).toDouble() < 10.0);  // it stopped short of the target
        QCOMPARE(stopped.at(0).at(3).toULongLong(), 1ull);
        QVERIFY(chunks.load() >= 1);
    }

    // Whatever changes the scenario (a preset, a session, the chain view's toggle), every
    // control that shows a model value shows the session's one scenario.
    void everyControlShowsTheOneScenario() {
        qputenv("CHAINLAB_PRESET_DIR", CHAINLAB_SOURCE_PRESETS);
        const std::vector<PresetInfo> presets = listPresets();
        QVERIFY(!presets.empty());
        MainWindow w(quietOptions());
        auto* toggle = w.chainView()->findChild<QCheckBox*>(QStringLiteral("frictionToggle"));
        auto* mu = w.chainView()->findChild<QDoubleSpinBox*>(QStringLiteral("frictionMu"));
        auto* eta = w.chainView()->findChild<QDoubleSpinBox*>(QStringLiteral("frictionEta"));
        QVERIFY(toggle && mu && eta);
        auto* slowFlow = w.findChild<SlowFlowPlot*>();
        QVERIFY(slowFlow);
        auto checkShown = [&](const Scenario& expected, const std::string& what) {
            const Friction f = expected.friction;
            const Scenario session = w.session().scenario();
            QVERIFY2(scenarioToJson(session) == scenarioToJson(w.panel()->scenario()),
                     what.c_str());
            QVERIFY2(sameFriction(session.friction, f), what.c_str());
            QVERIFY2(sameFriction(w.panel()->scenario().friction, f), what.c_str());
            QVERIFY2(sameFriction(w.chainView()->friction(), f), what.c_str());
            QVERIFY2(toggle->isChecked() == f.enabled, what.c_str());
            // The spin boxes round to their decimals (4 for μ, 0 for η).
            QVERIFY2(std::abs(mu->value() - f.mu) <= 0.5e-4 + 1e-12, what.c_str());
            QVERIFY2(std::abs(eta->value() - f.eta) <= 0.5 + 1e-9 * f.eta, what.c_str());
            QVERIFY2(slowFlow->frictionEnabled() == f.enabled, what.c_str());
            // The chain view's caption, as its scene draws it.
            SceneStyle style;
            style.mu = f.mu;
            style.eta = f.eta;
            QString caption;
            for (const TextLabel& label :
                 buildChainGeometry(w.chainView()->currentFrame(), {}, style, QSizeF(800, 300))
                     .labels)
                if (label.text.contains(QLatin1String("dry friction"))) caption = label.text;
            const QString expectedCaption = f.enabled
                                                ? QStringLiteral("dry friction on (μ = %1, η = %2)")
                                                      .arg(f.mu, 0, 'g', 4)
                                                      .arg(f.eta, 0, 'g', 4)
                                                : QStringLiteral("dry friction off");
            QVERIFY2(caption.contains(expectedCaption), qPrintable(caption));
            QVERIFY2(w.controller().scenario().excitation.Omega == expected.excitation.Omega,
                     what.c_str());
        };
        int withFriction = 0;
        for (const PresetInfo& p : presets) {
            QVERIFY2(w.loadPreset(QString::fromStdString(p.name)), p.name.c_str());
            const Parsed<Scenario> preset = loadPreset(p.name);
            QVERIFY(preset.ok());
            withFriction += preset.value->friction.enabled;
            checkShown(*preset.value, p.name);
        }
        QVERIFY2(withFriction > 0, "no preset with friction: the toggle is not exercised");
        // The chain view's toggle changes the scenario: the panel, the session and the slow
        // flow's note follow it.
        QVERIFY(w.loadPreset(QString::fromStdString(presets.front().name)));
        const bool before = w.session().scenario().friction.enabled;
        toggle->click();
        QCOMPARE(w.session().scenario().friction.enabled, !before);
        checkShown(w.session().scenario(), "after the chain view's toggle");
        // A saved session comes back into every control.
        const Scenario toggled = w.session().scenario();
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("s.chainlab"));
        QString error;
        QVERIFY2(w.saveSessionFile(path, &error), qPrintable(error));
        QVERIFY(w.loadPreset(QString::fromStdString(presets.front().name)));
        QCOMPARE(w.session().scenario().friction.enabled, before);
        QVERIFY2(w.openSessionFile(path, &error), qPrintable(error));
        checkShown(toggled, "the session reopened");
    }
};

QTEST_MAIN(LiveSessionTest)
#include "live_session_test.moc"
