// The bifurcation diagram: the section points X_i of every cell against the swept parameter,
// as dots, one graph per chosen oscillator and direction. The directions are told apart by
// colour (up and down, two Okabe–Ito colours of the Palette) and mark (up open and larger, down
// filled inside it, so both show where the branches agree), the oscillators by the mark's shape:
// the hysteresis loop between the two jumps shows as two colours side by side.
// Hovering over a dot names its cell (value, direction, response class); clicking one reports
// the cell (ClickToCell: a drag pans, a double-click resets the view).
#pragma once

#include <qcustomplot.h>

#include "ClickablePlot.hpp"
#include "chainlab/batch/bifurcation.hpp"

namespace chainlab::ui {

QColor directionColour(SweepDirection direction);
// "Bifurcation diagram over Ω, n = 3", with a0 (and Ω unless swept) of the base scenario.
std::string bifurcationFigureTitle(const BifurcationDefinition& definition);

class BifurcationPlot : public ClickablePlot {
    Q_OBJECT
  public:
    explicit BifurcationPlot(QWidget* parent = nullptr);

    // The result is read, not copied, on every rebuild(); it must outlive the plot's use of it.
    void setResult(const BifurcationResult* result);
    // Re-reads every cell and redraws; the view is reset unless the user has zoomed or panned.
    void rebuild();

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
    int itemAt(const QPointF& pixel) const override { return cellAt(pixel); }
    QString itemDescription(int index) const override { return cellDescription(index); }
    void resetView() override;

  private:
    const BifurcationResult* result_ = nullptr;
};

}  // namespace chainlab::ui
