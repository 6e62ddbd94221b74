// Colour map of a 2-D sweep (Fig. 13): a QCPColorMap of the chosen quantity of one oscillator
// over the (x, y) grid, with its colour scale and quantity always shown. Δτ_max/T uses the
// cyclic phase map of the Palette (0 ≡ 1: in-phase at both ends, anti-phase opposite), r_max
// and ranges viridis. When one axis is Ω, the anti-phase prediction Ω(x) of Eq. 35 (Eq. 29 mean
// for non-uniform chains) is drawn over it. Clicking a cell reports it.
#pragma once

#include "plots/Figure.hpp"

#include "SweepPlot.hpp"

namespace chainlab::ui {

class MapPlot : public Figure {
    Q_OBJECT
  public:
    explicit MapPlot(QWidget* parent = nullptr);

    void setResult(const SweepResult* result);  // read on rebuild(); must outlive its use
    void setOptions(const FigureOptions& options);
    const FigureOptions& options() const { return options_; }
    void rebuild();

    // The cell under plot coordinates (x, y), −1 outside the grid.
    int cellAt(double x, double y) const;
    // The Eq. 35 overlay (empty when neither axis is Ω): points (x, y) in plot coordinates.
    QVector<QPointF> predictionCurve() const;
    QCPColorMap* colorMap() const { return map_; }
    QCPColorScale* colorScale() const { return scale_; }
    QString titleText() const { return title_->text(); }  // as drawn, typeset
    QString predictionName() const { return prediction_->name(); }

  signals:
    void cellClicked(int index);

  protected:
    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;

  private:
    const SweepResult* result_ = nullptr;
    FigureOptions options_;
    QCPTextElement* title_ = nullptr;
    QCPColorMap* map_ = nullptr;
    QCPColorScale* scale_ = nullptr;
    QCPCurve* prediction_ = nullptr;
    ClickToCell clicks_;
    void resetView();
};

}  // namespace chainlab::ui
