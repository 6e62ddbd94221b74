// MainWindow: sessions, presets, recent files, exports, recovery and closing.
#include <QCloseEvent>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QStatusBar>
#include <QTextBrowser>
#include <QToolBar>

#include <functional>
#include <nlohmann/json.hpp>
#include "FigureExportDialog.hpp"
#include "MainWindow.hpp"
#include "OscillatorChooser.hpp"
#include "ParameterPanel.hpp"
#include "files/Exporter.hpp"
#include "plots/PhasePlot.hpp"
#include "plots/TimeSeriesPlot.hpp"

#include "chainlab/files/atomic_file.hpp"
#include "chainlab/files/command_lines.hpp"
#include "chainlab/files/scenario_json.hpp"
#include "chainlab/files/sweep_files.hpp"
#include "chainlab/model/presets.hpp"
#ifdef CHAINLAB_HAVE_SWEEPUI
#include "SweepDock.hpp"
#endif
#ifdef CHAINLAB_HAVE_BIFURCATIONUI
#include "BifurcationDock.hpp"
#endif
#ifdef CHAINLAB_HAVE_BASINSUI
#include "BasinDock.hpp"
#include "MultistabilityDock.hpp"
#endif
#ifdef CHAINLAB_HAVE_CONTINUATIONUI
#include "ContinuationDock.hpp"
#endif
#include "chainview/ChainView.hpp"

namespace chainlab::ui {

namespace {
constexpr int kMaxRecent = 8;

QString problemsText(const std::vector<Problem>& problems) {
    QStringList lines;
    for (const Problem& p : problems) lines << QString::fromStdString(toString(p));
    return lines.join('\n');
}

bool isScenarioPath(const QString& path) {
    return QFileInfo(path).suffix().compare(QLatin1String("json"), Qt::CaseInsensitive) == 0;
}

// The first local session or scenario file among dropped URLs; empty when there is none.
QString droppedFile(const QMimeData* mime) {
    if (mime == nullptr || !mime->hasUrls()) return QString();
    for (const QUrl& url : mime->urls())
        if (url.isLocalFile() && MainWindow::isOpenableFile(url.toLocalFile()))
            return url.toLocalFile();
    return QString();
}
}  // namespace

void MainWindow::buildPresetsMenu() {
    presetsMenu_->clear();
    const std::vector<PresetInfo> presets = listPresets();
    if (presets.empty()) {
        presetsMenu_->addAction(tr("(no presets found)"))->setEnabled(false);
        return;
    }
    presetsMenu_->setToolTipsVisible(true);
    for (const PresetInfo& p : presets) {
        const QString name = QString::fromStdString(p.name);
        QAction* a = presetsMenu_->addAction(
            QStringLiteral("%1 — %2").arg(name, QString::fromStdString(p.title)));
        a->setToolTip(QString::fromStdString(p.note));
        a->setData(name);
        connect(a, &QAction::triggered, this, [this, name] {
            QString error;
            if (!loadPreset(name, &error)) QMessageBox::warning(this, tr("Preset"), error);
        });
    }
}

bool MainWindow::loadPreset(const QString& name, QString* error) {
    const Parsed<Scenario> parsed = chainlab::loadPreset(name.toStdString());
    if (!parsed.ok()) {
        if (error) *error = problemsText(parsed.problems);
        return false;
    }
    openScenario(*parsed.value);
    sessionPath_.clear();
    setDirty(false);
    updateTitle();
    statusBar()->showMessage(tr("Preset %1 loaded").arg(name), 4000);
    return true;
}

void MainWindow::showPresetNote(const Scenario& s) {
    QString html = QStringLiteral("<h3>%1</h3>")
                       .arg(s.title.empty() ? tr("Scenario")
                                            : QString::fromStdString(s.title).toHtmlEscaped());
    if (!s.figure.empty())
        html += tr("<p><i>Reproduces the paper's Fig. %1.</i></p>")
                    .arg(QString::fromStdString(s.figure).toHtmlEscaped());
    if (!s.note.empty())
        html += QStringLiteral("<p>%1</p>")
                    .arg(QString::fromStdString(s.note).toHtmlEscaped().replace('\n', "<br>"));
    notes_->setHtml(html);
}

ViewSettings MainWindow::currentView() const {
    ViewSettings v;
    v.timeWindowPeriods = timeSeries_->windowPeriods();
    v.wholeHistory = timeSeries_->wholeHistory();
    v.logScale = timeSeries_->logScale();
    v.fadePeriods = phase_->fadePeriods();
    v.chosen = chooser_->chosen();
    for (std::size_t k = 0; k < plotDocks_.size(); ++k)
        if (plots_[k]->isVisible()) v.currentPlot = plots_[k]->title().toStdString();
    v.speed = controller().speed();
    v.runForever = controller().runForever();
    return v;
}

void MainWindow::applyView(const ViewSettings& v) {
    timeSeries_->setWindowPeriods(std::max(1, v.timeWindowPeriods));
    timeSeries_->setWholeHistory(v.wholeHistory);
    timeSeries_->setLogScale(v.logScale);
    phase_->setFadePeriods(std::max(1, v.fadePeriods));
    if (!v.chosen.empty()) chooser_->setChosen(v.chosen);
    for (std::size_t k = 0; k < plots_.size(); ++k)
        if (plots_[k]->title().toStdString() == v.currentPlot) raisePlot(static_cast<int>(k));
    controller().setRunForever(v.runForever);
    panel_->setRunForever(v.runForever);
    controller().setSpeed(v.speed);
    // The slider shows it; its signal re-sets the same speed.
    const double s = v.speed;
    speed_->setValue(s <= 0.0 ? speed_->maximum()
                              : std::clamp(static_cast<int>(std::lround(25.0 * std::log10(s))), 0,
                                           speed_->maximum() - 1));
    updateActions();
}

Session MainWindow::currentSession() const {
    Session s;
    s.scenario = panel_->scenario();
    s.view = currentView();
#ifdef CHAINLAB_HAVE_SWEEPUI
    // Only a dock that holds results has something to keep.
    const auto* sweep = static_cast<const SweepDock*>(sweepDock_);
    if (sweep != nullptr && !sweep->result().cells.empty()) s.sweep = sweep->toJson();
#endif
#ifdef CHAINLAB_HAVE_BIFURCATIONUI
    const auto* bifurcation = static_cast<const BifurcationDock*>(bifurcationDock_);
    if (bifurcation != nullptr && bifurcation->result().count(CellStatus::Ok) > 0)
        s.bifurcation = bifurcation->toJson();
#endif
#ifdef CHAINLAB_HAVE_BASINSUI
    const auto* basins = findChild<BasinDock*>();
    if (basins != nullptr && !basins->result().cells.empty()) s.basins = basins->toJson();
#endif
#ifdef CHAINLAB_HAVE_CONTINUATIONUI
    const auto* response = static_cast<const ContinuationDock*>(continuationDock_);
    if (response != nullptr && !response->diagram().empty()) s.continuation = response->toJson();
#endif
    return s;
}

bool MainWindow::saveSessionFile(const QString& path, QString* error) {
    if (!saveSession(path, currentSession(), error)) return false;
    sessionPath_ = path;
    addRecentFile(path);
    setDirty(false);
    updateTitle();
    return true;
}

bool MainWindow::openSessionFile(const QString& path, QString* error) {
    const Parsed<Session> parsed = loadSession(path);
    if (!parsed.ok()) {
        if (error) *error = problemsText(parsed.problems);
        return false;
    }
#ifdef CHAINLAB_HAVE_SWEEPUI
    // The sweep part first: a bad one rejects the file before anything is replaced.
    if (sweepDock_ != nullptr && !parsed.value->sweep.is_null()) {
        QString sweepError;
        if (!static_cast<SweepDock*>(sweepDock_)->fromJson(parsed.value->sweep, &sweepError)) {
            if (error) *error = tr("sweep: %1").arg(sweepError);
            return false;
        }
    }
#endif
#ifdef CHAINLAB_HAVE_BIFURCATIONUI
    if (bifurcationDock_ != nullptr && !parsed.value->bifurcation.is_null()) {
        QString message;
        auto* dock = static_cast<BifurcationDock*>(bifurcationDock_);
        if (!dock->fromJson(parsed.value->bifurcation, &message)) {
            if (error) *error = tr("bifurcation: %1").arg(message);
            return false;
        }
    }
#endif
#ifdef CHAINLAB_HAVE_BASINSUI
    if (auto* dock = findChild<BasinDock*>(); dock != nullptr && !parsed.value->basins.is_null()) {
        QString message;
        if (!dock->fromJson(parsed.value->basins, &message)) {
            if (error) *error = tr("basins: %1").arg(message);
            return false;
        }
    }
#endif
#ifdef CHAINLAB_HAVE_CONTINUATIONUI
    if (auto* dock = static_cast<ContinuationDock*>(continuationDock_);
        dock != nullptr && !parsed.value->continuation.is_null()) {
        QString message;
        if (!dock->fromJson(parsed.value->continuation, &message)) {
            if (error) *error = tr("continuation: %1").arg(message);
            return false;
        }
    }
#endif
    openScenario(parsed.value->scenario);
    applyView(parsed.value->view);
    sessionPath_ = path;
    addRecentFile(path);
    setDirty(false);
    updateTitle();
    return true;
}

bool MainWindow::exportScenarioFile(const QString& path, QString* error) const {
    std::string message;
    if (writeFileAtomically(QFile::encodeName(path).toStdString(),
                            scenarioToJson(panel_->scenario()).dump(2) + "\n", &message)) {
        return true;
    }
    if (error) *error = QString::fromStdString(message);
    return false;
}

QString MainWindow::scenarioCommandLine() const {
    return QString::fromStdString(simulateCommandLine(panel_->scenario()));
}

QString MainWindow::scenarioPython() const {
    return QString::fromStdString(simulatePython(panel_->scenario()));
}

// A JSON result of chainlab-cli: a sweep or map, bifurcation diagram, basin or multistability
// map or continued branches open in their dock, drawn as computed, and the dock's base scenario
// here; any other result its scenario (the provenance every result carries). False when the
// file is not a result; true with `error` set when it is one that cannot be opened.
bool MainWindow::openResultFile(const std::string& file, QString* error) {
    const std::optional<std::string> text = readTextFile(file);
    const nlohmann::json j = text ? nlohmann::json::parse(*text, nullptr, false) : nlohmann::json();
    if (!j.is_object()) return false;
    const std::string kind = j.value("kind", nlohmann::json()).is_string()
                                 ? j["kind"].get<std::string>()
                                 : std::string();
    QDockWidget* dock = nullptr;
    std::function<bool(QString*)> open;
    std::function<Scenario()> base;
    const auto into = [&](auto* d) {
        dock = d;
        open = [d, &j](QString* message) { return d->openResult(j, message); };
        base = [d] { return d->baseScenario(); };
    };
#ifdef CHAINLAB_HAVE_SWEEPUI
    if (kind == "chainlab-sweep" && sweepDock_ != nullptr)
        into(static_cast<SweepDock*>(sweepDock_));
#endif
#ifdef CHAINLAB_HAVE_BIFURCATIONUI
    if (kind == "chainlab-bifurcation" && bifurcationDock_ != nullptr)
        into(static_cast<BifurcationDock*>(bifurcationDock_));
#endif
#ifdef CHAINLAB_HAVE_BASINSUI
    if (kind == "chainlab-basins") {
        if (auto* d = findChild<BasinDock*>()) into(d);
    }
    if (kind == "chainlab-multistability") {
        if (auto* d = findChild<MultistabilityDock*>()) into(d);
    }
#endif
#ifdef CHAINLAB_HAVE_CONTINUATIONUI
    // chainlab-cli continue --method orbit wrote no kind before it had one: its method tells.
    const bool orbits = kind.empty() && j.value("method", nlohmann::json()) == "orbit";
    if ((kind == "chainlab-continuation" || orbits) && continuationDock_ != nullptr)
        into(static_cast<ContinuationDock*>(continuationDock_));
#endif
    if (dock != nullptr) {
        QString message;
        bool opened = false;
        try {
            opened = open(&message);
        } catch (const nlohmann::json::exception& e) {
            // A reader that met a value of the wrong type: the file is refused, not the app.
            message = tr("%1: a value of the wrong type (%2)")
                          .arg(QString::fromStdString(kind), QString::fromUtf8(e.what()));
        }
        if (!opened) {
            if (error) *error = message.isEmpty() ? tr("not a readable result") : message;
            return true;
        }
        openScenario(base());
        dock->show();
        dock->raise();
        return true;
    }
    if (!j.contains("provenance") || !j["provenance"].is_object() ||
        !j["provenance"].contains("scenario")) {
        if (kind.rfind("chainlab-", 0) == 0) {
            if (error)
                *error = tr("kind: \"%1\" opens in no dock, and the file has no "
                            "provenance.scenario to open")
                             .arg(QString::fromStdString(kind));
            return true;
        }
        return false;
    }
    const Parsed<Scenario> scenario = scenarioFromJson(j["provenance"]["scenario"]);
    if (!scenario.ok()) {
        if (error) *error = tr("provenance.scenario: %1").arg(problemsText(scenario.problems));
        return true;
    }
    openScenario(*scenario.value);
    return true;
}

bool MainWindow::openScenarioFile(const QString& path, QString* error) {
    const std::string file = QFile::encodeName(path).toStdString();
    const Parsed<Scenario> parsed = loadScenarioFile(file);
    if (!parsed.ok()) {
        QString resultError;
        if (openResultFile(file, &resultError)) {
            if (!resultError.isEmpty()) {
                if (error) *error = resultError;
                return false;
            }
            sessionPath_.clear();
            addRecentFile(path);
            setDirty(false);
            updateTitle();
            statusBar()->showMessage(tr("Result %1 opened").arg(QFileInfo(path).fileName()), 4000);
            return true;
        }
        if (error) *error = problemsText(parsed.problems);
        return false;
    }
    openScenario(*parsed.value);
    sessionPath_.clear();  // a scenario is not a session: Save asks where to write one
    addRecentFile(path);
    setDirty(false);
    updateTitle();
    statusBar()->showMessage(tr("Scenario %1 loaded").arg(QFileInfo(path).fileName()), 4000);
    return true;
}

bool MainWindow::isOpenableFile(const QString& path) {
    const QString suffix = QFileInfo(path).suffix();
    return suffix.compare(QLatin1String("chainlab"), Qt::CaseInsensitive) == 0 ||
           isScenarioPath(path);
}

bool MainWindow::openFile(const QString& path, QString* error) {
    if (!QFileInfo::exists(path)) {
        if (error) *error = tr("no such file");
        return false;
    }
    return isScenarioPath(path) ? openScenarioFile(path, error) : openSessionFile(path, error);
}

void MainWindow::reportOpenError(const QString& path, const QString& error) {
    statusBar()->showMessage(tr("Cannot open %1: %2").arg(path, error), 8000);
    if (options_.confirmations)
        QMessageBox::warning(this, tr("Open"), tr("%1:\n%2").arg(path, error));
}

void MainWindow::openSessionDialog() {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open session or scenario"), QString(),
        tr("ChainLab files (*.chainlab *.json);;Sessions (*.chainlab);;Scenarios (*.json)"));
    if (path.isEmpty()) return;
    QString error;
    if (!openFile(path, &error)) reportOpenError(path, error);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    if (droppedFile(event->mimeData()).isEmpty()) {
        event->ignore();
        return;
    }
    event->acceptProposedAction();
}

void MainWindow::dragMoveEvent(QDragMoveEvent* event) {
    if (droppedFile(event->mimeData()).isEmpty())
        event->ignore();
    else
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
    const QString path = droppedFile(event->mimeData());
    if (path.isEmpty()) {
        event->ignore();
        return;
    }
    event->acceptProposedAction();
    QString error;
    if (!openFile(path, &error)) reportOpenError(path, error);
}

void MainWindow::exportScenarioDialog() {
    QString path =
        QFileDialog::getSaveFileName(this, tr("Export scenario"), QStringLiteral("scenario.json"),
                                     tr("ChainLab scenarios (*.json)"));
    if (path.isEmpty()) return;
    if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".json");
    QString error;
    if (!exportScenarioFile(path, &error)) {
        QMessageBox::warning(this, tr("Export scenario"), error);
        return;
    }
    statusBar()->showMessage(tr("Scenario written to %1").arg(path), 4000);
}

bool MainWindow::saveSessionDialog(bool saveAs) {
    QString path = sessionPath_;
    if (saveAs || path.isEmpty()) {
        path = QFileDialog::getSaveFileName(this, tr("Save session"),
                                            QStringLiteral("session.chainlab"),
                                            tr("ChainLab sessions (*.chainlab)"));
        if (path.isEmpty()) return false;
        if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".chainlab");
    }
    QString error;
    if (!saveSessionFile(path, &error)) {
        QMessageBox::warning(this, tr("Save session"), error);
        return false;
    }
    statusBar()->showMessage(tr("Saved %1").arg(path), 4000);
    return true;
}

void MainWindow::addRecentFile(const QString& path) {
    QSettings settings;
    QStringList recent = settings.value(QStringLiteral("recentFiles")).toStringList();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    recent.removeAll(absolute);
    recent.prepend(absolute);
    while (recent.size() > kMaxRecent) recent.removeLast();
    settings.setValue(QStringLiteral("recentFiles"), recent);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
    recentMenu_->clear();
    const QStringList recent = QSettings().value(QStringLiteral("recentFiles")).toStringList();
    int number = 0;
    for (const QString& path : recent) {
        ++number;
        // &1 … &8: the menu's keyboard shortcuts, as desktop applications number them.
        QAction* a = recentMenu_->addAction(
            QStringLiteral("&%1 %2").arg(number).arg(QFileInfo(path).fileName()), this,
            [this, path] {
                QString error;
                if (!openFile(path, &error)) reportOpenError(path, error);
            });
        a->setToolTip(path);
        a->setData(path);
    }
    if (!recent.isEmpty()) {
        recentMenu_->addSeparator();
        recentMenu_->addAction(tr("&Clear list"), this, [this] {
            QSettings().remove(QStringLiteral("recentFiles"));
            rebuildRecentMenu();
        });
    }
    recentMenu_->setToolTipsVisible(true);
    recentMenu_->setEnabled(!recent.isEmpty());
}

bool MainWindow::exportTraceCsv(const QString& path, QString* error) {
    std::string message;
    if (!controller().store().writeCsv(QFile::encodeName(path).toStdString(), &message)) {
        if (error) *error = QString::fromStdString(message);
        return false;
    }
    return true;
}

void MainWindow::exportCsvDialog() {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export trace"), QStringLiteral("trace.csv"), tr("CSV (*.csv)"));
    if (path.isEmpty()) return;
    QString error;
    if (!exportTraceCsv(path, &error))
        QMessageBox::warning(this, tr("Export trace"), error);
    else if (controller().store().historyStride() > 1)
        statusBar()->showMessage(
            tr("Exported; samples older than τ = %1 are every %2th (decimated history)")
                .arg(controller().store().recentFirstTau(), 0, 'f', 1)
                .arg(controller().store().historyStride()),
            8000);
}

void MainWindow::exportPlotDialog() {
    PlotBase* current = nullptr;
    for (PlotBase* p : plots_)
        if (p->isVisible()) current = p;
    if (!current) return;
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export %1").arg(current->title()),
        current->title().toLower().replace(' ', '-').replace(QChar(0x2013), '-') + ".png",
        tr("PNG (*.png);;PDF (*.pdf);;SVG (*.svg)"));
    if (path.isEmpty()) return;
    const std::optional<FigureSize> size =
        FigureExportDialog::ask(this, tr("Size of %1").arg(current->title()));
    if (!size) return;
    QString error;
    if (!current->exportTo(path, *size, &error)) QMessageBox::warning(this, tr("Export"), error);
}

void MainWindow::exportChainViewDialog() {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export chain view"), QStringLiteral("chain-view.png"), tr("PNG (*.png)"));
    if (path.isEmpty()) return;
    const std::optional<FigureSize> size =
        FigureExportDialog::ask(this, tr("Size of the chain view"));
    if (!size) return;
    QString error;
    if (!exportChainViewPng(*chainView_, path, *size, &error))
        QMessageBox::warning(this, tr("Export chain view"), error);
}

bool MainWindow::exportAllFigures(const QString& directory, QStringList* written, QString* error,
                                  const FigureSize& size) {
    refreshAll();
    return exportFigures(directory, plots_, chainView_, written, error, size);
}

void MainWindow::exportAllDialog() {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Export all figures to"));
    if (dir.isEmpty()) return;
    const std::optional<FigureSize> size =
        FigureExportDialog::ask(this, tr("Size of every figure"));
    if (!size) return;
    QStringList written;
    QString error;
    if (!exportAllFigures(dir, &written, &error, *size))
        QMessageBox::warning(this, tr("Export all figures"), error);
    else
        statusBar()->showMessage(tr("Wrote %1 files to %2").arg(written.size()).arg(dir), 6000);
}

bool MainWindow::recoveryOffered() const {
    return recoveryBar_ && !recoveryBar_->isHidden();
}

void MainWindow::offerRecovery() {
    recoveryLabel_->setText(
        tr("  ChainLab did not exit cleanly. Restore the session autosaved at %1?  ")
            .arg(session_.autosave()->recoveryTime().toString(
                QStringLiteral("yyyy-MM-dd hh:mm:ss"))));
    recoveryBar_->show();
}

bool MainWindow::restoreRecovery(QString* error) {
    if (!session_.autosave() || !session_.autosave()->recoveryAvailable()) return false;
    const Parsed<Session> parsed = loadSession(session_.autosave()->recoveryPath());
    if (!parsed.ok()) {
        if (error) *error = problemsText(parsed.problems);
        statusBar()->showMessage(tr("Recovery failed: %1").arg(problemsText(parsed.problems)));
        return false;
    }
    openScenario(parsed.value->scenario);
    applyView(parsed.value->view);
    session_.autosave()->discardRecovery();
    recoveryBar_->hide();
    sessionPath_.clear();
    setDirty(true);  // recovered work is unsaved work
    updateTitle();
    return true;
}

void MainWindow::discardRecovery() {
    if (session_.autosave()) session_.autosave()->discardRecovery();
    recoveryBar_->hide();
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (options_.confirmations && dirty_) {
        const auto answer = QMessageBox::question(
            this, tr("Unsaved session"), tr("The session has unsaved changes. Save them?"),
            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
        if (answer == QMessageBox::Cancel ||
            (answer == QMessageBox::Save && !saveSessionDialog(false))) {
            event->ignore();
            return;
        }
    }
    if (options_.restoreLayout) {
        QSettings settings;
        settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
        // The window's own arrangement, not the presentation's.
        settings.setValue(QStringLiteral("window/state"), presenting_ ? normalState_ : saveState());
    }
    if (session_.autosave()) session_.autosave()->endCleanly();
    event->accept();
}

}  // namespace chainlab::ui
