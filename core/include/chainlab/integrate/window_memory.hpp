// The memory of a run's steady-state analysis window (analysis.hpp): (K + 1) periods of S grid
// samples of the exciter and the n oscillators, held whole until the run ends. It grows as
// n K S: for n = 1e5 and the default K = 20, S = 200 the window alone is 6.7 GB (positions and
// velocities), so runs check it against a limit before they start.
#pragma once

#include <cstddef>
#include <string>

#include "chainlab/model/model.hpp"

namespace chainlab {

// What a window keeps per sample: the positions (the window-only run, runAnalysedAlone) or
// positions and velocities (a traced run's WindowCollector, the GUI's live analysis).
enum class WindowContents { Positions, PositionsAndVelocities };

// Bytes of `samples` window samples of a chain of n (τ, X_0..X_n and, with velocities,
// V_0..V_n per sample; the analysis's own buffers are per oscillator, O(samples)).
double windowBytes(std::size_t n, std::size_t samples, WindowContents contents);
// Those of the scenario's window (windowSamplesExpected samples).
double windowBytes(const Scenario& scenario, WindowContents contents);

// The largest window a run may hold: half the physical memory (sysconf), or the bytes given by
// the environment variable CHAINLAB_WINDOW_MEMORY_LIMIT (e.g. for tests) when it is set.
double windowMemoryLimit();

// Empty when the window fits into `limit` bytes; else a message that states the window's size
// and the limit and names the fields to change (analysis.window_periods, with the largest value
// that fits, and run.samples_per_period).
std::string windowTooLarge(std::size_t n, int samplesPerPeriod, int windowPeriods,
                           std::size_t samples, WindowContents contents, double limit);
std::string windowTooLarge(const Scenario& scenario, WindowContents contents, double limit);

}  // namespace chainlab
