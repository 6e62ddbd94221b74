#include "MultiplierPlot.hpp"

#include <algorithm>
#include <cmath>

#include "Palette.hpp"

namespace chainlab::ui {

MultiplierPlot::MultiplierPlot(QWidget* parent) : Figure(parent) {
    plotLayout()->insertRow(0);
    caption_ = new QCPTextElement(this, QString(), QFont(font().family(), 9));
    plotLayout()->addElement(0, 0, caption_);
    setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    setMinimumSize(200, 200);
    clearSpectrum(tr("Click a branch point for its spectrum"));
}

void MultiplierPlot::clearSpectrum(const QString& caption) {
    values_.clear();
    caption_->setText(caption);
    redraw();
}

void MultiplierPlot::setSpectrum(Kind kind, const std::vector<std::complex<double>>& values,
                                 const QString& caption) {
    kind_ = kind;
    values_ = values;
    caption_->setText(caption);
    redraw();
}

void MultiplierPlot::redraw() {
    clearPlottables();
    const bool circle = kind_ == Kind::Multipliers;
    xAxis->setLabel(circle ? tr("Re μ") : tr("Re λ"));
    yAxis->setLabel(circle ? tr("Im μ") : tr("Im λ"));
    // The stability boundary: the unit circle, or the imaginary axis.
    auto* boundary = new QCPCurve(xAxis, yAxis);
    boundary->setPen(QPen(QColor(120, 120, 120), 1.2, Qt::DashLine));
    double extent = circle ? 1.0 : 0.0;
    for (const auto& v : values_)
        extent = std::max({extent, std::fabs(v.real()), std::fabs(v.imag())});
    extent = extent > 0 ? 1.15 * extent : 1.0;
    QVector<double> bx, by;
    if (circle) {
        for (int k = 0; k <= 180; ++k) {
            const double t = 2 * M_PI * k / 180;
            bx.push_back(std::cos(t));
            by.push_back(std::sin(t));
        }
    } else {
        bx = {0.0, 0.0};
        by = {-extent, extent};
    }
    boundary->setData(bx, by);
    QCPGraph* points = addGraph();
    points->setLineStyle(QCPGraph::lsNone);
    const QColor colour = oscillatorColour(2, 8);
    points->setScatterStyle(
        QCPScatterStyle(QCPScatterStyle::ssCross, QPen(colour, 2.0), Qt::NoBrush, 10));
    QVector<double> x, y;
    for (const auto& v : values_) {
        x.push_back(v.real());
        y.push_back(v.imag());
    }
    points->setData(x, y);
    xAxis->setRange(-extent, extent);
    yAxis->setRange(-extent, extent);
    replot();
}

}  // namespace chainlab::ui
