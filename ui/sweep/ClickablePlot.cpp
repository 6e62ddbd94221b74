#include "ClickablePlot.hpp"

#include <QToolTip>

namespace chainlab::ui {

ClickablePlot::ClickablePlot(QWidget* parent) : Figure(parent) {
    connect(&clicks_, &ClickToCell::cellClicked, this, &ClickablePlot::itemClicked);
    plotLayout()->insertRow(0);
    title_ = new QCPTextElement(this, QString(), QFont(font().family(), 11, QFont::Bold));
    plotLayout()->addElement(0, 0, title_);
    legend->setVisible(true);
    setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    setMouseTracking(true);
    setMinimumSize(320, 240);
}

void ClickablePlot::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton) {
        clicks_.press(event->pos());
        pressAt_ = event->pos();
    }
    QCustomPlot::mousePressEvent(event);
}

void ClickablePlot::mouseReleaseEvent(QMouseEvent* event) {
    QCustomPlot::mouseReleaseEvent(event);
    if (event->button() != Qt::LeftButton) return;
    if ((event->pos() - pressAt_).manhattanLength() > 4) userView_ = true;
    if (!axisRect()->rect().contains(event->pos())) return;
    clicks_.release(event->pos(), [this](const QPoint& at) { return itemAt(QPointF(at)); });
}

void ClickablePlot::mouseMoveEvent(QMouseEvent* event) {
    QCustomPlot::mouseMoveEvent(event);
    if (event->buttons() != Qt::NoButton) return;
    const int index = itemAt(event->position());
    if (index >= 0)
        QToolTip::showText(event->globalPosition().toPoint(), itemDescription(index), this);
    else
        QToolTip::hideText();
}

void ClickablePlot::wheelEvent(QWheelEvent* event) {
    userView_ = true;
    QCustomPlot::wheelEvent(event);
}

void ClickablePlot::mouseDoubleClickEvent(QMouseEvent* event) {
    QCustomPlot::mouseDoubleClickEvent(event);
    clicks_.doubleClicked();
    userView_ = false;
    resetView();
    replot();
}

}  // namespace chainlab::ui
