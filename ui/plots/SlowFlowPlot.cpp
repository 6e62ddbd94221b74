#include "SlowFlowPlot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "Palette.hpp"

namespace chainlab::ui {

namespace {
constexpr std::size_t kMaxSlowFlowOscillators = 12;
constexpr std::size_t kSlowFlowPointsPerCurve = 3000;  // per curve

}  // namespace

SlowFlowPlot::SlowFlowPlot(QWidget* parent)
    : PlotBase(tr("Slow flow"), parent), curves_(kSlowFlowPointsPerCurve) {
    plotLayout()->clear();
    amplitudeRect_ = new QCPAxisRect(this);
    phaseRect_ = new QCPAxisRect(this);
    errorRect_ = new QCPAxisRect(this);
    plotLayout()->addElement(0, 0, amplitudeRect_);
    plotLayout()->addElement(1, 0, phaseRect_);
    plotLayout()->addElement(2, 0, errorRect_);
    styleAxes(amplitudeRect_, QString(), QStringLiteral("aᵢ  (Eq. 18)"));
    styleAxes(phaseRect_, QString(), QStringLiteral("θᵢ = φᵢ − φᵢ₋₁"));
    styleAxes(errorRect_, QStringLiteral("τ"), QStringLiteral("eᵢ  (Eq. 21)"));
    // One τ axis for the three rows: zoom or pan one, the others follow.
    auto* group = new QCPMarginGroup(this);
    for (QCPAxisRect* r : {amplitudeRect_, phaseRect_, errorRect_}) {
        r->setMarginGroup(QCP::msLeft | QCP::msRight, group);
        connect(r->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::rangeChanged),
                this, [this](const QCPRange& range) {
                    for (QCPAxisRect* o : {amplitudeRect_, phaseRect_, errorRect_})
                        if (o->axis(QCPAxis::atBottom)->range() != range)
                            o->axis(QCPAxis::atBottom)->setRange(range);
                });
    }
    phaseRect_->axis(QCPAxis::atLeft)->setRange(-M_PI * 1.05, M_PI * 1.05);
    QSharedPointer<QCPAxisTickerPi> pi(new QCPAxisTickerPi);
    pi->setPiSymbol(QStringLiteral("π"));
    phaseRect_->axis(QCPAxis::atLeft)->setTicker(pi);
    legend = new QCPLegend;
    amplitudeRect_->insetLayout()->addElement(legend, Qt::AlignTop | Qt::AlignRight);
    legend->setLayer(QStringLiteral("legend"));
    legend->setBrush(QColor(255, 255, 255, 210));
    notice_ = new QCPItemText(this);
    notice_->setClipToAxisRect(false);
    notice_->position->setType(QCPItemPosition::ptViewportRatio);
    notice_->position->setCoords(0.5, 0.45);
    notice_->setPositionAlignment(Qt::AlignCenter);
    notice_->setTextAlignment(Qt::AlignCenter);
    notice_->setPadding(QMargins(12, 8, 12, 8));
    notice_->setBrush(QColor(255, 255, 255, 235));
    notice_->setPen(QPen(QColor(150, 150, 150)));
    updateNotice();
    limitChosen(kMaxSlowFlowOscillators);
    skipUnchangedTrace();
    applyFonts();
    // Every replot, export included, thins the θ dots to the pixels it is about to draw: a
    // zoom, a pan or a resize while paused gets dots as dense as before.
    connect(this, &QCustomPlot::afterLayout, this, &SlowFlowPlot::thinDots);
}

void SlowFlowPlot::thinDots() {
    const QCPRange x = phaseRect_->axis(QCPAxis::atBottom)->range();
    const QCPRange y = phaseRect_->axis(QCPAxis::atLeft)->range();
    const DotGrid grid{x.lower,
                       x.upper,
                       y.lower,
                       y.upper,
                       static_cast<double>(phaseRect_->width()),
                       static_cast<double>(phaseRect_->height()),
                       2.0 * lineScale()};
    if (thetaThinned_ && grid == thinnedFor_) return;
    const int m = static_cast<int>(thetaT_.size());
    for (int k = 0; k < m && m + k < graphCount(); ++k) {
        QVector<double> t = thetaT_[static_cast<std::size_t>(k)];
        QVector<double> v = thetaV_[static_cast<std::size_t>(k)];
        thinDotsToCells(grid, t, v);
        graph(m + k)->setData(t, v, true);
    }
    thinnedFor_ = grid;
    thetaThinned_ = true;
}

void SlowFlowPlot::setFrictionEnabled(bool on) {
    if (friction_ == on) return;
    friction_ = on;
    forgetDrawn(true);  // the next refresh rebuilds (or drops) the curves
    updateNotice();
    replot();
}

void SlowFlowPlot::setSlowFlowProblem(const QString& problem) {
    if (problem_ == problem) return;
    problem_ = problem;
    updateNotice();
    replot();
}

QString SlowFlowPlot::notice() const {
    return notice_->visible() ? notice_->text() : QString();
}

// What the plot shows instead of curves: the friction notice, or (no samples yet) a wait.
void SlowFlowPlot::updateNotice() {
    QString text;
    if (friction_) {
        text =
            tr("No slow flow with dry friction on\n\n"
               "The averaged equations (Eqs. 18–19) have no friction term:\n"
               "they describe the chain without friction, not this run.\n"
               "Turn dry friction off to compare the slow flow with the full solution.");
    } else if (!problem_.isEmpty()) {
        text = tr("The slow flow (Eqs. 18–19) could not be integrated:\n%1").arg(problem_);
    } else if (!hasData_) {
        text =
            tr("The slow flow (Eqs. 18–19) is drawn here as it is integrated, from the "
               "start of a run");
    }
    notice_->setText(text);
    notice_->setVisible(!text.isEmpty());
    // The rects stay (a hidden rect hides the notice, whose clip rect it is); their axes and
    // curves go.
    const bool curves = !friction_ && problem_.isEmpty();
    for (QCPAxisRect* r : {amplitudeRect_, phaseRect_, errorRect_}) {
        r->axis(QCPAxis::atLeft)->setVisible(curves);
        r->axis(QCPAxis::atBottom)->setVisible(curves);
        for (QCPGraph* g : r->graphs()) g->setVisible(curves);
    }
    if (legend != nullptr) legend->setVisible(curves);
    QFont f = font();
    f.setPointSizeF(presentation() ? 16.0 : 10.5);
    notice_->setFont(f);
}

void SlowFlowPlot::clearRun() {
    curves_.clear();
    thetaT_.clear();
    thetaV_.clear();
    clearGraphs();
    forgetDrawn(true);
    hasData_ = false;
    problem_.clear();
    updateNotice();
    replot();
}

bool SlowFlowPlot::updateFrom(const Refresh& refresh) {
    const PlotContext& context = refresh.context;
    const TraceStore& store = *context.store;
    const std::vector<std::size_t>& chosen = refresh.chosen;
    if (friction_) {
        if (hasData_ || graphCount() > 0) {
            thetaT_.clear();
            thetaV_.clear();
            clearGraphs();
            forgetDrawn(true);
            hasData_ = false;
        }
        updateNotice();
        return true;
    }
    const std::size_t n = store.n();
    if (refresh.change == TraceChange::Chosen) {
        clearGraphs();
        for (QCPAxisRect* r : {amplitudeRect_, phaseRect_, errorRect_}) {
            for (std::size_t i : chosen) {
                QCPAxis* key = r->axis(QCPAxis::atBottom);
                QCPAxis* value = r->axis(QCPAxis::atLeft);
                QCPGraph* g = new LiveGraph(key, value);
                g->setPen(curvePen(oscillatorColour(i, n), 1.4));
                if (r == phaseRect_) {
                    // θ lives on a circle: dots, so a wrap at ±π draws no vertical stroke.
                    g->setLineStyle(QCPGraph::lsNone);
                    // Squares, not discs: while streaming they are blitted (LiveGraph).
                    QColor c = oscillatorColour(i, n);
                    g->setScatterStyle(
                        QCPScatterStyle(QCPScatterStyle::ssSquare, c, c, 2.0 * lineScale()));
                    g->setAdaptiveSampling(false);
                }
                if (r == amplitudeRect_)
                    g->setName(QStringLiteral("a") + oscillatorLabel(i).mid(1));
                else
                    g->removeFromLegend();
            }
        }
    }
    const std::size_t slowCount = store.slowSamples();
    const double tauLast = store.lastTau();
    const double tauFrom = slowCount == 0 ? 0.0 : store.slowTau(0);
    const std::size_t m = chosen.size();
    // Brought up to the store: O(what the run computed since the last frame).
    curves_.update(store, chosen, context.startExcitation.Omega, context.startExcitation.phase);
    hasData_ = false;
    thetaT_.assign(m, {});
    thetaV_.assign(m, {});
    for (std::size_t k = 0; k < m && k < curves_.curves().size(); ++k) {
        const SlowFlowCurves::Curve& c = curves_.curves()[k];
        graph(static_cast<int>(k))->setData(c.t, c.a, true);
        hasData_ = hasData_ || !c.t.isEmpty();
        thetaT_[k] = c.t;
        thetaV_[k] = c.theta;
        graph(static_cast<int>(2 * m + k))->setData(c.errorT, c.error, true);
    }
    thetaThinned_ = false;  // drawn by thinDots() once the layout of this replot is known
    addMarkers(amplitudeRect_, context.markers, true);
    updateNotice();
    if (!userView()) {
        for (QCPAxisRect* r : {amplitudeRect_, errorRect_}) {
            for (QCPGraph* g : r->graphs()) g->rescaleAxes(g != r->graphs().front());
            const QCPRange y = r->axis(QCPAxis::atLeft)->range();
            r->axis(QCPAxis::atLeft)
                ->setRange(y.lower - 0.05 * y.size(), y.upper + 0.05 * y.size());
        }
        if (slowCount > 0)
            amplitudeRect_->axis(QCPAxis::atBottom)
                ->setRange(tauFrom, std::max(tauFrom + 1e-9,
                                             std::min(tauLast, store.slowTau(slowCount - 1))));
    }
    return true;
}

}  // namespace chainlab::ui
