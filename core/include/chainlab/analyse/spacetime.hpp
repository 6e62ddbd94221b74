// The space–time picture of a run: X_i(τ) with i along one axis and τ along the other, reduced
// for a long chain to at most the pixels it is drawn on. Consecutive grid samples form one
// τ column and consecutive oscillators one row bin; each cell keeps the signed sample of largest
// |X_i| in it (an extreme, not a mean or a pick: an oscillation faster than a column, or a
// wave shorter than a bin, keeps its amplitude instead of averaging or aliasing away).
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

#include "chainlab/integrate/trace.hpp"

namespace chainlab {

struct SpaceTimeColumn {
    double tauFrom = 0.0, tauTo = 0.0;  // first and last sample of the column
    std::vector<double> X;              // one value per oscillator bin
};

// Oscillator bins: bin b holds oscillators [b·n/B, (b+1)·n/B) (0-based), B = min(bins, n).
std::size_t oscillatorBinCount(std::size_t n, std::size_t bins);
std::size_t oscillatorBinFirst(std::size_t n, std::size_t binCount, std::size_t bin);

class SpaceTimeAccumulator {
  public:
    // Samples with τ ≥ tauFrom, samplesPerColumn of them per column; at most maxColumns columns
    // are kept (the oldest dropped first: a rolling view of a live run).
    SpaceTimeAccumulator(std::size_t n, std::size_t oscillatorBins, std::size_t samplesPerColumn,
                         double tauFrom = 0.0, std::size_t maxColumns = SIZE_MAX);

    void add(const TraceChunk& chunk);
    // The chunks in order (τ increasing within each, as a run's), as add() of each would take
    // them, without reading the samples of columns that later samples of the same call drop: a
    // rolling grid handed far more samples than it keeps costs what it keeps.
    void add(const std::vector<const TraceChunk*>& chunks);
    // The samples it takes from now on are the run's from index firstIndex (0: its first): the
    // columns start at the run's indices that are multiples of samplesPerColumn(), the columns of
    // a grid that took the run from its first sample, and the samples before the first such
    // index are not taken. For a grid made from what a store still holds of a run: its columns
    // are then those of a grid that took every sample, wherever the store's oldest one falls.
    // Only before the first sample is taken; clear() forgets it.
    void alignColumns(std::uint64_t firstIndex);
    // Closes a partly filled last column (the end of a run).
    void finish();
    void clear();

    std::size_t n() const { return n_; }
    std::size_t oscillatorBins() const { return bins_; }
    std::size_t samplesPerColumn() const { return samplesPerColumn_; }
    const std::deque<SpaceTimeColumn>& columns() const { return columns_; }
    // Columns completed since the accumulator was made or cleared (dropped ones included).
    std::size_t completedColumns() const { return completed_; }

  private:
    void closeColumn();
    // add() of one chunk, whose first `skip` samples to take are only counted (decremented);
    // when the last is, the open column and `dropped` columns in all have gone by.
    void addChunk(const TraceChunk& chunk, std::size_t& skip, std::size_t dropped);
    bool takes(double tau) const { return tau >= tauFrom_ && !(seenAny_ && tau <= lastTau_); }

    std::size_t n_, bins_, samplesPerColumn_, maxColumns_;
    double tauFrom_;
    std::vector<std::size_t> binOf_;    // oscillator → bin
    std::vector<std::size_t> firstOf_;  // bin → its first oscillator
    std::deque<SpaceTimeColumn> columns_;
    SpaceTimeColumn open_;
    std::size_t openSamples_ = 0, completed_ = 0;
    std::size_t leadSkip_ = 0;  // samples still to pass by before the first aligned column
    bool seenAny_ = false;
    double lastTau_ = 0.0;
};

// Samples per column so that a window of `samples` samples fills at most `columns` columns.
std::size_t samplesPerColumnFor(std::size_t samples, std::size_t columns);

}  // namespace chainlab
