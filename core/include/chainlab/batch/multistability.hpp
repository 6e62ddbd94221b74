// Multistability of the forced chain (Eq. 7) over two parameters (a0, Omega, alpha, beta, gamma,
// mu, eta as sweep.hpp names them): in every cell K runs from K initial states, each identified
// by its attractor (attractor.hpp), and the number of distinct periodic attractors they reach.
// The K initial states are the same in every cell, drawn once from the seed: X_i0 uniform in
// [−boxX, boxX] and V_i0 uniform in [−boxV, boxV] for every oscillator, from a 64-bit
// SplitMix generator (the same states on every platform and standard library).
//
// All cells × K runs are one batch (batch.hpp), each run stopping when identified; the
// attractors of a cell are matched in the order of its starts, so the map does not depend on the
// thread count. A cell whose scenario is invalid fails alone, with the reason.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "chainlab/analyse/attractor.hpp"
#include "chainlab/batch/sweep.hpp"
#include "chainlab/model/parsed.hpp"

namespace chainlab {

struct MultistabilityDefinition {
    Scenario base;
    SweepAxis x, y;  // parameters: a0, Omega, alpha, beta, gamma, mu, eta
    int starts = 8;  // K
    std::uint64_t seed = 1;
    double boxX = 2.0, boxV = 2.0;
    AttractorSettings settings;

    std::size_t columns() const { return x.values.size(); }
    std::size_t rows() const { return y.values.size(); }
    std::size_t cellCount() const { return columns() * rows(); }
};

// By field: "x" / "y" (not a parameter of this map, the same twice, no values), "starts"
// (1..1024), "box_x" / "box_v" (finite, ≥ 0), the base scenario's fields and the settings'.
std::vector<Problem> validateMultistability(const MultistabilityDefinition& definition);

// The K initial states [X_10..X_n0, V_10..V_n0] of every cell, start s at 2n s.
std::vector<double> multistabilityStarts(const MultistabilityDefinition& definition);

struct MultistabilityCell {
    std::vector<double> values;  // x, y
    CellStatus status = CellStatus::Pending;
    std::string message;         // why it failed
    std::size_t attractors = 0;  // distinct periodic attractors reached
    std::size_t notSettled = 0, diverged = 0, cancelled = 0;  // starts in those classes
    std::vector<Attractor> found;  // the periodic ones, with their counts (no amplitudes)
    std::vector<int> startIds;     // the attractor id of each start
};

struct MultistabilityMap {
    MultistabilityDefinition definition;
    std::vector<MultistabilityCell> cells;  // row by row
    double wallSeconds = 0.0;
    int threads = 1;
    std::size_t maxAttractors() const;
};

struct MultistabilityOptions {
    int threads = 0;
    const std::atomic<bool>* cancel = nullptr;
    // Called once per run (cell × start) that ends, serialised; progress counts runs.
    std::function<void(const BatchProgress& progress)> onRun;
};

MultistabilityMap runMultistability(const MultistabilityDefinition& definition,
                                    const MultistabilityOptions& options = {});

// CSV, one row per cell: x, y by name, attractors, not_settled, diverged, cancelled, periods
// (the periodic attractors' periods, space separated), status.
std::string multistabilityCsv(const MultistabilityMap& map);
// {"schema": 1, "kind": "chainlab-multistability", "definition", "starts": [[...]], "cells":
// [{"x", "y", "status", "message", "attractors", "not_settled", "diverged", "cancelled",
// "found": [{"label", "period", "cells", "section", ...}], "start_ids"}], "max_attractors"}.
nlohmann::json multistabilityToJson(const MultistabilityMap& map);
// The map back from multistabilityToJson's document (a CLI --json file); problems name the key
// ("kind", "definition.x", "cells[3].status", …).
Parsed<MultistabilityMap> multistabilityFromJson(const nlohmann::json& json);

}  // namespace chainlab
