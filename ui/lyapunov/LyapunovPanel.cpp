#include "LyapunovPanel.hpp"

#include <QCheckBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QShortcut>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <nlohmann/json.hpp>
#include "chainlab/files/atomic_file.hpp"

#include "DockForm.hpp"
#include "FigureExportDialog.hpp"

namespace chainlab::ui {

namespace {

// The full spectrum is offered up to this n: 2n tangent vectors of 2n, QR of a 2n × 2n matrix
// each period, and a legible plot of 2n curves.
constexpr std::size_t kFullSpectrumMaxN = 10;
constexpr int kMaxPeriods = 10000000;

// The form's label of a core settings field ("transient_periods" → "Transient periods").
QString formLabel(const std::string& field) {
    if (field == "exponents") return QObject::tr("Exponents m");
    if (field == "full_spectrum") return QObject::tr("Full spectrum");
    if (field == "transient_periods") return QObject::tr("Transient periods");
    if (field == "periods") return QObject::tr("Periods accumulated");
    return QObject::tr("Scenario %1").arg(QString::fromStdString(field));
}

// Four significant digits in the panel (UI.md); the exports have full precision.
QString number(double value) {
    return QString::number(value, 'g', 4);
}

const char* const kBadField = "QSpinBox, QCheckBox { border: 1px solid #b00020; }";

}  // namespace

LyapunovPanel::LyapunovPanel(QWidget* parent) : QDockWidget(tr("Lyapunov"), parent) {
    setObjectName(QStringLiteral("LyapunovDock"));
    source_ = [] { return basicScenario(3); };
    auto* splitter = new QSplitter(Qt::Horizontal);
    splitter->addWidget(buildForm());
    auto* right = new QSplitter(Qt::Vertical);
    plot_ = new LyapunovPlot;
    right->addWidget(plot_);
    auto* results = new QWidget;
    auto* resultsLayout = new QVBoxLayout(results);
    resultsLayout->setContentsMargins(0, 0, 0, 0);
    table_ = new QTableWidget(0, 3);
    table_->setHorizontalHeaderLabels({tr("exponent"), tr("λₖ (τ⁻¹)"), tr("band (τ⁻¹)")});
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->verticalHeader()->setVisible(false);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setToolTip(
        tr("The exponents largest first; band: the largest distance of the running estimate "
           "from its final value over the second half of the periods"));
    summary_ = new QLabel;
    summary_->setWordWrap(true);
    summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    resultsLayout->addWidget(table_, 1);
    resultsLayout->addWidget(summary_);
    right->addWidget(results);
    right->setStretchFactor(0, 3);
    right->setStretchFactor(1, 1);
    splitter->addWidget(right);
    splitter->setStretchFactor(1, 1);
    setWidget(splitter);

    connect(&run_, &LyapunovRun::progress, this, &LyapunovPanel::showProgress);
    connect(&run_, &LyapunovRun::finished, this, &LyapunovPanel::showResult);
    auto* runKey = new QShortcut(QKeySequence(Qt::CTRL | Qt::Key_Return), splitter);
    runKey->setContext(Qt::WidgetWithChildrenShortcut);
    connect(runKey, &QShortcut::activated, this, [this] { start(); });
    auto* cancelKey = new QShortcut(QKeySequence(Qt::Key_Escape), splitter);
    cancelKey->setContext(Qt::WidgetWithChildrenShortcut);
    connect(cancelKey, &QShortcut::activated, this, &LyapunovPanel::cancel);
}

QWidget* LyapunovPanel::buildForm() {
    auto* panel = new QWidget;
    auto* form = new QFormLayout;
    exponents_ = new QSpinBox;
    exponents_->setRange(1, static_cast<int>(2 * kMaxOscillators));
    exponents_->setValue(1);
    exponents_->setToolTip(
        tr("How many of the largest exponents to compute, 1 … 2n: m = 1 is the largest (chaos "
           "when positive), each more costs one more tangent vector"));
    form->addRow(tr("Exponents m"), exponents_);
    fullSpectrum_ = new QCheckBox(tr("all 2n (n ≤ %1)").arg(kFullSpectrumMaxN));
    fullSpectrum_->setToolTip(
        tr("The whole spectrum, whose sum is checked against the time "
           "average of trace J (Liouville)"));
    form->addRow(tr("Full spectrum"), fullSpectrum_);
    transient_ = new QSpinBox;
    transient_->setRange(0, kMaxPeriods);
    transient_->setValue(100);
    transient_->setToolTip(
        tr("Forcing periods T = 2π/Ω integrated before accumulating, for the "
           "orbit to settle and the tangent vectors to align"));
    form->addRow(tr("Transient periods"), transient_);
    periods_ = new QSpinBox;
    periods_->setRange(0, kMaxPeriods);
    periods_->setValue(500);
    periods_->setToolTip(
        tr("Forcing periods averaged, one re-orthonormalisation (QR) each; the "
           "estimate's error falls roughly as 1/p"));
    form->addRow(tr("Periods accumulated"), periods_);
    connect(fullSpectrum_, &QCheckBox::toggled, exponents_, &QWidget::setDisabled);

    controls_ = addDockControls(panel, form);
    controls_.run->setToolTip(tr("Compute for the current scenario (Ctrl+Return)"));
    controls_.cancel->setToolTip(tr("Stop the computation (Esc); the estimate so far is kept"));
    controls_.progress->setToolTip(tr("Forcing periods integrated, transient included"));
    controls_.exportButton->setToolTip(
        tr("The result as JSON (as chainlab-cli lyapunov --json), the "
           "running estimates as CSV, the plot as PNG"));
    addExportMenu(
        controls_.exportButton, controls_.problems, tr("Lyapunov exponents"),
        QStringLiteral("lyapunov"),
        {QStringLiteral("CSV"), QStringLiteral("JSON"), QStringLiteral("PNG")},
        [this](const QString& kind, const QString& path, const FigureSize& size, QString* error) {
            if (kind == QLatin1String("CSV")) return exportCsv(path, error);
            if (kind == QLatin1String("JSON")) return exportJson(path, error);
            return exportPng(path, error, size);
        });
    controls_.exportButton->setEnabled(false);
    connect(controls_.run, &QPushButton::clicked, this, [this] { start(); });
    connect(controls_.cancel, &QPushButton::clicked, this, &LyapunovPanel::cancel);
    return panel;
}

Parsed<LyapunovSettings> LyapunovPanel::settingsFor(const Scenario& scenario) const {
    Parsed<LyapunovSettings> out;
    LyapunovSettings s;
    s.exponents = exponents_->value();
    s.transientPeriods = transient_->value();
    s.periods = periods_->value();
    if (fullSpectrum_->isChecked()) {
        const std::size_t n = scenario.size();
        if (n > kFullSpectrumMaxN) {
            out.problems.push_back(
                {"full_spectrum", "only for n ≤ " + std::to_string(kFullSpectrumMaxN) +
                                      " (n = " + std::to_string(n) + "): choose m instead"});
        }
        s.exponents = static_cast<int>(2 * n);
    }
    for (const Problem& p : validateLyapunov(scenario, s)) out.problems.push_back(p);
    if (out.problems.empty()) out.value = s;
    return out;
}

QWidget* LyapunovPanel::fieldWidget(const std::string& field) const {
    if (field == "exponents") {
        return fullSpectrum_->isChecked() ? static_cast<QWidget*>(fullSpectrum_) : exponents_;
    }
    if (field == "full_spectrum") return fullSpectrum_;
    if (field == "transient_periods") return transient_;
    if (field == "periods") return periods_;
    return nullptr;
}

void LyapunovPanel::showProblems(const std::vector<Problem>& problems) {
    for (QWidget* w : {static_cast<QWidget*>(exponents_), static_cast<QWidget*>(fullSpectrum_),
                       static_cast<QWidget*>(transient_), static_cast<QWidget*>(periods_)}) {
        w->setStyleSheet(QString());
    }
    QStringList lines;
    for (const Problem& p : problems) {
        lines << QStringLiteral("%1: %2").arg(formLabel(p.field),
                                              QString::fromStdString(p.message));
        if (QWidget* w = fieldWidget(p.field)) w->setStyleSheet(QString::fromLatin1(kBadField));
    }
    controls_.problems->setText(lines.join('\n'));
}

bool LyapunovPanel::start() {
    if (run_.isRunning()) return false;
    const Scenario scenario = source_();
    const Parsed<LyapunovSettings> settings = settingsFor(scenario);
    showProblems(settings.problems);
    if (!settings.ok()) return false;
    run_.start(scenario, *settings.value);
    scenarioOfRun_ = scenario;
    clock_.start();
    controls_.progress->setRange(0, settings.value->transientPeriods + settings.value->periods);
    controls_.progress->setValue(0);
    controls_.status->setText(tr("Running: %1 exponent(s) of n = %2")
                                  .arg(settings.value->exponents)
                                  .arg(scenario.size()));
    controls_.run->setEnabled(false);
    controls_.cancel->setEnabled(true);
    controls_.exportButton->setEnabled(false);
    return true;
}

void LyapunovPanel::cancel() {
    run_.cancel();
}

void LyapunovPanel::showProgress(int done, int total) {
    controls_.progress->setValue(done);
    controls_.status->setText(tr("Running: period %1 of %2").arg(done).arg(total));
}

void LyapunovPanel::showResult() {
    wallSeconds_ = clock_.elapsed() / 1000.0;
    controls_.run->setEnabled(true);
    controls_.cancel->setEnabled(false);
    const LyapunovResult& r = run_.result();
    controls_.exportButton->setEnabled(!r.exponents.empty());
    if (r.finished) {
        controls_.status->setText(tr("Done: %1 periods in %2 s (%3, %4 steps)")
                                      .arg(r.periods)
                                      .arg(wallSeconds_, 0, 'f', 1)
                                      .arg(QString::fromLatin1(methodName(r.method)))
                                      .arg(r.steps));
    } else {
        controls_.status->setText(tr("Stopped (%1) after %2 accumulated periods")
                                      .arg(QString::fromStdString(r.message))
                                      .arg(r.periods));
    }
    table_->setRowCount(static_cast<int>(r.exponents.size()));
    for (std::size_t k = 0; k < r.exponents.size(); ++k) {
        const int row = static_cast<int>(k);
        table_->setItem(row, 0, new QTableWidgetItem(exponentSymbol(k + 1)));
        table_->setItem(row, 1, new QTableWidgetItem(number(r.exponents[k])));
        table_->setItem(row, 2, new QTableWidgetItem(number(r.convergenceBand[k])));
    }
    plot_->setResult(r);
    if (r.exponents.empty()) {
        summary_->clear();
    } else {
        double sum = 0.0;
        for (double l : r.exponents) sum += l;
        const bool all = r.exponents.size() == 2 * run_.scenario().size();
        const LyapunovVerdict verdict =
            classifyByLargestExponent(r.exponents[0], r.convergenceBand[0]);
        summary_->setText(
            tr("Σλ = %1, ⟨tr J⟩ = %2 (%3)\nVerdict: %4 (λ₁ against %5 ± its band%6)")
                .arg(number(sum), number(r.traceJacobian),
                     all ? tr("Liouville: equal for the full spectrum")
                         : tr("the sum of all 2n equals ⟨tr J⟩; of the m largest it is above"),
                     QString::fromLatin1(lyapunovVerdictName(verdict)), number(kChaosThreshold),
                     r.finished ? QString() : tr("; an unfinished estimate")));
    }
    emit finished();
}

QString LyapunovPanel::problemsText() const {
    return controls_.problems->text();
}

QString LyapunovPanel::statusText() const {
    return controls_.status->text();
}

QString LyapunovPanel::summaryText() const {
    return summary_->text();
}

bool LyapunovPanel::exportCsv(const QString& path, QString* error) const {
    std::string message;
    if (writeFileAtomically(path.toStdString(),
                            lyapunovConvergenceCsv(run_.scenario(), run_.settings(), result()),
                            &message)) {
        return true;
    }
    if (error) *error = QString::fromStdString(message);
    return false;
}

bool LyapunovPanel::exportJson(const QString& path, QString* error) const {
    nlohmann::json j = lyapunovSummaryToJson(run_.scenario(), run_.settings(), result());
    j["wall_time_s"] = wallSeconds_;
    std::string message;
    if (writeFileAtomically(path.toStdString(), j.dump(2) + "\n", &message)) return true;
    if (error) *error = QString::fromStdString(message);
    return false;
}

bool LyapunovPanel::exportPng(const QString& path, QString* error, const FigureSize& size) const {
    return exportPlotFigure(*plot_, path, size, error);
}

}  // namespace chainlab::ui
