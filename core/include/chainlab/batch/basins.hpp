// Basins of attraction of the forced chain (Eq. 7): a grid over two coordinates of the initial
// state (X0.<i>, V0.<i>, or X0 / V0 of all oscillators at once, as sweep.hpp names them), every
// cell one run from that initial state identified by the attractor it settles on
// (attractor.hpp). The map holds each cell's attractor id, the attractor table (label,
// amplitudes per oscillator, period, cell count, fraction; the not-settled and diverged classes
// included) and the basin boundary (the cells with a 4-neighbour of another id).
//
// The cells run on the batch engine (batch.hpp: both cores, SIMD lanes for short chains without
// friction), each stopping as soon as its attractor is identified: first the scout cells, then
// the others, which may also be recognised by recurrence on the scouts' orbits (attractor.hpp,
// basin_cells.hpp); the attractors are matched in cell order afterwards, so the map does not
// depend on the thread count. A failing cell is
// diverged, never a stop of the rest; cancel leaves the cells not run as kCancelledId.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "chainlab/analyse/attractor.hpp"
#include "chainlab/batch/sweep.hpp"
#include "chainlab/model/parsed.hpp"

namespace chainlab {

struct BasinMapDefinition {
    Scenario base;
    SweepAxis x, y;  // initial-state coordinates: X0, X0.<i>, V0, V0.<i>
    AttractorSettings settings;

    std::size_t columns() const { return x.values.size(); }
    std::size_t rows() const { return y.values.size(); }
    std::size_t cellCount() const { return columns() * rows(); }
};

// Every problem of the definition by field: "x" / "y" (not an initial-state coordinate, an
// oscillator beyond n, the same coordinate twice, no values), the scenario's fields, the
// settings' names.
std::vector<Problem> validateBasinMap(const BasinMapDefinition& definition);

// The scenario of cell index = ix + columns·iy (its initial state set by the axes), as run.
Scenario basinCellScenario(const BasinMapDefinition& definition, std::size_t index);

struct BasinMap {
    BasinMapDefinition definition;
    std::vector<int> cells;               // attractor id per cell, row by row
    std::vector<std::int64_t> settledAt;  // the period each cell was identified at
    std::vector<Attractor> attractors;    // periodic by id, then not settled, diverged
    double wallSeconds = 0.0;
    int threads = 1;

    std::size_t cancelledCells() const;
    // A cell (not cancelled) with a 4-neighbour (not cancelled) of another id.
    bool onBoundary(std::size_t index) const;
    const Attractor* attractor(int id) const;  // nullptr for kCancelledId
};

struct BasinOptions {
    int threads = 0;
    const std::atomic<bool>* cancel = nullptr;
    // Called once per cell that ends, serialised (batch.hpp's onResult).
    std::function<void(std::size_t index, const BatchProgress& progress)> onCell;
};

// Runs every cell (the definition must be valid: validateBasinMap empty; otherwise every cell
// is cancelled and the attractor table lists only the classes).
BasinMap runBasinMap(const BasinMapDefinition& definition, const BasinOptions& options = {});

// CSV, one row per cell: the two coordinates by name, attractor id, label, period, settled_at
// (the period it was identified at), boundary (0/1). Cancelled cells: id kCancelledId, label
// "cancelled".
std::string basinCsv(const BasinMap& map);

// {"schema": 1, "kind": "chainlab-basins", "definition": {"scenario", "x", "y", "settings"},
// "attractors": [{"id", "label", "kind", "period", "amplitude", "harmonic_amplitude", "cells",
// "fraction", "section", "amplitude_scale"}], "cells": {"columns", "rows", "id"}, "cancelled",
// "wall_time_s", "threads"}; "cells" also has "settled_at" per cell.
nlohmann::json basinMapToJson(const BasinMap& map);
// The map back from basinMapToJson's document (a saved session, a CLI --json file); problems
// name the part ("definition.x", "attractors[2]", "cells.id").
Parsed<BasinMap> basinMapFromJson(const nlohmann::json& json);
nlohmann::json attractorSettingsToJson(const AttractorSettings& settings);
// The settings back; keys left out keep their defaults.
AttractorSettings attractorSettingsFromJson(const nlohmann::json& json);
nlohmann::json attractorToJson(const Attractor& attractor, std::size_t n);
// An attractor of n oscillators back from attractorToJson's object; false when it is not one.
bool attractorFromJson(const nlohmann::json& json, std::size_t n, Attractor& attractor);

}  // namespace chainlab
