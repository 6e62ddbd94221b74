#include "SpaceTimeLayer.hpp"

#include <algorithm>
#include <cmath>

namespace chainlab::ui {

SpaceTimeLayer::SpaceTimeLayer(QCustomPlot& plot, QCPAxisRect* rect, int row, int column)
    : map_(new QCPColorMap(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft))),
      scale_(new QCPColorScale(&plot)) {
    plot.plotLayout()->addElement(row, column + 1, scale_);
    scale_->setType(QCPAxis::atRight);
    scale_->axis()->setLabel(QStringLiteral("Xᵢ"));
    map_->setColorScale(scale_);
    // Blue below zero, white at rest, red above: the sign of a wave's crest reads at a glance.
    QCPColorGradient gradient;
    gradient.clearColorStops();
    gradient.setColorStopAt(0.0, QColor(33, 102, 172));
    gradient.setColorStopAt(0.25, QColor(103, 169, 207));
    gradient.setColorStopAt(0.5, QColor(247, 247, 247));
    gradient.setColorStopAt(0.75, QColor(239, 138, 98));
    gradient.setColorStopAt(1.0, QColor(178, 24, 43));
    gradient.setColorInterpolation(QCPColorGradient::ciRGB);
    gradient.setNanHandling(QCPColorGradient::nhTransparent);
    map_->setGradient(gradient);
    map_->setInterpolate(false);
    map_->setTightBoundary(true);
    auto* margins = new QCPMarginGroup(&plot);
    rect->setMarginGroup(QCP::msBottom | QCP::msTop, margins);
    scale_->setMarginGroup(QCP::msBottom | QCP::msTop, margins);
}

void SpaceTimeLayer::clear() {
    map_->data()->clear();
    largest_ = 0.0;
}

void SpaceTimeLayer::show(const std::deque<SpaceTimeColumn>& columns, std::size_t n) {
    if (columns.empty() || n == 0) {
        clear();
        return;
    }
    const int keys = static_cast<int>(columns.size());
    const int bins = static_cast<int>(columns.front().X.size());
    // Cell centres: a column's mid-time, a bin's mean oscillator number (1-based).
    const double tauFirst = 0.5 * (columns.front().tauFrom + columns.front().tauTo);
    const double tauLast = 0.5 * (columns.back().tauFrom + columns.back().tauTo);
    const auto binCentre = [&](int b) {
        const auto count = static_cast<std::size_t>(bins);
        const double first = double(oscillatorBinFirst(n, count, static_cast<std::size_t>(b)));
        const double end = double(oscillatorBinFirst(n, count, static_cast<std::size_t>(b) + 1));
        return 0.5 * (first + end - 1.0) + 1.0;
    };
    auto* data = map_->data();
    data->setSize(keys, bins);
    data->setRange(QCPRange(tauFirst, keys > 1 ? tauLast : tauFirst + 1e-9),
                   QCPRange(binCentre(0), bins > 1 ? binCentre(bins - 1) : binCentre(0) + 1e-9));
    largest_ = 0.0;
    for (int k = 0; k < keys; ++k) {
        const std::vector<double>& X = columns[static_cast<std::size_t>(k)].X;
        for (int b = 0; b < bins && b < static_cast<int>(X.size()); ++b) {
            const double x = X[static_cast<std::size_t>(b)];
            data->setCell(k, b, x);
            if (std::isfinite(x)) largest_ = std::max(largest_, std::fabs(x));
        }
    }
    const double range = largest_ > 0 ? largest_ : 1.0;
    map_->setDataRange(QCPRange(-range, range));
}

}  // namespace chainlab::ui
