// Internal: DOP853 on several cells of a batch at once, one cell per SIMD lane, for the short
// chains of maps (n ≤ 4, no friction). Every lane has its own parameters, time, step size and
// step control; the arithmetic is Dop853Dense's and ChainKernel's operation for operation (same
// order, no FMA contraction), so each lane takes exactly the steps it takes alone and the results
// equal runAnalysed's bit for bit, on any ISA. A lane that finishes is refilled with the next cell;
// a lane that fails (non-finite state, step-size underflow) is refilled too and its cell is run
// again by runAnalysed, which gives the report of a failed run. Dense output only in the steps
// that hold a sample of the analysis window or τ_end. The lane loops are compiled for AVX-512,
// AVX2 and plain x86-64 (function multiversioning), chosen at run time by the CPU.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

#include "chainlab/batch/batch.hpp"
#include "chainlab/model/model.hpp"

namespace chainlab::detail {

constexpr std::size_t kMaxLaneOscillators = 4;
constexpr int kLanes = 8;  // one AVX-512 register of doubles, two AVX2 ones

struct LaneRunStats {
    std::uint64_t laneCells = 0;        // cells integrated in lanes
    std::uint64_t laneFailures = 0;     // of those, failed in a lane (re-run by runAnalysed)
    std::uint64_t scalarCells = 0;      // cells not eligible for lanes (runAnalysed)
    std::uint64_t iterations = 0;       // step tries of lane groups (each kLanes wide)
    std::uint64_t busyLaneTries = 0;    // lane tries with a cell in the lane
    std::uint64_t denseIterations = 0;  // iterations with dense output (for every lane)
    const char* isa = "";               // the clone the CPU runs: avx512, avx2, x86-64
};

// Cells that lanes integrate: valid, n ≤ kMaxLaneOscillators, DOP853 without friction.
bool laneEligible(const Scenario& scenario);

// For a caller with a progress display and a cancel button (a map run): cancel is polled once
// per lane-group iteration; the cells not finished then come back Cancelled. onResult is called
// once per finished cell (any order, one call at a time, from the worker threads).
struct LaneBatchOptions {
    const std::atomic<bool>* cancel = nullptr;
    std::function<void(std::size_t index, const BatchResult& result)> onResult;
    const StroboscopicProbe* probe = nullptr;  // batch.hpp; the states by the lane's dense output
};

// runBatch through lanes for the eligible cells (runAnalysed for the others); results in the
// order of the scenarios, independent of the number of threads (0: all cores).
std::vector<BatchResult> runBatchLanes(const std::vector<Scenario>& scenarios, int threads,
                                       LaneRunStats* stats = nullptr,
                                       const LaneBatchOptions& options = {});

// The instruction set the lane loops use on this CPU.
const char* laneIsa();

}  // namespace chainlab::detail
