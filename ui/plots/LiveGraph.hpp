// The live plots' own QCustomPlot plottables: the same pixels as QCPGraph's and QCPCurve's, drawn
// through the raster engine's batch paths while a run streams.
#pragma once

#include <qcustomplot.h>

namespace chainlab::ui {

// The live plots' graph: QCPGraph, whose non-antialiased drawing (while a run streams) takes
// the raster engine's batch paths for the same pixels. Lines: QCustomPlot draws a solid thin
// line as one integer segment per call, each call setting up the engine's stroker anew; here the
// same segments go in one call (the stroker draws and blends them one by one all the same).
// Opaque squares (the slow flow's θ dots): a square of side s covers the (s + 1)² pixels from the
// floor of its top-left corner, exactly what QPainter's rect with that pen and brush covers,
// and is filled as that integer rect, which the engine blits instead of rasterizing. Any other
// look (antialiased, wide or dashed, a vector export) is QCPGraph's own drawing.
class LiveGraph : public QCPGraph {
  public:
    using QCPGraph::QCPGraph;

  protected:
    void drawLinePlot(QCPPainter* painter, const QVector<QPointF>& lines) const override;
    void drawScatterPlot(QCPPainter* painter, const QVector<QPointF>& scatters,
                         const QCPScatterStyle& style) const override;
};

// The phase portrait's curve: QCPCurve with LiveGraph's batch of thin segments.
class LiveCurve : public QCPCurve {
  public:
    using QCPCurve::QCPCurve;

  protected:
    void drawCurveLine(QCPPainter* painter, const QVector<QPointF>& lines) const override;
};

}  // namespace chainlab::ui
