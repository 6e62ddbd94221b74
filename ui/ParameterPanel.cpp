#include "ParameterPanel.hpp"

#include <QFormLayout>
#include <QGroupBox>
#include <QRegularExpression>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <cmath>
#include <limits>

#include "ChainTables.hpp"
#include "FlowLayout.hpp"
#include "NumberField.hpp"
#include "chainlab/model/modes.hpp"
#include "chainlab/model/predictions.hpp"
#include "plots/FrictionLawPlot.hpp"

namespace chainlab::ui {

namespace {

QString fourDigits(double v) {
    return QString::number(v, 'g', 4);
}

QString joinNumbers(const std::vector<double>& values) {
    QStringList parts;
    for (double v : values) parts << QString::number(v, 'g', 6);
    return parts.join(QStringLiteral(", "));
}

// "0.1, 0.2 0.3" → {0.1, 0.2, 0.3}; an unreadable entry becomes NaN, which validate() flags.
std::vector<double> parseNumbers(const QString& text) {
    std::vector<double> values;
    for (const QString& part :
         text.split(QRegularExpression(QStringLiteral("[,;\\s]+")), Qt::SkipEmptyParts)) {
        bool ok = false;
        const double v = part.toDouble(&ok);
        values.push_back(ok ? v : std::numeric_limits<double>::quiet_NaN());
    }
    if (values.empty()) values.push_back(std::numeric_limits<double>::quiet_NaN());
    return values;
}

const char* kErrorStyle = "color: #c0392b; font-size: 90%;";

// A form whose rows put the field under its label when the two do not fit side by side, so the
// panel never needs more width than its widest field (presentation mode's large type in a
// third of a projector's width).
QFormLayout* panelForm(QWidget* owner) {
    auto* form = new QFormLayout(owner);
    form->setRowWrapPolicy(QFormLayout::WrapLongRows);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    return form;
}

}  // namespace

NumberField* ParameterPanel::omegaField() const {
    return Omega_->field();
}
NumberField* ParameterPanel::a0Field() const {
    return a0_->field();
}

ParameterPanel::ParameterPanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    generalProblems_ = new QLabel;
    generalProblems_->setStyleSheet(QLatin1String(kErrorStyle));
    generalProblems_->setWordWrap(true);
    generalProblems_->hide();
    layout->addWidget(generalProblems_);
    layout->addWidget(buildChainGroup());
    layout->addWidget(buildExcitationGroup());
    layout->addWidget(buildFrictionGroup());
    layout->addWidget(buildInitialGroup());
    layout->addWidget(buildRunGroup());
    layout->addStretch();
    setScenario(basicScenario(3));
}

void ParameterPanel::addRow(QFormLayout* form, const QString& label, QWidget* widget,
                            const std::string& field, const QString& tip) {
    auto* box = new QWidget;
    auto* v = new QVBoxLayout(box);
    v->setContentsMargins(0, 0, 0, 0);
    v->setSpacing(1);
    v->addWidget(widget);
    auto* error = new QLabel;
    error->setStyleSheet(QLatin1String(kErrorStyle));
    error->setWordWrap(true);
    error->hide();
    v->addWidget(error);
    auto* name = new QLabel(label);
    name->setToolTip(tip);
    widget->setToolTip(tip);
    if (auto* slider = qobject_cast<SliderField*>(widget)) slider->field()->setToolTip(tip);
    form->addRow(name, box);
    marks_[field] = FieldMark{widget, error};
}

QWidget* ParameterPanel::buildChainGroup() {
    auto* group = new QGroupBox(tr("Chain"));
    auto* form = panelForm(group);
    kind_ = new QComboBox;
    kind_->setObjectName(QStringLiteral("chainForm"));
    // Short names, so that the panel stays narrow in large type; the tooltips spell them out.
    kind_->addItem(tr("Uniform α, β, γ (Eq. 31)"));
    kind_->setItemData(0, tr("One α, β, γ for every link (Eq. 31)"), Qt::ToolTipRole);
    kind_->addItem(tr("Per link (Eq. 7)"));
    kind_->setItemData(1, tr("Per-link coefficients α_i, β_i, γ_i (Eq. 7)"), Qt::ToolTipRole);
    kind_->addItem(tr("Masses, springs (Eq. 6)"));
    kind_->setItemData(2, tr("Dimensional masses, springs and dampers (Eq. 6)"), Qt::ToolTipRole);
    form->addRow(tr("Form"), kind_);
    n_ = new QSpinBox;
    n_->setRange(1, static_cast<int>(kMaxOscillators));
    n_->setAccelerated(true);
    addRow(form, QStringLiteral("n"), n_, "chain.n",
           tr("Number of oscillators X₁..X_n driven by the exciter X₀ (changing it restarts)"));

    kindPages_ = new QStackedWidget;
    auto* uniform = new QWidget;
    // The pages keep the plain form: a stack asks every page for its height for a width, and a
    // page that could wrap would give the shown page the tallest page's height.
    auto* uf = new QFormLayout(uniform);
    uf->setContentsMargins(0, 0, 0, 0);
    alpha_ = new SliderField(-100, 1000, 0.0, 4.0);
    beta_ = new SliderField(-100, 1000, 0.0, 1.0);
    gamma_ = new SliderField(-100, 1000, 0.0, 0.2);
    addRow(uf, QStringLiteral("α"), alpha_, "chain.uniform.alpha",
           tr("Linear coupling stiffness α = k/(m ω_r²) of every link (Eq. 31); the last "
              "oscillator's left link is 2α (Manual §2.3)"));
    addRow(uf, QStringLiteral("β"), beta_, "chain.uniform.beta",
           tr("Cubic (Duffing) stiffness β of every link (Eq. 31)"));
    addRow(uf, QStringLiteral("γ"), gamma_, "chain.uniform.gamma",
           tr("Linear damping γ of every link (Eq. 31)"));
    kindPages_->addWidget(uniform);
    links_ = new ChainTable(ChainTable::Kind::Links);
    kindPages_->addWidget(links_);
    auto* dim = new QWidget;
    auto* df = new QFormLayout(dim);
    df->setContentsMargins(0, 0, 0, 0);
    dimensional_ = new ChainTable(ChainTable::Kind::Dimensional);
    df->addRow(dimensional_);
    g_ = new NumberField(-1e6, 1e6);
    addRow(df, QStringLiteral("g"), g_, "chain.dimensional.g",
           tr("Gravitational acceleration [m/s²], sets x_st = m₁g/k₁ (Manual §2.2)"));
    scales_ = new QLabel;
    df->addRow(scales_);
    kindPages_->addWidget(dim);
    form->addRow(kindPages_);
    marks_["chain.links"] = FieldMark{links_, nullptr};
    marks_["chain.dimensional"] = FieldMark{dimensional_, nullptr};

    connect(kind_, &QComboBox::currentIndexChanged, this, [this] {
        if (filling_) return;
        // Carry the current chain into the new form so the user edits what was running.
        const Scenario s = scenario();
        filling_ = true;
        if (kind_->currentIndex() == 1) links_->setLinks(s.buildChain());
        filling_ = false;
        updateKindPage();
        userEdited();
    });
    connect(n_, &QSpinBox::valueChanged, this, [this](int n) {
        if (filling_) return;
        links_->setRowCountKeeping(static_cast<std::size_t>(n));
        dimensional_->setRowCountKeeping(static_cast<std::size_t>(n));
        userEdited();
    });
    for (SliderField* f : {alpha_, beta_, gamma_})
        connect(f->field(), &NumberField::edited, this, &ParameterPanel::userEdited);
    connect(links_, &ChainTable::edited, this, &ParameterPanel::userEdited);
    connect(dimensional_, &ChainTable::edited, this, &ParameterPanel::userEdited);
    connect(g_, &NumberField::edited, this, &ParameterPanel::userEdited);
    return group;
}

QWidget* ParameterPanel::buildExcitationGroup() {
    auto* group = new QGroupBox(tr("Excitation X₀ = a0 cos(Ωτ)"));
    auto* form = panelForm(group);
    a0_ = new SliderField(-100, 1000, 0.0, 3.0);
    Omega_ = new SliderField(-100, 1000, 0.01, 4.0);
    addRow(form, QStringLiteral("a0"), a0_, "excitation.a0",
           tr("Excitation amplitude a0 = A0/x_st (Eq. 7); live while running"));
    addRow(form, QStringLiteral("Ω"), Omega_, "excitation.Omega",
           tr("Excitation frequency Ω = ω_ex/ω_r (Eq. 7); live while running, the exciter's "
              "phase stays continuous"));
    toInPhase_ = new QPushButton(tr("Ω → in-phase"));
    toInPhase_->setToolTip(
        tr("In-phase prediction Ω⁽¹⁾ → 0 (Eqs. 26, 35): sets Ω to 0.75 Ω₁, below the lowest "
           "natural frequency Ω₁ (Manual §3.4)"));
    toAntiPhase_ = new QPushButton(tr("Ω → anti-phase"));
    toAntiPhase_->setToolTip(
        tr("Anti-phase prediction Ω⁽²⁾ = 2√(α + 3a0²β) (Eq. 35) for a uniform chain, the mean "
           "of the per-oscillator values of Eq. 29 otherwise"));
    // Side by side where they fit, one under the other in a narrow panel.
    auto* buttons = new QWidget;
    auto* row = new FlowLayout(buttons, 6, 4);
    row->setContentsMargins(0, 0, 0, 0);
    row->addWidget(toInPhase_);
    row->addWidget(toAntiPhase_);
    form->addRow(buttons);
    predictions_ = new QLabel;
    predictions_->setWordWrap(true);
    form->addRow(predictions_);
    liveStatus_ = new QLabel;
    liveStatus_->setStyleSheet(QStringLiteral("color: #1f6f3f;"));
    liveStatus_->setWordWrap(true);
    form->addRow(liveStatus_);
    connect(a0_->field(), &NumberField::edited, this, &ParameterPanel::userEdited);
    connect(Omega_->field(), &NumberField::edited, this, &ParameterPanel::userEdited);
    connect(toInPhase_, &QPushButton::clicked, this, [this] {
        const Scenario s = scenario();
        if (!validate(s).empty() && !s.buildChain().size()) return;
        const double lowest = lowestNaturalFrequency(s.buildChain());
        if (!std::isfinite(lowest)) return;
        Omega_->field()->setValue(0.75 * lowest);
    });
    connect(toAntiPhase_, &QPushButton::clicked, this,
            [this] { Omega_->field()->setValue(antiPhasePrediction(scenario())); });
    return group;
}

QWidget* ParameterPanel::buildFrictionGroup() {
    auto* group = new QGroupBox(tr("Dry friction (Eq. 43)"));
    auto* form = panelForm(group);
    friction_ = new QCheckBox(tr("on"));
    addRow(form, tr("Friction"), friction_, "friction.enabled",
           tr("Smoothed dry friction f_i = −(2μ/π) arctan(η X_i') on every oscillator (Eq. 43); "
              "live while running"));
    mu_ = new SliderField(-100, 1000, 0.0, 0.5);
    addRow(form, QStringLiteral("μ"), mu_, "friction.mu",
           tr("Friction level μ: the Coulomb force −μ sgn(X') the smoothed law tends to"));
    eta_ = new NumberField(-1e12, 1e12);
    addRow(form, QStringLiteral("η"), eta_, "friction.eta",
           tr("Smoothing η of arctan(η X'): large η approaches Coulomb friction but makes the "
              "system stiff (the implicit Rosenbrock method is used)"));
    law_ = new FrictionLawPlot;
    form->addRow(law_);
    auto changed = [this] {
        if (filling_) return;
        law_->setLaw(mu_->field()->exact(), eta_->exact(), 1.0);
        userEdited();
        emit frictionEdited(scenario().friction);
    };
    connect(friction_, &QCheckBox::toggled, this, changed);
    connect(mu_->field(), &NumberField::edited, this, changed);
    connect(eta_, &NumberField::edited, this, changed);
    return group;
}

QWidget* ParameterPanel::buildInitialGroup() {
    auto* group = new QGroupBox(tr("Initial state"));
    auto* form = panelForm(group);
    initial_ = new QLineEdit;
    addRow(form, QStringLiteral("X_i0"), initial_, "initial.X0",
           tr("Initial displacements X_i(0): one value for all oscillators or n values separated "
              "by commas. Changing them restarts. (The system can be bistable: X_i0 = 0.5 "
              "leads elsewhere than 0.25, Manual §2.5.)"));
    connect(initial_, &QLineEdit::textEdited, this, [this](const QString& text) {
        initialX_ = parseNumbers(text);
        userEdited();
    });
    initialVelocity_ = new QLineEdit;
    addRow(form, QStringLiteral("V_i0"), initialVelocity_, "initial.V0",
           tr("Initial velocities dX_i/dτ(0): one value for all oscillators or n values separated "
              "by commas (0: released from rest). Changing them restarts."));
    connect(initialVelocity_, &QLineEdit::textEdited, this, [this](const QString& text) {
        initialV_ = parseNumbers(text);
        userEdited();
    });
    return group;
}

QWidget* ParameterPanel::buildRunGroup() {
    auto* group = new QGroupBox(tr("Run"));
    auto* form = panelForm(group);
    tauEnd_ = new NumberField(-1e12, 1e12);
    forever_ = new QCheckBox(tr("run forever"));
    addRow(form, QStringLiteral("τ_end"), tauEnd_, "run.tau_end",
           tr("End of the run in non-dimensional time τ = ω_r t"));
    // A row of its own: beside τ_end it would need the field column's width, which the form
    // sizes for its other rows.
    form->addRow(QString(), forever_);
    forever_->setToolTip(tr("Run until paused, without an end"));
    samples_ = new QSpinBox;
    samples_->setRange(1, 1000000);
    addRow(form, tr("samples/period"), samples_, "run.samples_per_period",
           tr("Samples per excitation period T = 2π/Ω of the output grid (also the lags of "
              "the correlation, Eq. 39); changing it restarts"));
    rtol_ = new NumberField(-1.0, 1e3);
    atol_ = new NumberField(-1.0, 1e3);
    addRow(form, QStringLiteral("rtol"), rtol_, "run.rtol", tr("Relative tolerance per step"));
    addRow(form, QStringLiteral("atol"), atol_, "run.atol", tr("Absolute tolerance per step"));
    method_ = new QComboBox;
    method_->addItem(tr("automatic"), static_cast<int>(Method::Automatic));
    method_->addItem(QStringLiteral("dopri5"), static_cast<int>(Method::Dopri5));
    method_->addItem(QStringLiteral("rosenbrock4"), static_cast<int>(Method::Rosenbrock4));
    addRow(form, tr("method"), method_, "run.method",
           tr("automatic: explicit DOP853 without friction, implicit rosenbrock4 with it (stiff "
              "for large η; Manual §4.1)"));
    window_ = new QSpinBox;
    window_->setRange(0, 1000000);
    addRow(form, tr("window K"), window_, "analysis.window_periods",
           tr("Steady-state window: the last K whole periods, for the correlation (Eq. 39), "
              "Δτ_max, r_max and the regime"));
    for (NumberField* f : {tauEnd_, rtol_, atol_})
        connect(f, &NumberField::edited, this, &ParameterPanel::userEdited);
    connect(samples_, &QSpinBox::valueChanged, this, &ParameterPanel::userEdited);
    connect(window_, &QSpinBox::valueChanged, this, &ParameterPanel::userEdited);
    connect(method_, &QComboBox::currentIndexChanged, this, &ParameterPanel::userEdited);
    connect(forever_, &QCheckBox::toggled, this, [this](bool on) {
        tauEnd_->setEnabled(!on);
        if (!filling_) emit runForeverChanged(on);
    });
    for (NumberField* f : {rtol_, atol_}) f->setStepType(QAbstractSpinBox::DefaultStepType);
    eta_->setStepType(QAbstractSpinBox::DefaultStepType);
    return group;
}

void ParameterPanel::setScenario(const Scenario& s) {
    filling_ = true;
    base_ = s;
    kind_->setCurrentIndex(static_cast<int>(s.chain.kind));
    n_->setValue(static_cast<int>(s.chain.n));
    alpha_->field()->setExact(s.chain.alpha);
    beta_->field()->setExact(s.chain.beta);
    gamma_->field()->setExact(s.chain.gamma);
    if (s.chain.kind == ChainKind::Links)
        links_->setLinks(s.chain.links);
    else
        links_->setLinks(s.buildChain());
    if (s.chain.kind == ChainKind::Dimensional) {
        dimensional_->setDimensional(s.chain.dimensional);
    } else {
        dimensional_->setRowCountKeeping(s.size());
    }
    g_->setExact(s.chain.dimensional.g);
    a0_->field()->setExact(s.excitation.a0);
    Omega_->field()->setExact(s.excitation.Omega);
    friction_->setChecked(s.friction.enabled);
    mu_->field()->setExact(s.friction.mu);
    eta_->setExact(s.friction.eta);
    law_->setLaw(s.friction.mu, s.friction.eta, 1.0);
    initialX_ = s.initialX;
    initial_->setText(joinNumbers(s.initialX));
    initialV_ = s.initialV;
    initialVelocity_->setText(joinNumbers(s.initialV));
    tauEnd_->setExact(s.run.tauEnd);
    samples_->setValue(s.run.samplesPerPeriod);
    rtol_->setExact(s.run.rtol);
    atol_->setExact(s.run.atol);
    method_->setCurrentIndex(method_->findData(static_cast<int>(s.run.method)));
    window_->setValue(s.analysis.windowPeriods);
    liveStatus_->clear();
    filling_ = false;
    updateKindPage();
    revalidate();
}

Scenario ParameterPanel::scenario() const {
    Scenario s = base_;
    s.chain.kind = static_cast<ChainKind>(kind_->currentIndex());
    s.chain.n = static_cast<std::size_t>(n_->value());
    if (s.chain.kind == ChainKind::Uniform) {
        s.chain.alpha = alpha_->field()->exact();
        s.chain.beta = beta_->field()->exact();
        s.chain.gamma = gamma_->field()->exact();
    } else if (s.chain.kind == ChainKind::Links) {
        s.chain.links = links_->links();
    } else {
        s.chain.dimensional = dimensional_->dimensional(g_->exact());
    }
    s.excitation.a0 = a0_->field()->exact();
    s.excitation.Omega = Omega_->field()->exact();
    s.friction.enabled = friction_->isChecked();
    s.friction.mu = mu_->field()->exact();
    s.friction.eta = eta_->exact();
    s.initialX = initialX_;
    s.initialV = initialV_;
    s.run.tauEnd = tauEnd_->exact();
    s.run.samplesPerPeriod = samples_->value();
    s.run.rtol = rtol_->exact();
    s.run.atol = atol_->exact();
    s.run.method = static_cast<Method>(method_->currentData().toInt());
    s.analysis.windowPeriods = window_->value();
    // Oscillators a figure plots only make sense within the chain.
    std::vector<std::size_t> shown;
    for (std::size_t i : s.shownOscillators)
        if (i >= 1 && i <= s.chain.n) shown.push_back(i);
    s.shownOscillators = shown;
    return s;
}

void ParameterPanel::setFriction(const Friction& f) {
    const Friction now = scenario().friction;
    if (now.enabled == f.enabled && now.mu == f.mu && now.eta == f.eta) return;
    filling_ = true;
    friction_->setChecked(f.enabled);
    mu_->field()->setExact(f.mu);
    eta_->setExact(f.eta);
    law_->setLaw(f.mu, f.eta, 1.0);
    filling_ = false;
    userEdited();
}

void ParameterPanel::setRunForever(bool runForever) {
    filling_ = true;
    forever_->setChecked(runForever);
    filling_ = false;
}

void ParameterPanel::setLiveStatus(const QString& text) {
    liveStatus_->setText(text);
}

void ParameterPanel::userEdited() {
    if (filling_) return;
    revalidate();
    emit edited();
}

void ParameterPanel::updateKindPage() {
    kindPages_->setCurrentIndex(kind_->currentIndex());
    // The stack takes the height of the page shown, not of its tallest page.
    for (int k = 0; k < kindPages_->count(); ++k)
        kindPages_->widget(k)->setSizePolicy(QSizePolicy::Preferred, k == kind_->currentIndex()
                                                                         ? QSizePolicy::Preferred
                                                                         : QSizePolicy::Ignored);
    kindPages_->adjustSize();
    const Scenario s = scenario();
    if (s.chain.kind == ChainKind::Dimensional) {
        const ReferenceScales r = referenceScales(s.chain.dimensional);
        scales_->setText(
            tr("ω_r = %1 rad/s, x_st = %2 m").arg(fourDigits(r.omegaR), fourDigits(r.xSt)));
    }
}

void ParameterPanel::updatePredictions() {
    const Scenario s = scenario();
    if (!validate(s).empty()) {
        predictions_->setText(QString());
        return;
    }
    const double lowest = lowestNaturalFrequency(s.buildChain());
    predictions_->setText(
        tr("Ω⁽²⁾ = %1 (anti-phase, Eq. %2)   Ω₁ = %3 (lowest mode)")
            .arg(fourDigits(antiPhasePrediction(s)))
            .arg(s.chain.kind == ChainKind::Uniform ? QStringLiteral("35") : QStringLiteral("29"))
            .arg(std::isfinite(lowest) ? fourDigits(lowest) : QStringLiteral("–")));
}

QString ParameterPanel::problemAt(const std::string& field) const {
    auto it = marks_.find(field);
    if (it == marks_.end() || !it->second.label) return QString();
    return it->second.label->text();
}

void ParameterPanel::revalidate() {
    problems_ = validate(scenario());
    std::map<std::string, QStringList> byField;
    QStringList general;
    for (const Problem& p : problems_) {
        // The longest registered name that prefixes the field answers for it.
        std::string best;
        for (const auto& [name, mark] : marks_)
            if (p.field.compare(0, name.size(), name) == 0 && name.size() > best.size() &&
                (p.field.size() == name.size() || p.field[name.size()] == '[' ||
                 p.field[name.size()] == '.'))
                best = name;
        if (best.empty())
            general << QString::fromStdString(toString(p));
        else
            byField[best] << QString::fromStdString(p.message);
    }
    for (auto& [name, mark] : marks_) {
        const auto found = byField.find(name);
        const QString text = found == byField.end() ? QString() : found->second.join('\n');
        if (mark.label) {
            mark.label->setText(text);
            mark.label->setVisible(!text.isEmpty());
        }
        QWidget* w = mark.widget;
        if (auto* slider = qobject_cast<SliderField*>(w)) w = slider->field();
        if (auto* nf = qobject_cast<NumberField*>(w)) {
            nf->setProblem(text);
        } else if (qobject_cast<ChainTable*>(w) == nullptr) {
            w->setStyleSheet(text.isEmpty() ? QString()
                                            : QStringLiteral("border: 2px solid #d62728;"));
        }
    }
    for (ChainTable* t : {links_, dimensional_}) {
        const QStringList messages = t->markProblems(problems_);
        if (t->isVisible() || kindPages_->currentWidget() == t ||
            (t == dimensional_ && kind_->currentIndex() == 2))
            general << messages;
    }
    general.removeDuplicates();
    generalProblems_->setText(general.join('\n'));
    generalProblems_->setVisible(!general.isEmpty());
    updatePredictions();
}

}  // namespace chainlab::ui
