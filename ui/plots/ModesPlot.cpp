#include "ModesPlot.hpp"

#include "BackgroundPriority.hpp"

#include <QMetaObject>
#include <algorithm>
#include <cmath>

#include "Palette.hpp"
#include "chainlab/model/predictions.hpp"

namespace chainlab::ui {

namespace {
constexpr int kResponsePoints = 600;
constexpr std::size_t kMaxModeOscillators = 12;
constexpr std::size_t kMaxModeLines = 200;
}  // namespace

ModesPlot::ModesPlot(QWidget* parent) : PlotBase(tr("Modes"), parent) {
    pool_.setMaxThreadCount(1);
    styleAxes(axisRect(), QStringLiteral("Ω"), QStringLiteral("|Zᵢ(Ω)|  linear response (β = 0)"));
    yAxis->setScaleType(QCPAxis::stLogarithmic);
    yAxis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
    legend->setVisible(true);
    legend->setBrush(QColor(255, 255, 255, 210));
    limitChosen(kMaxModeOscillators);
    applyFonts();
}

ModesPlot::~ModesPlot() {
    pool_.waitForDone();
}

void ModesPlot::clearRun() {
    drawn_ = nullptr;
    drawnChosen_.clear();
    hasData_ = false;
}

bool ModesPlot::updateFrom(const Refresh& refresh) {
    const PlotContext& context = refresh.context;
    if (!context.scenario || !validate(*context.scenario).empty()) return false;
    lastContext_ = context;
    lastContext_.analysis.reset();
    const Chain chain = context.scenario->buildChain();
    const double a0 = context.excitation.a0;
    const std::vector<std::size_t>& oscillators = refresh.chosen;
    if (!busy_ && (!sameChain(chain, requestedChain_) || a0 != requestedA0 ||
                   oscillators != requestedOscillators_)) {
        requestedChain_ = chain;
        requestedA0 = a0;
        requestedOscillators_ = oscillators;
        busy_ = true;
        ModesPlot* self = this;  // the destructor waits for the pool
        pool_.start([self, chain, a0, oscillators] {
            lowerThreadPriority(BackgroundWork::Auxiliary);
            auto c = std::make_shared<Computed>();
            c->chain = chain;
            c->a0 = a0;
            c->oscillators = oscillators;
            // Frequencies alone (no n × n shapes); a long chain's lines fill the band, so only
            // every few modes and both edges, by Sturm bisection (O(n) each, not the O(n²) of
            // all of them).
            const std::size_t n = chain.size();
            if (n <= kMaxModeLines) {
                c->frequencies = naturalFrequencies(chain);
            } else {
                const std::size_t every = (n + kMaxModeLines - 1) / kMaxModeLines;
                for (std::size_t k = 1; k <= n; k += every)
                    c->frequencies.push_back(naturalFrequency(chain, k));
                c->frequencies.push_back(naturalFrequency(chain, n));
                // A chain whose links the bisection cannot take: all of them.
                if (!std::isfinite(c->frequencies.front()))
                    c->frequencies = naturalFrequencies(chain);
            }
            const double top = c->frequencies.empty() ? 2.0 : c->frequencies.back();
            const std::vector<double> predictions = antiPhasePredictions(chain, a0);
            const double prediction =
                predictions.empty() ? top
                                    : *std::max_element(predictions.begin(), predictions.end());
            const double to = 1.25 * std::max(top, prediction);
            c->response = linearResponseCurve(chain, std::max(a0, 1e-12), to / kResponsePoints, to,
                                              kResponsePoints, oscillators);
            QMetaObject::invokeMethod(
                self, [self, c] { self->computed(c); }, Qt::QueuedConnection);
        });
    }
    return redraw(context, oscillators);
}

void ModesPlot::computed(std::shared_ptr<const Computed> result) {
    busy_ = false;
    current_ = std::move(result);
    // The oscillators chosen meanwhile are asked for now.
    const PlotContext context = lastContext_;
    refresh(context);
}

bool ModesPlot::redraw(const PlotContext& context, const std::vector<std::size_t>& chosen) {
    if (!current_ || !context.scenario) return false;
    const double Omega = context.excitation.Omega;
    const double prediction = antiPhasePrediction(*context.scenario);
    if (drawn_ == current_.get() && chosen == drawnChosen_ && Omega == drawnOmega_ &&
        prediction == drawnPrediction_)
        return false;
    drawn_ = current_.get();
    drawnChosen_ = chosen;
    drawnOmega_ = Omega;
    drawnPrediction_ = prediction;
    const std::size_t n = current_->chain.size();
    clearGraphs();
    for (QCPAbstractItem* item : items_) removeItem(item);
    items_.clear();
    const ResponseCurve& rc = current_->response;
    hasData_ = false;
    for (std::size_t i : chosen) {
        const auto at = std::find(current_->oscillators.begin(), current_->oscillators.end(), i);
        if (i < 1 || i > n || at == current_->oscillators.end()) continue;
        const auto row = static_cast<std::size_t>(at - current_->oscillators.begin());
        QCPGraph* g = addGraph();
        g->setName(QStringLiteral("|Z") + oscillatorLabel(i).mid(1) + QStringLiteral("|"));
        g->setPen(curvePen(oscillatorColour(i, n), 1.5));
        QVector<double> y(rc.amplitude[row].begin(), rc.amplitude[row].end());
        for (double& v : y) v = std::max(v, 1e-12);
        g->setData(QVector<double>(rc.Omega.begin(), rc.Omega.end()), y, true);
        hasData_ = true;
    }
    auto vline = [&](double x, const QPen& pen, const QString& label, double labelY) {
        auto* line = new QCPItemStraightLine(this);
        line->point1->setCoords(x, 1e-12);
        line->point2->setCoords(x, 1.0);
        line->setPen(pen);
        items_.push_back(line);
        if (label.isEmpty()) return;
        auto* text = new QCPItemText(this);
        text->position->setTypeX(QCPItemPosition::ptPlotCoords);
        text->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
        text->position->setCoords(x, labelY);
        text->setPositionAlignment(Qt::AlignHCenter | Qt::AlignTop);
        text->setText(label);
        text->setColor(pen.color());
        text->setBrush(QColor(255, 255, 255, 200));
        items_.push_back(text);
    };
    const auto& f = current_->frequencies;
    const bool labelModes = n <= 12;
    for (std::size_t k = 0; k < f.size(); ++k)
        vline(f[k], curvePen(QColor(120, 120, 120), 0.8, Qt::DotLine),
              labelModes ? QStringLiteral("Ω") + oscillatorLabel(k + 1).mid(1) : QString(), 0.02);
    vline(prediction, curvePen(phaseColour(M_PI), 1.2, Qt::DashLine),
          tr("Ω⁽²⁾ anti-phase (Eq. 35)"), 0.10);
    vline(kInPhasePrediction, curvePen(phaseColour(1.2), 1.2, Qt::DashLine),
          tr("  Ω⁽¹⁾ → 0 in-phase"), 0.18);
    // The Ω⁽¹⁾ label sits at the left edge: anchor it there instead of centring it.
    static_cast<QCPItemText*>(items_.back())->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
    vline(Omega, curvePen(QColor(20, 20, 20), 2.0), tr("Ωₑₓ = %1").arg(Omega, 0, 'g', 4), 0.26);
    if (!userView()) {
        rescaleAxes(true);
        const double top = rc.Omega.empty() ? 2.5 : rc.Omega.back();
        xAxis->setRange(0.0, std::max(top, 1.05 * Omega));
        const QCPRange y = yAxis->range();
        yAxis->setRange(y.lower / 2.0, y.upper * 3.0);
    }
    return true;
}

}  // namespace chainlab::ui
