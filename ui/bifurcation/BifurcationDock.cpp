#include "BifurcationDock.hpp"

#include "DockForm.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QVBoxLayout>
#include <algorithm>
#include <tuple>

namespace chainlab::ui {

namespace {

// The parameters a continuation can follow (not n, which resizes the state, nor the initial
// state, which is what is carried over), as parseSweepParameter names them.
const char* const kParameters[] = {"Omega", "a0", "alpha", "beta", "gamma", "mu", "eta"};

// Core's field names as the form labels them.
std::string formField(const std::string& field) {
    static const std::pair<const char*, const char*> names[] = {
        {"param", "Parameter"},
        {"values", "Values"},
        {"oscillators", "Oscillators"},
        {"section.transient_periods", "Transient periods"},
        {"section.periods", "Points per value"},
        {"section.phase", "Section phase"}};
    for (const auto& [core, label] : names) {
        if (field == core) return label;
    }
    return field;
}

}  // namespace

BifurcationDock::BifurcationDock(QWidget* parent) : QDockWidget(tr("Bifurcation diagram"), parent) {
    setObjectName(QStringLiteral("BifurcationDock"));
    base_ = basicScenario(3);
    auto* splitter = new QSplitter(Qt::Horizontal);
    auto* panel = new QWidget;
    buildForm(panel);
    splitter->addWidget(panel);
    plot_ = new BifurcationPlot;
    plot_->setResult(&result_);
    splitter->addWidget(plot_);
    splitter->setStretchFactor(1, 1);
    setWidget(splitter);
    connect(plot_, &BifurcationPlot::cellClicked, this, &BifurcationDock::openCell);
    Run::Handlers handlers;
    handlers.progress = [this](std::vector<BifurcationCell>& cells, const RunProgress&) {
        placeCells(cells);
    };
    handlers.finished = [this](BifurcationResult&& result, bool) { finishRun(std::move(result)); };
    run_ = std::make_unique<Run>(controls_.runControls(), std::move(handlers));
    updateSpacing();
}

BifurcationDock::~BifurcationDock() = default;

void BifurcationDock::buildForm(QWidget* panel) {
    auto* form = new QFormLayout;
    parameter_ = new QComboBox;
    for (const char* name : kParameters)
        parameter_->addItem(QString::fromStdString(sweepAxisLabel(name)),
                            QString::fromLatin1(name));
    parameter_->setToolTip(
        tr("The scenario parameter swept: Ω the exciter's frequency, a0 its "
           "amplitude (Eq. 7); α, β, γ need a uniform chain; μ, η turn dry "
           "friction on (Eq. 43)"));
    form->addRow(tr("Parameter"), parameter_);
    from_ = numberBox(1.9);
    from_->setToolTip(
        tr("The smallest value (the start of the sweep up, the end of the sweep down)"));
    to_ = numberBox(2.3);
    to_->setToolTip(tr("The largest value"));
    auto* range = new QHBoxLayout;
    range->addWidget(from_);
    range->addWidget(new QLabel(QStringLiteral("…")));
    range->addWidget(to_);
    form->addRow(tr("From … to"), range);
    spacing_ = new QComboBox;
    spacing_->addItem(tr("step"), QStringLiteral("step"));
    spacing_->addItem(tr("count"), QStringLiteral("count"));
    spacing_->setToolTip(
        tr("Space the values by a step (from, from + step, … up to to) or as a "
           "number of evenly spaced values from … to"));
    step_ = numberBox(0.02);
    step_->setToolTip(tr("The distance between neighbouring values; must be positive"));
    count_ = new QSpinBox;
    count_->setRange(1, 100000);
    count_->setValue(21);
    count_->setToolTip(tr("How many evenly spaced values, the ends included"));
    auto* spacing = new QHBoxLayout;
    spacing->addWidget(spacing_);
    spacing->addWidget(step_);
    spacing->addWidget(count_);
    form->addRow(tr("Values by"), spacing);
    direction_ = new QComboBox;
    for (auto d :
         {BifurcationDirections::Both, BifurcationDirections::Up, BifurcationDirections::Down}) {
        direction_->addItem(tr(directionsName(d)), QString::fromLatin1(directionsName(d)));
    }
    direction_->setToolTip(
        tr("Sweep up (increasing values), down, or both ways in parallel: each "
           "value starts from the end state of the previous one, so the two "
           "directions follow different branches inside a hysteresis loop"));
    form->addRow(tr("Direction"), direction_);
    oscillators_ = new QLineEdit(QStringLiteral("n"));
    oscillators_->setToolTip(
        tr("Comma-separated oscillators i whose X_i are plotted, 1..n; \"n\" "
           "(or \"last\") is the last one, e.g. \"1,n\""));
    form->addRow(tr("Oscillators"), oscillators_);
    transient_ = new QSpinBox;
    transient_->setRange(0, 1000000);
    transient_->setValue(200);
    transient_->setSuffix(tr(" T"));
    transient_->setToolTip(
        tr("Periods T = 2π/Ω integrated at each value before the first section "
           "point, for the response to settle on its branch"));
    form->addRow(tr("Transient periods"), transient_);
    points_ = new QSpinBox;
    points_->setRange(1, 100000);
    points_->setValue(32);
    points_->setToolTip(
        tr("Section points per value, one per period: a period-p response shows "
           "p dots, a quasi-periodic or chaotic one a band"));
    form->addRow(tr("Points per value"), points_);
    phase_ = new QDoubleSpinBox;
    phase_->setDecimals(3);
    phase_->setRange(0.0, 0.999);
    phase_->setSingleStep(0.05);
    phase_->setToolTip(
        tr("Where in the period the points are taken: τ_s/T in [0, 1), the "
           "section at τ = τ_s + kT"));
    form->addRow(tr("Section phase"), phase_);
    controls_ =
        addDockControls(panel, form,
                        tr("Hover over a mark for its response; click it to open that state "
                           "in the main window and run it."));
    controls_.run->setToolTip(tr("Compute the diagram in the background from the base scenario"));
    controls_.cancel->setToolTip(tr("Stop the run at its next step; the cells done are kept"));
    controls_.exportButton->setToolTip(
        tr("The points as CSV, the whole result as JSON, the figure as PNG or "
           "PDF"));
    QMenu* exportMenu = addExportMenu(
        controls_.exportButton, controls_.problems, tr("bifurcation diagram"),
        QStringLiteral("bifurcation"),
        {QStringLiteral("CSV"), QStringLiteral("JSON"), QStringLiteral("PNG"),
         QStringLiteral("PDF")},
        [this](const QString& kind, const QString& path, const FigureSize& size, QString* error) {
            if (kind == QLatin1String("CSV")) return exportCsv(path, error);
            if (kind == QLatin1String("JSON")) return exportJson(path, error);
            return kind == QLatin1String("PNG") ? exportPng(path, size) : exportPdf(path, size);
        });
    exportMenu->addAction(tr("Load results (JSON)…"), this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Load a bifurcation diagram"),
                                                          QString(), tr("JSON (*.json)"));
        if (path.isEmpty()) return;
        QString error;
        if (!loadJson(path, &error)) controls_.problems->setText(error);
    });
    // Named for tests and scripts, as the form labels them.
    const std::pair<QWidget*, const char*> names[] = {{parameter_, "parameter"},
                                                      {from_, "from"},
                                                      {to_, "to"},
                                                      {spacing_, "spacing"},
                                                      {step_, "step"},
                                                      {count_, "count"},
                                                      {direction_, "direction"},
                                                      {oscillators_, "oscillators"},
                                                      {transient_, "transient"},
                                                      {points_, "points"},
                                                      {phase_, "phase"}};
    for (const auto& [widget, name] : names) widget->setObjectName(QString::fromLatin1(name));
    connect(spacing_, &QComboBox::currentIndexChanged, this, &BifurcationDock::updateSpacing);
    connect(controls_.run, &QPushButton::clicked, this, [this] { start(); });
    connect(controls_.cancel, &QPushButton::clicked, this, &BifurcationDock::cancel);
}

void BifurcationDock::updateSpacing() {
    const bool byStep = spacing_->currentIndex() == 0;
    step_->setVisible(byStep);
    count_->setVisible(!byStep);
}

void BifurcationDock::setBaseScenario(const Scenario& scenario) {
    base_ = scenario;
}

Parsed<BifurcationDefinition> BifurcationDock::definitionFromForm() const {
    Parsed<BifurcationDefinition> out;
    BifurcationDefinition d;
    d.base = base_;
    d.parameter = parameter_->currentData().toString().toStdString();
    const double from = from_->value(), to = to_->value();
    if (to < from) out.problems.push_back({"To", "must not be below From"});
    if (spacing_->currentIndex() == 0) {
        if (!(step_->value() > 0)) {
            out.problems.push_back({"Step", "must be positive"});
        } else if (to >= from) {
            d.values = rangeValues(from, to, step_->value());
            if (d.values.empty()) out.problems.push_back({"Step", "gives too many values"});
        }
    } else if (to >= from) {
        const int count = count_->value();
        for (int k = 0; k < count; ++k) {
            d.values.push_back(count == 1 ? from : from + (to - from) * k / (count - 1));
        }
    }
    directionsFromName(direction_->currentData().toString().toStdString(), d.directions);
    const auto list = parseOscillatorList(oscillators_->text().trimmed().toStdString());
    if (list.ok()) d.oscillators = *list.value;
    for (const Problem& p : list.problems) out.problems.push_back({"Oscillators", p.message});
    d.section.transientPeriods = transient_->value();
    d.section.periods = points_->value();
    d.section.phase = phase_->value();
    if (out.problems.empty()) {
        for (const Problem& p : validateBifurcation(d))
            out.problems.push_back({formField(p.field), p.message});
    }
    if (out.problems.empty()) out.value = d;
    return out;
}

void BifurcationDock::setDefinition(const BifurcationDefinition& d) {
    base_ = d.base;
    const int p = parameter_->findData(QString::fromStdString(d.parameter));
    if (p >= 0) parameter_->setCurrentIndex(p);
    if (!d.values.empty()) {
        const auto [lo, hi] = std::minmax_element(d.values.begin(), d.values.end());
        from_->setValue(*lo);
        to_->setValue(*hi);
        count_->setValue(static_cast<int>(d.values.size()));
        if (d.values.size() > 1) step_->setValue((*hi - *lo) / double(d.values.size() - 1));
        spacing_->setCurrentIndex(1);
    }
    direction_->setCurrentIndex(
        direction_->findData(QString::fromLatin1(directionsName(d.directions))));
    QStringList labels;
    for (std::size_t i : d.oscillators)
        labels << (i == kLastOscillator ? QStringLiteral("n") : QString::number(i));
    oscillators_->setText(labels.join(','));
    transient_->setValue(d.section.transientPeriods);
    points_->setValue(d.section.periods);
    phase_->setValue(d.section.phase);
}

bool BifurcationDock::start() {
    if (isRunning()) return false;
    const Parsed<BifurcationDefinition> d = definitionFromForm();
    controls_.problems->clear();
    if (!d.ok()) {
        controls_.problems->setText(problemLines(d.problems));
        return false;
    }
    // Every cell pending, in the order each direction runs them, so the diagram fills in.
    result_ = BifurcationResult{};
    result_.definition = *d.value;
    std::vector<double> sorted = d.value->values;
    std::sort(sorted.begin(), sorted.end());
    if (d.value->directions != BifurcationDirections::Down) result_.up = sorted;
    if (d.value->directions != BifurcationDirections::Up)
        result_.down.assign(sorted.rbegin(), sorted.rend());
    for (auto [values, cells, direction] :
         {std::tuple{&result_.up, &result_.upCells, SweepDirection::Up},
          {&result_.down, &result_.downCells, SweepDirection::Down}}) {
        for (double v : *values) {
            BifurcationCell cell;
            cell.value = v;
            cell.direction = direction;
            cells->push_back(cell);
        }
    }
    upPlaced_ = downPlaced_ = 0;
    const std::size_t total = result_.upCells.size() + result_.downCells.size();
    plot_->forgetUserView();
    plot_->rebuild();
    const BifurcationDefinition definition = *d.value;
    return run_->start(
        [definition](Run::Job& job) {
            BifurcationOptions options;
            options.cancel = job.cancelFlag();
            options.onCell = [&job](const BifurcationCell& cell, const SweepProgress& p) {
                job.post(cell, p);
            };
            return runBifurcation(definition, options);
        },
        total, tr("Starting %1 cells…").arg(total));
}

void BifurcationDock::cancel() {
    run_->cancel();
}

bool BifurcationDock::isRunning() const {
    return run_->isRunning();
}

void BifurcationDock::placeCells(std::vector<BifurcationCell>& ready) {
    for (BifurcationCell& cell : ready) {
        const bool up = cell.direction == SweepDirection::Up;
        std::vector<BifurcationCell>& cells = up ? result_.upCells : result_.downCells;
        std::size_t& placed = up ? upPlaced_ : downPlaced_;
        if (placed < cells.size()) cells[placed++] = std::move(cell);
    }
    plot_->rebuild();
}

void BifurcationDock::finishRun(BifurcationResult&& result) {
    result_ = std::move(result);
    controls_.status->setText(tr("%1 ok, %2 failed, %3 cancelled in %4")
                                  .arg(result_.count(CellStatus::Ok))
                                  .arg(result_.count(CellStatus::Failed))
                                  .arg(result_.count(CellStatus::Cancelled))
                                  .arg(durationText(result_.wallSeconds)));
    showFailures();
    plot_->rebuild();
    emit finished();
}

void BifurcationDock::showFailures() {
    QStringList lines;
    std::size_t failed = 0;
    const int cells = static_cast<int>(result_.upCells.size() + result_.downCells.size());
    for (int index = 0; index < cells; ++index) {
        if (plot_->cell(index)->status != CellStatus::Failed) continue;
        if (++failed <= 3) lines << plot_->cellDescription(index);
    }
    if (failed > 3) lines << tr("… and %1 more").arg(failed - 3);
    controls_.problems->setText(
        failed == 0 ? QString() : tr("%1 failed:\n%2").arg(failed).arg(lines.join('\n')));
}

void BifurcationDock::setResult(const BifurcationResult& result) {
    if (isRunning()) return;
    result_ = result;
    setDefinition(result.definition);
    const std::size_t total = result_.upCells.size() + result_.downCells.size();
    controls_.progress->setRange(0, std::max(1, static_cast<int>(total)));
    controls_.progress->setValue(
        static_cast<int>(result_.count(CellStatus::Ok) + result_.count(CellStatus::Failed)));
    controls_.status->setText(tr("Loaded: %1 ok, %2 failed of %3 cells")
                                  .arg(result_.count(CellStatus::Ok))
                                  .arg(result_.count(CellStatus::Failed))
                                  .arg(total));
    showFailures();
    plot_->forgetUserView();
    plot_->rebuild();
}

QString BifurcationDock::statusText() const {
    return controls_.status->text();
}

QString BifurcationDock::problemsText() const {
    return controls_.problems->text();
}

void BifurcationDock::openCell(int index) {
    const BifurcationCell* cell = plot_->cell(index);
    if (cell == nullptr) return;
    const BifurcationDefinition& d = result_.definition;
    const std::size_t n = d.base.size();
    if (cell->status != CellStatus::Ok || cell->endState.size() != 2 * n) {
        controls_.problems->setText(
            tr("%1: no end state to open").arg(plot_->cellDescription(index)));
        return;
    }
    Scenario s = d.base;
    const std::optional<SweepParameter> p = parseSweepParameter(d.parameter);
    if (!p) return;
    if (const std::optional<Problem> problem = applySweepParameter(s, *p, cell->value)) {
        controls_.problems->setText(QString::fromStdString(toString(*problem)));
        return;
    }
    s.initialX.assign(cell->endState.begin(), cell->endState.begin() + static_cast<long>(n));
    s.initialV.assign(cell->endState.begin() + static_cast<long>(n), cell->endState.end());
    s.title = (d.base.title.empty() ? std::string("Bifurcation diagram") : d.base.title) + " — " +
              sweepAxisLabel(d.parameter) + " = " +
              QString::number(cell->value, 'g', 6).toStdString() + ", " +
              directionName(cell->direction) + " branch";
    emit openScenarioRequested(s);
}

}  // namespace chainlab::ui
