#include "PlotBase.hpp"

#include <algorithm>
#include <cmath>

namespace chainlab::ui {

QString oscillatorLabel(std::size_t i) {
    static const QChar subscripts[10] = {QChar(0x2080), QChar(0x2081), QChar(0x2082), QChar(0x2083),
                                         QChar(0x2084), QChar(0x2085), QChar(0x2086), QChar(0x2087),
                                         QChar(0x2088), QChar(0x2089)};
    QString name = QStringLiteral("X");
    for (QChar digit : QString::number(static_cast<qulonglong>(i)))
        name += subscripts[digit.unicode() - '0'];
    return name;
}

PlotBase::PlotBase(const QString& title, QWidget* parent) : Figure(title, parent) {
    setObjectName(title);
    setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    setNoAntialiasingOnDrag(true);
    // Solid thin lines through QPainter's fast polyline path.
    setPlottingHint(QCP::phFastPolylines, true);
    // A replot draws the buffers and leaves the widget's paint to the window's next paint
    // event (QCustomPlot's default repaints at once): a live frame's draw step then holds the
    // GUI thread for the replot alone, and the frame's views reach the screen in one flush.
    setPlottingHint(QCP::phImmediateRefresh, false);
    // QCustomPlot gives its overlay layer (selection rects, which these plots do not use) a
    // buffer of its own: an empty full-size image cleared at every replot and blended at every
    // paint. Shared with the other layers, it costs nothing and changes no pixel.
    if (QCPLayer* overlay = layer(QStringLiteral("overlay"))) overlay->setMode(QCPLayer::lmLogical);
    setMinimumSize(320, 220);
    // Any wheel or drag hands the view to the user until "reset view".
    connect(this, &QCustomPlot::mouseWheel, this, [this] { userView_ = true; });
    connect(this, &QCustomPlot::mouseMove, this, [this](QMouseEvent* e) {
        if (e->buttons() & Qt::LeftButton) userView_ = true;
    });
    // Any replot, whoever asked for it, draws what a staged refresh left pending.
    connect(this, &QCustomPlot::beforeReplot, this, [this] { replotPending_ = false; });
    applyFonts();
}

void PlotBase::requestReplot() {
    applyCurveLook();  // curves made by this refresh
    if (staged_)
        replotPending_ = true;
    else
        replot(QCustomPlot::rpQueuedReplot);
}

PlotBase::TraceChange PlotBase::traceChange(const TraceStore& store,
                                            const std::vector<std::size_t>& chosen) {
    const bool chosenChanged = !chosenDrawn_ || chosen != drawnChosen_;
    if (!chosenChanged && store.revision() == drawnRevision_) return TraceChange::None;
    drawnRevision_ = store.revision();
    if (!chosenChanged) return TraceChange::Data;
    drawnChosen_ = chosen;
    chosenDrawn_ = true;
    return TraceChange::Chosen;
}

void PlotBase::refresh(const PlotContext& context) {
    Refresh r{context, context.chosen, TraceChange::None};
    if (r.chosen.size() > maxShown_) r.chosen.resize(maxShown_);
    if (context.store) r.change = traceChange(*context.store, r.chosen);
    if (skipUnchangedTrace_ && r.change == TraceChange::None) return;
    if (updateFrom(r)) requestReplot();
}

void PlotBase::forgetDrawn(bool chosenToo) {
    drawnRevision_ = ~0ull;
    if (chosenToo) chosenDrawn_ = false;
}

void PlotBase::styleAxes(QCPAxisRect* rect, const QString& xLabel, const QString& yLabel) {
    rect->axis(QCPAxis::atBottom)->setLabel(xLabel);
    rect->axis(QCPAxis::atLeft)->setLabel(yLabel);
    rect->setRangeDrag(Qt::Horizontal | Qt::Vertical);
    rect->setRangeZoom(Qt::Horizontal | Qt::Vertical);
}

QPen PlotBase::curvePen(const QColor& colour, double width, Qt::PenStyle style) const {
    // Widths above 1 px go through the stroker, far slower: thin lines unless presenting.
    QPen pen(colour, presentation() ? 2.0 * width : std::min(width, 1.0), style);
    pen.setCosmetic(true);
    return pen;
}

void PlotBase::autoRange() {
    if (userView_) return;
    rescaleAxes(true);
    for (QCPAxisRect* rect : axisRects()) {
        for (QCPAxis* axis : rect->axes()) {
            QCPRange r = axis->range();
            if (axis->scaleType() == QCPAxis::stLogarithmic) continue;
            if (r.size() <= 0.0) r = QCPRange(r.lower - 0.5, r.upper + 0.5);
            // A little air above and below the curves.
            if (axis->orientation() == Qt::Vertical) {
                const double pad = 0.05 * r.size();
                r = QCPRange(r.lower - pad, r.upper + pad);
            }
            axis->setRange(r);
        }
    }
}

void PlotBase::resetView() {
    userView_ = false;
    autoRange();
    replot();
    emit viewReset();
}

void PlotBase::mouseDoubleClickEvent(QMouseEvent* event) {
    QCustomPlot::mouseDoubleClickEvent(event);
    resetView();
}

void PlotBase::setLive(bool live) {
    if (live_ && !live) forgetDrawn(false);
    live_ = live;
    applyCurveLook();
}

void PlotBase::applyCurveLook() {
    const bool streaming = streamingLook();
    setNotAntialiasedElements(streaming ? QCP::aePlottables : QCP::aeNone);
    // The curve's own width, and the width this function last gave it: a pen set since (a new
    // curve, a restyled one) brings a new own width.
    static const char* const kOwnWidth = "chainlabOwnPenWidth";
    static const char* const kGivenWidth = "chainlabGivenPenWidth";
    for (int k = 0; k < plottableCount(); ++k) {
        QCPAbstractPlottable* p = plottable(k);
        QPen pen = p->pen();
        const QVariant given = p->property(kGivenWidth);
        if (!given.isValid() || given.toDouble() != pen.widthF())
            p->setProperty(kOwnWidth, pen.widthF());
        const double own = p->property(kOwnWidth).toDouble();
        const double width = streaming && !presentation() ? std::min(1.0, own) : own;
        p->setProperty(kGivenWidth, width);
        if (pen.widthF() != width) {
            pen.setWidthF(width);
            p->setPen(pen);
        }
        if (auto* dots = dynamic_cast<LiveGraph*>(p)) dots->setAntialiasedScatters(!streaming);
    }
}

void PlotBase::beginExport() {
    exporting_ = true;
    applyCurveLook();
}

void PlotBase::endExport() {
    exporting_ = false;
    applyCurveLook();
}

void PlotBase::addMarkers(QCPAxisRect* rect, const std::vector<LiveMarker>& markers, bool labels) {
    for (QCPAbstractItem* item : markerItems_) removeItem(item);
    markerItems_.clear();
    QCPAxis* x = rect->axis(QCPAxis::atBottom);
    QCPAxis* y = rect->axis(QCPAxis::atLeft);
    for (const LiveMarker& m : markers) {
        auto* line = new QCPItemStraightLine(this);
        line->setClipAxisRect(rect);
        line->point1->setAxes(x, y);
        line->point2->setAxes(x, y);
        line->point1->setCoords(m.tau, 0.0);
        line->point2->setCoords(m.tau, 1.0);
        line->setPen(QPen(QColor(200, 40, 40, 160), lineScale(), Qt::DashDotLine));
        markerItems_.push_back(line);
        if (!labels) continue;
        auto* text = new QCPItemText(this);
        text->setClipAxisRect(rect);
        text->position->setAxes(x, y);
        text->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
        text->position->setAxisRect(rect);
        text->position->setCoords(m.tau, 0.02);
        text->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
        text->setText(QStringLiteral(" %1 (τ = %2)").arg(m.what).arg(m.tau, 0, 'g', 6));
        text->setColor(QColor(200, 40, 40));
        markerItems_.push_back(text);
    }
}

}  // namespace chainlab::ui
