// A titled figure whose marks stand for items (a diagram's cells, a branch's points): hovering
// over a mark names its item, clicking it reports the item, a drag pans and the wheel zooms
// (both keep the user's view while data streams in), a double-click returns to the full view.
// Subclasses say which item is under a pixel, how to name it and what the full view is.
#pragma once

#include "plots/Figure.hpp"

#include "SweepPlot.hpp"

namespace chainlab::ui {

class ClickablePlot : public Figure {
    Q_OBJECT
  public:
    explicit ClickablePlot(QWidget* parent = nullptr);

    QString titleText() const { return title_->text(); }
    // The next rebuild fits the view to the data again (a new run, a loaded result).
    void forgetUserView() { userView_ = false; }

  signals:
    void itemClicked(int index);

  protected:
    // The item of the mark nearest to a pixel, −1 when none is near enough.
    virtual int itemAt(const QPointF& pixel) const = 0;
    virtual QString itemDescription(int index) const = 0;
    virtual void resetView() = 0;

    QCPTextElement* title() const { return title_; }
    bool userView() const { return userView_; }

    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

  private:
    QCPTextElement* title_ = nullptr;
    ClickToCell clicks_;
    bool userView_ = false;
    QPoint pressAt_;
};

}  // namespace chainlab::ui
