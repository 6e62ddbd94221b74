// The live session (as KDE Step's WorldModel holds a world): the scenario being explored, the
// simulation controller running it, the live steady-state analysis of its trace, the frame
// scheduler that paces the live views, the analysis timer and the autosave. The main window
// arranges widgets and talks to this object; every control that shows a model value follows
// scenarioChanged(), whatever changed the scenario (a preset, a session, the panel, the chain
// view's friction toggle).
#pragma once

#include <QObject>
#include <QString>
#include <QTimer>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "FrameScheduler.hpp"
#include "LiveAnalysis.hpp"
#include "SimulationController.hpp"
#include "chainlab/model/model.hpp"

namespace chainlab::ui {

class Autosave;

class LiveSession : public QObject {
    Q_OBJECT
  public:
    // Where a scenario change came from: a control that made it need not be set again.
    enum class Origin { Loaded, Panel, ChainView };

    explicit LiveSession(QObject* parent = nullptr);
    ~LiveSession() override;

    // The scenario as last loaded or edited (the run takes it when it is valid).
    const Scenario& scenario() const { return scenario_; }
    // A new scenario (preset, session, scenario file, recovery): a fresh run at τ = 0 when it
    // is valid (the panel's verdict).
    void load(const Scenario& scenario, bool valid);
    // An edit of the scenario, applied to the run the way the physics allows; invalid edits
    // are shown but not run (valid: the panel's verdict).
    SimulationController::EditKind edit(const Scenario& scenario, bool valid, Origin origin);

    SimulationController& controller() { return controller_; }
    const SimulationController& controller() const { return controller_; }
    LiveAnalysis& analysis() { return analysis_; }
    const LiveAnalysis& analysis() const { return analysis_; }
    FrameScheduler& frames() { return frames_; }
    const FrameScheduler& frames() const { return frames_; }
    // The excitation the current run started with (the slow flow's).
    const Excitation& startExcitation() const { return startExcitation_; }

    // The oscillators the analysis follows (the chooser's; empty: the last one).
    void setAnalysedOscillators(std::vector<std::size_t> oscillators);
    // Starts a steady-state analysis of the latest window unless one is running or the
    // window cannot fit in memory (then analysisUnavailable()).
    void requestAnalysis();

    // Autosave every intervalMs of snapshot() (the session text) into directory (empty: the
    // application data directory); null until enabled.
    void enableAutosave(const QString& directory, int intervalMs,
                        std::function<std::string()> snapshot);
    Autosave* autosave() const { return autosave_.get(); }

  signals:
    void scenarioChanged(const chainlab::Scenario& scenario,
                         chainlab::ui::LiveSession::Origin origin);
    // A run of the current scenario restarted at τ = 0 (a load, a reset, an edit that needs it).
    void runRestarted();
    // New data for the live views: a new analysis result, a stopped run.
    void viewsStale();
    void analysisUnavailable(const QString& why);
    // A line for the status bar.
    void message(const QString& text);

  private:
    void onRunRestarted();
    void onStopped(StopReason reason);

    SimulationController controller_;
    LiveAnalysis analysis_;
    FrameScheduler frames_;
    QTimer analysisTimer_;
    std::unique_ptr<Autosave> autosave_;
    Scenario scenario_;
    Excitation startExcitation_;
    std::vector<std::size_t> analysed_;
};

}  // namespace chainlab::ui
