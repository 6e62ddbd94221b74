// A basin map run in parts (the chunks of MPI ranks, the shards of a job array): each part runs
// some cells to their
// verdicts (what each run settled on, attractor.hpp), and one place catalogues the verdicts of
// every cell in cell order into the map, so that the map does not depend on how the cells were
// shared. The verdicts and the definition travel as JSON, doubles exactly.
#pragma once

#include <cstddef>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "chainlab/batch/basins.hpp"
#include "chainlab/batch/sweep_shards.hpp"

namespace chainlab {

struct BasinCellVerdicts {
    std::vector<RunAttractor> verdicts;  // one per cell asked for, in that order
    std::vector<char> cancelled;         // 1 where the cell's run was cancelled
};

// The scout cells of a map and what they reached: the references of the recognition by
// recurrence (AttractorSettings). The same for the whole map however its cells are shared, so
// a process that runs several parts of one map computes them once.
struct BasinScouts {
    bool used = false;               // recurrence on (radius > 0, stride ≥ 2)
    std::vector<std::size_t> cells;  // ascending
    BasinCellVerdicts run;           // one per scout
    std::vector<KnownAttractor> known;
};
BasinScouts runBasinScouts(const BasinMapDefinition& definition, const BasinOptions& options = {});

// The cells' runs (the definition must be valid), on the batch engine as runBasinMap runs them:
// the map's scouts first (unless given: runBasinScouts of the same definition), then the other
// cells asked for, recognised by recurrence on the scouts' orbits.
BasinCellVerdicts runBasinCells(const BasinMapDefinition& definition,
                                const std::vector<std::size_t>& cells,
                                const BasinOptions& options = {},
                                const BasinScouts* scouts = nullptr);

// The map from every cell's verdict, in cell order (cancelled: 1 for a cell not run).
BasinMap basinMapFromVerdicts(const BasinMapDefinition& definition,
                              const std::vector<RunAttractor>& verdicts,
                              const std::vector<char>& cancelled, int threads);

nlohmann::json runAttractorToJson(const RunAttractor& verdict);
bool runAttractorFromJson(const nlohmann::json& json, RunAttractor& verdict);

// The definition as basinMapToJson writes it ("scenario", "x", "y", "settings"), and back.
nlohmann::json basinDefinitionToJson(const BasinMapDefinition& definition);
Parsed<BasinMapDefinition> basinDefinitionFromJson(const nlohmann::json& json);

// A shard's file: {"schema": 1, "kind": "chainlab-basin-shard", "shard": "K/N", "definition",
// "cells": [{"index", "verdict"} or {"index", "cancelled": true}]}.
nlohmann::json basinShardToJson(const BasinMapDefinition& definition, const Shard& shard,
                                const std::vector<std::size_t>& cells,
                                const BasinCellVerdicts& run);
// The map of every cell from the shards' files: the same definition in each, every cell in
// exactly one; problems name the part ("part 2") or the missing cells otherwise.
Parsed<BasinMap> mergeBasinShards(const std::vector<nlohmann::json>& parts, int threads);

}  // namespace chainlab
