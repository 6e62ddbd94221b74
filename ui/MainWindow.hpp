// The main window (UI.md layout): docks for the parameter panel, preset notes, the oscillator
// list, the chain view and the plots (time series, phase, correlation, slow flow, modes, section,
// spectrum), every dock movable and the layout remembered with QSettings; the run toolbar with
// speed control; the status bar with τ, steps per second, Δτ_max, the response class and the live
// regime. The live session (ui/live) runs the scenario; its frame scheduler redraws the views on
// screen from the TraceStore at the display's refresh rate, never per sample.
#pragma once

#include <QElapsedTimer>
#include <QLabel>
#include <QMainWindow>
#include <QPointer>
#include <QProgressBar>
#include <QSlider>
#include <memory>
#include <optional>
#include <vector>

#include "chainlab/model/model.hpp"
#include "files/Autosave.hpp"
#include "files/SessionIO.hpp"
#include "live/LiveSession.hpp"
#include "plots/FigureFile.hpp"
#include "plots/PlotContext.hpp"

class QTextBrowser;
class QToolBar;

namespace chainlab::ui {

class ChainView;
class ParameterPanel;
class OscillatorChooser;
class PlotBase;
class TimeSeriesPlot;
class PhasePlot;
class CorrelationPlot;
class SlowFlowPlot;
class ModesPlot;
class ResponseStatus;
class ParameterHistory;

class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    struct Options {
        bool autosave = true;
        QString autosaveDirectory;  // empty: QStandardPaths::AppDataLocation
        int autosaveIntervalMs = 60000;
        bool restoreLayout = true;
        bool confirmations = true;  // dirty-state prompt on close
    };

    MainWindow();
    explicit MainWindow(const Options& options, QWidget* parent = nullptr);
    ~MainWindow() override;

    // For other docks (the sweep/map helper adds "Sweep / Map…" here).
    QMenu* analysisMenu() const { return analysisMenu_; }
    // Loads a scenario into the panel and a fresh run, as a preset does.
    void openScenario(const chainlab::Scenario& scenario);
    bool loadPreset(const QString& name, QString* error = nullptr);
    bool openSessionFile(const QString& path, QString* error = nullptr);
    // A scenario (.json, core's format): loaded as a preset is, remembered in Open recent.
    bool openScenarioFile(const QString& path, QString* error = nullptr);
    // A session (.chainlab) or a scenario (.json), by the suffix: the command line's file,
    // a dropped file, Open and Open recent.
    bool openFile(const QString& path, QString* error = nullptr);
    static bool isOpenableFile(const QString& path);
    bool saveSessionFile(const QString& path, QString* error = nullptr);
    // The panel's scenario as a scenario file (core's format), atomically.
    bool exportScenarioFile(const QString& path, QString* error = nullptr) const;
    // The panel's scenario as a chainlab-cli command line or a Python script, as "Copy as
    // command line" and "Copy as Python" put it on the clipboard.
    QString scenarioCommandLine() const;
    QString scenarioPython() const;
    Session currentSession() const;
    bool exportTraceCsv(const QString& path, QString* error = nullptr);
    bool exportAllFigures(const QString& directory, QStringList* written = nullptr,
                          QString* error = nullptr, const FigureSize& size = FigureSize{});

    // Recovery after an unclean exit (offered in a bar at the top, not a modal dialog).
    bool recoveryOffered() const;
    bool restoreRecovery(QString* error = nullptr);
    void discardRecovery();
    Autosave* autosave() const { return session_.autosave(); }

    // Redraws every plot now, visible or not, with an immediate replot (screenshots, tests).
    void refreshAll();
    // Large type and thick lines for a projector, the docks arranged for it, full screen unless
    // told otherwise (a screenshot of a given size); off restores the window's own arrangement
    // (MainWindowPresentation.cpp).
    void setPresentationMode(bool on, bool fullScreen = true);
    bool presentationMode() const { return presenting_; }
    bool isDirty() const { return dirty_; }
    void setConfirmations(bool on) { options_.confirmations = on; }

    // Access for tests and the screenshot runner.
    LiveSession& session() { return session_; }
    SimulationController& controller() { return session_.controller(); }
    LiveAnalysis& analysis() { return session_.analysis(); }
    const SimulationController& controller() const { return session_.controller(); }
    const LiveAnalysis& analysis() const { return session_.analysis(); }
    ParameterPanel* panel() const { return panel_; }
    ParameterHistory* history() const { return history_; }
    ChainView* chainView() const { return chainView_; }
    OscillatorChooser* chooser() const { return chooser_; }
    const std::vector<PlotBase*>& plots() const { return plots_; }
    TimeSeriesPlot* timeSeriesPlot() const { return timeSeries_; }
    ModesPlot* modesPlot() const { return modes_; }
    QAction* runAction() const { return runAction_; }
    QAction* pauseAction() const { return pauseAction_; }
    quint64 refreshCount() const { return session_.frames().framesDrawn(); }
    QString regimeText() const;
    void raisePlot(int index);

  signals:
    void refreshed();  // after each frame that redrew something

  protected:
    void closeEvent(QCloseEvent* event) override;
    void showEvent(QShowEvent* event) override;
    // Presenting, the chain view and the plots share the new height.
    void resizeEvent(QResizeEvent* event) override;
    // A session or scenario file dropped on the window opens it.
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dragMoveEvent(QDragMoveEvent* event) override;
    void dropEvent(QDropEvent* event) override;

  private:
    void buildDocks();
    void buildActions();
    void buildToolBar();
    void buildStatusBar();
    void buildPresetsMenu();
    void onPanelEdited();
    // Every control outside the panel that shows a model value (the chain view's friction
    // toggle, μ, η and caption, its Ω; the slow flow's friction note) from the session's one
    // scenario, whatever changed it.
    void showModelValues(const Scenario& scenario);
    void onStateChanged();
    void onRunRestarted();
    // The live views, registered with the session's frame scheduler.
    void registerFrameViews();
    // At every frame tick: the status bar, and new data mark the views dirty.
    void frameTick();
    void showChainFrame();
    void updateStatus();
    void updateActions();
    void updateReplaySource();
    void updateTitle();
    void setDirty(bool dirty);
    PlotContext makeContext() const;
    // Files (MainWindowFiles.cpp).
    void openSessionDialog();
    bool saveSessionDialog(bool saveAs);
    bool openResultFile(const std::string& file, QString* error);
    void exportScenarioDialog();
    void exportCsvDialog();
    void exportPlotDialog();
    void exportAllDialog();
    // The chain view's Export → PNG image…: the file, then its size and dpi.
    void exportChainViewDialog();
    void reportOpenError(const QString& path, const QString& error);
    void addRecentFile(const QString& path);
    void rebuildRecentMenu();
    void offerRecovery();
    void showPresetNote(const Scenario& scenario);
    void applyView(const ViewSettings& view);
    ViewSettings currentView() const;
    // Presentation (MainWindowPresentation.cpp).
    void arrangeForPresentation();
    void fitDocksForPresentation();
    QList<QDockWidget*> presentedDocks() const;  // those presented without a title bar
    void leavePresentationArrangement();

    Options options_;
    LiveSession session_;
    ParameterPanel* panel_ = nullptr;
    ParameterHistory* history_ = nullptr;  // undo/redo of the panel's scenario
    OscillatorChooser* chooser_ = nullptr;
    QTextBrowser* notes_ = nullptr;
    ChainView* chainView_ = nullptr;
    QDockWidget* parametersDock_ = nullptr;
    QDockWidget* notesDock_ = nullptr;
    QDockWidget* oscillatorsDock_ = nullptr;
    QDockWidget* chainDock_ = nullptr;
    bool presenting_ = false;
    QByteArray normalState_;  // the docks' arrangement before presenting
    TimeSeriesPlot* timeSeries_ = nullptr;
    PhasePlot* phase_ = nullptr;
    CorrelationPlot* correlation_ = nullptr;
    SlowFlowPlot* slowFlow_ = nullptr;
    ModesPlot* modes_ = nullptr;
    std::vector<PlotBase*> plots_;
    std::vector<QDockWidget*> plotDocks_;
    QDockWidget* sweepDock_ = nullptr;         // ui/sweep's SweepDock when it is built
    QDockWidget* bifurcationDock_ = nullptr;   // ui/bifurcation's BifurcationDock, likewise
    QDockWidget* continuationDock_ = nullptr;  // ui/continuation's ContinuationDock, likewise
    QMenu* fileMenu_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QMenu* runMenu_ = nullptr;
    QMenu* viewMenu_ = nullptr;
    QMenu* presetsMenu_ = nullptr;
    QMenu* analysisMenu_ = nullptr;
    QAction* runAction_ = nullptr;
    QAction* pauseAction_ = nullptr;
    QAction* stepAction_ = nullptr;
    QAction* resetAction_ = nullptr;
    QAction* presentationAction_ = nullptr;
    QSlider* speed_ = nullptr;
    QLabel* speedLabel_ = nullptr;
    QLabel* regimeBadge_ = nullptr;
    QLabel* tauLabel_ = nullptr;
    QLabel* rateLabel_ = nullptr;
    QLabel* dtauLabel_ = nullptr;
    QLabel* memoryLabel_ = nullptr;
    ResponseStatus* responseLabel_ = nullptr;
    // λ1 of the Lyapunov tab when it was computed for the scenario running, checked once per
    // analysis result.
    std::optional<double> largestExponentOfLiveRun(const AnalysisResult* analysis);
    const AnalysisResult* exponentCheckedFor_ = nullptr;
    std::optional<double> liveExponent_;
    QProgressBar* progress_ = nullptr;
    QToolBar* recoveryBar_ = nullptr;
    QLabel* recoveryLabel_ = nullptr;
    // What every view reads in a frame, gathered once at the frame's start.
    std::shared_ptr<const PlotContext> frameContext_;
    std::vector<FrameScheduler::ViewId> plotViews_;
    FrameScheduler::ViewId chainViewId_ = 0;
    quint64 seenRevision_ = 0;   // the store's revision the views were last marked for
    QElapsedTimer statusShown_;  // since the frame clock last updated the status line
    bool tabsPrepared_ = false;
    QString sessionPath_;
    bool dirty_ = false;
};

}  // namespace chainlab::ui
