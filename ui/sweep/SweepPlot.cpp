#include "SweepPlot.hpp"

#include <cmath>

#include "Palette.hpp"

namespace chainlab::ui {

QString oscillatorName(std::size_t oscillator) {
    return QString::fromStdString(typesetSymbols(
        oscillator == kLastOscillator ? std::string("X_n") : "X_" + std::to_string(oscillator)));
}

std::vector<std::size_t> shownSlots(const SweepDefinition& d, const FigureOptions& options) {
    std::vector<std::size_t> chosen;
    for (std::size_t s : options.shown) {
        if (s < d.oscillators.size()) chosen.push_back(s);
    }
    if (chosen.empty()) {
        for (std::size_t s = 0; s < d.oscillators.size(); ++s) chosen.push_back(s);
    }
    return chosen;
}

ClickToCell::ClickToCell(QObject* parent) : QObject(parent) {
    timer_.setSingleShot(true);
    connect(&timer_, &QTimer::timeout, this, [this] {
        if (pending_ >= 0) emit cellClicked(pending_);
    });
}

void ClickToCell::release(const QPoint& at, std::function<int(const QPoint&)> cellAt) {
    if ((at - pressAt_).manhattanLength() > 4) return;  // a drag pans, it does not open
    pending_ = cellAt(at);
    if (pending_ >= 0) timer_.start(QApplication::doubleClickInterval());
}

SweepPlot::SweepPlot(QWidget* parent) : Figure(parent) {
    connect(&clicks_, &ClickToCell::cellClicked, this, &SweepPlot::cellClicked);
    plotLayout()->insertRow(0);
    title_ = new QCPTextElement(this, QString(), QFont(font().family(), 11, QFont::Bold));
    plotLayout()->addElement(0, 0, title_);
    legend->setVisible(true);
    setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    setMinimumSize(320, 240);
}

void SweepPlot::setResult(const SweepResult* result) {
    result_ = result;
}

void SweepPlot::setOptions(const FigureOptions& options) {
    options_ = options;
}

void SweepPlot::rebuild() {
    clearGraphs();
    title_->setText(QString::fromStdString(typesetSymbols(options_.title)));
    if (result_ == nullptr || result_->definition.axes.empty()) {
        replot();
        return;
    }
    const SweepDefinition& d = result_->definition;
    xAxis->setLabel(QString::fromStdString(sweepAxisLabel(d.axes[0].parameter)));
    yAxis->setLabel(QString::fromStdString(sweepQuantityLabel(options_.quantity)));
    const Qt::PenStyle styles[] = {Qt::SolidLine, Qt::DashLine, Qt::DotLine, Qt::DashDotLine};
    int order = 0;
    for (std::size_t slot : shownSlots(d, options_)) {
        const std::size_t i = d.oscillators[slot];
        QCPGraph* graph = addGraph();
        QPen pen(oscillatorColour(i == kLastOscillator ? d.base.size() : i, d.base.size()));
        pen.setWidthF(1.8);
        pen.setStyle(styles[order++ % 4]);
        graph->setPen(pen);
        graph->setScatterStyle(
            QCPScatterStyle(QCPScatterStyle::ssDisc, pen.color(), pen.color(), 3.5));
        graph->setName(oscillatorName(i));
        QVector<double> x, y;
        for (const SweepCell& cell : result_->cells) {
            x.push_back(cell.values.empty() ? NAN : cell.values[0]);
            y.push_back(cellQuantity(cell, slot, options_.quantity));  // NaN: a gap
        }
        graph->setData(x, y, true);
    }
    yAxis->setScaleType(options_.logY ? QCPAxis::stLogarithmic : QCPAxis::stLinear);
    if (options_.logY) {
        yAxis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
    } else {
        yAxis->setTicker(QSharedPointer<QCPAxisTicker>(new QCPAxisTicker));
    }
    resetView();
    replot();
}

void SweepPlot::resetView() {
    rescaleAxes();
    const std::vector<double>& values = result_ != nullptr && !result_->definition.axes.empty()
                                            ? result_->definition.axes[0].values
                                            : std::vector<double>{};
    if (!values.empty()) {
        const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
        const double pad = *hi > *lo ? 0.02 * (*hi - *lo) : 0.5;
        xAxis->setRange(*lo - pad, *hi + pad);
    }
    const bool shift = options_.quantity == SweepQuantity::DtauMax ||
                       options_.quantity == SweepQuantity::DtauMaxNeighbour;
    if (options_.yMax > options_.yMin)
        yAxis->setRange(options_.yMin, options_.yMax);
    else if (shift)
        yAxis->setRange(0.0, 1.0);  // Δτ_max/T lives on [0, 1)
    else if (!options_.logY) {
        const QCPRange r = yAxis->range();
        yAxis->setRange(std::min(0.0, r.lower), r.upper > 0 ? r.upper * 1.05 : 1.0);
    }
}

int SweepPlot::cellNearest(double x) const {
    if (result_ == nullptr || result_->cells.empty()) return -1;
    int best = -1;
    double distance = INFINITY;
    for (std::size_t k = 0; k < result_->cells.size(); ++k) {
        const double d = std::fabs(result_->cells[k].values.at(0) - x);
        if (d < distance) {
            distance = d;
            best = static_cast<int>(k);
        }
    }
    return best;
}

void SweepPlot::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton) clicks_.press(event->pos());
    QCustomPlot::mousePressEvent(event);
}

void SweepPlot::mouseReleaseEvent(QMouseEvent* event) {
    QCustomPlot::mouseReleaseEvent(event);
    if (event->button() != Qt::LeftButton || !axisRect()->rect().contains(event->pos())) return;
    clicks_.release(event->pos(),
                    [this](const QPoint& at) { return cellNearest(xAxis->pixelToCoord(at.x())); });
}

void SweepPlot::mouseDoubleClickEvent(QMouseEvent* event) {
    QCustomPlot::mouseDoubleClickEvent(event);
    clicks_.doubleClicked();
    resetView();
    replot();
}

}  // namespace chainlab::ui
