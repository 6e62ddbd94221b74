#include "MultistabilityDock.hpp"

#include "BackgroundPriority.hpp"
#include "BasinFigures.hpp"
#include "BasinGrids.hpp"
#include "DockForm.hpp"
#include "FigureExportDialog.hpp"

#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QThread>
#include <QVBoxLayout>
#include <atomic>
#include <mutex>
#include <nlohmann/json.hpp>

#include "chainlab/files/atomic_file.hpp"
#include "chainlab/model/parsed.hpp"

namespace chainlab::ui {

// The worker: runMultistability on a QThread; the GUI's poll timer reads the progress.
struct MultistabilityDock::Run {
    MultistabilityDefinition definition;
    std::atomic<bool> cancel{false};
    std::atomic<bool> done{false};
    std::mutex mutex;
    BatchProgress progress;
    MultistabilityMap final;
    QThread* thread = nullptr;
};

namespace {

std::vector<double> evenValues(double from, double to, int count) {
    std::vector<double> values;
    for (int k = 0; k < count; ++k) {
        values.push_back(count == 1 ? from : from + (to - from) * k / (count - 1));
    }
    return values;
}

// Core's field names as the form labels them.
std::string formField(const std::string& field) {
    static const std::pair<const char*, const char*> names[] = {
        {"x", "x parameter"}, {"y", "y parameter"}, {"starts", "Initial states"},
        {"box_x", "X0 box"},  {"box_v", "V0 box"},  {"max_periods", "Periods at most"}};
    for (const auto& [core, label] : names) {
        if (field == core) return label;
    }
    return field;
}

}  // namespace

MultistabilityDock::MultistabilityDock(QWidget* parent)
    : QDockWidget(tr("Multistability map"), parent) {
    setObjectName(QStringLiteral("MultistabilityDock"));
    base_ = basicScenario(3);
    auto* splitter = new QSplitter(Qt::Horizontal);
    auto* panel = new QWidget;
    buildForm(panel);
    splitter->addWidget(panel);
    plot_ = new CategoricalMapPlot;
    splitter->addWidget(plot_);
    splitter->setStretchFactor(1, 1);
    setWidget(splitter);
    poll_.setInterval(100);
    connect(&poll_, &QTimer::timeout, this, &MultistabilityDock::pollRun);
}

MultistabilityDock::~MultistabilityDock() {
    if (run_ && run_->thread != nullptr) {
        run_->cancel = true;
        run_->thread->wait();
        delete run_->thread;
    }
}

void MultistabilityDock::buildForm(QWidget* panel) {
    auto* form = new QFormLayout;
    const QString parameterTip =
        tr("A parameter of the scenario: a0, Omega, alpha, beta, gamma, mu or eta");
    const auto axisRow = [&](const QString& label, const QString& name, double from, double to,
                             int count, QLineEdit*& nameField, QDoubleSpinBox*& fromBox,
                             QDoubleSpinBox*& toBox, QSpinBox*& countBox) {
        nameField = new QLineEdit(name);
        nameField->setToolTip(parameterTip);
        fromBox = numberBox(from);
        toBox = numberBox(to);
        countBox = new QSpinBox;
        countBox->setRange(1, 4096);
        countBox->setValue(count);
        countBox->setToolTip(tr("Evenly spaced values, the ends included"));
        auto* row = new QHBoxLayout;
        row->addWidget(nameField);
        row->addWidget(fromBox);
        row->addWidget(new QLabel(QStringLiteral("…")));
        row->addWidget(toBox);
        row->addWidget(countBox);
        form->addRow(label, row);
    };
    axisRow(tr("x parameter"), QStringLiteral("Omega"), 1.9, 2.3, 21, xName_, xFrom_, xTo_,
            xCount_);
    axisRow(tr("y parameter"), QStringLiteral("a0"), 0.1, 1.0, 10, yName_, yFrom_, yTo_, yCount_);
    starts_ = new QSpinBox;
    starts_->setRange(1, 1024);
    starts_->setValue(8);
    starts_->setToolTip(tr("K initial states per cell, the same in every cell"));
    form->addRow(tr("Initial states"), starts_);
    seed_ = new QSpinBox;
    seed_->setRange(0, 2147483647);
    seed_->setValue(1);
    seed_->setToolTip(tr("The initial states' seed (SplitMix64): the same seed, the same states"));
    form->addRow(tr("Seed"), seed_);
    boxX_ = numberBox(2.0);
    boxX_->setToolTip(tr("X_i0 uniform in [−box, box] for every oscillator"));
    form->addRow(tr("X0 box"), boxX_);
    boxV_ = numberBox(2.0);
    boxV_->setToolTip(tr("V_i0 uniform in [−box, box] for every oscillator"));
    form->addRow(tr("V0 box"), boxV_);
    periods_ = new QSpinBox;
    periods_->setRange(4, 10000000);
    periods_->setValue(300);
    periods_->setToolTip(tr("Forcing periods a run may take to be identified"));
    form->addRow(tr("Periods at most"), periods_);
    runButton_ = new QPushButton(tr("Run"));
    cancelButton_ = new QPushButton(tr("Cancel"));
    cancelButton_->setEnabled(false);
    auto* exportButton = new QPushButton(tr("Export"));
    auto* exportMenu = new QMenu(exportButton);
    for (const QString& kind :
         {QStringLiteral("CSV"), QStringLiteral("JSON"), QStringLiteral("PNG")}) {
        exportMenu->addAction(kind, this, [this, kind] { chooseAndExport(kind); });
    }
    exportButton->setMenu(exportMenu);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(runButton_);
    buttons->addWidget(cancelButton_);
    buttons->addWidget(exportButton);
    progress_ = new QProgressBar;
    progress_->setRange(0, 1);
    progress_->setValue(0);
    status_ = new QLabel;
    status_->setWordWrap(true);
    problems_ = new QLabel;
    problems_->setWordWrap(true);
    problems_->setStyleSheet(QStringLiteral("color: #b00020"));
    auto* layout = new QVBoxLayout(panel);
    layout->addLayout(form);
    layout->addLayout(buttons);
    layout->addWidget(progress_);
    layout->addWidget(status_);
    layout->addWidget(problems_);
    layout->addStretch(1);
    const std::pair<QWidget*, const char*> names[] = {
        {xName_, "xName"},    {xFrom_, "xFrom"}, {xTo_, "xTo"},   {xCount_, "xCount"},
        {yName_, "yName"},    {yFrom_, "yFrom"}, {yTo_, "yTo"},   {yCount_, "yCount"},
        {starts_, "starts"},  {seed_, "seed"},   {boxX_, "boxX"}, {boxV_, "boxV"},
        {periods_, "periods"}};
    for (const auto& [widget, name] : names) widget->setObjectName(QString::fromLatin1(name));
    connect(runButton_, &QPushButton::clicked, this, [this] { start(); });
    connect(cancelButton_, &QPushButton::clicked, this, &MultistabilityDock::cancel);
}

void MultistabilityDock::setBaseScenario(const Scenario& scenario) {
    base_ = scenario;
}

Parsed<MultistabilityDefinition> MultistabilityDock::definitionFromForm() const {
    Parsed<MultistabilityDefinition> out;
    MultistabilityDefinition d;
    d.base = base_;
    if (xTo_->value() < xFrom_->value()) out.problems.push_back({"x parameter", "to < from"});
    if (yTo_->value() < yFrom_->value()) out.problems.push_back({"y parameter", "to < from"});
    d.x = {xName_->text().trimmed().toStdString(),
           evenValues(xFrom_->value(), xTo_->value(), xCount_->value())};
    d.y = {yName_->text().trimmed().toStdString(),
           evenValues(yFrom_->value(), yTo_->value(), yCount_->value())};
    d.starts = starts_->value();
    d.seed = static_cast<std::uint64_t>(seed_->value());
    d.boxX = boxX_->value();
    d.boxV = boxV_->value();
    d.settings.maxPeriods = periods_->value();
    d.settings.points = std::min(d.settings.points, d.settings.maxPeriods);
    d.settings.maxCycle = std::min(d.settings.maxCycle, d.settings.points / 2);
    if (out.problems.empty()) {
        for (const Problem& p : validateMultistability(d)) {
            out.problems.push_back({formField(p.field), p.message});
        }
    }
    if (out.problems.empty()) out.value = d;
    return out;
}

bool MultistabilityDock::start() {
    if (isRunning()) return false;
    const Parsed<MultistabilityDefinition> d = definitionFromForm();
    problems_->clear();
    if (!d.ok()) {
        problems_->setText(problemLines(d.problems));
        return false;
    }
    if (run_ && run_->thread != nullptr) {
        run_->thread->wait();
        delete run_->thread;
    }
    run_ = std::make_unique<Run>();
    run_->definition = *d.value;
    Run* run = run_.get();
    run->thread = QThread::create([run] {
        lowerThreadPriority(BackgroundWork::Simulation);
        MultistabilityOptions options;
        options.cancel = &run->cancel;
        options.onRun = [run](const BatchProgress& p) {
            std::lock_guard<std::mutex> lock(run->mutex);
            run->progress = p;
        };
        MultistabilityMap map = runMultistability(run->definition, options);
        std::lock_guard<std::mutex> lock(run->mutex);
        run->final = std::move(map);
        run->done = true;
    });
    const std::size_t runs = d.value->cellCount() * static_cast<std::size_t>(d.value->starts);
    progress_->setRange(0, static_cast<int>(std::min<std::size_t>(runs, 2147483647)));
    progress_->setValue(0);
    status_->setText(
        tr("Running %1 cells × %2 initial states…").arg(d.value->cellCount()).arg(d.value->starts));
    runButton_->setEnabled(false);
    cancelButton_->setEnabled(true);
    run->thread->start();
    poll_.start();
    return true;
}

void MultistabilityDock::cancel() {
    if (run_) run_->cancel = true;
}

bool MultistabilityDock::isRunning() const {
    return run_ && run_->thread != nullptr && !run_->done;
}

void MultistabilityDock::pollRun() {
    if (!run_) return;
    BatchProgress p;
    {
        std::lock_guard<std::mutex> lock(run_->mutex);
        p = run_->progress;
    }
    if (run_->done) {
        finishRun();
        return;
    }
    progress_->setValue(static_cast<int>(p.done));
    status_->setText(tr("%1 / %2 runs, %3 elapsed, about %4 left")
                         .arg(p.done)
                         .arg(p.total)
                         .arg(durationText(p.elapsedSeconds))
                         .arg(durationText(p.remainingSeconds)));
}

void MultistabilityDock::finishRun() {
    run_->thread->wait();
    result_ = std::move(run_->final);
    poll_.stop();
    runButton_->setEnabled(true);
    cancelButton_->setEnabled(false);
    std::size_t failed = 0, cancelled = 0;
    for (const MultistabilityCell& c : result_.cells) {
        failed += c.status == CellStatus::Failed;
        cancelled += c.cancelled > 0;
    }
    status_->setText(tr("up to %1 attractors, %2 cells (%3 failed, %4 with cancelled runs) in %5")
                         .arg(result_.maxAttractors())
                         .arg(result_.cells.size())
                         .arg(failed)
                         .arg(cancelled)
                         .arg(durationText(result_.wallSeconds)));
    progress_->setValue(progress_->maximum());
    plot_->setGrid(multistabilityGrid(result_));
    emit finished();
}

bool MultistabilityDock::exportCsv(const QString& path, QString* error) const {
    std::string message;
    const bool ok = writeFileAtomically(path.toStdString(), multistabilityCsv(result_), &message);
    if (!ok && error != nullptr) *error = QString::fromStdString(message);
    return ok;
}

bool MultistabilityDock::exportJson(const QString& path, QString* error) const {
    std::string message;
    const bool ok = writeFileAtomically(path.toStdString(),
                                        multistabilityToJson(result_).dump(1) + "\n", &message);
    if (!ok && error != nullptr) *error = QString::fromStdString(message);
    return ok;
}

bool MultistabilityDock::exportPng(const QString& path, const FigureSize& size) const {
    FigureOptions options;
    options.width = size.width;
    options.height = size.height;
    options.dpi = size.dpi;
    return writeMultistabilityPng(result_, options, path.toStdString(), nullptr);
}

void MultistabilityDock::chooseAndExport(const QString& kind) {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export the multistability map as %1").arg(kind),
        QStringLiteral("multistability.") + kind.toLower(),
        kind + QStringLiteral(" (*.") + kind.toLower() + QStringLiteral(")"));
    if (path.isEmpty()) return;
    std::optional<FigureSize> size;
    if (kind != QStringLiteral("CSV") && kind != QStringLiteral("JSON")) {
        size = FigureExportDialog::ask(this, QString());
        if (!size) return;
    }
    QString error;
    const bool ok = kind == QStringLiteral("CSV")    ? exportCsv(path, &error)
                    : kind == QStringLiteral("JSON") ? exportJson(path, &error)
                                                     : exportPng(path, *size);
    if (!ok) problems_->setText(error.isEmpty() ? tr("Could not write %1").arg(path) : error);
}

QString MultistabilityDock::statusText() const {
    return status_->text();
}

QString MultistabilityDock::problemsText() const {
    return problems_->text();
}

}  // namespace chainlab::ui
