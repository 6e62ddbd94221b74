// A map of classes over a grid of two values (the basins of attraction, the number of
// coexisting attractors): one flat colour per class, a legend of the classes with their cell
// counts, and the cells on a class boundary (a 4-neighbour in another class) marked. Clicking a
// cell reports it.
#pragma once

#include <QColor>
#include <QString>
#include "plots/Figure.hpp"

#include <vector>

#include "SweepPlot.hpp"

namespace chainlab::ui {

struct MapCategory {
    QString name;  // the legend's text
    QColor colour;
};

struct CategoricalGrid {
    QString title, xLabel, yLabel;
    std::vector<double> xs, ys;
    std::vector<int> category;  // per cell ix + nx·iy: an index into categories, −1 none (grey)
    std::vector<MapCategory> categories;
    bool markBoundary = true;
};

// Whether cell `index` has a 4-neighbour of another category (cells of none, −1, not counted).
bool onCategoryBoundary(const CategoricalGrid& grid, std::size_t index);

// The colour of class k of a map: the Okabe–Ito hues for the first, then viridis.
QColor categoryColour(std::size_t k);

class CategoricalMapPlot : public Figure {
    Q_OBJECT
  public:
    explicit CategoricalMapPlot(QWidget* parent = nullptr);

    void setGrid(CategoricalGrid grid);
    const CategoricalGrid& grid() const { return grid_; }
    int cellAt(double x, double y) const;  // −1 outside the grid
    QCPColorMap* colorMap() const { return map_; }
    QCPGraph* boundaryGraph() const { return boundary_; }
    QString titleText() const { return title_->text(); }

  signals:
    void cellClicked(int index);

  protected:
    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;

  private:
    void rebuild();
    void resetView();
    CategoricalGrid grid_;
    QCPTextElement* title_ = nullptr;
    QCPColorMap* map_ = nullptr;
    QCPGraph* boundary_ = nullptr;
    std::vector<QCPGraph*> keys_;  // legend entries, one per category
    ClickToCell clicks_;
};

}  // namespace chainlab::ui
