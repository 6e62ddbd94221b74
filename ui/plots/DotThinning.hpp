#pragma once

#include <QVector>

namespace chainlab::ui {

// Scatter dots `cellPx` wide in an axis rect of widthPx × heightPx pixels showing x × y: keeps
// the first dot of each dot-sized cell and drops the rest, in place (t must not decrease). The
// dropped dots would paint the same pixels again: a steady θ puts thousands of them on one
// row, a frame's worth of painting for nothing. Dots outside the y range are kept.
struct DotGrid {
    double xLower = 0.0, xUpper = 0.0, yLower = 0.0, yUpper = 0.0;
    double widthPx = 0.0, heightPx = 0.0, cellPx = 1.0;
    bool operator==(const DotGrid& o) const {
        return xLower == o.xLower && xUpper == o.xUpper && yLower == o.yLower &&
               yUpper == o.yUpper && widthPx == o.widthPx && heightPx == o.heightPx &&
               cellPx == o.cellPx;
    }
};
void thinDotsToCells(const DotGrid& grid, QVector<double>& t, QVector<double>& v);

}  // namespace chainlab::ui
