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

#include "chainlab/analyse/correlation.hpp"
#include "chainlab/analyse/response.hpp"
#include "chainlab/batch/batch.hpp"
#include "chainlab/batch/sweep_definition.hpp"

namespace chainlab {

enum class CellStatus { Pending, Ok, Failed, Cancelled };
const char* cellStatusName(CellStatus status);  // "pending", "ok", "failed", "cancelled"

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

}  // namespace chainlab
