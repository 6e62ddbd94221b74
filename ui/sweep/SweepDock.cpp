#include "SweepDock.hpp"

#include "DockForm.hpp"
#include "FigureExportDialog.hpp"

#include <QClipboard>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QStackedWidget>
#include <QVBoxLayout>

#include "chainlab/files/atomic_file.hpp"
#include "chainlab/files/command_lines.hpp"
#include "chainlab/files/scenario_json.hpp"
#include "chainlab/files/sweep_files.hpp"
#include "plots/FigureFile.hpp"

namespace chainlab::ui {

namespace {

const char* const kParameters[] = {"a0", "Omega", "alpha", "beta", "gamma", "mu", "eta", "n", "X0"};

}  // namespace

SweepDock::SweepDock(QWidget* parent) : QDockWidget(tr("Sweep / Map"), parent) {
    setObjectName(QStringLiteral("SweepDock"));
    base_ = basicScenario(3);
    auto* splitter = new QSplitter(Qt::Horizontal);
    auto* panel = new QWidget;
    buildForm(panel);
    splitter->addWidget(panel);
    plots_ = new QStackedWidget;
    sweepPlot_ = new SweepPlot;
    mapPlot_ = new MapPlot;
    sweepPlot_->setResult(&result_);
    mapPlot_->setResult(&result_);
    plots_->addWidget(sweepPlot_);
    plots_->addWidget(mapPlot_);
    splitter->addWidget(plots_);
    splitter->setStretchFactor(1, 1);
    setWidget(splitter);
    connect(sweepPlot_, &SweepPlot::cellClicked, this, &SweepDock::openCell);
    connect(mapPlot_, &MapPlot::cellClicked, this, &SweepDock::openCell);
    Run::Handlers handlers;
    handlers.progress = [this](std::vector<std::pair<std::size_t, SweepCell>>& cells,
                               const RunProgress&) {
        for (auto& [index, cell] : cells) {
            if (index < result_.cells.size()) result_.cells[index] = std::move(cell);
        }
        replot();
    };
    handlers.finished = [this](SweepResult&& result, bool) { finishRun(std::move(result)); };
    run_ = std::make_unique<Run>(controls_.runControls(), std::move(handlers));
    updateMode();
}

SweepDock::~SweepDock() = default;

void SweepDock::buildForm(QWidget* panel) {
    auto* form = new QFormLayout;
    mode_ = new QComboBox;
    mode_->addItems({tr("Sweep (one parameter)"), tr("Map (two parameters)")});
    mode_->setToolTip(tr("A sweep plots lines against one parameter; a map colours a grid"));
    form->addRow(tr("Kind"), mode_);
    const double defaults[2][3] = {{0.05, 2.0, 0.05}, {0.1, 3.0, 0.1}};
    for (int a = 0; a < 2; ++a) {
        parameter_[a] = new QComboBox;
        for (const char* p : kParameters) parameter_[a]->addItem(QString::fromLatin1(p));
        parameter_[a]->setCurrentText(a == 0 ? QStringLiteral("a0") : QStringLiteral("Omega"));
        parameter_[a]->setToolTip(
            tr("alpha/beta/gamma/n need a uniform chain; mu/eta turn friction on; X0: all X_i0"));
        from_[a] = numberBox(defaults[a][0]);
        to_[a] = numberBox(defaults[a][1]);
        step_[a] = numberBox(defaults[a][2]);
        auto* row = new QHBoxLayout;
        row->addWidget(from_[a]);
        row->addWidget(new QLabel(QStringLiteral("…")));
        row->addWidget(to_[a]);
        row->addWidget(new QLabel(tr("step")));
        row->addWidget(step_[a]);
        form->addRow(a == 0 ? tr("x parameter") : tr("y parameter"), parameter_[a]);
        form->addRow(a == 0 ? tr("x range") : tr("y range"), row);
    }
    omegaRule_ = new QComboBox;
    omegaRule_->addItem(tr("fixed (scenario's Ω)"), QStringLiteral("fixed"));
    omegaRule_->addItem(tr("anti-phase prediction (Eq. 35)"), QStringLiteral("prediction"));
    omegaRule_->setToolTip(tr("Ω = 2√(α + 3a0²β) for each cell (Eq. 35; Eq. 29 mean otherwise)"));
    form->addRow(tr("Ω rule"), omegaRule_);
    oscillators_ = new QLineEdit(QStringLiteral("1,2,last"));
    oscillators_->setToolTip(tr("Comma-separated oscillators i; \"last\" is X_n of each cell"));
    form->addRow(tr("Oscillators"), oscillators_);
    lyapunovPeriods_ = new QSpinBox;
    lyapunovPeriods_->setObjectName(QStringLiteral("lyapunovPeriods"));
    lyapunovPeriods_->setRange(0, 1000000);
    lyapunovPeriods_->setSingleStep(100);
    lyapunovPeriods_->setSpecialValueText(tr("off"));
    lyapunovPeriods_->setToolTip(
        tr("Cells whose response is not periodic: chaotic, quasi-periodic or not settled by the "
           "largest Lyapunov exponent over this many periods, continuing the cell's run"));
    form->addRow(tr("Chaos test (periods)"), lyapunovPeriods_);
    threads_ = new QSpinBox;
    threads_->setRange(0, 256);
    threads_->setSpecialValueText(tr("all cores"));
    form->addRow(tr("Threads"), threads_);
    quantity_ = new QComboBox;
    for (SweepQuantity q : kSweepQuantities) {
        quantity_->addItem(QString::fromStdString(sweepQuantityLabel(q)), static_cast<int>(q));
    }
    form->addRow(tr("Plot"), quantity_);
    controls_ = addDockControls(panel, form);
    QMenu* exportMenu = addExportMenu(
        controls_.exportButton, controls_.problems, tr("sweep"), QStringLiteral("sweep"),
        {QStringLiteral("CSV"), QStringLiteral("JSON"), QStringLiteral("PNG"),
         QStringLiteral("PDF"), QStringLiteral("SVG")},
        [this](const QString& kind, const QString& path, const FigureSize& size, QString* error) {
            if (kind == QLatin1String("CSV")) return exportCsv(path, error);
            if (kind == QLatin1String("JSON")) return exportJson(path, error);
            return exportFigure(path, error, size);  // PNG, PDF or SVG by the file's extension
        });
    exportMenu->addSeparator();
    QAction* copyLine =
        exportMenu->addAction(tr("Copy as command line"), this, [this] { copyDefinition(false); });
    copyLine->setToolTip(tr("The chainlab-cli sweep/map command that runs this definition"));
    QAction* copyPython =
        exportMenu->addAction(tr("Copy as Python"), this, [this] { copyDefinition(true); });
    copyPython->setToolTip(tr("A script that runs this definition with the chainlab module"));
    exportMenu->setToolTipsVisible(true);
    exportMenu->addAction(tr("Load results (JSON)…"), this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Load sweep results"), QString(),
                                                          tr("JSON (*.json)"));
        if (path.isEmpty()) return;
        const Parsed<SweepResult> loaded = loadSweepResultFile(path.toStdString());
        if (!loaded.ok()) {
            controls_.problems->setText(QString::fromStdString(toString(loaded.problems.front())));
            return;
        }
        setResult(*loaded.value);
    });
    connect(mode_, &QComboBox::currentIndexChanged, this, &SweepDock::updateMode);
    connect(quantity_, &QComboBox::currentIndexChanged, this, &SweepDock::replot);
    connect(controls_.run, &QPushButton::clicked, this, [this] { start(); });
    connect(controls_.cancel, &QPushButton::clicked, this, &SweepDock::cancel);
}

void SweepDock::updateMode() {
    const bool map = mode_->currentIndex() == 1;
    for (QWidget* w : {static_cast<QWidget*>(parameter_[1]), static_cast<QWidget*>(from_[1]),
                       static_cast<QWidget*>(to_[1]), static_cast<QWidget*>(step_[1])}) {
        w->setEnabled(map);
    }
    plots_->setCurrentIndex(map ? 1 : 0);
}

void SweepDock::setBaseScenario(const Scenario& scenario) {
    base_ = scenario;
}

Parsed<SweepDefinition> SweepDock::definitionFromForm() const {
    Parsed<SweepDefinition> out;
    SweepDefinition d;
    d.base = base_;
    const int axes = mode_->currentIndex() == 1 ? 2 : 1;
    for (int a = 0; a < axes; ++a) {
        SweepAxis axis{parameter_[a]->currentText().toStdString(),
                       rangeValues(from_[a]->value(), to_[a]->value(), step_[a]->value())};
        if (axis.values.empty()) {
            out.problems.push_back(
                {a == 0 ? "x range" : "y range", "needs from ≤ to and a positive step"});
        }
        d.axes.push_back(axis);
    }
    omegaRuleFromName(omegaRule_->currentData().toString().toStdString(), d.omegaRule);
    d.lyapunovPeriods = lyapunovPeriods_->value();
    const auto list = parseOscillatorList(oscillators_->text().toStdString());
    if (list.ok()) d.oscillators = *list.value;
    for (const Problem& p : list.problems) out.problems.push_back({"Oscillators", p.message});
    if (out.problems.empty()) out.problems = validateSweep(d);
    if (out.problems.empty()) out.value = d;
    return out;
}

void SweepDock::setDefinition(const SweepDefinition& d) {
    base_ = d.base;
    mode_->setCurrentIndex(d.isMap() ? 1 : 0);
    for (std::size_t a = 0; a < d.axes.size() && a < 2; ++a) {
        const std::vector<double>& v = d.axes[a].values;
        parameter_[a]->setCurrentText(QString::fromStdString(d.axes[a].parameter));
        if (v.empty()) continue;
        from_[a]->setValue(v.front());
        to_[a]->setValue(v.back());
        step_[a]->setValue(v.size() > 1 ? (v.back() - v.front()) / double(v.size() - 1) : 1.0);
    }
    omegaRule_->setCurrentIndex(d.omegaRule == OmegaRule::AntiPhasePrediction ? 1 : 0);
    lyapunovPeriods_->setValue(d.lyapunovPeriods);
    QStringList labels;
    for (std::size_t i : d.oscillators) labels << QString::fromStdString(oscillatorLabel(i));
    oscillators_->setText(labels.join(','));
    updateMode();
}

bool SweepDock::start() {
    if (isRunning()) return false;
    const Parsed<SweepDefinition> d = definitionFromForm();
    controls_.problems->clear();
    if (!d.ok()) {
        QStringList lines;
        for (const Problem& p : d.problems) lines << QString::fromStdString(toString(p));
        controls_.problems->setText(lines.join('\n'));
        return false;
    }
    // Every cell pending, so that the plots show the grid filling up.
    result_ = SweepResult{};
    result_.definition = *d.value;
    for (std::size_t k = 0; k < d.value->cellCount(); ++k) {
        SweepCell cell;
        cell.values = cellValues(*d.value, k);
        cell.oscillators.resize(d.value->oscillators.size());
        result_.cells.push_back(cell);
    }
    updateMode();
    replot();
    const SweepDefinition definition = *d.value;
    const int threads = threads_->value();
    return run_->start(
        [definition, threads](Run::Job& job) {
            SweepOptions options;
            options.threads = threads;
            options.cancel = job.cancelFlag();
            options.onCell = [&job](std::size_t index, const SweepCell& cell,
                                    const SweepProgress& p) {
                job.post({index, cell}, p);
            };
            return runSweep(definition, options);
        },
        d.value->cellCount(), tr("Starting %1 cells…").arg(d.value->cellCount()));
}

void SweepDock::cancel() {
    run_->cancel();
}

bool SweepDock::isRunning() const {
    return run_->isRunning();
}

void SweepDock::finishRun(SweepResult&& result) {
    result_ = std::move(result);
    controls_.status->setText(tr("%1 ok, %2 failed, %3 cancelled in %4 (%5 threads)")
                                  .arg(result_.count(CellStatus::Ok))
                                  .arg(result_.count(CellStatus::Failed))
                                  .arg(result_.count(CellStatus::Cancelled))
                                  .arg(durationText(result_.wallSeconds))
                                  .arg(result_.threads));
    for (const SweepCell& c : result_.cells) {
        if (c.status == CellStatus::Failed) {
            controls_.problems->setText(
                tr("First failed cell: %1").arg(QString::fromStdString(c.message)));
            break;
        }
    }
    replot();
    emit finished();
}

void SweepDock::setResult(const SweepResult& result) {
    if (isRunning()) return;
    result_ = result;
    setDefinition(result.definition);
    controls_.progress->setRange(0, std::max(1, static_cast<int>(result_.cells.size())));
    controls_.progress->setValue(
        static_cast<int>(result_.count(CellStatus::Ok) + result_.count(CellStatus::Failed)));
    controls_.status->setText(tr("Loaded: %1 ok, %2 failed of %3 cells")
                                  .arg(result_.count(CellStatus::Ok))
                                  .arg(result_.count(CellStatus::Failed))
                                  .arg(result_.cells.size()));
    replot();
}

bool SweepDock::openResult(const nlohmann::json& document, QString* error) {
    const Parsed<SweepResult> r = sweepResultFromJson(document);
    if (!r.ok() || isRunning()) {
        if (error) *error = r.ok() ? tr("a sweep is running") : problemLines(r.problems);
        return false;
    }
    setResult(*r.value);
    return true;
}

void SweepDock::replot() {
    FigureOptions options;
    options.quantity = static_cast<SweepQuantity>(quantity_->currentData().toInt());
    options.title = sweepFigureTitle(result_.definition);
    sweepPlot_->setOptions(options);
    mapPlot_->setOptions(options);
    if (result_.definition.isMap())
        mapPlot_->rebuild();
    else
        sweepPlot_->rebuild();
}

void SweepDock::openCell(int index) {
    if (index < 0 || static_cast<std::size_t>(index) >= result_.cells.size()) return;
    const Parsed<Scenario> s = cellScenario(result_.definition, static_cast<std::size_t>(index));
    if (!s.ok()) {
        controls_.problems->setText(QString::fromStdString(toString(s.problems.front())));
        return;
    }
    emit openScenarioRequested(*s.value);
}

nlohmann::json SweepDock::toJson() const {
    nlohmann::json j;
    j["result"] = sweepResultToJson(result_);
    j["quantity"] = sweepQuantityName(static_cast<SweepQuantity>(quantity_->currentData().toInt()));
    j["threads"] = threads_->value();
    j["lyapunov_periods"] = lyapunovPeriods_->value();
    j["base"] = scenarioToJson(base_);
    return j;
}

bool SweepDock::fromJson(const nlohmann::json& j, QString* error) {
    if (!j.is_object()) {
        if (error) *error = tr("sweep state must be an object");
        return false;
    }
    if (j.contains("base")) {
        const Parsed<Scenario> base = scenarioFromJson(j["base"]);
        if (base.ok()) base_ = *base.value;
    }
    if (j.contains("result") && !j["result"].is_null()) {
        const Parsed<SweepResult> r = sweepResultFromJson(j["result"]);
        if (r.ok() && !r.value->cells.empty()) {
            setResult(*r.value);
        } else if (!r.ok()) {
            if (error) *error = QString::fromStdString(toString(r.problems.front()));
            return false;
        }
    }
    SweepQuantity q;
    if (sweepQuantityFromName(j.value("quantity", std::string()), q)) {
        quantity_->setCurrentIndex(quantity_->findData(static_cast<int>(q)));
    }
    threads_->setValue(j.value("threads", 0));
    if (j.contains("lyapunov_periods") && j["lyapunov_periods"].is_number_integer()) {
        lyapunovPeriods_->setValue(j["lyapunov_periods"].get<int>());
    }
    return true;
}

bool SweepDock::exportCsv(const QString& path, QString* error) const {
    std::string message;
    if (writeFileAtomically(path.toStdString(), sweepCsv(result_), &message)) return true;
    if (error) *error = QString::fromStdString(message);
    return false;
}

bool SweepDock::exportJson(const QString& path, QString* error) const {
    std::string message;
    if (saveSweepResultFile(path.toStdString(), result_, &message)) return true;
    if (error) *error = QString::fromStdString(message);
    return false;
}

QCustomPlot* SweepDock::currentPlot() const {
    return result_.definition.isMap() ? static_cast<QCustomPlot*>(mapPlot_) : sweepPlot_;
}

bool SweepDock::exportFigure(const QString& path, QString* error, const FigureSize& size) const {
    return exportPlotFigure(*currentPlot(), path, size, error);
}

void SweepDock::copyDefinition(bool python) {
    const Parsed<SweepDefinition> d = definitionFromForm();
    if (!d.ok()) {
        controls_.problems->setText(QString::fromStdString(toString(d.problems.front())));
        return;
    }
    const std::string text =
        python ? sweepPython(*d.value)
               : sweepCommandLine(*d.value, d.value->isMap() ? "map.json" : "sweep.json");
    QGuiApplication::clipboard()->setText(QString::fromStdString(text));
    controls_.problems->clear();
    controls_.status->setText(python ? tr("Python script copied") : tr("Command line copied"));
}

}  // namespace chainlab::ui
