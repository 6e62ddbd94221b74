// The basin and multistability maps as figures: the grids of classes the CategoricalMapPlot
// draws (in the GUI's dock and in the CLI's PNGs), and the PNG writers. Qt-free, as
// SweepFigures.hpp: chainlab-cli includes it without loading Qt.
#pragma once

#include <string>

#include "SweepFigures.hpp"
#include "chainlab/batch/basins.hpp"
#include "chainlab/batch/multistability.hpp"

namespace chainlab::ui {

// "A1: period-1, X_1 amplitude 0.602" etc. for the legend; "not settled", "diverged".
std::string attractorLegend(const Attractor& attractor);
// The basin map's title: "Basins of attraction, n = 1, Ω = 1.12, a0 = 0.03".
std::string basinFigureTitle(const BasinMapDefinition& definition);

// The basins in categorical colours, the legend (attractor, amplitudes, period, cells and
// fraction), the basin boundary marked. options.title overrides the title.
bool writeBasinPng(const BasinMap& map, const FigureOptions& options, const std::string& path,
                   std::string* error = nullptr);
// The number of distinct attractors per cell, one colour per count.
bool writeMultistabilityPng(const MultistabilityMap& map, const FigureOptions& options,
                            const std::string& path, std::string* error = nullptr);

}  // namespace chainlab::ui
