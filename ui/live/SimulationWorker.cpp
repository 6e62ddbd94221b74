#include "SimulationWorker.hpp"

#include "BackgroundPriority.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "chainlab/model/averaging.hpp"

namespace chainlab::ui {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

// The GUI may hold at most this many undigested chunks; beyond it the worker waits, so an
// "as fast as possible" run can never flood the GUI thread's event queue.
constexpr int kMaxChunksInFlight = 6;
// Wall time one slice aims at: short enough for live edits and pause to feel immediate.
constexpr double kSliceSeconds = 0.02;
// The slow flow is integrated ahead to this horizon at most in "run forever" mode.
constexpr double kSlowFlowMaxHorizon = 2e5;
// Slow-flow samples per delivery (32 periods at 8 a period): the plot fills as it is integrated
// instead of at the end (a whole run of fig7a, n = 10 and Ω = 0.1, is 2546 samples).
constexpr std::size_t kSlowFlowChunkSamples = 256;

}  // namespace

SimulationWorker::SimulationWorker(QuietLanes::Policy slowFlowLanes)
    : slowLanes_(std::move(slowFlowLanes), BackgroundWork::Auxiliary), slowWatch_(this) {
    slowWatch_.setInterval(500);
    connect(&slowWatch_, &QTimer::timeout, this, &SimulationWorker::watchSlowFlow);
}
SimulationWorker::~SimulationWorker() {
    stopSlowFlow();
}

void SimulationWorker::stopSlowFlow() {
    if (slowPass_) slowPass_->giveUp();
    slowLanes_.waitForDone();
    slowPass_.reset();
}

void SimulationWorker::setSpeed(double tauPerSecond) {
    speed_.store(tauPerSecond);
    speedChanged_.store(true);
    wake();
}

void SimulationWorker::waitForRoom(int limit) {
    std::unique_lock<std::mutex> lock(waitMutex_);
    wakeUp_.wait(lock, [&] { return inFlight_.load() < limit || cancel_.load(); });
}

void SimulationWorker::waitUntil(Clock::time_point until, quint64 runId) {
    std::unique_lock<std::mutex> lock(waitMutex_);
    wakeUp_.wait_until(lock, until, [&] {
        return cancel_.load() || runId <= pauseUpTo_.load() || hasPending_.load() ||
               speedChanged_.load();
    });
}

void SimulationWorker::queueLiveEdit(const LiveEdit& edit) {
    std::lock_guard<std::mutex> lock(editMutex_);
    if (edit.excitation) pending_.excitation = edit.excitation;
    if (edit.chain) pending_.chain = edit.chain;
    if (edit.friction) pending_.friction = edit.friction;
    hasPending_.store(true);
    wake();
}

void SimulationWorker::setup(const chainlab::Scenario& scenario, quint64 generation,
                             std::size_t historyCapacity) {
    {
        std::lock_guard<std::mutex> lock(editMutex_);
        pending_ = LiveEdit{};
        hasPending_.store(false);
    }
    if (generation != latestGeneration_.load()) return;  // already superseded
    stopSlowFlow();
    cancel_.store(false);
    scenario_ = scenario;
    generation_ = generation;
    // Chunks of about 2 MB: small enough for a huge n, large enough to amortise the signals.
    const std::size_t bytesPerSample = (2 + 2 * scenario.size()) * sizeof(double);
    const std::size_t chunkSamples = std::clamp<std::size_t>((2u << 20) / bytesPerSample, 16, 4096);
    simulator_ = std::make_unique<Simulator>(scenario, chunkSamples);
    decimator_.reset(scenario.size(), historyCapacity);
    // The averaged equations have no friction term: with friction they describe another model.
    slowFlowValid_ = !scenario.friction.enabled;
    slowFlowHorizon_ = 0.0;
    computeSlowFlow(std::min(scenario.run.tauEnd, kSlowFlowMaxHorizon));
}

// The slow flow (Eqs. 18–19) of the scenario as started, on a coarse grid of 8 samples per
// period (it varies on the slow scale; the plots interpolate). Recomputed from τ = 0 to a
// doubled horizon when a "run forever" run overtakes it.
void SimulationWorker::computeSlowFlow(double horizon) {
    if (!slowFlowValid_ || horizon <= slowFlowHorizon_ || (slowPass_ && !slowPass_->done())) return;
    slowFlowHorizon_ = horizon;
    startSlowFlow();
}

void SimulationWorker::startSlowFlow() {
    Scenario slow = scenario_;
    slow.run.tauEnd = slowFlowHorizon_;
    slow.run.samplesPerPeriod = 8;
    const quint64 generation = generation_, pass = ++slowPasses_;
    slowPass_ = slowLanes_.start([this, slow, generation, pass](QuietLanes::Ticket& ticket) {
        bool first = true;
        const RunOutcome outcome = simulateSlowFlow(
            slow,
            [&](SlowFlowChunkPtr chunk) {
                emit slowFlowReady(std::move(chunk), generation, pass, first);
                first = false;
            },
            ticket.givenUpFlag(), kSlowFlowChunkSamples);
        if (outcome.status == RunStatus::Failed)
            emit slowFlowFailed(QString::fromStdString(outcome.message), generation);
    });
    if (slowPass_->quiet()) slowWatch_.start();  // watched while the worker is idle too
}

void SimulationWorker::watchSlowFlow() {
    if (!slowPass_ || slowPass_->done()) {
        slowWatch_.stop();
        return;
    }
    if (!slowLanes_.starved(*slowPass_)) return;
    slowPass_->giveUp();
    startSlowFlow();  // the quiet lane is still held: on the ordinary one
}

bool SimulationWorker::applyPendingEdits() {
    if (!hasPending_.load()) return false;
    LiveEdit edit;
    {
        std::lock_guard<std::mutex> lock(editMutex_);
        edit = pending_;
        pending_ = LiveEdit{};
        hasPending_.store(false);
    }
    QString what;
    if (edit.excitation) {
        const Excitation& now = simulator_->excitation();
        if (edit.excitation->a0 != now.a0 || edit.excitation->Omega != now.Omega) {
            simulator_->setExcitation(edit.excitation->a0, edit.excitation->Omega);
            what += QStringLiteral("a0, Ω ");
        }
    }
    if (edit.chain) {
        simulator_->setChain(*edit.chain);
        what += QStringLiteral("α, β, γ ");
    }
    if (edit.friction) {
        simulator_->setFriction(*edit.friction);
        what += QStringLiteral("friction ");
    }
    if (what.isEmpty()) return false;
    // From here on the averaged equations of the initial parameters no longer describe the run.
    slowFlowValid_ = false;
    const Excitation& e = simulator_->excitation();
    emit liveEditApplied(simulator_->tau(), e.a0, e.Omega, e.phase, what.trimmed(), generation_);
    return true;
}

void SimulationWorker::run(double tauTarget, quint64 generation, quint64 runId) {
    lowerThreadPriority(BackgroundWork::Simulation);
    if (!simulator_ || generation != generation_ || generation != latestGeneration_.load()) {
        emit stopped(cancelReason_.load(), QString(), 0.0, generation);
        return;
    }
    const auto sink = [this](TraceChunkPtr chunk) {
        // Back-pressure: wait (cancellably) while the GUI is behind.
        waitForRoom(kMaxChunksInFlight);
        // A slice's last chunk is mostly reserved, unused space: keep only what it holds.
        if (chunk->tau.capacity() > 2 * chunk->tau.size())
            chunk = std::make_shared<const TraceChunk>(*chunk);
        HistorySlicePtr history = decimator_.decimate(*chunk);
        inFlight_.fetch_add(1);
        emit chunkReady(std::move(chunk), std::move(history), generation_);
    };

    auto paceStart = Clock::now();
    double paceTau = simulator_->tau();
    auto rateStart = Clock::now();
    std::uint64_t rateSteps = simulator_->stats().steps;
    double stepsPerSecond = 0.0;
    double sliceTau = simulator_->excitation().period();
    auto lastProgress = Clock::now();

    StopReason reason = StopReason::Finished;
    QString message;
    bool reachedTarget = false;
    while (true) {
        if (cancel_.load()) {
            reason = cancelReason_.load();
            break;
        }
        if (runId <= pauseUpTo_.load()) {
            reason = StopReason::Paused;
            break;
        }
        if (applyPendingEdits() || speedChanged_.exchange(false)) {
            paceStart = Clock::now();
            paceTau = simulator_->tau();
        }
        const double tau = simulator_->tau();
        // The last grid sample may lie up to one step h short of the target: done once a slice
        // to the target itself has finished.
        if (reachedTarget || tau >= tauTarget) break;
        watchSlowFlow();
        if (std::isinf(tauTarget) && tau > 0.9 * slowFlowHorizon_ &&
            slowFlowHorizon_ < kSlowFlowMaxHorizon)
            computeSlowFlow(
                std::min(2.0 * std::max(slowFlowHorizon_, 1000.0), kSlowFlowMaxHorizon));

        double next;
        const double speed = speed_.load();
        if (speed > 0.0) {
            // Paced: stay level with wall time, a slice ahead at most.
            const double due = paceTau + speed * secondsSince(paceStart);
            if (tau >= due) {
                // Ahead of wall time: sleep until the run is due again (or a request comes).
                waitUntil(paceStart + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>((tau - paceTau) / speed)),
                          runId);
                continue;
            }
            next = std::min(due + speed * kSliceSeconds, tauTarget);
        } else {
            next = std::min(tau + sliceTau, tauTarget);
        }
        const auto sliceStart = Clock::now();
        const RunOutcome outcome = simulator_->advanceTo(next, sink, &cancel_);
        const double sliceWall = secondsSince(sliceStart);
        if (speed <= 0.0 && outcome.status == RunStatus::Finished) {
            // Adapt the slice so that one takes about kSliceSeconds of wall time.
            const double factor = std::clamp(kSliceSeconds / std::max(sliceWall, 1e-4), 0.5, 2.0);
            sliceTau = std::max(simulator_->gridStep(), sliceTau * factor);
        }
        const double rateWall = secondsSince(rateStart);
        if (rateWall > 0.25) {
            const std::uint64_t steps = outcome.stats.steps;
            stepsPerSecond = static_cast<double>(steps - rateSteps) / rateWall;
            rateSteps = steps;
            rateStart = Clock::now();
        }
        if (secondsSince(lastProgress) > 0.05) {
            emit progress(simulator_->tau(), stepsPerSecond, generation_);
            lastProgress = Clock::now();
        }
        if (outcome.status == RunStatus::Finished && next >= tauTarget) reachedTarget = true;
        if (outcome.status == RunStatus::Cancelled) {
            reason = cancelReason_.load();
            break;
        }
        if (outcome.status == RunStatus::Failed) {
            reason = StopReason::Failed;
            message = QString::fromStdString(outcome.message);
            break;
        }
    }
    emit progress(simulator_->tau(), stepsPerSecond, generation_);
    emit stopped(reason, message, simulator_->tau(), generation_);
}

}  // namespace chainlab::ui
