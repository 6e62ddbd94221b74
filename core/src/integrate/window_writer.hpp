// Internal: the observer of a window-only run (analysed_run.cpp), which delivers the analysis
// window's samples straight into the columns that the analysis reads: X_0 in column 0, the
// positions in columns 1..n, a step's samples at once where the engine offers it (DOP853's
// dense output of short chains), else staged sample by sample (ColumnWriter).
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "integrate/column_block.hpp"
#include "integrate/exciter_sampler.hpp"
#include "integrate/grid_sampler.hpp"

namespace chainlab::detail {

class WindowWriter {
  public:
    // At most `expected` samples (the window's) into columns 0..n.
    WindowWriter(ColumnBlock& columns, std::size_t n, std::size_t expected,
                 const ExciterSampler& exciter)
        : columns_(columns),
          writer_(columns, n),
          n_(n),
          expected_(expected),
          x0_(columns.column(0)),
          exciter_(exciter) {
        taus_.reserve(expected);
    }

    void operator()(double tau, const double* state) {
        if (taus_.size() == expected_) {
            overflow_ = true;
            return;
        }
        x0_[taus_.size()] = exciter_(tau);
        taus_.push_back(tau);
        writer_.add(state);
    }
    // The samples of a step at once, straight into their columns; false: one by one.
    template <class Engine>
    bool batch(Engine& engine, std::int64_t first, const double* taus, std::size_t count) {
        if (n_ == 0 || taus_.size() + count > expected_) return false;  // operator() decides
        const std::size_t row = taus_.size();
        if (!engine.positionsBatch(taus, count, columns_.column(1) + row, columns_.stride())) {
            return false;
        }
        writer_.reserve(count);
        exciter_.onGrid(first, count, x0_ + row);
        taus_.insert(taus_.end(), taus, taus + count);
        return true;
    }
    void flush() { writer_.flush(); }
    // More samples than the window has: never expected, but then the run is not analysed.
    bool overflowed() const { return overflow_; }
    const std::vector<double>& taus() const { return taus_; }

  private:
    ColumnBlock& columns_;
    ColumnWriter writer_;
    std::size_t n_, expected_;
    double* x0_;
    ExciterSampler exciter_;
    std::vector<double> taus_;
    bool overflow_ = false;
};

template <class Engine>
GridResult sampleSlice(Engine& engine, GridPosition& grid, double tauTarget, WindowWriter& window,
                       const std::atomic<bool>* cancel, std::vector<double>& scratch) {
    return sampleOnGridInto(engine, grid, tauTarget, window, cancel, scratch, true,
                            engine.offersBatches());
}

}  // namespace chainlab::detail
