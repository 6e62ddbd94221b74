#include "CategoricalMapPlot.hpp"

#include <algorithm>
#include <cmath>

#include "Palette.hpp"

namespace chainlab::ui {

namespace {

int nearestIndex(const std::vector<double>& values, double v) {
    if (values.empty()) return -1;
    std::size_t best = 0;
    for (std::size_t k = 1; k < values.size(); ++k) {
        if (std::fabs(values[k] - v) < std::fabs(values[best] - v)) best = k;
    }
    const double step = values.size() > 1 ? std::fabs(values[1] - values[0]) : 1.0;
    return std::fabs(values[best] - v) <= 0.5 * step + 1e-12 ? static_cast<int>(best) : -1;
}

QCPRange spanOf(const std::vector<double>& values) {
    if (values.empty()) return QCPRange(0, 1);
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    return *hi > *lo ? QCPRange(*lo, *hi) : QCPRange(*lo - 0.5, *lo + 0.5);
}

}  // namespace

bool onCategoryBoundary(const CategoricalGrid& g, std::size_t index) {
    const std::size_t nx = g.xs.size(), ny = g.ys.size();
    if (nx == 0 || index >= g.category.size() || g.category[index] < 0) return false;
    const std::size_t ix = index % nx, iy = index / nx;
    const auto differs = [&](std::size_t other) {
        return other < g.category.size() && g.category[other] >= 0 &&
               g.category[other] != g.category[index];
    };
    return (ix > 0 && differs(index - 1)) || (ix + 1 < nx && differs(index + 1)) ||
           (iy > 0 && differs(index - nx)) || (iy + 1 < ny && differs(index + nx));
}

QColor categoryColour(std::size_t k) {
    if (k < 8) return oscillatorColour(k + 1, 8);
    return viridis(std::fmod(0.618034 * static_cast<double>(k), 1.0));
}

CategoricalMapPlot::CategoricalMapPlot(QWidget* parent) : Figure(parent) {
    plotLayout()->insertRow(0);
    title_ = new QCPTextElement(this, QString(), QFont(font().family(), 11, QFont::Bold));
    plotLayout()->addElement(0, 0, title_);
    map_ = new QCPColorMap(xAxis, yAxis);
    map_->removeFromLegend();
    map_->setInterpolate(false);
    boundary_ = new QCPGraph(xAxis, yAxis);
    boundary_->setLineStyle(QCPGraph::lsNone);
    boundary_->setScatterStyle(
        QCPScatterStyle(QCPScatterStyle::ssSquare, QColor(20, 20, 20), QColor(20, 20, 20), 2.5));
    boundary_->setName(QStringLiteral("basin boundary"));
    // The legend under the map, not over it, in two columns.
    plotLayout()->addElement(2, 0, legend);
    legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
    legend->setWrap(2);
    legend->setVisible(true);
    legend->setFont(QFont(font().family(), 9));
    setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    connect(&clicks_, &ClickToCell::cellClicked, this, &CategoricalMapPlot::cellClicked);
    setMinimumSize(320, 240);
}

void CategoricalMapPlot::setGrid(CategoricalGrid grid) {
    grid_ = std::move(grid);
    rebuild();
}

void CategoricalMapPlot::rebuild() {
    title_->setText(grid_.title);
    xAxis->setLabel(grid_.xLabel);
    yAxis->setLabel(grid_.yLabel);
    const int nx = static_cast<int>(grid_.xs.size()), ny = static_cast<int>(grid_.ys.size());
    const int levels = std::max<int>(1, static_cast<int>(grid_.categories.size()));
    map_->data()->setSize(std::max(1, nx), std::max(1, ny));
    map_->data()->setRange(spanOf(grid_.xs), spanOf(grid_.ys));
    std::vector<std::size_t> counts(grid_.categories.size(), 0);
    QVector<double> bx, by;
    for (int iy = 0; iy < ny; ++iy) {
        for (int ix = 0; ix < nx; ++ix) {
            const auto k = static_cast<std::size_t>(ix + nx * iy);
            const int c = k < grid_.category.size() ? grid_.category[k] : -1;
            const bool known = c >= 0 && c < levels && !grid_.categories.empty();
            map_->data()->setCell(ix, iy, known ? c : NAN);
            if (known) ++counts[static_cast<std::size_t>(c)];
            if (grid_.markBoundary && onCategoryBoundary(grid_, k)) {
                bx.push_back(grid_.xs[static_cast<std::size_t>(ix)]);
                by.push_back(grid_.ys[static_cast<std::size_t>(iy)]);
            }
        }
    }
    // One flat level per category, centred on its index.
    QCPColorGradient gradient;
    gradient.clearColorStops();
    gradient.setLevelCount(std::max(2, levels));
    for (int c = 0; c < levels; ++c) {
        const QColor colour = grid_.categories.empty()
                                  ? QColor(200, 200, 200)
                                  : grid_.categories[static_cast<std::size_t>(c)].colour;
        gradient.setColorStopAt(levels > 1 ? static_cast<double>(c) / (levels - 1) : 0.0, colour);
        if (levels == 1) gradient.setColorStopAt(1.0, colour);
    }
    gradient.setNanHandling(QCPColorGradient::nhNanColor);
    gradient.setNanColor(QColor(200, 200, 200));
    map_->setGradient(gradient);
    map_->setDataRange(QCPRange(0.0, std::max(1, levels - 1)));
    boundary_->setData(bx, by);
    boundary_->setVisible(grid_.markBoundary);
    for (QCPGraph* key : keys_) removePlottable(key);
    keys_.clear();
    for (std::size_t c = 0; c < grid_.categories.size(); ++c) {
        QCPGraph* key = addGraph();
        key->setLineStyle(QCPGraph::lsNone);
        const QColor colour = grid_.categories[c].colour;
        key->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssSquare, colour, colour, 10));
        key->setName(QStringLiteral("%1 (%2 cells)").arg(grid_.categories[c].name).arg(counts[c]));
        keys_.push_back(key);
    }
    boundary_->removeFromLegend();
    if (grid_.markBoundary && !bx.isEmpty()) boundary_->addToLegend();
    // As tall as its text: the map takes the rest.
    legend->setMaximumSize(QWIDGETSIZE_MAX, legend->minimumOuterSizeHint().height());
    resetView();
    replot();
}

int CategoricalMapPlot::cellAt(double x, double y) const {
    const int ix = nearestIndex(grid_.xs, x), iy = nearestIndex(grid_.ys, y);
    if (ix < 0 || iy < 0) return -1;
    return ix + static_cast<int>(grid_.xs.size()) * iy;
}

void CategoricalMapPlot::resetView() {
    for (int a = 0; a < 2; ++a) {
        const std::vector<double>& v = a == 0 ? grid_.xs : grid_.ys;
        const QCPRange span = spanOf(v);
        const double half = v.size() > 1 ? 0.5 * span.size() / (v.size() - 1) : 0.5;
        (a == 0 ? xAxis : yAxis)->setRange(span.lower - half, span.upper + half);
    }
}

void CategoricalMapPlot::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton) clicks_.press(event->pos());
    QCustomPlot::mousePressEvent(event);
}

void CategoricalMapPlot::mouseReleaseEvent(QMouseEvent* event) {
    QCustomPlot::mouseReleaseEvent(event);
    if (event->button() != Qt::LeftButton || !axisRect()->rect().contains(event->pos())) return;
    clicks_.release(event->pos(), [this](const QPoint& at) {
        return cellAt(xAxis->pixelToCoord(at.x()), yAxis->pixelToCoord(at.y()));
    });
}

void CategoricalMapPlot::mouseDoubleClickEvent(QMouseEvent* event) {
    QCustomPlot::mouseDoubleClickEvent(event);
    clicks_.doubleClicked();
    resetView();
    replot();
}

}  // namespace chainlab::ui
