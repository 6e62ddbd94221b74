#include "ScreenshotRun.hpp"

#include <QCoreApplication>
#include <algorithm>

#include "MainWindow.hpp"
#include "OscillatorChooser.hpp"
#include "files/PngFile.hpp"
#include "plots/ModesPlot.hpp"
#include "plots/PlotBase.hpp"

namespace chainlab::ui {

ScreenshotRun::ScreenshotRun(MainWindow& window, double tau, QString output, double wallCapSeconds,
                             QObject* parent)
    : QObject(parent),
      window_(window),
      tau_(tau),
      output_(std::move(output)),
      wallCap_(wallCapSeconds) {
    poll_.setInterval(50);
    connect(&poll_, &QTimer::timeout, this, &ScreenshotRun::poll);
}

void ScreenshotRun::start() {
    SimulationController& c = window_.controller();
    Scenario s = c.scenario();
    const double target = std::min(tau_ > 0.0 ? tau_ : s.run.tauEnd, kMaxTau);
    if (target != s.run.tauEnd) {
        s.run.tauEnd = target;
        window_.openScenario(s);
    }
    c.setRunForever(false);
    c.setSpeed(0.0);
    wall_.start();
    c.run();
    poll_.start();
}

void ScreenshotRun::poll() {
    SimulationController& c = window_.controller();
    if (!stopped_) {
        if (c.isRunning()) {
            if (wall_.elapsed() > wallCap_ * 1000.0) {
                message_ = QStringLiteral("wall-time cap of %1 s reached at τ = %2")
                               .arg(wallCap_)
                               .arg(c.tau());
                c.pause();
            }
            return;
        }
        if (c.state() == SimulationController::State::Failed)
            message_ = QStringLiteral("run failed: %1").arg(c.lastError());
        stopped_ = true;
        settle_.start();
    }
    // Wait for the analysis of the final window and the modes curve (15 s at most).
    LiveAnalysis& analysis = window_.analysis();
    const TraceStore& store = c.store();
    const AnalysisResultPtr latest = analysis.latest();
    const bool analysed = latest && latest->tauTo >= store.lastTau() - 1e-9;
    if (!analysed && !analysis.busy() && !store.empty()) {
        std::vector<std::size_t> chosen = window_.chooser()->chosen();
        if (chosen.empty()) chosen.push_back(store.n());
        analysis.request(store, c.liveExcitation(),
                         std::max(1, c.scenario().analysis.windowPeriods), chosen, c.generation());
    }
    window_.refreshAll();
    const bool modesReady = window_.modesPlot()->hasData() || window_.chooser()->chosen().empty();
    // The slow flow is integrated on its own thread and may end after the full run.
    const Scenario& s = c.scenario();
    const std::size_t slow = store.slowSamples();
    const bool slowReady =
        s.friction.enabled || !c.slowFlowProblem().isEmpty() || store.empty() ||
        (slow > 0 && store.slowTau(slow - 1) >= store.lastTau() - s.excitation.period() / 8.0 -
                                                    1e-9 * std::max(1.0, store.lastTau()));
    if ((analysed && modesReady && slowReady) || settle_.elapsed() > 15000) capture();
}

void ScreenshotRun::capture() {
    poll_.stop();
    window_.refreshAll();
    QCoreApplication::processEvents();
    window_.refreshAll();
    const QImage image = window_.grab().toImage();
    QString error;
    if (!writePngAtomically(image, output_, &error)) {
        message_ = QStringLiteral("cannot write %1: %2").arg(output_, error);
        emit done(1);
        return;
    }
    if (!figures_.isEmpty() && !window_.exportAllFigures(figures_, nullptr, &error)) {
        message_ = QStringLiteral("cannot export the figures to %1: %2").arg(figures_, error);
        emit done(1);
        return;
    }
    emit done(0);
}

}  // namespace chainlab::ui
