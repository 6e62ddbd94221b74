// The basin and multistability maps as grids of classes for the CategoricalMapPlot: the
// attractors (periodic ones in the categorical hues, not settled dark grey, diverged dark red),
// and the counts of coexisting attractors (0 for a cell that reached none periodic).
#pragma once

#include "CategoricalMapPlot.hpp"
#include "chainlab/batch/basins.hpp"
#include "chainlab/batch/multistability.hpp"

namespace chainlab::ui {

CategoricalGrid basinGrid(const BasinMap& map, const std::string& title = {});
CategoricalGrid multistabilityGrid(const MultistabilityMap& map, const std::string& title = {});
// The category of the basin grid that attractor id is drawn in (−1: none).
int basinCategory(const BasinMap& map, int id);

}  // namespace chainlab::ui
