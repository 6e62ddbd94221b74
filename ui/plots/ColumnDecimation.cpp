#include "ColumnDecimation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace chainlab::ui {

ColumnDecimator::ColumnDecimator(double xLower, double xUpper, int columns)
    : xLower_(xLower),
      scale_(xUpper > xLower ? std::max(columns, 1) / (xUpper - xLower) : 0.0),
      columns_(std::max(columns, 0)) {}

std::int64_t ColumnDecimator::columnOf(double t) const {
    const double c = std::floor((t - xLower_) * scale_);
    // Everything left of the range is column −1, everything right of it column `columns`.
    if (!(c >= 0.0)) return -1;
    if (c >= static_cast<double>(columns_)) return columns_;
    return static_cast<std::int64_t>(c);
}

void ColumnDecimator::add(double t, double y) {
    if (columns_ == 0) {
        t_.push_back(t);
        y_.push_back(y);
        return;
    }
    const std::int64_t column = columnOf(t);
    if (count_ > 0 && column != column_) flush();
    if (count_ == 0) {
        column_ = column;
        firstT_ = minT_ = maxT_ = t;
        firstY_ = minY_ = maxY_ = y;
    } else {
        if (y < minY_) minT_ = t, minY_ = y;
        if (y > maxY_) maxT_ = t, maxY_ = y;
    }
    lastT_ = t;
    lastY_ = y;
    ++count_;
}

void ColumnDecimator::finish() {
    if (count_ > 0) flush();
}

void ColumnDecimator::flush() {
    // First, then min and max in the order they came, then last: each point once.
    std::array<std::pair<double, double>, 4> p{
        {{firstT_, firstY_}, {minT_, minY_}, {maxT_, maxY_}, {lastT_, lastY_}}};
    if (maxT_ < minT_) std::swap(p[1], p[2]);
    const std::pair<double, double>* previous = nullptr;
    for (const auto& q : p) {
        if (previous != nullptr && q == *previous) continue;
        t_.push_back(q.first);
        y_.push_back(q.second);
        previous = &q;
    }
    count_ = 0;
}

}  // namespace chainlab::ui
