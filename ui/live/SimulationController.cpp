#include "SimulationController.hpp"

#include <QElapsedTimer>
#include <QMetaObject>
#include <algorithm>
#include <cmath>
#include <limits>

#include "chainlab/integrate/simulate.hpp"

namespace chainlab::ui {

namespace {

// Full-resolution samples kept: the analysis window plus its history, and at least 50 periods
// for the sliding plots, within 96 MB whatever n is.
std::size_t recentSamplesFor(const Scenario& s) {
    const std::size_t periods = std::max<std::size_t>(
        static_cast<std::size_t>(std::max(1, s.analysis.windowPeriods)) + 2, 50);
    const std::size_t wanted = periods * static_cast<std::size_t>(s.run.samplesPerPeriod);
    const std::size_t bytesPerSample = (2 + 2 * s.size()) * sizeof(double);
    return std::min(wanted, (96u << 20) / bytesPerSample);
}

bool sameRunSetup(const Scenario& a, const Scenario& b) {
    return a.size() == b.size() && a.chain.kind == b.chain.kind &&
           a.initialDisplacements() == b.initialDisplacements() &&
           a.initialVelocities() == b.initialVelocities() &&
           a.run.samplesPerPeriod == b.run.samplesPerPeriod && a.run.rtol == b.run.rtol &&
           a.run.atol == b.run.atol && a.run.method == b.run.method;
}

bool sameFriction(const Friction& a, const Friction& b) {
    return a.enabled == b.enabled && a.mu == b.mu && a.eta == b.eta;
}

// GUI time per pass of the event loop for appending received chunks: well under the frame
// steps' budget, since a pass may run both (the drain's and the frame's timers fall due
// together).
constexpr double kDrainBudgetMs = 0.75;

}  // namespace

SimulationController::SimulationController(QObject* parent, QuietLanes::Policy slowFlowLanes)
    : QObject(parent) {
    qRegisterMetaType<chainlab::TraceChunkPtr>("chainlab::TraceChunkPtr");
    qRegisterMetaType<chainlab::SlowFlowChunkPtr>("chainlab::SlowFlowChunkPtr");
    qRegisterMetaType<chainlab::ui::HistorySlicePtr>("chainlab::ui::HistorySlicePtr");
    qRegisterMetaType<chainlab::ui::StopReason>("chainlab::ui::StopReason");
    worker_ = new SimulationWorker(std::move(slowFlowLanes));
    worker_->moveToThread(&thread_);
    connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
    connect(worker_, &SimulationWorker::chunkReady, this, &SimulationController::onChunk);
    connect(worker_, &SimulationWorker::slowFlowReady, this, &SimulationController::onSlowFlow);
    connect(worker_, &SimulationWorker::slowFlowFailed, this,
            [this](const QString& message, quint64 generation) {
                if (generation != generation_) return;
                slowFlowProblem_ = message;
                emit slowFlowFailed(message);
            });
    connect(worker_, &SimulationWorker::progress, this, &SimulationController::onProgress);
    connect(worker_, &SimulationWorker::liveEditApplied, this, &SimulationController::onLiveEdit);
    connect(worker_, &SimulationWorker::stopped, this, &SimulationController::onStopped);
    drainTimer_.setObjectName(QStringLiteral("chunkDrainTimer"));
    drainTimer_.setInterval(0);
    connect(&drainTimer_, &QTimer::timeout, this, [this] { drainChunks(kDrainBudgetMs); });
    thread_.setObjectName(QStringLiteral("chainlab-simulation"));
    thread_.start();
    scenario_ = basicScenario(3);
}

SimulationController::~SimulationController() {
    // The running slice returns within one solver step.
    worker_->supersede(++generation_, StopReason::Cancelled);
    thread_.quit();
    thread_.wait();
}

double SimulationController::tauTarget() const {
    return forever_ ? std::numeric_limits<double>::infinity() : scenario_.run.tauEnd;
}

void SimulationController::setState(State state) {
    if (state_ == state) return;
    state_ = state;
    emit stateChanged();
}

void SimulationController::load(const Scenario& scenario) {
    scenario_ = scenario;
    restart(false);
}

void SimulationController::reset() {
    restart(false);
}

void SimulationController::restart(bool keepRunning) {
    const quint64 generation = ++generation_;
    worker_->supersede(generation);
    dropPendingChunks();
    runsInFlight_ = 0;
    stepTarget_ = -1.0;
    markers_.clear();
    tau_ = 0.0;
    stepsPerSecond_ = 0.0;
    lastError_.clear();
    slowFlowProblem_.clear();
    liveExcitation_ = scenario_.excitation;
    const double h = scenario_.excitation.period() / std::max(1, scenario_.run.samplesPerPeriod);
    store_.reset(scenario_.size(), h, recentSamplesFor(scenario_));
    SimulationWorker* worker = worker_;
    const Scenario scenario = scenario_;
    const std::size_t capacity = store_.historyCapacity();
    QMetaObject::invokeMethod(
        worker_,
        [worker, scenario, generation, capacity] { worker->setup(scenario, generation, capacity); },
        Qt::QueuedConnection);
    worker_->setSpeed(speed_);
    emit runRestarted();
    setState(State::Idle);
    if (keepRunning) run();
}

void SimulationController::startWorkerRun(double target) {
    SimulationWorker* worker = worker_;
    const quint64 generation = generation_;
    const quint64 runId = ++runCounter_;
    ++runsInFlight_;
    QMetaObject::invokeMethod(
        worker_, [worker, target, generation, runId] { worker->run(target, generation, runId); },
        Qt::QueuedConnection);
    setState(State::Running);
}

void SimulationController::run() {
    if (!validate(scenario_).empty()) return;
    if (state_ == State::Running || state_ == State::Finished || state_ == State::Failed) return;
    stepTarget_ = -1.0;
    startWorkerRun(tauTarget());
}

void SimulationController::pause() {
    if (state_ != State::Running) return;
    worker_->requestPause(runCounter_);
}

void SimulationController::step() {
    if (state_ == State::Running || state_ == State::Failed) return;
    if (!validate(scenario_).empty()) return;
    stepTarget_ = tau_ + liveExcitation_.period();
    if (!forever_) stepTarget_ = std::min(stepTarget_, scenario_.run.tauEnd);
    if (stepTarget_ <= tau_) return;
    startWorkerRun(stepTarget_);
}

void SimulationController::setSpeed(double tauPerSecond) {
    speed_ = tauPerSecond;
    worker_->setSpeed(tauPerSecond);
}

void SimulationController::setRunForever(bool runForever) {
    if (forever_ == runForever) return;
    forever_ = runForever;
    if (state_ == State::Running) {
        // The worker's target changes: pause it and continue towards the new one.
        worker_->requestPause(runCounter_);
        startWorkerRun(tauTarget());
    }
}

SimulationController::EditKind SimulationController::applyEdit(const Scenario& edited) {
    // An invalid edit is not taken: the run keeps the last valid scenario (Run is disabled).
    if (!validate(edited).empty()) return EditKind::None;
    const Scenario previous = scenario_;
    scenario_ = edited;
    const bool started = tau_ > 0.0 || !store_.empty();
    if (!started || !sameRunSetup(previous, edited)) {
        restart(state_ == State::Running);
        return EditKind::Restart;
    }
    LiveEdit edit;
    if (edited.excitation.a0 != previous.excitation.a0 ||
        edited.excitation.Omega != previous.excitation.Omega)
        edit.excitation = edited.excitation;
    const Chain chain = edited.buildChain();
    if (!sameChain(chain, previous.buildChain())) edit.chain = chain;
    if (!sameFriction(edited.friction, previous.friction)) edit.friction = edited.friction;
    const bool live = edit.excitation || edit.chain || edit.friction;
    if (live) worker_->queueLiveEdit(edit);
    const bool targetChanged = edited.run.tauEnd != previous.run.tauEnd;
    if (targetChanged && state_ == State::Running && !forever_) {
        worker_->requestPause(runCounter_);
        startWorkerRun(tauTarget());
    } else if (targetChanged && state_ == State::Finished &&
               tau_ + store_.gridStep() <= edited.run.tauEnd) {
        setState(State::Paused);
    }
    if (live) return EditKind::Live;
    return targetChanged ? EditKind::TargetOnly : EditKind::None;
}

void SimulationController::onChunk(chainlab::TraceChunkPtr chunk,
                                   chainlab::ui::HistorySlicePtr history, quint64 generation) {
    if (generation != generation_) {
        worker_->chunkConsumed();
        return;
    }
    pendingChunks_.push_back({std::move(chunk), std::move(history)});
    if (!drainTimer_.isActive()) drainTimer_.start();
}

void SimulationController::drainChunks(double budgetMs) {
    QElapsedTimer spent;
    spent.start();
    while (!pendingChunks_.empty()) {
        const PendingChunk next = std::move(pendingChunks_.front());
        pendingChunks_.pop_front();
        worker_->chunkConsumed();
        // O(chunk): the worker has decimated it already.
        store_.append(next.chunk, next.history);
        tau_ = store_.lastTau();
        emit chunkAppended(next.chunk);
        if (budgetMs >= 0.0 && spent.nsecsElapsed() > budgetMs * 1e6) break;
    }
    if (pendingChunks_.empty()) drainTimer_.stop();
}

void SimulationController::dropPendingChunks() {
    for (std::size_t k = 0; k < pendingChunks_.size(); ++k) worker_->chunkConsumed();
    pendingChunks_.clear();
    drainTimer_.stop();
}

void SimulationController::onSlowFlow(chainlab::SlowFlowChunkPtr chunk, quint64 generation,
                                      quint64 pass, bool restart) {
    if (generation != generation_ || !chunk) return;
    if (restart ? pass < slowPass_ : pass != slowPass_) return;  // of a given-up pass
    if (restart) {
        slowPass_ = pass;
        store_.resetSlowFlow();
        // Keep the slow flow cut where the first live edit made it stale.
        if (!markers_.empty()) store_.truncateSlowFlowAt(markers_.front().tau);
    }
    store_.appendSlowFlow(chunk);  // kept as delivered, no copy
}

void SimulationController::onProgress(double tau, double stepsPerSecond, quint64 generation) {
    if (generation != generation_) return;
    tau_ = std::max(tau_, tau);
    stepsPerSecond_ = stepsPerSecond;
    emit progressed();
}

void SimulationController::onLiveEdit(double tau, double a0, double Omega, double phase,
                                      const QString& what, quint64 generation) {
    if (generation != generation_) return;
    liveExcitation_.a0 = a0;
    liveExcitation_.Omega = Omega;
    liveExcitation_.phase = phase;
    markers_.push_back({tau, what});
    store_.truncateSlowFlowAt(tau);
    emit liveEditApplied(tau, what);
}

void SimulationController::onStopped(StopReason reason, const QString& message, double tau,
                                     quint64 generation) {
    if (generation != generation_) return;
    drainChunks(-1.0);  // what the run delivered is in the store before it counts as stopped
    runsInFlight_ = std::max(0, runsInFlight_ - 1);
    if (tau > 0.0) tau_ = std::max(tau_, tau);
    if (runsInFlight_ > 0) return;  // a newer run request is queued behind this one
    // Finished only when the sample grid has reached τ_end (the last sample lies within one
    // step h of it); a single step that ends earlier leaves the run paused.
    const bool atEnd = !forever_ && tau_ + store_.gridStep() > scenario_.run.tauEnd;
    stepTarget_ = -1.0;
    lastStopReason_ = reason;
    if (reason == StopReason::Failed) {
        lastError_ = message;
        setState(State::Failed);
        emit failed(message);
    } else if (reason == StopReason::Finished && atEnd) {
        setState(State::Finished);
    } else {
        setState(State::Paused);
    }
    emit stopped(reason);
}

}  // namespace chainlab::ui
