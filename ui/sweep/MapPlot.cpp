#include "MapPlot.hpp"

#include <algorithm>
#include <cmath>

#include "Palette.hpp"
#include "chainlab/model/predictions.hpp"

namespace chainlab::ui {

namespace {

bool isShift(SweepQuantity q) {
    return q == SweepQuantity::DtauMax || q == SweepQuantity::DtauMaxNeighbour;
}

// The largest period a map tells apart by colour (the classification's maximum).
constexpr int kMaxShownPeriod = 16;

// Periods as classes: one flat colour per p (a level each), not periodic (0) dark grey, period 1
// pale, then the Okabe–Ito hues, which stay distinct for the short periods that matter most.
QCPColorGradient periodGradient() {
    QCPColorGradient gradient;
    gradient.clearColorStops();
    gradient.setLevelCount(kMaxShownPeriod + 1);
    for (int p = 0; p <= kMaxShownPeriod; ++p) {
        const double t = static_cast<double>(p) / kMaxShownPeriod;
        QColor colour = p == 0   ? QColor(64, 64, 64)
                        : p == 1 ? QColor(240, 240, 225)
                                 : oscillatorColour(static_cast<std::size_t>((p - 2) % 8 + 1), 8);
        gradient.setColorStopAt(t, colour);
    }
    gradient.setNanHandling(QCPColorGradient::nhNanColor);
    gradient.setNanColor(QColor(200, 200, 200));
    return gradient;
}

QCPColorGradient gradientFor(SweepQuantity q) {
    if (q == SweepQuantity::Period) return periodGradient();
    QCPColorGradient gradient;
    gradient.clearColorStops();
    const int stops = 16;
    for (int k = 0; k <= stops; ++k) {
        const double t = static_cast<double>(k) / stops;
        // Δτ_max/T as a phase 2πΔτ: in-phase (0 ≡ 1) pale, anti-phase (0.5) dark.
        gradient.setColorStopAt(t, isShift(q) ? phaseColour(2.0 * M_PI * t) : viridis(t));
    }
    gradient.setPeriodic(isShift(q));
    gradient.setNanHandling(QCPColorGradient::nhNanColor);
    gradient.setNanColor(QColor(200, 200, 200));
    return gradient;
}

// Index of the value nearest to v, −1 when v lies more than half a step outside the values.
int nearestIndex(const std::vector<double>& values, double v) {
    if (values.empty()) return -1;
    int best = 0;
    for (std::size_t k = 1; k < values.size(); ++k) {
        if (std::fabs(values[k] - v) < std::fabs(values[static_cast<std::size_t>(best)] - v)) {
            best = static_cast<int>(k);
        }
    }
    const double step = values.size() > 1 ? std::fabs(values[1] - values[0]) : 1.0;
    return std::fabs(values[static_cast<std::size_t>(best)] - v) <= 0.5 * step + 1e-12 ? best : -1;
}

QCPRange spanOf(const std::vector<double>& values) {
    if (values.empty()) return QCPRange(0, 1);
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    return *hi > *lo ? QCPRange(*lo, *hi) : QCPRange(*lo - 0.5, *lo + 0.5);
}

}  // namespace

MapPlot::MapPlot(QWidget* parent) : QCustomPlot(parent) {
    plotLayout()->insertRow(0);
    title_ = new QCPTextElement(this, QString(), QFont(font().family(), 11, QFont::Bold));
    plotLayout()->addElement(0, 0, title_);
    map_ = new QCPColorMap(xAxis, yAxis);
    map_->removeFromLegend();  // the legend lists only the Eq. 35 curve
    scale_ = new QCPColorScale(this);
    plotLayout()->addElement(1, 1, scale_);
    scale_->setType(QCPAxis::atRight);
    map_->setColorScale(scale_);
    auto* group = new QCPMarginGroup(this);
    axisRect()->setMarginGroup(QCP::msBottom | QCP::msTop, group);
    scale_->setMarginGroup(QCP::msBottom | QCP::msTop, group);
    prediction_ = new QCPCurve(xAxis, yAxis);
    QPen pen(QColor(230, 159, 0));  // Okabe–Ito orange: visible on pale and dark cells
    pen.setWidthF(2.0);
    pen.setStyle(Qt::DashLine);
    prediction_->setPen(pen);
    prediction_->setName(QStringLiteral("Ω⁽²⁾, Eq. 35"));
    legend->setVisible(false);
    setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    connect(&clicks_, &ClickToCell::cellClicked, this, &MapPlot::cellClicked);
    setMinimumSize(320, 240);
}

void MapPlot::setResult(const SweepResult* result) {
    result_ = result;
}

void MapPlot::setOptions(const FigureOptions& options) {
    options_ = options;
}

void MapPlot::rebuild() {
    title_->setText(QString::fromStdString(typesetSymbols(options_.title)));
    if (result_ == nullptr || !result_->definition.isMap()) {
        map_->data()->clear();
        prediction_->data()->clear();
        replot();
        return;
    }
    const SweepDefinition& d = result_->definition;
    const std::vector<double>& xs = d.axes[0].values;
    const std::vector<double>& ys = d.axes[1].values;
    const int nx = static_cast<int>(xs.size()), ny = static_cast<int>(ys.size());
    map_->data()->setSize(nx, ny);
    map_->data()->setRange(spanOf(xs), spanOf(ys));
    const std::size_t slot = shownSlots(d, options_).front();
    for (int iy = 0; iy < ny; ++iy) {
        for (int ix = 0; ix < nx; ++ix) {
            const std::size_t k = static_cast<std::size_t>(ix + nx * iy);
            const double v = k < result_->cells.size()
                                 ? cellQuantity(result_->cells[k], slot, options_.quantity)
                                 : NAN;
            map_->data()->setCell(ix, iy, v);
        }
    }
    map_->setGradient(gradientFor(options_.quantity));
    map_->setInterpolate(false);
    if (isShift(options_.quantity)) {
        map_->setDataRange(QCPRange(0.0, 1.0));
    } else if (options_.quantity == SweepQuantity::Period) {
        // Level p spans [p − ½, p + ½]: integer ticks at the middle of each colour.
        map_->setDataRange(QCPRange(-0.5, kMaxShownPeriod + 0.5));
    } else {
        map_->rescaleDataRange(true);
    }
    for (int a = 0; a < 2; ++a)
        (a == 0 ? xAxis : yAxis)
            ->setLabel(QString::fromStdString(sweepAxisLabel(d.axes[a].parameter)));
    const std::size_t i = d.oscillators[slot];
    // The period is the whole chain's; the other quantities are the oscillator's.
    scale_->axis()->setLabel(QString::fromStdString(sweepQuantityLabel(options_.quantity)) +
                             (options_.quantity == SweepQuantity::Period
                                  ? QString()
                                  : QStringLiteral(", ") + oscillatorName(i)));
    QVector<double> t, px, py;
    const QVector<QPointF> curve = predictionCurve();
    for (int k = 0; k < curve.size(); ++k) {
        t.push_back(k);
        px.push_back(curve[k].x());
        py.push_back(curve[k].y());
    }
    prediction_->setData(t, px, py, true);
    legend->setVisible(!curve.isEmpty());
    resetView();
    replot();
}

QVector<QPointF> MapPlot::predictionCurve() const {
    QVector<QPointF> points;
    if (result_ == nullptr || !result_->definition.isMap()) return points;
    const SweepDefinition& d = result_->definition;
    const int omegaAxis =
        d.axes[1].parameter == "Omega" ? 1 : (d.axes[0].parameter == "Omega" ? 0 : -1);
    if (omegaAxis < 0) return points;
    const SweepAxis& other = d.axes[1 - omegaAxis];
    const std::optional<SweepParameter> p = parseSweepParameter(other.parameter);
    if (!p) return points;
    const QCPRange span = spanOf(other.values);
    const int samples = 200;
    for (int k = 0; k <= samples; ++k) {
        const double v = span.lower + span.size() * k / samples;
        Scenario s = d.base;
        if (applySweepParameter(s, *p, v) || !validate(s).empty()) continue;
        const double omega = antiPhasePrediction(s);
        points.push_back(omegaAxis == 1 ? QPointF(v, omega) : QPointF(omega, v));
    }
    return points;
}

int MapPlot::cellAt(double x, double y) const {
    if (result_ == nullptr || !result_->definition.isMap()) return -1;
    const SweepDefinition& d = result_->definition;
    const int ix = nearestIndex(d.axes[0].values, x), iy = nearestIndex(d.axes[1].values, y);
    if (ix < 0 || iy < 0) return -1;
    return ix + static_cast<int>(d.axes[0].values.size()) * iy;
}

void MapPlot::resetView() {
    if (result_ == nullptr || !result_->definition.isMap()) return;
    const SweepDefinition& d = result_->definition;
    // Whole cells: half a step beyond the first and last centres.
    for (int a = 0; a < 2; ++a) {
        const std::vector<double>& v = d.axes[a].values;
        const QCPRange span = spanOf(v);
        const double half = v.size() > 1 ? 0.5 * span.size() / (v.size() - 1) : 0.5;
        (a == 0 ? xAxis : yAxis)->setRange(span.lower - half, span.upper + half);
    }
}

void MapPlot::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton) clicks_.press(event->pos());
    QCustomPlot::mousePressEvent(event);
}

void MapPlot::mouseReleaseEvent(QMouseEvent* event) {
    QCustomPlot::mouseReleaseEvent(event);
    if (event->button() != Qt::LeftButton || !axisRect()->rect().contains(event->pos())) return;
    clicks_.release(event->pos(), [this](const QPoint& at) {
        return cellAt(xAxis->pixelToCoord(at.x()), yAxis->pixelToCoord(at.y()));
    });
}

void MapPlot::mouseDoubleClickEvent(QMouseEvent* event) {
    QCustomPlot::mouseDoubleClickEvent(event);
    clicks_.doubleClicked();
    resetView();
    replot();
}

}  // namespace chainlab::ui
