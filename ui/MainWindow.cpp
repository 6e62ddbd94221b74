#include "MainWindow.hpp"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QCursor>
#include <QDockWidget>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QIcon>
#include <QMenuBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTextBrowser>
#include <QToolBar>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "About.hpp"
#include "HelpBrowser.hpp"
#include "LyapunovPanel.hpp"
#include "OscillatorChooser.hpp"
#include "Palette.hpp"
#include "ParameterHistory.hpp"
#include "ParameterPanel.hpp"
#include "ResponseStatus.hpp"
#include "SteadyText.hpp"
#include "WindowSize.hpp"
#include "chainlab/analyse/correlation.hpp"
#include "chainlab/files/scenario_json.hpp"
#include "chainlab/integrate/window_memory.hpp"
#include "chainview/ChainView.hpp"
#include "files/FrameSequenceDialog.hpp"
#include "plots/CorrelationPlot.hpp"
#include "plots/ModesPlot.hpp"
#include "plots/PhasePlot.hpp"
#include "plots/SectionPlot.hpp"
#include "plots/SlowFlowPlot.hpp"
#include "plots/SpaceTimePlot.hpp"
#include "plots/SpectrumPlot.hpp"
#include "plots/TimeSeriesPlot.hpp"
#ifdef CHAINLAB_HAVE_SWEEPUI
#include "SweepDock.hpp"
#endif
#ifdef CHAINLAB_HAVE_BIFURCATIONUI
#include "BifurcationDock.hpp"
#endif
#ifdef CHAINLAB_HAVE_CONTINUATIONUI
#include "ContinuationDock.hpp"
#endif
#ifdef CHAINLAB_HAVE_BASINSUI
#include "BasinDock.hpp"
#include "MultistabilityDock.hpp"
#endif

namespace chainlab::ui {

namespace {

// Speed slider: 0..99 → 10^(v/25) τ per second (1 … ~9000), 100 → as fast as possible.
constexpr int kFastest = 100;
double speedFromSlider(int v) {
    return v >= kFastest ? 0.0 : std::pow(10.0, v / 25.0);
}

QString regimeLabel(Regime regime) {
    switch (regime) {
        case Regime::InPhase:
            return QObject::tr("IN-PHASE");
        case Regime::AntiPhase:
            return QObject::tr("ANTI-PHASE");
        case Regime::Neither:
            return QObject::tr("NEITHER");
    }
    return QString();
}

}  // namespace

MainWindow::MainWindow() : MainWindow(Options{}) {}

MainWindow::MainWindow(const Options& options, QWidget* parent)
    : QMainWindow(parent), options_(options) {
    setObjectName(QStringLiteral("ChainLabMainWindow"));
    setDockNestingEnabled(true);
    setDockOptions(dockOptions() | QMainWindow::AllowTabbedDocks | QMainWindow::GroupedDragging);
    setTabPosition(Qt::AllDockWidgetAreas, QTabWidget::North);
    history_ = new ParameterHistory(
        [this](const Scenario& scenario, bool load) {
            if (load) {
                openScenario(scenario);
            } else {
                panel_->setScenario(scenario);
                onPanelEdited();
            }
            setDirty(true);
        },
        this);
    buildDocks();
    buildActions();
    buildToolBar();
    buildStatusBar();
    buildPresetsMenu();

    connect(panel_, &ParameterPanel::edited, this, &MainWindow::onPanelEdited);
    connect(panel_, &ParameterPanel::edited, history_,
            [this] { history_->recordEdit(panel_->scenario()); });
    connect(panel_, &ParameterPanel::runForeverChanged, this, [this](bool on) {
        controller().setRunForever(on);
        setDirty(true);
        updateActions();
    });
    connect(&session_.controller(), &SimulationController::stateChanged, this,
            &MainWindow::onStateChanged);
    connect(&session_.controller(), &SimulationController::runRestarted, this,
            &MainWindow::onRunRestarted);
    connect(&session_.controller(), &SimulationController::liveEditApplied, this,
            [this](double tau, const QString& what) {
                panel_->setLiveStatus(tr("%1 applied at τ = %2").arg(what).arg(tau, 0, 'g', 6));
            });
    connect(&session_.controller(), &SimulationController::slowFlowFailed, this,
            [this](const QString& message) {
                QString why = message;
                const std::vector<double> x0 = controller().scenario().initialDisplacements();
                // Eq. 19 divides by a_i, and a_i(0) = X_i(0).
                if (std::find(x0.begin(), x0.end(), 0.0) != x0.end())
                    why +=
                        tr("\nEq. 19 divides by each amplitude aᵢ: it is singular at aᵢ = 0, "
                           "and aᵢ(0) = Xᵢ(0) = 0 here. Start every Xᵢ(0) ≠ 0 to see it.");
                slowFlow_->setSlowFlowProblem(why);
            });
    connect(&session_, &LiveSession::message, this,
            [this](const QString& text) { statusBar()->showMessage(text, 8000); });
    connect(&session_, &LiveSession::analysisUnavailable, this, [this](const QString& text) {
        if (statusBar()->currentMessage() != text) statusBar()->showMessage(text);
    });
    connect(chooser_, &OscillatorChooser::changed, this, [this] {
        session_.setAnalysedOscillators(chooser_->chosen());
        session_.frames().markAllDirty();
        setDirty(true);
    });
    connect(&session_, &LiveSession::viewsStale, this,
            [this] { session_.frames().markAllDirty(); });
    connect(&session_, &LiveSession::scenarioChanged, this,
            [this](const Scenario& scenario) { showModelValues(scenario); });
    // One state of friction between the chain view's toggle and the panel: the toggle edits
    // the panel, whose edit changes the session's scenario, which every control then shows.
    connect(chainView_, &ChainView::frictionChanged, panel_, &ParameterPanel::setFriction);
    connect(chainView_, &ChainView::pngExportRequested, this, &MainWindow::exportChainViewDialog);
    connect(chainView_, &ChainView::frameSequenceExportRequested, this, [this] {
        const QString written = FrameSequenceDialog::exportFromView(*chainView_, this);
        if (!written.isEmpty()) statusBar()->showMessage(written, 8000);
    });

    for (PlotBase* p : plots_) p->setStagedReplot(true);
    registerFrameViews();

    setWindowIcon(QIcon(QStringLiteral(":/icons/chainlab.svg")));
    setAcceptDrops(true);
    fitWindowToScreen(*this);
    if (options_.restoreLayout) {
        QSettings settings;
        restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
        restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
    }
    if (options_.autosave) {
        session_.enableAutosave(options_.autosaveDirectory, options_.autosaveIntervalMs,
                                [this] { return sessionToText(currentSession()); });
        if (session_.autosave()->recoveryAvailable()) offerRecovery();
    }
    openScenario(basicScenario(3));
    history_->reset(panel_->scenario());
    updateTitle();
}

MainWindow::~MainWindow() {
    // A window destroyed without close() (tests, the screenshot) still exits cleanly.
    if (session_.autosave()) session_.autosave()->endCleanly();
}

void MainWindow::buildDocks() {
    auto makeDock = [this](const QString& title, const QString& name, QWidget* widget) {
        auto* dock = new QDockWidget(title, this);
        dock->setObjectName(name);
        dock->setWidget(widget);
        return dock;
    };
    panel_ = new ParameterPanel;
    auto* scroll = new QScrollArea;
    scroll->setWidget(panel_);
    scroll->setWidgetResizable(true);
    // Wide enough for the panel in the normal type; in the presentation's larger type its rows
    // wrap to the column's width.
    scroll->setMinimumWidth(panel_->sizeHint().width() + 24);
    QDockWidget* params = makeDock(tr("Parameters"), QStringLiteral("ParametersDock"), scroll);
    parametersDock_ = params;
    addDockWidget(Qt::LeftDockWidgetArea, params);
    notes_ = new QTextBrowser;
    notes_->setOpenExternalLinks(false);
    QDockWidget* notes = makeDock(tr("Preset notes"), QStringLiteral("NotesDock"), notes_);
    notesDock_ = notes;
    addDockWidget(Qt::LeftDockWidgetArea, notes);
    splitDockWidget(params, notes, Qt::Vertical);
    chooser_ = new OscillatorChooser;
    QDockWidget* osc = makeDock(tr("Oscillators"), QStringLiteral("OscillatorsDock"), chooser_);
    oscillatorsDock_ = osc;
    addDockWidget(Qt::LeftDockWidgetArea, osc);
    tabifyDockWidget(notes, osc);
    notes->raise();
    resizeDocks({params, notes}, {640, 200}, Qt::Vertical);

    chainView_ = new ChainView;
    chainView_->setMinimumHeight(160);
    QDockWidget* chain = makeDock(tr("Chain view"), QStringLiteral("ChainViewDock"), chainView_);
    chainDock_ = chain;
    addDockWidget(Qt::RightDockWidgetArea, chain);

    timeSeries_ = new TimeSeriesPlot;
    phase_ = new PhasePlot;
    correlation_ = new CorrelationPlot;
    slowFlow_ = new SlowFlowPlot;
    modes_ = new ModesPlot;
    auto* section = new SectionPlot;
    section->follow(controller());
    auto* spectrum = new SpectrumPlot;
    auto* spaceTime = new SpaceTimePlot;
    spaceTime->follow(controller());
    plots_ = {timeSeries_, phase_, correlation_, slowFlow_, modes_, section, spectrum, spaceTime};
    const QStringList names = {QStringLiteral("TimeSeriesDock"),  QStringLiteral("PhaseDock"),
                               QStringLiteral("CorrelationDock"), QStringLiteral("SlowFlowDock"),
                               QStringLiteral("ModesDock"),       QStringLiteral("SectionDock"),
                               QStringLiteral("SpectrumDock"),    QStringLiteral("SpaceTimeDock")};
    // Tab order: the section after the phase portrait, the spectrum after the correlation, the
    // space–time view last.
    const std::vector<std::size_t> tabOrder = {0, 1, 5, 2, 6, 3, 4, 7};
    plotDocks_.assign(plots_.size(), nullptr);
    for (std::size_t k : tabOrder) {
        PlotBase* plot = plots_[k];
        auto* box = new QWidget;
        auto* v = new QVBoxLayout(box);
        v->setContentsMargins(2, 2, 2, 2);
        auto* row = new QHBoxLayout;
        if (plot == timeSeries_) row->addWidget(timeSeries_->controls());
        if (plot == phase_) row->addWidget(phase_->controls());
        if (plot == section) row->addWidget(section->controls());
        if (plot == spectrum) row->addWidget(spectrum->controls());
        if (plot == spaceTime) row->addWidget(spaceTime->controls());
        row->addStretch();
        auto* reset = new QPushButton(tr("Reset view"));
        reset->setToolTip(tr("Back to automatic ranges (or double-click the plot)"));
        connect(reset, &QPushButton::clicked, plot, &PlotBase::resetView);
        row->addWidget(reset);
        v->addLayout(row);
        v->addWidget(plot, 1);
        QDockWidget* dock = makeDock(plot->title(), names[static_cast<int>(k)], box);
        addDockWidget(Qt::RightDockWidgetArea, dock);
        if (k == 0)
            splitDockWidget(chain, dock, Qt::Vertical);
        else
            tabifyDockWidget(plotDocks_.front(), dock);
        plotDocks_[k] = dock;
    }
    auto* lyapunov = new LyapunovPanel(this);
    lyapunov->setScenarioSource([this] { return panel_->scenario(); });
    // A new exponent may tell the live run's class.
    connect(lyapunov, &LyapunovPanel::finished, this, [this] { exponentCheckedFor_ = nullptr; });
    addDockWidget(Qt::RightDockWidgetArea, lyapunov);
    tabifyDockWidget(plotDocks_.back(), lyapunov);
    plotDocks_.front()->raise();
    resizeDocks({chain, plotDocks_.front()}, {230, 600}, Qt::Vertical);
#ifdef CHAINLAB_HAVE_SWEEPUI
    auto* sweep = new SweepDock(this);
    if (sweep->objectName().isEmpty()) sweep->setObjectName(QStringLiteral("SweepDock"));
    addDockWidget(Qt::BottomDockWidgetArea, sweep);
    sweep->hide();
    // A clicked point or cell opens that scenario here, as a preset would.
    connect(sweep, &SweepDock::openScenarioRequested, this, &MainWindow::openScenario);
    sweepDock_ = sweep;
#endif
#ifdef CHAINLAB_HAVE_BIFURCATIONUI
    auto* bifurcation = new BifurcationDock(this);
    addDockWidget(Qt::BottomDockWidgetArea, bifurcation);
    bifurcation->hide();
    // A clicked dot opens its cell's state here, ready to run on.
    connect(bifurcation, &BifurcationDock::openScenarioRequested, this, &MainWindow::openScenario);
    bifurcationDock_ = bifurcation;
#endif
#ifdef CHAINLAB_HAVE_CONTINUATIONUI
    auto* response = new ContinuationDock(this);
    addDockWidget(Qt::BottomDockWidgetArea, response);
    response->hide();
    // A clicked branch point opens its state here and runs it.
    connect(response, &ContinuationDock::openScenarioRequested, this, &MainWindow::openScenario);
#ifdef CHAINLAB_HAVE_BIFURCATIONUI
    // The sweeps up and down drawn over the branches, as soon as they are done.
    connect(bifurcation, &BifurcationDock::finished, response,
            [response, bifurcation] { response->setSweeps(&bifurcation->result()); });
#endif
    // The running simulation's point, from each new steady-state analysis.
    connect(&analysis(), &LiveAnalysis::resultReady, response, [this, response] {
        const AnalysisResultPtr& latest = analysis().latest();
        response->setLiveSummary(controller().scenario(), latest ? &latest->summary : nullptr);
    });
    continuationDock_ = response;
#endif
#ifdef CHAINLAB_HAVE_BASINSUI
    auto* basins = new BasinDock(this);
    addDockWidget(Qt::BottomDockWidgetArea, basins);
    basins->hide();
    // A clicked cell's initial state opens here and runs live.
    connect(basins, &BasinDock::runScenarioRequested, this, [this](const Scenario& scenario) {
        openScenario(scenario);
        if (panel_->isValid()) controller().run();
    });
    auto* multistability = new MultistabilityDock(this);
    addDockWidget(Qt::BottomDockWidgetArea, multistability);
    multistability->hide();
#endif
    resizeDocks({params, chain}, {380, 1000}, Qt::Horizontal);
}

void MainWindow::buildActions() {
    fileMenu_ = menuBar()->addMenu(tr("&File"));
    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    runMenu_ = menuBar()->addMenu(tr("&Run"));
    viewMenu_ = menuBar()->addMenu(tr("&View"));
    presetsMenu_ = menuBar()->addMenu(tr("&Presets"));
    analysisMenu_ = menuBar()->addMenu(tr("&Analysis"));
    QMenu* help = menuBar()->addMenu(tr("&Help"));
#ifdef CHAINLAB_HAVE_SWEEPUI
    analysisMenu_->addAction(tr("Sweep / Map…"), this, [this] {
        auto* sweep = static_cast<SweepDock*>(sweepDock_);
        if (!sweep->isRunning()) sweep->setBaseScenario(panel_->scenario());
        sweep->show();
        sweep->raise();
    });
#endif
#ifdef CHAINLAB_HAVE_BIFURCATIONUI
    QAction* bifurcation = analysisMenu_->addAction(tr("Bifurcation diagram…"), this, [this] {
        auto* dock = static_cast<BifurcationDock*>(bifurcationDock_);
        if (!dock->isRunning()) dock->setBaseScenario(panel_->scenario());
        dock->show();
        dock->raise();
    });
    bifurcation->setShortcut(QKeySequence(QStringLiteral("Ctrl+B")));
#endif
#ifdef CHAINLAB_HAVE_CONTINUATIONUI
    QAction* response = analysisMenu_->addAction(tr("&Frequency response…"), this, [this] {
        auto* dock = static_cast<ContinuationDock*>(continuationDock_);
        if (!dock->isRunning()) dock->setBaseScenario(panel_->scenario());
        dock->show();
        dock->raise();
    });
    response->setShortcut(QKeySequence(QStringLiteral("Ctrl+Shift+F")));
    response->setToolTip(
        tr("Branches of steady states over a parameter, with their folds and "
           "stability (Manual §5.19)"));
#endif
#ifdef CHAINLAB_HAVE_BASINSUI
    analysisMenu_->addAction(tr("Basins of attraction…"), this, [this] {
        auto* dock = findChild<BasinDock*>();
        if (!dock->isRunning()) dock->setBaseScenario(panel_->scenario());
        dock->show();
        dock->raise();
    });
    analysisMenu_->addAction(tr("Multistability map…"), this, [this] {
        auto* dock = findChild<MultistabilityDock*>();
        if (!dock->isRunning()) dock->setBaseScenario(panel_->scenario());
        dock->show();
        dock->raise();
    });
#endif
    analysisMenu_->addAction(tr("&Lyapunov exponents…"),
                             QKeySequence(QStringLiteral("Ctrl+Shift+L")), this, [this] {
                                 auto* lyapunov = findChild<LyapunovPanel*>();
                                 lyapunov->show();
                                 lyapunov->raise();
                             });

    fileMenu_->addAction(tr("&Open session or scenario…"), QKeySequence::Open, this,
                         &MainWindow::openSessionDialog);
    recentMenu_ = fileMenu_->addMenu(tr("Open &recent"));
    recentMenu_->setObjectName(QStringLiteral("recentMenu"));
    rebuildRecentMenu();
    fileMenu_->addAction(tr("&Save session"), QKeySequence::Save, this,
                         [this] { saveSessionDialog(false); });
    fileMenu_->addAction(tr("Save session &as…"), QKeySequence::SaveAs, this,
                         [this] { saveSessionDialog(true); });
    fileMenu_->addSeparator();
    fileMenu_->addAction(tr("&Export current plot…"), QKeySequence(QStringLiteral("Ctrl+E")), this,
                         &MainWindow::exportPlotDialog);
    fileMenu_->addAction(tr("Export &all figures…"), this, &MainWindow::exportAllDialog);
    fileMenu_->addAction(tr("Export trace as &CSV…"), this, &MainWindow::exportCsvDialog);
    fileMenu_->addAction(tr("Export &scenario (JSON)…"), this, &MainWindow::exportScenarioDialog);
    fileMenu_->addSeparator();
    fileMenu_->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

    QAction* undo = history_->stack()->createUndoAction(this, tr("Undo"));
    undo->setObjectName(QStringLiteral("undoAction"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = history_->stack()->createRedoAction(this, tr("Redo"));
    redo->setObjectName(QStringLiteral("redoAction"));
    redo->setShortcuts(
        {QKeySequence(QStringLiteral("Ctrl+Shift+Z")), QKeySequence(QStringLiteral("Ctrl+Y"))});
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    QAction* copyLine = edit->addAction(
        tr("Copy as &command line"), QKeySequence(QStringLiteral("Ctrl+Shift+C")), this, [this] {
            QGuiApplication::clipboard()->setText(scenarioCommandLine());
            statusBar()->showMessage(tr("chainlab-cli command line copied"), 3000);
        });
    copyLine->setToolTip(tr("The chainlab-cli simulate command that runs this scenario"));
    QAction* copyPython = edit->addAction(
        tr("Copy as &Python"), QKeySequence(QStringLiteral("Ctrl+Shift+P")), this, [this] {
            QGuiApplication::clipboard()->setText(scenarioPython());
            statusBar()->showMessage(tr("Python script copied"), 3000);
        });
    copyPython->setToolTip(tr("A script that runs this scenario with the chainlab module"));
    edit->addSeparator();
    edit->addAction(tr("Ω → &in-phase prediction"), panel_->inPhaseButton(), &QPushButton::click);
    edit->addAction(tr("Ω → &anti-phase prediction"), panel_->antiPhaseButton(),
                    &QPushButton::click);

    runAction_ = runMenu_->addAction(tr("Run ▶"), this, [this] { controller().run(); });
    runAction_->setToolTip(tr("Run (Space)"));
    pauseAction_ = runMenu_->addAction(tr("Pause ❚❚"), this, [this] { controller().pause(); });
    auto* toggle = new QAction(tr("Run / pause"), this);
    toggle->setShortcut(QKeySequence(Qt::Key_Space));
    toggle->setShortcutContext(Qt::WindowShortcut);
    connect(toggle, &QAction::triggered, this, [this] {
        if (controller().isRunning())
            controller().pause();
        else if (runAction_->isEnabled())
            controller().run();
    });
    addAction(toggle);
    runMenu_->addAction(toggle);
    stepAction_ = runMenu_->addAction(tr("Step"), this, [this] { controller().step(); });
    stepAction_->setToolTip(tr("Advance one excitation period T = 2π/Ω"));
    resetAction_ = runMenu_->addAction(tr("Reset"), QKeySequence(QStringLiteral("Ctrl+R")), this,
                                       [this] { controller().reset(); });
    resetAction_->setToolTip(tr("Back to τ = 0 with the current parameters (Ctrl+R)"));

    for (std::size_t k = 0; k < plotDocks_.size(); ++k) {
        QAction* a = viewMenu_->addAction(plots_[k]->title(), this,
                                          [this, k] { raisePlot(static_cast<int>(k)); });
        a->setShortcut(QKeySequence(QStringLiteral("Ctrl+%1").arg(k + 1)));
    }
    viewMenu_->addSeparator();
    for (QDockWidget* dock : findChildren<QDockWidget*>())
        viewMenu_->addAction(dock->toggleViewAction());
    viewMenu_->addSeparator();
    presentationAction_ = viewMenu_->addAction(tr("&Presentation mode"));
    presentationAction_->setCheckable(true);
    presentationAction_->setShortcut(QKeySequence(Qt::Key_F11));
    connect(presentationAction_, &QAction::toggled, this,
            [this](bool on) { setPresentationMode(on); });

    // F1: the manual at the section about the view under the mouse (or with the focus).
    help->addAction(tr("&Manual"), QKeySequence::HelpContents, this, [this] {
        const QWidget* at = QApplication::widgetAt(QCursor::pos());
        HelpBrowser::open(this, HelpBrowser::sectionFor(at ? at : QApplication::focusWidget()));
    });
    help->addAction(tr("&Teaching guide"), this,
                    [this] { HelpBrowser::open(this, {}, QStringLiteral("teaching.md")); });
    QAction* about =
        help->addAction(tr("&About ChainLab"), this, [this] { showAboutChainLab(this); });
    about->setObjectName(QStringLiteral("aboutAction"));
    about->setMenuRole(QAction::AboutRole);
    QAction* aboutQt = help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
    aboutQt->setObjectName(QStringLiteral("aboutQtAction"));
    aboutQt->setMenuRole(QAction::AboutQtRole);
}

void MainWindow::buildToolBar() {
    QToolBar* bar = addToolBar(tr("Run"));
    bar->setObjectName(QStringLiteral("RunToolBar"));
    bar->addAction(runAction_);
    bar->addAction(pauseAction_);
    bar->addAction(stepAction_);
    bar->addAction(resetAction_);
    bar->addSeparator();
    bar->addWidget(new QLabel(tr(" speed ")));
    speed_ = new QSlider(Qt::Horizontal);
    speed_->setRange(0, kFastest);
    speed_->setValue(kFastest);
    speed_->setFixedWidth(160);
    speed_->setToolTip(tr("Simulated τ per second of wall time; far right: as fast as possible"));
    bar->addWidget(speed_);
    speedLabel_ = new QLabel;
    speedLabel_->setMinimumWidth(90);
    bar->addWidget(speedLabel_);
    connect(speed_, &QSlider::valueChanged, this, [this](int v) {
        const double s = speedFromSlider(v);
        controller().setSpeed(s);
        speedLabel_->setText(s <= 0.0 ? tr("max") : tr("%1 τ/s").arg(s, 0, 'g', 3));
    });
    speedLabel_->setText(tr("max"));
    auto* spacer = new QWidget;
    spacer->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
    bar->addWidget(spacer);
    bar->addWidget(new QLabel(tr("regime: ")));
    regimeBadge_ = new QLabel(QStringLiteral("—"));
    regimeBadge_->setToolTip(
        tr("Live regime of the chain from the correlation over the last K periods (Eq. 39, "
           "Manual §3.6): in-phase when every Δτ_max against the left neighbour is near 0 or 1, "
           "anti-phase when near 0.5"));
    regimeBadge_->setMinimumWidth(110);
    regimeBadge_->setAlignment(Qt::AlignCenter);
    bar->addWidget(regimeBadge_);

    addToolBarBreak();
    recoveryBar_ = addToolBar(tr("Recovery"));
    recoveryBar_->setObjectName(QStringLiteral("RecoveryBar"));
    recoveryLabel_ = new QLabel;
    recoveryBar_->addWidget(recoveryLabel_);
    recoveryBar_->addAction(tr("Restore"), this, [this] { restoreRecovery(); });
    recoveryBar_->addAction(tr("Discard"), this, &MainWindow::discardRecovery);
    recoveryBar_->setStyleSheet(QStringLiteral("QToolBar { background: #fff3cd; }"));
    recoveryBar_->hide();
}

void MainWindow::buildStatusBar() {
    tauLabel_ = new QLabel;
    rateLabel_ = new QLabel;
    dtauLabel_ = new QLabel;
    memoryLabel_ = new QLabel;
    tauLabel_->setMinimumWidth(120);
    rateLabel_->setMinimumWidth(120);
    dtauLabel_->setToolTip(tr("Δτ_max/T of the last oscillator against X₀ (Eq. 39)"));
    memoryLabel_->setToolTip(tr("Stored trace: samples kept and memory"));
    progress_ = new QProgressBar;
    progress_->setRange(0, 1000);
    progress_->setMaximumWidth(220);
    progress_->setFormat(QStringLiteral("%p %"));
    statusBar()->addPermanentWidget(tauLabel_);
    statusBar()->addPermanentWidget(rateLabel_);
    statusBar()->addPermanentWidget(dtauLabel_);
    statusBar()->addPermanentWidget(memoryLabel_);
    responseLabel_ = new ResponseStatus;
    statusBar()->addPermanentWidget(responseLabel_);
    statusBar()->addPermanentWidget(progress_);
}

void MainWindow::showEvent(QShowEvent* event) {
    QMainWindow::showEvent(event);
    if (tabsPrepared_) return;
    tabsPrepared_ = true;
    // A plot tab's first showing polishes it and sends its first resize (tens of ms of GUI
    // time each, page faults for fresh buffers mostly): done here, once, rather than as a stall
    // when the user first raises the tab during a run. Nothing paints in between.
    QDockWidget* front = nullptr;
    for (QDockWidget* dock : plotDocks_)
        if (!dock->visibleRegion().isEmpty()) front = dock;
    for (QDockWidget* dock : plotDocks_)
        if (dock != front && !tabifiedDockWidgets(dock).isEmpty()) dock->raise();
    if (front) front->raise();
}

void MainWindow::raisePlot(int index) {
    if (index < 0 || index >= static_cast<int>(plotDocks_.size())) return;
    plotDocks_[static_cast<std::size_t>(index)]->show();
    plotDocks_[static_cast<std::size_t>(index)]->raise();
}

void MainWindow::openScenario(const chainlab::Scenario& scenario) {
    panel_->setScenario(scenario);
    chooser_->setChain(scenario.size(), defaultChosen(scenario.size(), scenario.shownOscillators));
    session_.setAnalysedOscillators(chooser_->chosen());
    session_.load(panel_->scenario(), panel_->isValid());
    showPresetNote(scenario);
    updateActions();
    history_->recordLoad(panel_->scenario(),
                         scenario.title.empty()
                             ? tr("scenario")
                             : QStringLiteral("“%1”").arg(QString::fromStdString(scenario.title)));
}

void MainWindow::showModelValues(const Scenario& scenario) {
    chainView_->setFriction(scenario.friction);
    chainView_->setExcitation(scenario.excitation);
    slowFlow_->setFrictionEnabled(scenario.friction.enabled);
}

void MainWindow::onPanelEdited() {
    const Scenario s = panel_->scenario();
    const std::size_t before = session_.controller().scenario().size();
    const auto kind = session_.edit(s, panel_->isValid(), LiveSession::Origin::Panel);
    if (panel_->isValid()) {
        if (s.size() != before || chooser_->size() != s.size()) {
            chooser_->setChain(s.size(), defaultChosen(s.size(), s.shownOscillators));
            session_.setAnalysedOscillators(chooser_->chosen());
        }
        if (kind == SimulationController::EditKind::Live)
            panel_->setLiveStatus(tr("edit pending (applied between slices)…"));
        else if (kind == SimulationController::EditKind::Restart)
            panel_->setLiveStatus(
                tr("restarted from τ = 0 (n, initial state or sampling changed)"));
    }
    exponentCheckedFor_ = nullptr;
    setDirty(true);
    updateActions();
}

void MainWindow::onStateChanged() {
    for (PlotBase* p : plots_) p->setLive(controller().isRunning());
    updateActions();
    updateStatus();
    if (!controller().isRunning()) {
        updateReplaySource();
        session_.frames().markAllDirty();
    }
}

void MainWindow::onRunRestarted() {
    for (PlotBase* p : plots_) p->clearRun();
    session_.frames().markAllDirty();
    exponentCheckedFor_ = nullptr;
    updateReplaySource();
    updateStatus();
}

void MainWindow::updateActions() {
    const bool valid = panel_->isValid();
    const auto state = controller().state();
    const bool running = state == SimulationController::State::Running;
    const bool finished = state == SimulationController::State::Finished ||
                          state == SimulationController::State::Failed;
    runAction_->setEnabled(valid && !running && !finished);
    pauseAction_->setEnabled(running);
    stepAction_->setEnabled(valid && !running && !finished);
    resetAction_->setEnabled(valid);
    progress_->setVisible(!controller().runForever());
}

void MainWindow::updateReplaySource() {
    const TraceStore* store = &controller().store();
    const AnalysisResultPtr analysis = session_.analysis().latest();
    const bool friction = controller().scenario().friction.enabled;
    chainView_->setReplaySource(
        [store, analysis, friction](double tau, ChainFrame& frame) {
            double t = 0.0, x0 = 0.0;
            if (!store->sampleNear(tau, t, x0, frame.X, frame.V)) return false;
            frame.tau = t;
            frame.x0 = x0;
            frame.frictionEnabled = friction;
            frame.phase.clear();
            frame.amplitude.clear();
            if (analysis && analysis->summary.valid) {
                for (const OscillatorSummary& o : analysis->summary.oscillators) {
                    frame.phase.push_back(o.harmonicPhase);
                    frame.amplitude.push_back(o.harmonicAmplitude);
                }
            }
            return true;
        },
        store->empty() ? 0.0 : store->firstTau(), store->empty() ? 0.0 : store->lastTau());
}

PlotContext MainWindow::makeContext() const {
    PlotContext c;
    c.store = &controller().store();
    c.scenario = &controller().scenario();
    c.excitation = controller().liveExcitation();
    c.startExcitation = session_.startExcitation();
    c.chosen = chooser_->chosen();
    for (const auto& m : controller().markers()) c.markers.push_back({m.tau, m.what});
    c.analysis = analysis().latest();
    return c;
}

void MainWindow::registerFrameViews() {
    FrameScheduler& frames = session_.frames();
    frames.setTickHook([this] { frameTick(); });
    frames.setFrameStartHook(
        [this] { frameContext_ = std::make_shared<const PlotContext>(makeContext()); });
    for (PlotBase* p : plots_) {
        FrameScheduler::View view;
        view.name = p->title();
        // A dock tab behind another is still isVisible(); only what is on screen is drawn, the
        // others stay dirty and catch up when raised.
        view.onScreen = [p] { return !p->visibleRegion().isEmpty(); };
        view.update = [this, p] { p->refresh(*frameContext_); };
        view.draw = [p] {
            if (p->replotPending()) p->replot();
        };
        view.drawPending = [p] { return p->replotPending(); };
        plotViews_.push_back(frames.addView(std::move(view)));
    }
    FrameScheduler::View chain;
    chain.name = QStringLiteral("chain view");
    chain.onScreen = [this] { return chainView_->isVisible(); };
    chain.update = [this] { showChainFrame(); };
    chainViewId_ = frames.addView(std::move(chain));
    connect(&frames, &FrameScheduler::frameDrawn, this, &MainWindow::refreshed);
    frames.start();
}

void MainWindow::frameTick() {
    // The status line is read, not watched: it need not change every frame, and each change
    // lays out and repaints its labels. A stop, a restart and refreshAll() update it at once.
    constexpr qint64 kStatusIntervalMs = 100;
    if (!statusShown_.isValid() || statusShown_.elapsed() >= kStatusIntervalMs) {
        statusShown_.start();
        updateStatus();
    }
    const quint64 revision = controller().store().revision();
    if (revision != seenRevision_) {
        seenRevision_ = revision;
        session_.frames().markAllDirty();
    }
}

void MainWindow::showChainFrame() {
    const TraceStore& store = controller().store();
    const AnalysisResult* analysis = session_.analysis().latest().get();
    ChainFrame frame;
    if (!store.latest(frame.tau, frame.x0, frame.X, frame.V)) return;
    frame.frictionEnabled = controller().scenario().friction.enabled;
    if (analysis && analysis->summary.valid) {
        for (const OscillatorSummary& o : analysis->summary.oscillators) {
            frame.phase.push_back(o.harmonicPhase);
            frame.amplitude.push_back(o.harmonicAmplitude);
        }
    }
    chainView_->showFrame(frame);
}

void MainWindow::refreshAll() {
    const PlotContext context = makeContext();
    for (PlotBase* p : plots_) {
        p->refresh(context);
        p->replot(QCustomPlot::rpImmediateRefresh);
    }
    // The chain view takes the same data now (else a screenshot could show a frame without the
    // analysis' phases).
    showChainFrame();
    chainView_->finishRendering();
    updateStatus();
}

QString MainWindow::regimeText() const {
    return regimeBadge_->text();
}

void MainWindow::updateStatus() {
    const TraceStore& store = controller().store();
    const double tau = controller().tau();
    setSteadyText(tauLabel_, QStringLiteral("τ = %1").arg(tau, 0, 'f', 1));
    setSteadyText(rateLabel_, tr("%1 steps/s").arg(controller().stepsPerSecond(), 0, 'g', 3));
    setSteadyText(memoryLabel_, tr("%1 samples, %2 MB")
                                    .arg(store.receivedSamples())
                                    .arg(store.memoryBytes() / 1048576.0, 0, 'f', 1));
    const double end = controller().scenario().run.tauEnd;
    progress_->setValue(end > 0 ? static_cast<int>(std::lround(1000.0 * std::min(1.0, tau / end)))
                                : 0);
    const AnalysisResultPtr& a = analysis().latest();
    responseLabel_->showAnalysis(a.get(), largestExponentOfLiveRun(a.get()));
    if (a && a->summary.valid && !a->summary.oscillators.empty()) {
        const OscillatorSummary& last = a->summary.oscillators.back();
        setSteadyText(dtauLabel_, QStringLiteral("Δτ_max(%1) = %2")
                                      .arg(oscillatorLabel(last.i))
                                      .arg(last.dtauMax, 0, 'g', 4));
        const Regime r = a->summary.chainRegime;
        regimeBadge_->setText(regimeLabel(r));
        const QColor c = r == Regime::InPhase     ? phaseColour(0.35)
                         : r == Regime::AntiPhase ? phaseColour(M_PI)
                                                  : QColor(110, 110, 110);
        // Set only when it changes: a style sheet set, even the same, repolishes the badge.
        const QString sheet = QStringLiteral(
                                  "QLabel { background: %1; color: %2; font-weight: bold; "
                                  "border-radius: 4px; padding: 2px 8px; }")
                                  .arg(c.name(), c.lightnessF() > 0.6 ? QStringLiteral("black")
                                                                      : QStringLiteral("white"));
        if (regimeBadge_->styleSheet() != sheet) regimeBadge_->setStyleSheet(sheet);
    } else {
        setSteadyText(dtauLabel_, QStringLiteral("Δτ_max = –"));
        regimeBadge_->setText(QStringLiteral("—"));
        if (!regimeBadge_->styleSheet().isEmpty()) regimeBadge_->setStyleSheet(QString());
    }
}

std::optional<double> MainWindow::largestExponentOfLiveRun(const AnalysisResult* analysis) {
    if (analysis == exponentCheckedFor_) return liveExponent_;
    exponentCheckedFor_ = analysis;
    liveExponent_.reset();
    const auto* lyapunov = findChild<LyapunovPanel*>();
    if (analysis == nullptr || lyapunov == nullptr || lyapunov->isRunning() ||
        !lyapunov->result().finished || lyapunov->result().exponents.empty()) {
        return liveExponent_;
    }
    // Only an exponent of the scenario the panel holds, which is the one running (the Lyapunov
    // tab takes its scenario from the panel; an edit since makes it another system).
    if (scenarioToJson(lyapunov->scenarioOfResult()) == scenarioToJson(panel_->scenario())) {
        liveExponent_ = lyapunov->result().exponents.front();
    }
    return liveExponent_;
}

void MainWindow::setDirty(bool dirty) {
    if (dirty_ == dirty) return;
    dirty_ = dirty;
    updateTitle();
}

void MainWindow::updateTitle() {
    const QString name =
        sessionPath_.isEmpty() ? tr("untitled") : QFileInfo(sessionPath_).fileName();
    setWindowTitle(
        QStringLiteral("ChainLab — %1%2").arg(name, dirty_ ? QStringLiteral(" *") : QString()));
}

}  // namespace chainlab::ui
