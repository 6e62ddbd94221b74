#include "LiveGraph.hpp"

#include <cmath>

namespace chainlab::ui {

namespace {

// The raster engine untransformed: where the batch paths give QCustomPlot's pixels.
bool rasterUntransformed(const QCPPainter* painter) {
    return painter->transform().type() == QTransform::TxNone &&
           painter->compositionMode() == QPainter::CompositionMode_SourceOver &&
           !painter->modes().testFlag(QCPPainter::pmVectorized) &&
           painter->paintEngine() != nullptr &&
           painter->paintEngine()->type() == QPaintEngine::Raster;
}

// QCPAbstractPlottable1D::drawPolyline of a plottable's `lines` in one batch, when the pen and the
// painter give the same pixels that way (see LiveGraph); false when they do not (nothing drawn).
bool drawThinSegments(QCPPainter* painter, const QCustomPlot* plot, const QVector<QPointF>& lines) {
    // QCustomPlot's own reduction of a one-pixel pen to a cosmetic one.
    QPen pen = painter->pen();
    if (!painter->modes().testFlag(QCPPainter::pmVectorized) && qFuzzyCompare(pen.widthF(), 1.0))
        pen.setWidth(0);
    const bool batch = !painter->antialiasing() && pen.style() == Qt::SolidLine &&
                       pen.widthF() <= 1.0 && pen.brush().style() == Qt::SolidPattern &&
                       plot->plottingHints().testFlag(QCP::phFastPolylines) &&
                       !painter->modes().testFlag(QCPPainter::pmNoCaching) &&
                       rasterUntransformed(painter);
    if (!batch) return false;
    painter->setPen(pen);
    // drawPolyline's segments: from the first point with both coordinates, each point to the
    // next, a NaN breaking the line; each segment rounded to whole pixels as QCPPainter::drawLine
    // rounds it without antialiasing.
    const auto isNan = [](const QPointF& p) { return qIsNaN(p.x()) || qIsNaN(p.y()); };
    QVector<QLine> segments;
    segments.reserve(lines.size());
    int i = 0;
    while (i < lines.size() && isNan(lines.at(i))) ++i;
    ++i;
    bool lastIsNan = false;
    for (; i < lines.size(); ++i) {
        if (!isNan(lines.at(i))) {
            if (!lastIsNan)
                segments.push_back(QLineF(lines.at(i - 1), lines.at(i)).toLine());
            else
                lastIsNan = false;
        } else {
            lastIsNan = true;
        }
    }
    painter->drawLines(segments.constData(), static_cast<int>(segments.size()));
    return true;
}

}  // namespace

void LiveGraph::drawLinePlot(QCPPainter* painter, const QVector<QPointF>& lines) const {
    if (painter->pen().style() == Qt::NoPen || painter->pen().color().alpha() == 0) return;
    applyDefaultAntialiasingHint(painter);
    if (!drawThinSegments(painter, mParentPlot, lines)) QCPGraph::drawLinePlot(painter, lines);
}

void LiveCurve::drawCurveLine(QCPPainter* painter, const QVector<QPointF>& lines) const {
    if (painter->pen().style() == Qt::NoPen || painter->pen().color().alpha() == 0) return;
    applyDefaultAntialiasingHint(painter);
    if (!drawThinSegments(painter, mParentPlot, lines)) QCPCurve::drawCurveLine(painter, lines);
}

void LiveGraph::drawScatterPlot(QCPPainter* painter, const QVector<QPointF>& scatters,
                                const QCPScatterStyle& style) const {
    applyScattersAntialiasingHint(painter);
    style.applyTo(painter, mPen);
    const QPen pen = painter->pen();
    const QBrush brush = painter->brush();
    const double size = style.size();
    // The conditions of the pixel rule above: a one-pixel solid pen of the brush's opaque
    // colour on the raster engine, untransformed, over the default composition.
    const bool blit = !painter->antialiasing() && style.shape() == QCPScatterStyle::ssSquare &&
                      size >= 1.0 && size == std::floor(size) && pen.style() == Qt::SolidLine &&
                      pen.widthF() <= 1.0 && pen.brush().style() == Qt::SolidPattern &&
                      brush.style() == Qt::SolidPattern && pen.color() == brush.color() &&
                      brush.color().alpha() == 255 && rasterUntransformed(painter);
    if (!blit) {
        QCPGraph::drawScatterPlot(painter, scatters, style);
        return;
    }
    const double half = size / 2.0;
    const int side = static_cast<int>(size) + 1;
    const QColor colour = brush.color();
    for (const QPointF& p : scatters) {
        if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
        painter->fillRect(QRect(static_cast<int>(std::floor(p.x() - half)),
                                static_cast<int>(std::floor(p.y() - half)), side, side),
                          colour);
    }
}

}  // namespace chainlab::ui
