#include "MultistabilityDock.hpp"

#include "BasinFigures.hpp"
#include "BasinGrids.hpp"
#include "DockForm.hpp"
#include "FigureExportDialog.hpp"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QVBoxLayout>
#include <nlohmann/json.hpp>

#include "chainlab/files/atomic_file.hpp"
#include "chainlab/model/parsed.hpp"

namespace chainlab::ui {

namespace {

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
    run_ = std::make_unique<Run>(
        controls_.runControls(tr("runs")),
        Run::Handlers{
            {}, [this](MultistabilityMap&& result, bool) { finishRun(std::move(result)); }, {}});
}

MultistabilityDock::~MultistabilityDock() = default;

void MultistabilityDock::buildForm(QWidget* panel) {
    auto* form = new QFormLayout;
    const QString parameterTip =
        tr("A parameter of the scenario: a0, Omega, alpha, beta, gamma, mu or eta");
    xAxis_ = addGridAxisRow(form, tr("x parameter"), parameterTip,
                            {QStringLiteral("Omega"), 1.9, 2.3, 21}, "x");
    yAxis_ = addGridAxisRow(form, tr("y parameter"), parameterTip,
                            {QStringLiteral("a0"), 0.1, 1.0, 10}, "y");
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
    controls_ = addDockControls(panel, form);
    addExportMenu(
        controls_.exportButton, controls_.problems, tr("the multistability map"),
        QStringLiteral("multistability"),
        {QStringLiteral("CSV"), QStringLiteral("JSON"), QStringLiteral("PNG")},
        [this](const QString& kind, const QString& path, const FigureSize& size, QString* error) {
            if (kind == QLatin1String("CSV")) return exportCsv(path, error);
            if (kind == QLatin1String("JSON")) return exportJson(path, error);
            return exportPng(path, size);
        });
    const std::pair<QWidget*, const char*> names[] = {{starts_, "starts"},
                                                      {seed_, "seed"},
                                                      {boxX_, "boxX"},
                                                      {boxV_, "boxV"},
                                                      {periods_, "periods"}};
    for (const auto& [widget, name] : names) widget->setObjectName(QString::fromLatin1(name));
    connect(controls_.run, &QPushButton::clicked, this, [this] { start(); });
    connect(controls_.cancel, &QPushButton::clicked, this, &MultistabilityDock::cancel);
}

void MultistabilityDock::setBaseScenario(const Scenario& scenario) {
    base_ = scenario;
}

Parsed<MultistabilityDefinition> MultistabilityDock::definitionFromForm() const {
    Parsed<MultistabilityDefinition> out;
    MultistabilityDefinition d;
    d.base = base_;
    if (gridAxisReversed(xAxis_)) out.problems.push_back({"x parameter", "to < from"});
    if (gridAxisReversed(yAxis_)) out.problems.push_back({"y parameter", "to < from"});
    d.x = gridAxis(xAxis_);
    d.y = gridAxis(yAxis_);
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
    controls_.problems->clear();
    if (!d.ok()) {
        controls_.problems->setText(problemLines(d.problems));
        return false;
    }
    const std::size_t runs = d.value->cellCount() * static_cast<std::size_t>(d.value->starts);
    const MultistabilityDefinition definition = *d.value;
    return run_->start(
        [definition](Run::Job& job) {
            MultistabilityOptions options;
            options.cancel = job.cancelFlag();
            options.onRun = [&job](const BatchProgress& p) { job.report(p); };
            return runMultistability(definition, options);
        },
        runs,
        tr("Running %1 cells × %2 initial states…").arg(d.value->cellCount()).arg(d.value->starts));
}

void MultistabilityDock::cancel() {
    run_->cancel();
}

bool MultistabilityDock::isRunning() const {
    return run_->isRunning();
}

void MultistabilityDock::finishRun(MultistabilityMap&& result) {
    setResult(result);
    emit finished();
}

void MultistabilityDock::setResult(const MultistabilityMap& map) {
    result_ = map;
    std::size_t failed = 0, cancelled = 0;
    for (const MultistabilityCell& c : result_.cells) {
        failed += c.status == CellStatus::Failed;
        cancelled += c.cancelled > 0;
    }
    controls_.status->setText(
        tr("up to %1 attractors, %2 cells (%3 failed, %4 with cancelled runs) in %5")
            .arg(result_.maxAttractors())
            .arg(result_.cells.size())
            .arg(failed)
            .arg(cancelled)
            .arg(durationText(result_.wallSeconds)));
    plot_->setGrid(multistabilityGrid(result_));
}

void MultistabilityDock::setDefinition(const MultistabilityDefinition& d) {
    base_ = d.base;
    showGridAxis(d.x, xAxis_);
    showGridAxis(d.y, yAxis_);
    starts_->setValue(d.starts);
    seed_->setValue(static_cast<int>(std::min<std::uint64_t>(d.seed, 2147483647)));
    boxX_->setValue(d.boxX);
    boxV_->setValue(d.boxV);
    periods_->setValue(d.settings.maxPeriods);
}

bool MultistabilityDock::openResult(const nlohmann::json& document, QString* error) {
    const Parsed<MultistabilityMap> r = multistabilityFromJson(document);
    if (!r.ok() || isRunning()) {
        if (error)
            *error =
                r.ok() ? tr("a multistability map is being computed") : problemLines(r.problems);
        return false;
    }
    setDefinition(r.value->definition);
    setResult(*r.value);
    return true;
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

QString MultistabilityDock::statusText() const {
    return controls_.status->text();
}

QString MultistabilityDock::problemsText() const {
    return controls_.problems->text();
}

}  // namespace chainlab::ui
