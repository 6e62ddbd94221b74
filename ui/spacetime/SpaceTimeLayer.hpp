// X_i(τ) as a colour map on a QCustomPlot axis rect: τ on the key axis, the oscillator i on the
// value axis, a diverging colour scale symmetric about X = 0 beside it. Fed with the columns of
// a SpaceTimeAccumulator (already decimated to at most the pixels shown).
#pragma once

#include <qcustomplot.h>

#include <deque>

#include "chainlab/analyse/spacetime.hpp"

namespace chainlab::ui {

class SpaceTimeLayer {
  public:
    // The map on rect's bottom and left axes, its colour scale in a new column of the plot's
    // layout, right of the rect at (row, column).
    SpaceTimeLayer(QCustomPlot& plot, QCPAxisRect* rect, int row, int column);

    // Replaces the picture; the colour range is ±max|X| of the columns (±1 when all are 0).
    void show(const std::deque<SpaceTimeColumn>& columns, std::size_t n);
    void clear();

    QCPColorMap* map() const { return map_; }
    QCPColorScale* scale() const { return scale_; }
    double largest() const { return largest_; }  // max |X| shown

  private:
    QCPColorMap* map_;
    QCPColorScale* scale_;
    double largest_ = 0.0;
};

}  // namespace chainlab::ui
