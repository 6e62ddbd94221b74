// Line plot of a 1-D sweep (Figs. 9–11, 14, 16, 18): one graph per chosen oscillator, in the
// oscillator's colour (Palette) and, as in the paper, solid / dashed / dotted in turn, of the
// chosen quantity (Δτ_max/T, r_max, ΔX_i, ...) against the swept parameter. Cells not computed
// (pending, failed) leave gaps. Clicking a point reports its cell.
#pragma once

#include "plots/Figure.hpp"

#include <QTimer>
#include <functional>

#include "SweepFigures.hpp"

namespace chainlab::ui {

// A click (no drag) opens a cell, after the double-click interval so that a double-click (reset
// the view, UI.md) does not open one too.
class ClickToCell : public QObject {
    Q_OBJECT
  public:
    explicit ClickToCell(QObject* parent = nullptr);
    void press(const QPoint& at) { pressAt_ = at; }
    // Schedules the cell under `at` when the release ends a click; cellAt maps pixels to cells.
    void release(const QPoint& at, std::function<int(const QPoint&)> cellAt);
    void doubleClicked() { timer_.stop(); }

  signals:
    void cellClicked(int index);

  private:
    QPoint pressAt_;
    QTimer timer_;
    int pending_ = -1;
};

class SweepPlot : public Figure {
    Q_OBJECT
  public:
    explicit SweepPlot(QWidget* parent = nullptr);

    // The result is read, not copied, on every rebuild(); it must outlive the plot's use of it.
    void setResult(const SweepResult* result);
    void setOptions(const FigureOptions& options);
    const FigureOptions& options() const { return options_; }
    QString titleText() const { return title_->text(); }  // as drawn, typeset
    // Re-reads every cell (cheap: one point per cell) and redraws.
    void rebuild();
    // The cell nearest to x on the swept axis, −1 without cells.
    int cellNearest(double x) const;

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
    ClickToCell clicks_;
    void resetView();
};

// Labels shared by the plots: "X₃", or "Xₙ" for the last oscillator of a swept n.
QString oscillatorName(std::size_t oscillator);
// The slots a figure shows: options.shown or all of the definition's oscillators.
std::vector<std::size_t> shownSlots(const SweepDefinition& definition,
                                    const FigureOptions& options);
// Saves a figure of options.width × options.height (savePlotFigure: PNG, PDF or SVG by the
// file's extension), atomically (no partial file).
bool saveFigure(QCustomPlot& plot, const FigureOptions& options, const std::string& path,
                std::string* error);

}  // namespace chainlab::ui
