// A line curve reduced to the pixel columns that draw it: the samples of one column give way to
// their first, lowest, highest and last (in time order), which paint the same column of the
// polyline, so a curve costs O(columns) points to draw however many samples it has. Samples
// left or right of the range share one column each, so the line still leaves the rect as before.
#pragma once

#include <QVector>
#include <cstdint>

namespace chainlab::ui {

class ColumnDecimator {
  public:
    // The abscissa range [xLower, xUpper] drawn on `columns` pixel columns; 0 keeps every
    // sample (a drawing that must show the curve as it is).
    ColumnDecimator(double xLower, double xUpper, int columns);
    // The next sample; t must not decrease.
    void add(double t, double y);
    // Flushes the last column; the points are complete after it.
    void finish();
    const QVector<double>& t() const { return t_; }
    const QVector<double>& y() const { return y_; }

  private:
    std::int64_t columnOf(double t) const;
    void flush();

    double xLower_, scale_;
    std::int64_t columns_;
    std::int64_t column_ = 0;
    int count_ = 0;
    double firstT_ = 0, firstY_ = 0, minT_ = 0, minY_ = 0, maxT_ = 0, maxY_ = 0, lastT_ = 0,
           lastY_ = 0;
    QVector<double> t_, y_;
};

}  // namespace chainlab::ui
