#include "BasinGrids.hpp"

#include <cstdio>

#include "SweepFigures.hpp"

namespace chainlab::ui {

namespace {

QString label(const std::string& plain) {
    return QString::fromStdString(typesetSymbols(plain));
}

}  // namespace

std::string attractorLegend(const Attractor& a) {
    if (a.kind != AttractorKind::Periodic) return a.label;
    char buffer[160];
    std::string amplitudes;
    for (std::size_t i = 0; i < a.amplitude.size() && i < 4; ++i) {
        std::snprintf(buffer, sizeof buffer, "%s%.3g", i > 0 ? ", " : "", a.amplitude[i]);
        amplitudes += buffer;
    }
    if (a.amplitude.size() > 4) amplitudes += ", …";
    std::snprintf(buffer, sizeof buffer, "%s: period-%d, A = %s, %.1f %%", a.label.c_str(),
                  a.period, amplitudes.c_str(), 100.0 * a.fraction);
    return buffer;
}

std::string basinFigureTitle(const BasinMapDefinition& d) {
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, "Basins of attraction, n = %zu, Ω = %.6g, a0 = %.6g",
                  d.base.size(), d.base.excitation.Omega, d.base.excitation.a0);
    return buffer;
}

int basinCategory(const BasinMap& map, int id) {
    for (std::size_t k = 0; k < map.attractors.size(); ++k) {
        if (map.attractors[k].id == id) return static_cast<int>(k);
    }
    return -1;
}

CategoricalGrid basinGrid(const BasinMap& map, const std::string& title) {
    const BasinMapDefinition& d = map.definition;
    CategoricalGrid grid;
    grid.title = label(title.empty() ? basinFigureTitle(d) : title);
    grid.xLabel = label(sweepAxisLabel(d.x.parameter));
    grid.yLabel = label(sweepAxisLabel(d.y.parameter));
    grid.xs = d.x.values;
    grid.ys = d.y.values;
    std::size_t periodic = 0;
    for (const Attractor& a : map.attractors) {
        MapCategory c;
        c.name = QString::fromStdString(attractorLegend(a));
        if (a.kind == AttractorKind::NotSettled) {
            c.colour = QColor(90, 90, 90);
        } else if (a.kind == AttractorKind::Diverged) {
            c.colour = QColor(120, 20, 20);
        } else {
            c.colour = categoryColour(periodic++);
        }
        grid.categories.push_back(c);
    }
    grid.category.reserve(map.cells.size());
    for (int id : map.cells) grid.category.push_back(basinCategory(map, id));
    return grid;
}

CategoricalGrid multistabilityGrid(const MultistabilityMap& map, const std::string& title) {
    const MultistabilityDefinition& d = map.definition;
    CategoricalGrid grid;
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, "Coexisting attractors from %d starts, n = %zu", d.starts,
                  d.base.size());
    grid.title = label(title.empty() ? std::string(buffer) : title);
    grid.xLabel = label(sweepAxisLabel(d.x.parameter));
    grid.yLabel = label(sweepAxisLabel(d.y.parameter));
    grid.xs = d.x.values;
    grid.ys = d.y.values;
    grid.markBoundary = false;
    const std::size_t most = map.maxAttractors();
    for (std::size_t count = 0; count <= most; ++count) {
        MapCategory c;
        c.name =
            count == 1 ? QStringLiteral("1 attractor") : QStringLiteral("%1 attractors").arg(count);
        // 0 (none periodic) dark grey, 1 pale, then the categorical hues.
        c.colour = count == 0   ? QColor(90, 90, 90)
                   : count == 1 ? QColor(240, 240, 225)
                                : categoryColour(count - 2);
        grid.categories.push_back(c);
    }
    for (const MultistabilityCell& cell : map.cells) {
        grid.category.push_back(cell.status == CellStatus::Ok ? static_cast<int>(cell.attractors)
                                                              : -1);
    }
    return grid;
}

}  // namespace chainlab::ui
