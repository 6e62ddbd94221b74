#include "FrictionLawPlot.hpp"

#include <cmath>

namespace chainlab::ui {

FrictionLawPlot::FrictionLawPlot(QWidget* parent) : Figure(parent) {
    setMinimumHeight(110);
    QFont f = font();
    f.setPointSizeF(7.5);
    xAxis->setTickLabelFont(f);
    yAxis->setTickLabelFont(f);
    xAxis->setLabelFont(f);
    yAxis->setLabelFont(f);
    xAxis->setLabel(QStringLiteral("X'"));
    yAxis->setLabel(QStringLiteral("f(X')"));
    addGraph();
    graph(0)->setPen(QPen(QColor(150, 150, 150), 1.0, Qt::DashLine));
    graph(0)->setName(QStringLiteral("−μ sgn X'"));
    addGraph();
    graph(1)->setPen(QPen(QColor(213, 94, 0), 1.6));
    graph(1)->setName(QStringLiteral("−(2μ/π) arctan ηX'"));
    legend->setVisible(true);
    legend->setFont(f);
    legend->setBrush(QColor(255, 255, 255, 200));
    axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
    setToolTip(
        tr("Eq. 43: the smoothed dry friction −(2μ/π)·arctan(η·X') against the Coulomb "
           "law −μ·sgn(X') (the paper's Fig. 15). Larger η: a sharper switch, a stiffer "
           "system."));
    setLaw(0.05, 1e5, 1.0);
}

void FrictionLawPlot::setLaw(double mu, double eta, double velocityRange) {
    if (!(velocityRange > 0.0) || !std::isfinite(velocityRange)) velocityRange = 1.0;
    if (!std::isfinite(mu)) mu = 0.0;
    if (!std::isfinite(eta) || eta <= 0.0) eta = 1.0;
    // Show the smoothing: zoom onto a few widths 1/η unless the range is narrower already.
    const double width = std::min(velocityRange, 8.0 / eta * 4.0);
    const int points = 401;
    QVector<double> v(points), coulomb(points), smooth(points);
    for (int k = 0; k < points; ++k) {
        v[k] = -width + 2.0 * width * k / (points - 1);
        coulomb[k] = v[k] > 0 ? -mu : (v[k] < 0 ? mu : 0.0);
        smooth[k] = -(2.0 * mu / M_PI) * std::atan(eta * v[k]);
    }
    graph(0)->setData(v, coulomb, true);
    graph(1)->setData(v, smooth, true);
    xAxis->setRange(-width, width);
    const double m = std::max(std::abs(mu), 1e-9);
    yAxis->setRange(-1.3 * m, 1.3 * m);
    replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace chainlab::ui
