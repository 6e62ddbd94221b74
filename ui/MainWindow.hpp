// The main window (UI.md layout): docks for the parameter panel, preset notes, the oscillator
// list, the chain view and the plots (time series, phase, correlation, slow flow, modes, section,
// spectrum), every dock movable and the layout remembered with QSettings; the run toolbar with
// speed control; the status bar with τ, steps per second, Δτ_max, the response class and the live
// regime. One refresh timer (~30 Hz) redraws what is visible from the TraceStore; never per
// sample.
#pragma once

#include <QLabel>
#include <QMainWindow>
#include <QPointer>
#include <QProgressBar>
#include <QSlider>
#include <QTimer>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "Autosave.hpp"
#include "LiveAnalysis.hpp"
#include "PlotContext.hpp"
#include "SessionIO.hpp"
#include "SimulationController.hpp"
#include "chainlab/model/model.hpp"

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
                          QString* error = nullptr);

    // Recovery after an unclean exit (offered in a bar at the top, not a modal dialog).
    bool recoveryOffered() const;
    bool restoreRecovery(QString* error = nullptr);
    void discardRecovery();
    Autosave* autosave() const { return autosave_.get(); }

    // Redraws every plot now, visible or not, with an immediate replot (screenshots, tests).
    void refreshAll();
    void setPresentationMode(bool on);
    bool isDirty() const { return dirty_; }
    void setConfirmations(bool on) { options_.confirmations = on; }

    // Access for tests and the screenshot runner.
    SimulationController& controller() { return controller_; }
    LiveAnalysis& analysis() { return analysis_; }
    ParameterPanel* panel() const { return panel_; }
    ChainView* chainView() const { return chainView_; }
    OscillatorChooser* chooser() const { return chooser_; }
    const std::vector<PlotBase*>& plots() const { return plots_; }
    TimeSeriesPlot* timeSeriesPlot() const { return timeSeries_; }
    ModesPlot* modesPlot() const { return modes_; }
    QAction* runAction() const { return runAction_; }
    QAction* pauseAction() const { return pauseAction_; }
    quint64 refreshCount() const { return refreshes_; }
    QString regimeText() const;
    void raisePlot(int index);

  signals:
    void refreshed();  // after each refresh tick that redrew something

  protected:
    void closeEvent(QCloseEvent* event) override;
    void showEvent(QShowEvent* event) override;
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
    // toggle, μ, η and caption, its Ω; the slow flow's friction note) from one scenario.
    void showModelValues(const Scenario& scenario);
    void onStateChanged();
    void onRunRestarted();
    void refreshTick();
    // One step of the frame refreshTick() planned; the timer calls it until the frame is drawn.
    void runFrameStep();
    void showChainFrame();
    void analysisTick();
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
    void reportOpenError(const QString& path, const QString& error);
    void addRecentFile(const QString& path);
    void rebuildRecentMenu();
    void offerRecovery();
    void showPresetNote(const Scenario& scenario);
    void applyView(const ViewSettings& view);
    ViewSettings currentView() const;

    Options options_;
    SimulationController controller_;
    LiveAnalysis analysis_;
    std::unique_ptr<Autosave> autosave_;
    ParameterPanel* panel_ = nullptr;
    OscillatorChooser* chooser_ = nullptr;
    QTextBrowser* notes_ = nullptr;
    ChainView* chainView_ = nullptr;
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
    QTimer refreshTimer_, analysisTimer_;
    // A live frame is drawn in steps (status, each visible plot's refresh, its replot, the
    // chain view), one per pass of the event loop, so that the GUI thread never holds on to
    // one long event: input and timers get their turn between the steps.
    QTimer frameTimer_;
    std::vector<std::function<void()>> frameSteps_;
    std::size_t nextFrameStep_ = 0;
    bool tabsPrepared_ = false;
    quint64 refreshes_ = 0;
    quint64 drawnRevision_ = ~0ull;
    const AnalysisResult* drawnAnalysis_ = nullptr;
    Excitation startExcitation_;
    QString sessionPath_;
    bool dirty_ = false;
};

}  // namespace chainlab::ui
