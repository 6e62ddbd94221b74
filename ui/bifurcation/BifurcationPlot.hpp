// The bifurcation diagram: the section points X_i of every cell against the swept parameter,
// as dots, one graph per chosen oscillator and direction. The directions are told apart by
// colour (up and down, two Okabe–Ito colours of the Palette) and mark (up open and larger, down
// filled inside it, so both show where the branches agree), the oscillators by the mark's shape:
// the hysteresis loop between the two jumps shows as two colours side by side.
// Hovering over a dot names its cell (value, direction, response class); clicking one reports
// the cell (ClickToCell: a drag pans, a double-click resets the view).
#pragma once

#include <qcustomplot.h>

#include "SweepPlot.hpp"
#include "chainlab/bifurcation.hpp"

namespace chainlab::ui {

QColor directionColour(SweepDirection direction);
// "Bifurcation diagram over Ω, n = 3", with a0 (and Ω unless swept) of the base scenario.
std::string bifurcationFigureTitle(const BifurcationDefinition& definition);

class BifurcationPlot : public QCustomPlot {
    Q_OBJECT
  public:
    explicit BifurcationPlot(QWidget* parent = nullptr);

    // The result is read, not copied, on every rebuild(); it must outlive the plot's use of it.
    void setResult(const BifurcationResult* result);
    // Re-reads every cell and redraws; the view is reset unless the user has zoomed or panned.
    void rebuild();
    QString titleText() const { return title_->text(); }
    // The next rebuild fits the view to the data again (a new run, a loaded result).
    void forgetUserView() { userView_ = false; }

    // Cells are numbered up first, then down: index c of upCells, or up.size() + c of downCells.
    const BifurcationCell* cell(int index) const;
    // The cell of the dot nearest to a pixel of the plot, −1 when none is within `radius` px.
    int cellAt(const QPointF& pixel, double radius = 12.0) const;
    // What the tooltip of a cell says: "Ω = 1.128, up: period-1".
    QString cellDescription(int index) const;
    // The pixel of point k of oscillator slot j of a cell (for tests and tooltips).
    QPointF pointPixel(int index, std::size_t slot, std::size_t k) const;

  signals:
    void cellClicked(int index);

  protected:
    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

  private:
    const BifurcationResult* result_ = nullptr;
    QCPTextElement* title_ = nullptr;
    ClickToCell clicks_;
    bool userView_ = false;
    QPoint pressAt_;
    void resetView();
};

}  // namespace chainlab::ui
