// The worker that owns the core Simulator, living on its own QThread. It integrates in short
// slices (advanceTo(τ + slice)) so that live parameter changes, speed changes, pause and
// cancel are taken between slices, and the cancel flag handed to advanceTo stops a slice
// within one solver step. Chunks leave by queued signal as immutable shared pointers, each with
// its decimated history slice (the O(history) side of the trace never runs in the GUI thread).
// Whenever it waits (the GUI behind by too many chunks, a paced run ahead of wall time) it
// sleeps on a condition variable that every request from the GUI signals: a pause, a cancel, a
// consumed chunk or an edit wakes it at once, no polling. Each run ends with a StopReason.
#pragma once

#include <QObject>
#include <QString>
#include <QTimer>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>

#include "QuietLanes.hpp"
#include "StopReason.hpp"
#include "TraceStore.hpp"
#include "chainlab/integrate/simulate.hpp"
#include "chainlab/integrate/trace.hpp"
#include "chainlab/model/model.hpp"

namespace chainlab::ui {

// What the GUI wants changed; taken by the worker between slices.
struct LiveEdit {
    std::optional<Excitation> excitation;  // a0, Ω (the phase is the simulator's)
    std::optional<Chain> chain;
    std::optional<Friction> friction;
};

class SimulationWorker : public QObject {
    Q_OBJECT
  public:
    // The slow flow runs on QuietLanes of this policy.
    explicit SimulationWorker(QuietLanes::Policy slowFlowLanes = {});
    ~SimulationWorker() override;

    // Thread-safe, callable from the GUI thread.
    // Supersedes every run of an older generation (they return at once or at the next step),
    // which report `why` as their stop reason.
    void supersede(quint64 generation, StopReason why = StopReason::Restarted) {
        latestGeneration_.store(generation);
        cancelReason_.store(why);
        cancel_.store(true);
        wake();
    }
    // Pauses every run posted with an id ≤ runId (a run posted later is not affected).
    void requestPause(quint64 runId) {
        quint64 now = pauseUpTo_.load();
        while (now < runId && !pauseUpTo_.compare_exchange_weak(now, runId)) {
        }
        wake();
    }
    void setSpeed(double tauPerSecond);  // ≤ 0: as fast as possible
    void queueLiveEdit(const LiveEdit& edit);
    void chunkConsumed() {
        inFlight_.fetch_sub(1);
        wake();
    }

  public slots:
    // Worker thread: a new run (generation tags every chunk so stale ones can be dropped);
    // historyCapacity is the GUI store's, so the worker decimates exactly as the store would.
    void setup(const chainlab::Scenario& scenario, quint64 generation, std::size_t historyCapacity);
    // Integrates until tauTarget (∞ for "run forever"), a pause, a cancel or a failure.
    void run(double tauTarget, quint64 generation, quint64 runId);

  signals:
    // With each raw chunk its decimated history samples, so the GUI thread only links them.
    void chunkReady(chainlab::TraceChunkPtr chunk, chainlab::ui::HistorySlicePtr history,
                    quint64 generation);
    // Each integration of the slow flow has a larger `pass`; its first chunk starts the curves
    // over (restart), and chunks of an older pass than the last restart are stale.
    void slowFlowReady(chainlab::SlowFlowChunkPtr chunk, quint64 generation, quint64 pass,
                       bool restart);
    // The averaged equations could not be integrated (e.g. singular at a zero amplitude).
    void slowFlowFailed(QString message, quint64 generation);
    void progress(double tau, double stepsPerSecond, quint64 generation);
    void liveEditApplied(double tau, double a0, double Omega, double phase, QString what,
                         quint64 generation);
    // message: why it failed (Failed only).
    void stopped(chainlab::ui::StopReason reason, QString message, double tau, quint64 generation);

  private:
    // Starts the slow flow to `horizon` on its own thread, so the run never waits for it.
    void computeSlowFlow(double horizon);
    // Integrates the slow flow from τ = 0 to its horizon, on the quiet lane if it is free.
    void startSlowFlow();
    // Worker thread, in the run loop and on a timer: a quiet pass that starves is given up and
    // integrated again on the ordinary lane.
    void watchSlowFlow();
    void stopSlowFlow();
    bool applyPendingEdits();
    // Wakes a wait below (after the flag it waits on was set, so no wake-up is lost).
    void wake() {
        { const std::lock_guard<std::mutex> lock(waitMutex_); }
        wakeUp_.notify_all();
    }
    // Sleeps until the GUI holds fewer than `limit` chunks, or a cancel.
    void waitForRoom(int limit);
    // Sleeps until `until`, or sooner when a request of the GUI (cancel, pause of runId, edit,
    // speed) wants the run loop's attention.
    void waitUntil(std::chrono::steady_clock::time_point until, quint64 runId);

    std::unique_ptr<Simulator> simulator_;
    HistoryDecimator decimator_;
    Scenario scenario_;
    quint64 generation_ = 0;
    double slowFlowHorizon_ = 0.0;
    QuietLanes slowLanes_;
    QuietLanes::TicketPtr slowPass_;
    quint64 slowPasses_ = 0;
    QTimer slowWatch_;
    bool slowFlowValid_ = true;

    std::atomic<quint64> latestGeneration_{0};
    std::atomic<bool> cancel_{false};
    std::atomic<StopReason> cancelReason_{StopReason::Restarted};
    std::mutex waitMutex_;
    std::condition_variable wakeUp_;
    std::atomic<quint64> pauseUpTo_{0};
    std::atomic<int> inFlight_{0};
    std::atomic<double> speed_{0.0};
    std::atomic<bool> speedChanged_{false};
    std::mutex editMutex_;
    LiveEdit pending_;
    std::atomic<bool> hasPending_{false};
};

}  // namespace chainlab::ui
