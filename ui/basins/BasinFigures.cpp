#include "BasinFigures.hpp"

#include "BasinGrids.hpp"
#include "SweepPlot.hpp"

namespace chainlab::ui {

namespace {

bool writeGrid(const CategoricalGrid& grid, const FigureOptions& options, const std::string& path,
               std::string* error) {
    CategoricalMapPlot plot;
    plot.resize(options.width, options.height);
    plot.setGrid(grid);
    return saveFigure(plot, options, path, error);
}

}  // namespace

bool writeBasinPng(const BasinMap& map, const FigureOptions& options, const std::string& path,
                   std::string* error) {
    if (!ensureGuiApplication(error)) return false;
    return writeGrid(basinGrid(map, options.title), options, path, error);
}

bool writeMultistabilityPng(const MultistabilityMap& map, const FigureOptions& options,
                            const std::string& path, std::string* error) {
    if (!ensureGuiApplication(error)) return false;
    return writeGrid(multistabilityGrid(map, options.title), options, path, error);
}

}  // namespace chainlab::ui
