// Parameter sweeps (1-D) and maps (2-D grids) of a scenario, the paper's Figs. 9–11, 13, 14, 16
// and 18: every cell is one long run of the full equations of motion (Eq. 7, with Eq. 43 when
// friction is on) reduced over its steady-state window (analysis.hpp) to, per chosen
// oscillator, Δτ_max and r_max vs X_0 and vs X_{i-1} (Eqs. 39–40), the amplitude, the
// displacement range ΔX_i = max − min (Eq. 44) and the regime. Optionally Ω follows the
// anti-phase prediction of each cell (Eq. 35 for a uniform chain, the mean of Eq. 29
// otherwise), as the paper does for its a0, α and β sweeps.
//
// The cells are one batch (batch.hpp: both cores, SIMD lanes for short chains); each cell
// depends only on its own scenario, so the numbers do not depend on the thread count. A cell
// that fails (invalid parameters, solver failure, window too short) is recorded with its reason
// and the others go on; cancel stops the running cells at their next step.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "chainlab/batch.hpp"
#include "chainlab/correlation.hpp"
#include "chainlab/io.hpp"
#include "chainlab/model.hpp"

namespace chainlab {

// A swept scenario parameter, by the name used on the command line and in files:
//   a0, Omega, alpha, beta, gamma (uniform chains only), mu, eta (turn friction on), n (uniform
//   chains with one common X_i0 and V_i0), X0 (all initial displacements X_i0), X0.<i> (X_i0 of
//   one i), V0 (all initial velocities V_i0), V0.<i> (V_i0 of one i).
struct SweepParameter {
    enum class Kind { A0, Omega, Alpha, Beta, Gamma, Mu, Eta, N, X0All, X0One, V0All, V0One };
    Kind kind = Kind::A0;
    std::size_t index = 0;  // i (1-based) for X0One, V0One
    std::string name;       // canonical: "a0", "Omega", ..., "X0.3", "V0.2"
};
// The accepted names, for help texts.
const std::vector<std::string>& sweepParameterNames();
std::optional<SweepParameter> parseSweepParameter(const std::string& name,
                                                  std::string* error = nullptr);
// The quantity as printed on axes: "a0", "Ω", "α", "β", "γ", "μ", "η", "n", "X_i0", "V_i0",
// "X_i0 (i = 3)".
std::string sweepParameterSymbol(const SweepParameter& parameter);
// Writes value into the scenario (X0.<i> and V0.<i> expand one common value to all n first). A
// problem names the field when the value cannot be applied (e.g. n not a whole number).
std::optional<Problem> applySweepParameter(Scenario& scenario, const SweepParameter& parameter,
                                           double value);

struct SweepAxis {
    std::string parameter;       // a name accepted by parseSweepParameter
    std::vector<double> values;  // in the order of the cells
};
// from, from + step, ... up to `to` inclusive (within 1e-9 of a step); values are computed as
// from + k·step, not accumulated. Empty when step ≤ 0, to < from or the count exceeds 1e7.
std::vector<double> rangeValues(double from, double to, double step);
// "name:from:to:step" (a range) or "name=v1,v2,..." (a list), as in `map --x alpha:0.1:3:0.05`.
Parsed<SweepAxis> parseAxisSpec(const std::string& spec);

enum class OmegaRule {
    Fixed,                // Ω of the base scenario (or the swept Ω)
    AntiPhasePrediction,  // Ω = antiPhasePrediction(cell scenario): Eq. 35 / mean of Eq. 29
};
const char* omegaRuleName(OmegaRule rule);  // "fixed", "prediction"
bool omegaRuleFromName(const std::string& name, OmegaRule& rule);

// Oscillator i of a cell, 1-based; kLastOscillator means i = n of that cell (n may be swept).
constexpr std::size_t kLastOscillator = 0;
std::string oscillatorLabel(std::size_t oscillator);  // "3" or "last"
// "1,2,3", "last", "8,9,last".
Parsed<std::vector<std::size_t>> parseOscillatorList(const std::string& text);

struct SweepDefinition {
    Scenario base;
    std::vector<SweepAxis> axes;  // one: a sweep; two: a map (axes[0] = x, axes[1] = y)
    OmegaRule omegaRule = OmegaRule::Fixed;
    std::vector<std::size_t> oscillators{kLastOscillator};
    // > 0: a cell whose response is not periodic is told chaotic, quasi-periodic or not settled
    // by its largest Lyapunov exponent over this many periods, continuing its run.
    int lyapunovPeriods = 0;

    bool isMap() const { return axes.size() == 2; }
    std::size_t cellCount() const;
};

// Every problem of the definition as a whole (unknown parameter, α swept on a non-uniform
// chain, Ω both swept and predicted, oscillator beyond n, ...), by field name. Problems of
// single values (e.g. a negative α) are not listed: they fail their cell only.
std::vector<Problem> validateSweep(const SweepDefinition& definition);

// The values of cell `index` on each axis; maps are stored row by row: index = ix + nx·iy.
std::vector<double> cellValues(const SweepDefinition& definition, std::size_t index);
// The scenario cell `index` runs (its title names the values), or the problem that prevents it.
Parsed<Scenario> cellScenario(const SweepDefinition& definition, std::size_t index);

enum class CellStatus { Pending, Ok, Failed, Cancelled };
const char* cellStatusName(CellStatus status);  // "pending", "ok", "failed", "cancelled"

constexpr double kNotComputed = std::numeric_limits<double>::quiet_NaN();

struct CellOscillator {
    std::size_t i = 0;  // resolved 1..n; 0 when the oscillator does not exist in this cell
    double dtauMax = kNotComputed, rMax = kNotComputed;                    // vs X_0
    double dtauMaxNeighbour = kNotComputed, rMaxNeighbour = kNotComputed;  // vs X_{i-1}
    double amplitude = kNotComputed;          // half peak-to-peak over the window
    double harmonicAmplitude = kNotComputed;  // first harmonic at Ω
    double range = kNotComputed;              // ΔX_i = max − min over the window (Eq. 44)
    Regime regime = Regime::Neither;          // from dtauMax (vs X_0)
    Regime regimeNeighbour = Regime::Neither;
};

struct SweepCell {
    std::vector<double> values;   // one per axis
    double Omega = kNotComputed;  // the Ω the cell ran at
    CellStatus status = CellStatus::Pending;
    std::string message;                      // why it failed
    std::vector<CellOscillator> oscillators;  // one per definition.oscillators
    // The response class of the cell's steady-state window (analysis.hpp); none unless Ok.
    std::optional<ResponseClassification> response;
};

struct SweepResult {
    SweepDefinition definition;
    std::vector<SweepCell> cells;  // cellCount() of them, in cell order
    double wallSeconds = 0.0;
    int threads = 1;

    std::size_t count(CellStatus status) const;
};

// Runs one cell (used by runSweep; public for the GUI's "open this cell" and for tests).
SweepCell runSweepCell(const SweepDefinition& definition, std::size_t index,
                       const std::atomic<bool>* cancel = nullptr);

using SweepProgress = BatchProgress;  // counted over every cell, invalid ones included

struct SweepOptions {
    int threads = 0;  // 0: OpenMP's default (OMP_NUM_THREADS or all cores)
    const std::atomic<bool>* cancel = nullptr;
    // Called once per finished cell (ok, failed or cancelled), from a worker thread, serialised:
    // never two calls at once. Keep it short; it must not call runSweep.
    std::function<void(std::size_t index, const SweepCell& cell, const SweepProgress& progress)>
        onCell;
    // Only these cells run (a shard of a job, a chunk of an MPI rank); the others stay Pending
    // and are not counted in the progress. Empty: every cell.
    std::vector<std::size_t> cells;
};

// Runs every cell. Cells not reached after a cancel are marked Cancelled. Problems of the
// definition (validateSweep) fail every cell with the first problem as reason.
SweepResult runSweep(const SweepDefinition& definition, const SweepOptions& options = {});

// CSV, one row per cell: the swept parameter name(s), then per chosen oscillator
// dtau_max_<i>, r_max_<i>, amplitude_<i>, range_<i>, regime_<i> (<i> as oscillatorLabel), the
// response class and its period (0 unless periodic), and last status ("ok", "failed: reason",
// "cancelled", "pending"). Values not computed are empty.
std::string sweepCsv(const SweepResult& result);

// JSON: {"schema": 1, "kind": "chainlab-sweep", "definition": {...}, "cells": [...]}, with the
// base scenario in scenario format; readable back without recomputing.
constexpr int kSweepSchema = 1;
nlohmann::json sweepDefinitionToJson(const SweepDefinition& definition);
Parsed<SweepDefinition> sweepDefinitionFromJson(const nlohmann::json& json);
nlohmann::json sweepResultToJson(const SweepResult& result);
// One cell as it appears in the result's "cells"; read back exactly (doubles round-trip).
nlohmann::json sweepCellToJson(const SweepCell& cell);
// Cell `index` of the definition from its JSON; problems name the field as cells[index].
Parsed<SweepCell> sweepCellFromJson(const nlohmann::json& json, const SweepDefinition& definition,
                                    std::size_t index);
Parsed<SweepResult> sweepResultFromJson(const nlohmann::json& json);
Parsed<SweepResult> loadSweepResultFile(const std::string& path);
bool saveSweepResultFile(const std::string& path, const SweepResult& result,
                         std::string* error = nullptr);

}  // namespace chainlab
