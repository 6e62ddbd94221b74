#include "BasinDock.hpp"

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
#include "chainlab/files/scenario_json.hpp"

namespace chainlab::ui {

namespace {

// Core's field names as the form labels them.
std::string formField(const std::string& field) {
    static const std::pair<const char*, const char*> names[] = {
        {"x", "x coordinate"},
        {"y", "y coordinate"},
        {"max_periods", "Periods at most"},
        {"settle_tolerance", "Settle tolerance"},
        {"match_tolerance", "Match tolerance"}};
    for (const auto& [core, label] : names) {
        if (field == core) return label;
    }
    return field;
}

QDoubleSpinBox* toleranceBox(double value) {
    auto* box = new QDoubleSpinBox;
    box->setDecimals(6);
    box->setRange(1e-6, 1.0);
    box->setSingleStep(1e-4);
    box->setValue(value);
    return box;
}

}  // namespace

BasinDock::BasinDock(QWidget* parent) : QDockWidget(tr("Basins of attraction"), parent) {
    setObjectName(QStringLiteral("BasinDock"));
    base_ = basicScenario(3);
    auto* splitter = new QSplitter(Qt::Horizontal);
    auto* panel = new QWidget;
    buildForm(panel);
    splitter->addWidget(panel);
    plot_ = new CategoricalMapPlot;
    splitter->addWidget(plot_);
    splitter->setStretchFactor(1, 1);
    setWidget(splitter);
    connect(plot_, &CategoricalMapPlot::cellClicked, this, &BasinDock::openCell);
    run_ = std::make_unique<Run>(
        controls_.runControls(tr("cells")),
        Run::Handlers{{}, [this](BasinMap&& result, bool) { finishRun(std::move(result)); }, {}});
}

BasinDock::~BasinDock() = default;

void BasinDock::buildForm(QWidget* panel) {
    auto* form = new QFormLayout;
    const QString coordinateTip =
        tr("An initial-state coordinate: X0.<i> or V0.<i> (oscillator i), X0 or V0 (all "
           "oscillators at once)");
    xAxis_ = addGridAxisRow(form, tr("x coordinate"), coordinateTip,
                            {QStringLiteral("X0.1"), -3.0, 3.0, 41}, "x");
    yAxis_ = addGridAxisRow(form, tr("y coordinate"), coordinateTip,
                            {QStringLiteral("V0.1"), -3.0, 3.0, 41}, "y");
    periods_ = new QSpinBox;
    periods_->setRange(4, 10000000);
    periods_->setValue(300);
    periods_->setToolTip(
        tr("Forcing periods a cell may run; one that has not settled by then is "
           "\"not settled\""));
    form->addRow(tr("Periods at most"), periods_);
    settle_ = toleranceBox(1e-4);
    settle_->setToolTip(
        tr("Settled when the last 32 section points return within this fraction of their "
           "amplitude scale after p periods (p ≤ 8); the cell stops there"));
    form->addRow(tr("Settle tolerance"), settle_);
    match_ = toleranceBox(1e-2);
    match_->setToolTip(
        tr("Two cells reach the same attractor when their cycles agree within this "
           "fraction of the amplitude scale"));
    form->addRow(tr("Match tolerance"), match_);
    controls_ = addDockControls(panel, form,
                                tr("Click a cell to run its initial state in the main window."));
    addExportMenu(
        controls_.exportButton, controls_.problems, tr("basins"), QStringLiteral("basins"),
        {QStringLiteral("CSV"), QStringLiteral("JSON"), QStringLiteral("PNG")},
        [this](const QString& kind, const QString& path, const FigureSize& size, QString* error) {
            if (kind == QLatin1String("CSV")) return exportCsv(path, error);
            if (kind == QLatin1String("JSON")) return exportJson(path, error);
            return exportPng(path, size);
        });
    const std::pair<QWidget*, const char*> names[] = {
        {periods_, "periods"}, {settle_, "settle"}, {match_, "match"}};
    for (const auto& [widget, name] : names) widget->setObjectName(QString::fromLatin1(name));
    connect(controls_.run, &QPushButton::clicked, this, [this] { start(); });
    connect(controls_.cancel, &QPushButton::clicked, this, &BasinDock::cancel);
}

void BasinDock::setBaseScenario(const Scenario& scenario) {
    base_ = scenario;
}

Parsed<BasinMapDefinition> BasinDock::definitionFromForm() const {
    Parsed<BasinMapDefinition> out;
    BasinMapDefinition d;
    d.base = base_;
    if (gridAxisReversed(xAxis_)) out.problems.push_back({"x coordinate", "to < from"});
    if (gridAxisReversed(yAxis_)) out.problems.push_back({"y coordinate", "to < from"});
    d.x = gridAxis(xAxis_);
    d.y = gridAxis(yAxis_);
    d.settings.maxPeriods = periods_->value();
    d.settings.points = std::min(d.settings.points, d.settings.maxPeriods);
    d.settings.maxCycle = std::min(d.settings.maxCycle, d.settings.points / 2);
    d.settings.settleTolerance = settle_->value();
    d.settings.matchTolerance = match_->value();
    if (out.problems.empty()) {
        for (const Problem& p : validateBasinMap(d)) {
            out.problems.push_back({formField(p.field), p.message});
        }
    }
    if (out.problems.empty()) out.value = d;
    return out;
}

bool BasinDock::start() {
    if (isRunning()) return false;
    const Parsed<BasinMapDefinition> d = definitionFromForm();
    controls_.problems->clear();
    if (!d.ok()) {
        controls_.problems->setText(problemLines(d.problems));
        return false;
    }
    const BasinMapDefinition definition = *d.value;
    return run_->start(
        [definition](Run::Job& job) {
            BasinOptions options;
            options.cancel = job.cancelFlag();
            options.onCell = [&job](std::size_t, const BatchProgress& p) { job.report(p); };
            return runBasinMap(definition, options);
        },
        d.value->cellCount(), tr("Running %1 cells…").arg(d.value->cellCount()));
}

void BasinDock::cancel() {
    run_->cancel();
}

bool BasinDock::isRunning() const {
    return run_->isRunning();
}

void BasinDock::finishRun(BasinMap&& result) {
    result_ = std::move(result);
    showResult();
    emit finished();
}

void BasinDock::showResult() {
    std::size_t periodic = 0;
    for (const Attractor& a : result_.attractors) periodic += a.kind == AttractorKind::Periodic;
    controls_.status->setText(tr("%1 attractors, %2 cells (%3 cancelled) in %4")
                                  .arg(periodic)
                                  .arg(result_.cells.size())
                                  .arg(result_.cancelledCells())
                                  .arg(durationText(result_.wallSeconds)));
    plot_->setGrid(basinGrid(result_));
}

void BasinDock::setResult(const BasinMap& map) {
    result_ = map;
    showResult();
}

void BasinDock::setDefinition(const BasinMapDefinition& d) {
    base_ = d.base;
    showGridAxis(d.x, xAxis_);
    showGridAxis(d.y, yAxis_);
    periods_->setValue(d.settings.maxPeriods);
    settle_->setValue(d.settings.settleTolerance);
    match_->setValue(d.settings.matchTolerance);
}

bool BasinDock::openResult(const nlohmann::json& document, QString* error) {
    const Parsed<BasinMap> r = basinMapFromJson(document);
    if (!r.ok() || isRunning()) {
        if (error) *error = r.ok() ? tr("a basin map is being computed") : problemLines(r.problems);
        return false;
    }
    setDefinition(r.value->definition);
    setResult(*r.value);
    return true;
}

nlohmann::json BasinDock::formToJson() const {
    nlohmann::json form = {{"periods", periods_->value()},
                           {"settle_tolerance", settle_->value()},
                           {"match_tolerance", match_->value()}};
    gridAxisToJson(xAxis_, "x", form);
    gridAxisToJson(yAxis_, "y", form);
    return form;
}

void BasinDock::formFromJson(const nlohmann::json& form) {
    if (!form.is_object()) return;
    const auto number = [&](const char* key, QDoubleSpinBox* box) {
        if (form.contains(key) && form[key].is_number()) box->setValue(form[key].get<double>());
    };
    const auto whole = [&](const char* key, QSpinBox* box) {
        if (form.contains(key) && form[key].is_number_integer())
            box->setValue(form[key].get<int>());
    };
    gridAxisFromJson(form, "x", xAxis_);
    gridAxisFromJson(form, "y", yAxis_);
    whole("periods", periods_);
    number("settle_tolerance", settle_);
    number("match_tolerance", match_);
}

nlohmann::json BasinDock::toJson() const {
    nlohmann::json j = {{"form", formToJson()}, {"base", scenarioToJson(base_)}};
    j["result"] = result_.cells.empty() ? nlohmann::json() : basinMapToJson(result_);
    return j;
}

bool BasinDock::fromJson(const nlohmann::json& j, QString* error) {
    if (!j.is_object()) {
        if (error) *error = tr("basins state must be an object");
        return false;
    }
    std::optional<Scenario> base;
    if (j.contains("base")) {
        const Parsed<Scenario> b = scenarioFromJson(j["base"]);
        if (!b.ok()) {
            if (error) *error = tr("base: %1").arg(problemLines(b.problems));
            return false;
        }
        base = *b.value;
    }
    std::optional<BasinMap> result;
    if (j.contains("result") && !j["result"].is_null()) {
        const Parsed<BasinMap> r = basinMapFromJson(j["result"]);
        if (!r.ok()) {
            if (error) *error = tr("result: %1").arg(problemLines(r.problems));
            return false;
        }
        result = *r.value;
    }
    if (isRunning()) {
        if (error) *error = tr("a basin map is being computed");
        return false;
    }
    if (base) base_ = *base;
    formFromJson(j.value("form", nlohmann::json()));
    if (result) setResult(*result);
    return true;
}

void BasinDock::openCell(int index) {
    if (index < 0 || static_cast<std::size_t>(index) >= result_.cells.size()) return;
    const BasinMapDefinition& d = result_.definition;
    Scenario s = d.base;  // its own run settings, the cell's initial state
    const Scenario cell = basinCellScenario(d, static_cast<std::size_t>(index));
    s.initialX = cell.initialX;
    s.initialV = cell.initialV;
    s.title = cell.title;
    emit runScenarioRequested(s);
}

bool BasinDock::exportCsv(const QString& path, QString* error) const {
    std::string message;
    const bool ok = writeFileAtomically(path.toStdString(), basinCsv(result_), &message);
    if (!ok && error != nullptr) *error = QString::fromStdString(message);
    return ok;
}

bool BasinDock::exportJson(const QString& path, QString* error) const {
    std::string message;
    const bool ok =
        writeFileAtomically(path.toStdString(), basinMapToJson(result_).dump(1) + "\n", &message);
    if (!ok && error != nullptr) *error = QString::fromStdString(message);
    return ok;
}

bool BasinDock::exportPng(const QString& path, const FigureSize& size) const {
    FigureOptions options;
    options.width = size.width;
    options.height = size.height;
    options.dpi = size.dpi;
    return writeBasinPng(result_, options, path.toStdString(), nullptr);
}

QString BasinDock::statusText() const {
    return controls_.status->text();
}

QString BasinDock::problemsText() const {
    return controls_.problems->text();
}

}  // namespace chainlab::ui
