#include "LyapunovPlot.hpp"

#include <algorithm>
#include <cmath>

#include "Palette.hpp"

namespace chainlab::ui {

QString exponentSymbol(std::size_t k) {
    QString digits = QString::number(k);
    for (QChar& c : digits) c = QChar(0x2080 + (c.unicode() - '0'));
    return QStringLiteral("λ") + digits;
}

LyapunovPlot::LyapunovPlot(QWidget* parent) : Figure(parent) {
    xAxis->setLabel(tr("periods accumulated p"));
    yAxis->setLabel(tr("λₖ (τ⁻¹)"));
    legend->setVisible(true);
    setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    setMinimumSize(320, 220);
    zero_ = new QCPItemStraightLine(this);
    zero_->point1->setCoords(0.0, 0.0);
    zero_->point2->setCoords(1.0, 0.0);
    zero_->setPen(QPen(QColor(120, 120, 120), 1.0, Qt::DashLine));
    xAxis->setRange(0.0, 1.0);
    yAxis->setRange(-1.0, 1.0);
    applyStyle();
}

void LyapunovPlot::applyStyle() {
    // The sizes of the other plots (PlotBase), normal and presentation.
    applyHouseFonts();
    const double width = lineScale();
    for (int g = 0; g < graphCount(); ++g) {
        QPen pen = graph(g)->pen();
        pen.setWidthF(1.6 * width);
        graph(g)->setPen(pen);
    }
}

void LyapunovPlot::clear() {
    clearGraphs();
    resetView();
    replot();
}

void LyapunovPlot::setResult(const LyapunovResult& result) {
    clearGraphs();
    const std::size_t m = result.convergence.size();
    for (std::size_t k = 0; k < m; ++k) {
        const std::vector<double>& series = result.convergence[k];
        QVector<double> p(static_cast<int>(series.size())), value(static_cast<int>(series.size()));
        for (std::size_t j = 0; j < series.size(); ++j) {
            p[static_cast<int>(j)] = double(j + 1);
            value[static_cast<int>(j)] = series[j];
        }
        QCPGraph* graph = addGraph();
        QPen pen(oscillatorColour(k + 1, m));
        pen.setWidthF(presentation() ? 3.2 : 1.6);
        graph->setPen(pen);
        graph->setName(exponentSymbol(k + 1));
        graph->setData(p, value, true);
    }
    resetView();
    replot();
}

void LyapunovPlot::resetView() {
    // The first periods' estimates are far from the limit; the range follows the last 90 % of
    // each curve and always shows λ = 0.
    double lo = 0.0, hi = 0.0, pMax = 1.0;
    for (int g = 0; g < graphCount(); ++g) {
        const QSharedPointer<QCPGraphDataContainer> data = graph(g)->data();
        const int n = data->size();
        for (int j = n / 10; j < n; ++j) {
            const double v = data->at(j)->value;
            if (!std::isfinite(v)) continue;
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        if (n > 0) pMax = std::max(pMax, data->at(n - 1)->key);
    }
    const double pad = hi > lo ? 0.08 * (hi - lo) : 0.1;
    xAxis->setRange(0.0, pMax);
    yAxis->setRange(lo - pad, hi + pad);
}

void LyapunovPlot::mouseDoubleClickEvent(QMouseEvent* event) {
    QCustomPlot::mouseDoubleClickEvent(event);
    resetView();
    replot();
}

}  // namespace chainlab::ui
