#include "SimulationWorker.hpp"

#include "BackgroundPriority.hpp"

#include <QThread>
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

SimulationWorker::SimulationWorker() {
    slowPool_.setMaxThreadCount(1);
}
SimulationWorker::~SimulationWorker() {
    stopSlowFlow();
}

void SimulationWorker::stopSlowFlow() {
    slowCancel_.store(true);
    slowPool_.waitForDone();
    slowCancel_.store(false);
}

void SimulationWorker::setSpeed(double tauPerSecond) {
    speed_.store(tauPerSecond);
    speedChanged_.store(true);
}

void SimulationWorker::queueLiveEdit(const LiveEdit& edit) {
    std::lock_guard<std::mutex> lock(editMutex_);
    if (edit.excitation) pending_.excitation = edit.excitation;
    if (edit.chain) pending_.chain = edit.chain;
    if (edit.friction) pending_.friction = edit.friction;
    hasPending_.store(true);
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
    if (!slowFlowValid_ || horizon <= slowFlowHorizon_ || slowPool_.activeThreadCount() > 0) return;
    Scenario slow = scenario_;
    slow.run.tauEnd = horizon;
    slow.run.samplesPerPeriod = 8;
    slowFlowHorizon_ = horizon;
    const quint64 generation = generation_;
    slowPool_.start([this, slow, generation] {
        lowerThreadPriority(BackgroundWork::Auxiliary);
        bool first = true;
        const RunOutcome outcome = simulateSlowFlow(
            slow,
            [&](SlowFlowChunkPtr chunk) {
                emit slowFlowReady(std::move(chunk), generation, first);
                first = false;
            },
            &slowCancel_, kSlowFlowChunkSamples);
        if (outcome.status == RunStatus::Failed)
            emit slowFlowFailed(QString::fromStdString(outcome.message), generation);
    });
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
        emit stopped(static_cast<int>(RunStatus::Cancelled), QString(), 0.0, generation);
        return;
    }
    const auto sink = [this](TraceChunkPtr chunk) {
        // Back-pressure: wait (cancellably) while the GUI is behind.
        while (inFlight_.load() >= kMaxChunksInFlight && !cancel_.load()) QThread::usleep(500);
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

    RunStatus status = RunStatus::Finished;
    QString message;
    bool paused = false;
    bool reachedTarget = false;
    while (true) {
        if (cancel_.load()) {
            status = RunStatus::Cancelled;
            break;
        }
        if (runId <= pauseUpTo_.load()) {
            paused = true;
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
                QThread::msleep(2);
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
            status = RunStatus::Cancelled;
            break;
        }
        if (outcome.status == RunStatus::Failed) {
            status = RunStatus::Failed;
            message = QString::fromStdString(outcome.message);
            break;
        }
    }
    emit progress(simulator_->tau(), stepsPerSecond, generation_);
    emit stopped(paused ? -1 : static_cast<int>(status), message, simulator_->tau(), generation_);
}

}  // namespace chainlab::ui
