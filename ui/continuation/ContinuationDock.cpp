#include "ContinuationDock.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "DockForm.hpp"
#include "FigureExportDialog.hpp"
#include "SweepFigures.hpp"
#include "chainlab/files/atomic_file.hpp"
#include "chainlab/files/scenario_json.hpp"
#include "chainlab/nonlinear/periodic_orbit.hpp"
#include "chainlab/nonlinear/steady_states.hpp"

namespace chainlab::ui {

namespace {

// Parameters a steady state varies continuously in (continuation_parameter.hpp); the link
// coefficients (alpha_left.<i>, ...) are typed in.
const char* const kParameters[] = {"Omega", "a0", "alpha", "beta", "gamma"};

}  // namespace

ContinuationDock::ContinuationDock(QWidget* parent)
    : QDockWidget(tr("Frequency response"), parent) {
    setObjectName(QStringLiteral("ContinuationDock"));
    base_ = basicScenario(3);
    auto* splitter = new QSplitter(Qt::Horizontal);
    auto* panel = new QWidget;
    buildForm(panel);
    splitter->addWidget(panel);
    plot_ = new FrequencyResponsePlot;
    plot_->setDiagram(&diagram_);
    splitter->addWidget(plot_);
    spectrum_ = new MultiplierPlot;
    spectrum_->setObjectName(QStringLiteral("spectrum"));
    splitter->addWidget(spectrum_);
    splitter->setStretchFactor(1, 3);
    splitter->setStretchFactor(2, 1);
    setWidget(splitter);
    connect(plot_, &FrequencyResponsePlot::pointClicked, this, &ContinuationDock::openPoint);
    Run::Handlers handlers;
    handlers.label = [this](const Progress& p) {
        return tr("Continuing: %1 points, at %2 = %3")
            .arg(p.points)
            .arg(parameter_->currentText())
            .arg(p.at, 0, 'g', 5);
    };
    handlers.finished = [this](Branches&& branches, bool cancelled) {
        finishRun(std::move(branches), cancelled);
    };
    run_ = std::make_unique<Run>(controls_.runControls(), std::move(handlers));
    spectrumRun_ = std::make_unique<SpectrumRun>(
        RunControls{}, SpectrumRun::Handlers{
                           {}, [this](PeriodicOrbit&& orbit, bool) { showSpectrum(orbit); }, {}});
    plot_->rebuild();
}

ContinuationDock::~ContinuationDock() = default;

void ContinuationDock::buildForm(QWidget* panel) {
    auto* form = new QFormLayout;
    parameter_ = new QComboBox;
    parameter_->setEditable(true);
    for (const char* name : kParameters)
        parameter_->addItem(QString::fromStdString(sweepAxisLabel(name)),
                            QString::fromLatin1(name));
    parameter_->setToolTip(
        tr("The parameter the branches are continued in: Ω the exciter's frequency, a0 its "
           "amplitude; α, β, γ of a uniform chain; or type one link's coefficient, e.g. "
           "beta_right.2 (oscillator 2's link to 3). Manual §5.19"));
    form->addRow(tr("Parameter"), parameter_);
    from_ = numberBox(1.5);
    from_->setToolTip(tr("Where the branches start: every steady state there is continued"));
    to_ = numberBox(2.6);
    to_->setToolTip(tr("Where they end (the steady states there are continued back as well)"));
    auto* range = new QHBoxLayout;
    range->addWidget(from_);
    range->addWidget(new QLabel(QStringLiteral("…")));
    range->addWidget(to_);
    form->addRow(tr("From … to"), range);
    method_ = new QComboBox;
    method_->addItem(tr("slow flow (averaged equations)"), QStringLiteral("slowflow"));
    method_->addItem(tr("periodic orbits (full equations)"), QStringLiteral("orbit"));
    method_->setToolTip(
        tr("Slow flow: steady states of the averaged equations (Eqs. 18–19), amplitudes a_i of "
           "the harmonic X_i ≈ a_i cos(Ωτ + φ_i), stable where every eigenvalue has Re λ < 0; "
           "every branch, no friction. Periodic orbits: the full equations' orbit reached by "
           "the scenario's run at From, followed by shooting, stable where every Floquet "
           "multiplier has |μ| < 1; one branch, friction allowed, slower"));
    form->addRow(tr("Method"), method_);
    oscillator_ = new QSpinBox;
    oscillator_->setRange(1, 1);
    oscillator_->setToolTip(tr("The oscillator i whose amplitude is plotted"));
    form->addRow(tr("Oscillator shown"), oscillator_);
    controls_ = addDockControls(
        panel, form,
        tr("Solid: stable, dashed: unstable; F folds (where sweeps jump), H Hopf points, BP "
           "branch points. Click a point to run that state in the main window."),
        false);
    controls_.run->setToolTip(
        tr("Continue the branches in the background (Ctrl+Shift+F opens this)"));
    controls_.cancel->setToolTip(tr("Stop at the next point; the branches so far are kept"));
    controls_.exportButton->setToolTip(
        tr("The branch points as CSV, the result as JSON, the figure as PNG"));
    addExportMenu(
        controls_.exportButton, controls_.problems, tr("the frequency response"),
        QStringLiteral("frequency-response"),
        {QStringLiteral("CSV"), QStringLiteral("JSON"), QStringLiteral("PNG")},
        [this](const QString& kind, const QString& path, const FigureSize& size, QString* error) {
            if (kind == QLatin1String("CSV")) return exportCsv(path, error);
            if (kind == QLatin1String("JSON")) return exportJson(path, error);
            return exportPng(path, error, size);
        });
    const std::pair<QWidget*, const char*> names[] = {{parameter_, "parameter"},
                                                      {from_, "from"},
                                                      {to_, "to"},
                                                      {method_, "method"},
                                                      {oscillator_, "oscillator"},
                                                      {controls_.run, "run"},
                                                      {controls_.cancel, "cancel"}};
    for (const auto& [widget, name] : names) widget->setObjectName(QString::fromLatin1(name));
    connect(controls_.run, &QPushButton::clicked, this, [this] { start(); });
    connect(controls_.cancel, &QPushButton::clicked, this, &ContinuationDock::cancel);
    connect(oscillator_, &QSpinBox::valueChanged, this, [this](int i) {
        plot_->setOscillator(static_cast<std::size_t>(i));
        updateCurrentPoint();
        plot_->rebuild();
    });
}

void ContinuationDock::setBaseScenario(const Scenario& scenario) {
    base_ = scenario;
    const int n = static_cast<int>(scenario.size());
    oscillator_->setRange(1, std::max(1, n));
    if (oscillator_->value() > n) oscillator_->setValue(n);
}

void ContinuationDock::setRequest(const std::string& parameter, double from, double to,
                                  const std::string& method) {
    const int m = method_->findData(QString::fromStdString(method));
    if (m >= 0) method_->setCurrentIndex(m);
    const int k = parameter_->findData(QString::fromStdString(parameter));
    if (k >= 0)
        parameter_->setCurrentIndex(k);
    else
        parameter_->setEditText(QString::fromStdString(parameter));
    from_->setValue(from);
    to_->setValue(to);
}

// The chosen entry's name, or the typed one.
std::string ContinuationDock::formParameter() const {
    const int k = parameter_->currentIndex();
    const QString typed = parameter_->currentText();
    return k >= 0 && parameter_->itemText(k) == typed
               ? parameter_->itemData(k).toString().toStdString()
               : typed.trimmed().toStdString();
}

Parsed<ContinuationDock::Request> ContinuationDock::requestFromForm() const {
    Parsed<Request> out;
    Request r;
    r.parameter = formParameter();
    std::string error;
    if (!parseContinuationParameter(r.parameter, &error)) {
        out.problems.push_back({"Parameter", error.empty() ? "unknown parameter" : error});
    }
    r.from = from_->value();
    r.to = to_->value();
    r.method = method_->currentData().toString().toStdString();
    if (!(r.from != r.to)) out.problems.push_back({"To", "must differ from From"});
    if (out.problems.empty()) out.value = r;
    return out;
}

bool ContinuationDock::start() {
    if (isRunning()) return false;
    const Parsed<Request> request = requestFromForm();
    std::vector<Problem> problems = request.problems;
    if (request.ok() && request.value->method == "orbit") {
        OrbitContinuationSettings settings;
        settings.parameter = request.value->parameter;
        settings.from = request.value->from;
        settings.to = request.value->to;
        for (const Problem& p : validateOrbitContinuation(base_, settings)) problems.push_back(p);
    } else {
        for (const Problem& p : slowFlowSteadyStateProblems(base_)) problems.push_back(p);
    }
    if (!problems.empty()) {
        controls_.problems->setText(problemLines(problems));
        return false;
    }
    controls_.problems->clear();
    runRequest_ = *request.value;
    const Scenario base = base_;
    const Request r = runRequest_;
    const QString text =
        r.method == "orbit"
            ? tr("Shooting the orbit at %1 = %2…").arg(parameter_->currentText()).arg(r.from)
            : tr("Finding the steady states at %1 = %2…")
                  .arg(parameter_->currentText())
                  .arg(r.from);
    return run_->start(
        [base, r](Run::Job& job) {
            Progress counted;
            const auto progress = [&job, &counted](const ContinuationProgress& p) {
                ++counted.points;
                counted.at = p.parameter;
                job.report(counted);
            };
            Branches out;
            if (r.method == "orbit") {
                OrbitContinuationSettings settings;
                settings.parameter = r.parameter;
                settings.from = r.from;
                settings.to = r.to;
                settings.continuation.cancel = job.cancelFlag();
                settings.continuation.progress = progress;
                out.orbits = continueOrbits(base, {}, settings);
            } else {
                SteadyStateContinuationOptions options;
                options.continuation.cancel = job.cancelFlag();
                options.search.cancel = job.cancelFlag();
                options.continuation.progress = progress;
                out.slowFlow = continueSteadyStates(base, r.parameter, r.from, r.to, options);
            }
            return out;
        },
        0, text);
}

void ContinuationDock::cancel() {
    run_->cancel();
}

bool ContinuationDock::isRunning() const {
    return run_->isRunning();
}

bool ContinuationDock::waitForRun(int msecs) {
    return run_->wait(msecs);
}

void ContinuationDock::finishRun(Branches&& branches, bool cancelled) {
    cancelled = cancelled || branches.slowFlow.cancelled;
    result_ = std::move(branches.slowFlow);
    orbitResult_ = std::move(branches.orbits);
    showResult(runRequest_.method, runRequest_.from, runRequest_.to, cancelled);
    emit finished();
}

// The diagram of result_ or orbitResult_ drawn, with its summary under the form.
void ContinuationDock::showResult(const std::string& method, double from, double to,
                                  bool cancelled) {
    if (method == "orbit") {
        diagram_ = diagramFromOrbits(orbitResult_, from, to);
        if (!orbitResult_.ok)
            controls_.problems->setText(QString::fromStdString(orbitResult_.message));
    } else {
        diagram_ = diagramFromSlowFlow(result_);
        if (!result_.problems.empty()) controls_.problems->setText(problemLines(result_.problems));
    }
    std::size_t points = 0;
    long iterations = 0;
    for (const ResponseBranch& b : diagram_.branches) {
        points += b.points.size();
        for (const ResponsePoint& p : b.points) iterations += p.newtonIterations;
    }
    std::map<std::string, int> events;
    for (const ResponseEventMark& e : diagram_.events) ++events[e.type];
    QStringList counts;
    for (const auto& [type, count] : events) {
        counts << QStringLiteral("%1 %2").arg(count).arg(QString::fromStdString(type));
    }
    if (diagram_.empty()) {
        controls_.status->setText(cancelled ? tr("Cancelled") : tr("Not computed"));
    } else {
        controls_.status->setText(
            tr("%1%2 branches, %3 points, events: %4; %5 Newton iterations per point")
                .arg(cancelled ? tr("Cancelled: ") : QString())
                .arg(diagram_.branches.size())
                .arg(points)
                .arg(counts.isEmpty() ? tr("none") : counts.join(QStringLiteral(", ")))
                .arg(points > 0 ? double(iterations) / double(points) : 0.0, 0, 'f', 1));
    }
    plot_->forgetUserView();
    updateCurrentPoint();
    plot_->rebuild();
}

nlohmann::json ContinuationDock::toJson() const {
    const nlohmann::json form = {{"parameter", formParameter()},
                                 {"from", from_->value()},
                                 {"to", to_->value()},
                                 {"method", method_->currentData().toString().toStdString()},
                                 {"oscillator", oscillator_->value()}};
    nlohmann::json j = {{"form", form}, {"base", scenarioToJson(base_)}};
    if (diagram_.method == "slowflow" && !result_.branches.empty())
        j["result"] = steadyStateContinuationToJson(result_);
    else if (diagram_.method == "orbit" && !orbitResult_.points.empty())
        j["result"] = orbitContinuationToJson(base_, orbitResult_);
    else
        j["result"] = nlohmann::json();
    return j;
}

bool ContinuationDock::fromJson(const nlohmann::json& j, QString* error) {
    const auto fail = [error](const QString& message) {
        if (error) *error = message;
        return false;
    };
    if (!j.is_object()) return fail(tr("the frequency-response state must be an object"));
    const nlohmann::json form = j.value("form", nlohmann::json());
    if (!form.is_object() || !form.value("parameter", nlohmann::json()).is_string() ||
        !form.value("from", nlohmann::json()).is_number() ||
        !form.value("to", nlohmann::json()).is_number() ||
        !form.value("oscillator", nlohmann::json()).is_number_integer())
        return fail(tr("form: needs parameter, from, to and oscillator"));
    const std::string method = form.value("method", std::string());
    if (method != "slowflow" && method != "orbit")
        return fail(tr("form: method must be \"slowflow\" or \"orbit\""));
    const Parsed<Scenario> base = scenarioFromJson(j.value("base", nlohmann::json()));
    if (!base.ok()) return fail(tr("base: %1").arg(problemLines(base.problems)));
    std::string message;
    if (!parseContinuationParameter(form["parameter"].get<std::string>(), &message))
        return fail(tr("form: parameter: %1").arg(QString::fromStdString(message)));
    const int oscillator = form["oscillator"].get<int>();
    if (oscillator < 1 || static_cast<std::size_t>(oscillator) > base.value->size())
        return fail(tr("form: oscillator must be 1 … %1").arg(base.value->size()));
    std::optional<SteadyStateContinuationResult> result;
    std::optional<OrbitContinuationResult> orbits;
    const std::size_t n = base.value->size();
    if (j.contains("result") && !j["result"].is_null()) {
        const nlohmann::json& saved = j["result"];
        if (saved.is_object() && saved.value("method", std::string()) == "orbit") {
            Parsed<OrbitContinuationResult> r = orbitContinuationFromJson(saved);
            if (!r.ok()) return fail(tr("result: %1").arg(problemLines(r.problems)));
            for (const OrbitBranchPoint& p : r.value->points) {
                if (p.state.size() != 2 * n)
                    return fail(tr("result: its branch is not of the base scenario"));
            }
            orbits = std::move(*r.value);
        } else {
            Parsed<SteadyStateContinuationResult> r = steadyStateContinuationFromJson(saved);
            if (!r.ok()) return fail(tr("result: %1").arg(problemLines(r.problems)));
            for (const SteadyStateBranch& b : r.value->branches) {
                for (const SteadyStateBranchPoint& p : b.points) {
                    if (p.a.size() != n)
                        return fail(tr("result: its branches are not of the base scenario"));
                }
            }
            result = std::move(*r.value);
        }
    }
    if (isRunning()) return fail(tr("a continuation is running"));
    setBaseScenario(*base.value);
    setRequest(form["parameter"].get<std::string>(), form["from"].get<double>(),
               form["to"].get<double>(), method);
    oscillator_->setValue(oscillator);
    controls_.problems->clear();
    orbitResult_ = orbits ? std::move(*orbits) : OrbitContinuationResult{};
    result_ = result ? std::move(*result) : SteadyStateContinuationResult{};
    if (result) {
        showResult("slowflow", result_.from, result_.to, result_.cancelled);
    } else if (orbits) {
        showResult("orbit", orbitResult_.from, orbitResult_.to,
                   orbitResult_.branch.status == ContinuationStatus::Cancelled);
    } else {
        diagram_ = {};
        controls_.status->setText(tr("Not run"));
        plot_->forgetUserView();
        updateCurrentPoint();
        plot_->rebuild();
    }
    return true;
}

bool ContinuationDock::openResult(const nlohmann::json& document, QString* error) {
    const auto fail = [error](const QString& message) {
        if (error) *error = message;
        return false;
    };
    if (!document.is_object()) return fail(tr("kind: not a continuation"));
    // The file's scenario: its own, or the provenance's (chainlab-cli writes both).
    nlohmann::json scenario = document.value("scenario", nlohmann::json());
    if (scenario.is_null() && document.value("provenance", nlohmann::json()).is_object())
        scenario = document["provenance"].value("scenario", nlohmann::json());
    if (scenario.is_null())
        return fail(tr("scenario: missing (the base scenario of the branches)"));
    std::string parameter;
    double from = 0.0, to = 0.0;
    const bool orbit = document.value("method", std::string()) == "orbit";
    if (orbit) {
        const Parsed<OrbitContinuationResult> r = orbitContinuationFromJson(document);
        if (!r.ok()) return fail(problemLines(r.problems));
        parameter = r.value->parameter;
        from = r.value->from;
        to = r.value->to;
    } else {
        const Parsed<SteadyStateContinuationResult> r = steadyStateContinuationFromJson(document);
        if (!r.ok()) return fail(problemLines(r.problems));
        parameter = r.value->parameter.name;
        from = r.value->from;
        to = r.value->to;
    }
    const Parsed<Scenario> base = scenarioFromJson(scenario);
    if (!base.ok()) return fail(tr("scenario: %1").arg(problemLines(base.problems)));
    const int n = static_cast<int>(base.value->size());
    const nlohmann::json state = {
        {"form",
         {{"parameter", parameter},
          {"from", from},
          {"to", to},
          {"method", orbit ? "orbit" : "slowflow"},
          {"oscillator", std::clamp(oscillator_->value(), 1, std::max(1, n))}}},
        {"base", scenario},
        {"result", document}};
    return fromJson(state, error);
}

void ContinuationDock::openPoint(int index) {
    std::size_t branch = 0, k = 0;
    if (!plot_->pointOf(index, branch, k)) return;
    const std::optional<Scenario> scenario = scenarioAtPoint(base_, diagram_, branch, k);
    if (!scenario) return;
    emit openScenarioRequested(*scenario);
    spectrumRun_->wait(-1);  // the shooting has no cancel; the last click's spectrum wins
    const ResponsePoint& p = diagram_.branches[branch].points[k];
    spectrumWhere_ =
        QStringLiteral("%1 = %2")
            .arg(QString::fromStdString(continuationParameterSymbol(diagram_.parameter)))
            .arg(p.parameter, 0, 'g', 5);
    if (!p.multipliers.empty()) {  // an orbit's point: its multipliers are known
        spectrum_->setSpectrum(MultiplierPlot::Kind::Multipliers, p.multipliers,
                               tr("Floquet multipliers of the orbit at %1: %2")
                                   .arg(spectrumWhere_, p.stable ? tr("stable") : tr("unstable")));
        return;
    }
    // A slow-flow point: its eigenvalues at once, its orbit's multipliers when shot.
    const Scenario shot = *scenario;
    const std::vector<double> guess = stateFromSlowFlow(shot, p.a, p.phi);
    const SteadyState state = describeSteadyState(
        CartesianSlowFlow(shot.buildChain(), shot.excitation), cartesianFromPolar(p.a, p.phi));
    spectrumEigenvalues_ = state.eigenvalues;
    spectrum_->setSpectrum(
        MultiplierPlot::Kind::Eigenvalues, spectrumEigenvalues_,
        tr("Slow-flow eigenvalues at %1; shooting the orbit…").arg(spectrumWhere_));
    spectrumRun_->start(
        [shot, guess](SpectrumRun::Job&) {
            ShootingSettings settings;
            return shootPeriodicOrbit(shot, guess, settings);
        },
        0, QString(), BackgroundWork::Auxiliary);
}

void ContinuationDock::showSpectrum(const PeriodicOrbit& orbit) {
    if (orbit.converged) {
        double largest = 0;
        for (const auto& mu : orbit.multipliers) largest = std::max(largest, std::abs(mu));
        spectrum_->setSpectrum(
            MultiplierPlot::Kind::Multipliers, orbit.multipliers,
            tr("Floquet multipliers of the orbit at %1: %2 (|μ|max = %3)")
                .arg(spectrumWhere_, orbit.stable ? tr("stable") : tr("unstable"))
                .arg(largest, 0, 'g', 4));
    } else {
        spectrum_->setSpectrum(MultiplierPlot::Kind::Eigenvalues, spectrumEigenvalues_,
                               tr("Slow-flow eigenvalues at %1 (the orbit did not converge: %2)")
                                   .arg(spectrumWhere_, QString::fromStdString(orbit.message)));
    }
}

bool ContinuationDock::waitForSpectrum(int msecs) {
    return spectrumRun_->wait(msecs);
}

void ContinuationDock::setSweeps(const BifurcationResult* sweeps) {
    plot_->setSweeps(sweeps);
    plot_->rebuild();
}

void ContinuationDock::setLiveSummary(const Scenario& running, const SteadyStateSummary* summary) {
    running_ = running;
    if (summary != nullptr)
        liveSummary_ = *summary;
    else
        liveSummary_.reset();
    updateCurrentPoint();
    if (isVisible()) plot_->rebuild();
}

void ContinuationDock::updateCurrentPoint() {
    std::optional<QPointF> point;
    const auto parameter = parseContinuationParameter(diagram_.parameter.name);
    const std::size_t i = plot_->oscillator();
    if (running_ && liveSummary_ && parameter && !diagram_.empty() &&
        i - 1 < liveSummary_->oscillators.size()) {
        point = QPointF(continuationParameterValue(*running_, *parameter),
                        liveSummary_->oscillators[i - 1].harmonicAmplitude);
    }
    plot_->setCurrentPoint(point);
}

QString ContinuationDock::statusText() const {
    return controls_.status->text();
}
QString ContinuationDock::problemsText() const {
    return controls_.problems->text();
}

bool ContinuationDock::exportCsv(const QString& path, QString* error) const {
    std::string message;
    const std::string text = diagram_.method == "orbit" ? orbitContinuationCsv(orbitResult_)
                                                        : steadyStateContinuationCsv(result_);
    if (writeFileAtomically(path.toStdString(), text, &message)) return true;
    if (error) *error = QString::fromStdString(message);
    return false;
}

bool ContinuationDock::exportJson(const QString& path, QString* error) const {
    std::string message;
    const nlohmann::json j = diagram_.method == "orbit"
                                 ? orbitContinuationToJson(base_, orbitResult_)
                                 : steadyStateContinuationToJson(result_);
    if (writeFileAtomically(path.toStdString(), j.dump(1) + "\n", &message)) return true;
    if (error) *error = QString::fromStdString(message);
    return false;
}

bool ContinuationDock::exportPng(const QString& path, QString* error,
                                 const FigureSize& size) const {
    return exportPlotFigure(*plot_, path, size, error);
}

}  // namespace chainlab::ui
