#include "TimeSeriesPlot.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <algorithm>
#include <cmath>
#include <limits>

#include "ColumnDecimation.hpp"
#include "Palette.hpp"

namespace chainlab::ui {

namespace {
constexpr std::size_t kTimeSeriesPointsPerCurve = 3000;  // per curve, after min/max decimation
constexpr int kColumnsPerPixel = 2;
constexpr double kLogFloor = 1e-12;  // |X| below this is drawn at the floor
}  // namespace

TimeSeriesPlot::TimeSeriesPlot(QWidget* parent) : PlotBase(tr("Time series"), parent) {
    styleAxes(axisRect(), QStringLiteral("τ"), QStringLiteral("Xᵢ, ±aᵢ"));
    legend->setVisible(true);
    axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
    legend->setBrush(QColor(255, 255, 255, 210));
    periods_ = new QSpinBox;
    periods_->setRange(1, 100000);
    periods_->setValue(20);
    periods_->setSuffix(tr(" periods"));
    periods_->setToolTip(tr("Sliding window: the last K excitation periods T = 2π/Ω"));
    whole_ = new QCheckBox(tr("Whole history"));
    whole_->setToolTip(tr("Show the whole run (older samples decimated)"));
    log_ = new QCheckBox(tr("Log |X|"));
    log_->setToolTip(tr("Amplitudes |Xᵢ| and envelopes aᵢ on a logarithmic axis"));
    connect(periods_, &QSpinBox::valueChanged, this, &TimeSeriesPlot::settingsChanged);
    connect(whole_, &QCheckBox::toggled, this, &TimeSeriesPlot::settingsChanged);
    connect(log_, &QCheckBox::toggled, this, &TimeSeriesPlot::settingsChanged);
    skipUnchangedTrace();
    applyFonts();
}

QWidget* TimeSeriesPlot::controls() {
    if (controls_) return controls_;
    controls_ = new QWidget;
    auto* row = new QHBoxLayout(controls_);
    row->setContentsMargins(0, 0, 0, 0);
    row->addWidget(new QLabel(tr("Window:")));
    row->addWidget(periods_);
    row->addWidget(whole_);
    row->addWidget(log_);
    row->addStretch();
    return controls_;
}

void TimeSeriesPlot::settingsChanged() {
    forgetDrawn(false);
    periods_->setEnabled(!whole_->isChecked());
    const bool log = log_->isChecked();
    yAxis->setScaleType(log ? QCPAxis::stLogarithmic : QCPAxis::stLinear);
    if (log)
        yAxis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
    else
        yAxis->setTicker(QSharedPointer<QCPAxisTicker>(new QCPAxisTicker));
    yAxis->setLabel(log ? QStringLiteral("|Xᵢ|, aᵢ") : QStringLiteral("Xᵢ, ±aᵢ"));
    resetView();
}

void TimeSeriesPlot::clearRun() {
    clearGraphs();
    forgetDrawn(true);
    hasData_ = false;
    replot();
}

bool TimeSeriesPlot::updateFrom(const Refresh& refresh) {
    const PlotContext& context = refresh.context;
    const TraceStore& store = *context.store;
    const std::vector<std::size_t>& chosen = refresh.chosen;
    const std::size_t n = store.n();
    const bool log = log_->isChecked();
    std::vector<std::size_t> which{0};
    which.insert(which.end(), chosen.begin(), chosen.end());

    if (refresh.change == TraceChange::Chosen ||
        graphCount() != static_cast<int>(3 * which.size())) {
        clearGraphs();
        for (std::size_t i : which) {
            QCPGraph* g = new LiveGraph(xAxis, yAxis);
            g->setName(i == 0 ? QStringLiteral("X₀ (exciter)") : oscillatorLabel(i));
            g->setPen(curvePen(oscillatorColour(i, n), i == 0 ? 1.2 : 1.5));
            g->setAdaptiveSampling(true);
        }
        for (std::size_t k = 0; k < which.size(); ++k) {
            const std::size_t i = which[k];
            for (int sign = 0; sign < 2; ++sign) {
                QCPGraph* g = new LiveGraph(xAxis, yAxis);
                g->setPen(curvePen(oscillatorColour(i, n), 1.1, Qt::DashLine));
                g->removeFromLegend();
                if (sign == 0 && i > 0) g->setName(QStringLiteral("a") + oscillatorLabel(i).mid(1));
            }
        }
    }

    const double period = context.excitation.period();
    const double tauFrom = whole_->isChecked() ? -std::numeric_limits<double>::infinity()
                                               : store.lastTau() - periods_->value() * period;
    const std::vector<TraceCurve> curves =
        store.positions(tauFrom, which, kTimeSeriesPointsPerCurve);
    hasData_ = false;
    for (std::size_t k = 0; k < which.size(); ++k) {
        QVector<double> t(curves[k].t.begin(), curves[k].t.end());
        QVector<double> y(curves[k].y.begin(), curves[k].y.end());
        if (log)
            for (double& v : y) v = std::max(std::abs(v), kLogFloor);
        graph(static_cast<int>(k))->setData(t, y, true);
        hasData_ = hasData_ || !t.isEmpty();
    }
    // Envelopes ±a_i from the slow flow over the same range (a single +a_i on a log axis). A
    // long run's slow flow holds far more samples than the rect has pixels: live frames keep
    // the extremes of each of kColumnsPerPixel columns per pixel, a stopped run draws them all.
    const std::size_t first = store.slowLowerBound(tauFrom);
    const std::size_t last = store.slowUpperBound(store.lastTau());
    const double xFrom = first < last ? store.slowTau(first) : 0.0;
    const int columns = live() ? kColumnsPerPixel * std::max(1, axisRect()->width()) : 0;
    for (std::size_t k = 0; k < which.size(); ++k) {
        const std::size_t i = which[k];
        ColumnDecimator up(xFrom, store.lastTau(), columns), down(xFrom, store.lastTau(), columns);
        if (i > 0) {
            store.forEachSlowSample(first, last, 1,
                                    [&](double tau, const double* amplitude, const double*) {
                                        const double a = std::abs(amplitude[i - 1]);
                                        up.add(tau, log ? std::max(a, kLogFloor) : a);
                                        if (!log) down.add(tau, -a);
                                    });
        }
        up.finish();
        down.finish();
        graph(static_cast<int>(which.size() + 2 * k))->setData(up.t(), up.y(), true);
        graph(static_cast<int>(which.size() + 2 * k + 1))->setData(down.t(), down.y(), true);
    }
    addMarkers(axisRect(), context.markers, true);
    autoRange();
    if (!userView() && !curves.empty() && !curves[0].t.empty() && !whole_->isChecked()) {
        // Keep the window exactly K periods wide, even while it fills.
        xAxis->setRange(std::max(curves[0].t.front(), store.lastTau() - periods_->value() * period),
                        store.lastTau());
    }
    return true;
}

}  // namespace chainlab::ui
