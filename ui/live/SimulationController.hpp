// GUI-thread side of the simulation: owns the worker QThread and the TraceStore, turns the
// buttons (run, pause, step, reset) into worker calls, and decides per edit whether it can be
// applied live (Ω, a0, α, β, γ, μ, η, friction on/off: continue from the current state) or
// needs a restart (n, initial state, sampling, tolerances, method).
#pragma once

#include <QObject>
#include <QString>
#include <QThread>
#include <QTimer>
#include <deque>
#include <vector>

#include "SimulationWorker.hpp"
#include "TraceStore.hpp"
#include "chainlab/model/model.hpp"

namespace chainlab::ui {

class SimulationController : public QObject {
    Q_OBJECT
  public:
    enum class State { Idle, Running, Paused, Finished, Failed };
    enum class EditKind { None, Live, Restart, TargetOnly };

    struct Marker {
        double tau;
        QString what;
    };

    // slowFlowLanes: where the worker integrates the slow flow (tests hold its quiet lane).
    explicit SimulationController(QObject* parent = nullptr, QuietLanes::Policy slowFlowLanes = {});
    ~SimulationController() override;

    // A new run at τ = 0, not started.
    void load(const Scenario& scenario);
    void run();
    void pause();
    void reset();
    void step();                         // one excitation period
    void setSpeed(double tauPerSecond);  // ≤ 0: as fast as possible
    double speed() const { return speed_; }
    void setRunForever(bool runForever);
    bool runForever() const { return forever_; }
    // Applies the edited scenario the way the physics allows (see the header comment).
    EditKind applyEdit(const Scenario& edited);

    const Scenario& scenario() const { return scenario_; }
    const TraceStore& store() const { return store_; }
    State state() const { return state_; }
    bool isRunning() const { return state_ == State::Running; }
    double tau() const { return tau_; }
    double tauTarget() const;
    double stepsPerSecond() const { return stepsPerSecond_; }
    const Excitation& liveExcitation() const { return liveExcitation_; }
    const std::vector<Marker>& markers() const { return markers_; }
    quint64 generation() const { return generation_; }
    QString lastError() const { return lastError_; }
    // Why the worker's last run of this generation stopped (Finished before any run).
    StopReason lastStopReason() const { return lastStopReason_; }
    // Why the slow flow of this run could not be integrated; empty when it could (or is still
    // being integrated).
    QString slowFlowProblem() const { return slowFlowProblem_; }

  signals:
    void stateChanged();
    void progressed();
    void runRestarted();
    void liveEditApplied(double tau, const QString& what);
    void failed(const QString& message);
    // A run of this generation stopped (a finished step, a pause, the end, a failure).
    void stopped(chainlab::ui::StopReason reason);
    void slowFlowFailed(const QString& message);
    // Each chunk as it enters the store (views that must see every sample, not only the
    // latest ones the store keeps at full resolution).
    void chunkAppended(const chainlab::TraceChunkPtr& chunk);

  private:
    void restart(bool keepRunning);
    void startWorkerRun(double target);
    void setState(State state);
    void onChunk(chainlab::TraceChunkPtr chunk, chainlab::ui::HistorySlicePtr history,
                 quint64 generation);
    void onSlowFlow(chainlab::SlowFlowChunkPtr chunk, quint64 generation, quint64 pass,
                    bool restart);
    void onProgress(double tau, double stepsPerSecond, quint64 generation);
    void onLiveEdit(double tau, double a0, double Omega, double phase, const QString& what,
                    quint64 generation);
    void onStopped(StopReason reason, const QString& message, double tau, quint64 generation);
    // Appends the chunks received so far to the store, for at most budgetMs of GUI time
    // (the rest on the next pass of the event loop); budgetMs < 0: all of them.
    void drainChunks(double budgetMs);
    void dropPendingChunks();

    QThread thread_;
    // Chunks received but not yet in the store. At n = 3 the worker delivers ~1000 chunks a
    // second; appended in the event that brought them, several landed in one pass of the
    // event loop (10+ ms). Each counts against the worker's back-pressure until appended.
    struct PendingChunk {
        TraceChunkPtr chunk;
        HistorySlicePtr history;
    };
    std::deque<PendingChunk> pendingChunks_;
    QTimer drainTimer_;
    SimulationWorker* worker_ = nullptr;
    TraceStore store_;
    Scenario scenario_;
    Excitation liveExcitation_;
    std::vector<Marker> markers_;
    State state_ = State::Idle;
    quint64 generation_ = 0;
    quint64 slowPass_ = 0;  // the slow-flow pass the store holds
    int runsInFlight_ = 0;
    quint64 runCounter_ = 0;  // id of the latest run posted to the worker
    double tau_ = 0.0, stepsPerSecond_ = 0.0, speed_ = 0.0;
    double stepTarget_ = -1.0;  // target of a single step, < 0 when none
    bool forever_ = false;
    QString lastError_;
    StopReason lastStopReason_ = StopReason::Finished;
    QString slowFlowProblem_;
};

}  // namespace chainlab::ui
