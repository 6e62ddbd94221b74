#include "LiveSession.hpp"

#include <algorithm>
#include <cmath>

#include "chainlab/integrate/window_memory.hpp"
#include "files/Autosave.hpp"

namespace chainlab::ui {

LiveSession::LiveSession(QObject* parent) : QObject(parent) {
    qRegisterMetaType<chainlab::ui::LiveSession::Origin>("chainlab::ui::LiveSession::Origin");
    scenario_ = controller_.scenario();
    connect(&controller_, &SimulationController::runRestarted, this, &LiveSession::onRunRestarted);
    connect(&controller_, &SimulationController::stopped, this, &LiveSession::onStopped);
    connect(&analysis_, &LiveAnalysis::resultReady, this, &LiveSession::viewsStale);
    analysisTimer_.setObjectName(QStringLiteral("analysisTimer"));  // named for the GUI bench
    connect(&analysisTimer_, &QTimer::timeout, this, &LiveSession::requestAnalysis);
    analysisTimer_.start(500);
}

LiveSession::~LiveSession() = default;

void LiveSession::load(const Scenario& scenario, bool valid) {
    scenario_ = scenario;
    if (valid) controller_.load(scenario);
    emit scenarioChanged(scenario_, Origin::Loaded);
}

SimulationController::EditKind LiveSession::edit(const Scenario& scenario, bool valid,
                                                 Origin origin) {
    scenario_ = scenario;
    const auto kind =
        valid ? controller_.applyEdit(scenario) : SimulationController::EditKind::None;
    emit scenarioChanged(scenario_, origin);
    return kind;
}

void LiveSession::setAnalysedOscillators(std::vector<std::size_t> oscillators) {
    analysed_ = std::move(oscillators);
}

void LiveSession::onRunRestarted() {
    analysis_.clear();
    startExcitation_ = controller_.scenario().excitation;
    emit runRestarted();
}

void LiveSession::onStopped(StopReason reason) {
    if (reason == StopReason::Finished &&
        controller_.state() == SimulationController::State::Finished)
        emit message(
            tr("Run %1 at τ = %2").arg(stopReasonText(reason)).arg(controller_.tau(), 0, 'f', 1));
    else if (reason == StopReason::Failed)
        emit message(tr("Run failed: %1").arg(controller_.lastError()));
    emit viewsStale();
    requestAnalysis();  // a final analysis of the stopped run
}

void LiveSession::requestAnalysis() {
    const TraceStore& store = controller_.store();
    if (store.empty()) return;
    const AnalysisResultPtr& latest = analysis_.latest();
    if (!controller_.isRunning() && latest && latest->tauTo >= store.lastTau()) return;
    const int windowPeriods = std::max(1, controller_.scenario().analysis.windowPeriods);
    const Excitation excitation = controller_.liveExcitation();
    // The live analysis copies its window (positions and velocities): not started when that
    // cannot fit; the run and the plots go on.
    const long lags =
        store.gridStep() > 0.0 ? std::lround(excitation.period() / store.gridStep()) : 0;
    const std::size_t samples =
        static_cast<std::size_t>(windowPeriods + 1) * static_cast<std::size_t>(std::max(0L, lags)) +
        2;
    const std::string tooLarge =
        windowTooLarge(store.n(), static_cast<int>(lags), windowPeriods, samples,
                       WindowContents::PositionsAndVelocities, windowMemoryLimit());
    if (!tooLarge.empty()) {
        emit analysisUnavailable(
            tr("No steady-state analysis: %1").arg(QString::fromStdString(tooLarge)));
        return;
    }
    std::vector<std::size_t> oscillators = analysed_;
    oscillators.erase(std::remove_if(oscillators.begin(), oscillators.end(),
                                     [&](std::size_t i) { return i < 1 || i > store.n(); }),
                      oscillators.end());
    if (oscillators.empty()) oscillators.push_back(store.n());
    analysis_.request(store, excitation, windowPeriods, oscillators, controller_.generation());
}

void LiveSession::enableAutosave(const QString& directory, int intervalMs,
                                 std::function<std::string()> snapshot) {
    autosave_ = std::make_unique<Autosave>(directory);
    autosave_->begin(std::move(snapshot), intervalMs);
}

}  // namespace chainlab::ui
