// The bounded history of a run, kept in the GUI thread (PlotJuggler's "one shared store").
// Two tiers: the most recent samples at full resolution, held as the worker's own immutable
// chunks (no copy), enough for the analysis window and the sliding plots; and the whole history
// decimated — the samples of global index I ≡ 0 (mod stride), the stride doubling whenever the
// history outgrows its memory budget — so a run of 1e7 samples stays within a few hundred MB.
//
// Nothing the GUI thread does here is O(history): the worker decimates each chunk (it runs the
// same HistoryDecimator, so it knows the stride), the store only links or copies the already
// decimated samples (O(chunk)), and when the stride doubles the older blocks are thinned a few
// at a time on the following appends, never all at once. Nor does it take fresh memory once the
// first doubling is behind it: blocks are thinned in place (keeping every 2nd sample only moves
// data towards lower indices, so two blocks compact into one) and the blocks that empties are
// kept for new data — fresh pages cost tens of ms per MB in page faults on a busy machine.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "chainlab/integrate/trace.hpp"

namespace chainlab::ui {

// One plotted curve: abscissa and ordinate.
struct TraceCurve {
    std::vector<double> t, y;
};

// The decimated samples of one raw chunk: uniform pieces (global indices first, first + stride,
// ...), two when the stride doubled inside the chunk. Posted to one store, which takes the
// pieces over (it may keep one as a history block and thin it in place): nobody else reads them.
struct HistorySlice {
    struct Piece {
        std::uint64_t first = 0;
        std::size_t stride = 1;
        std::shared_ptr<TraceChunk> samples;
    };
    std::vector<Piece> pieces;
    std::uint64_t receivedAfter = 0;  // raw samples seen once this chunk is in
    std::size_t strideAfter = 1;
};
using HistorySlicePtr = std::shared_ptr<const HistorySlice>;

// The stride policy, shared by the worker and the store: keep sample I iff I % stride == 0;
// double the stride as soon as ⌈received / stride⌉ (the samples kept) exceeds the capacity.
class HistoryDecimator {
  public:
    void reset(std::size_t n, std::size_t capacity);
    HistorySlicePtr decimate(const TraceChunk& chunk);
    std::size_t stride() const { return stride_; }
    std::uint64_t received() const { return received_; }

  private:
    std::size_t n_ = 0, capacity_ = 1, stride_ = 1;
    std::uint64_t received_ = 0;
};

class TraceStore {
  public:
    explicit TraceStore(std::size_t historyBudgetBytes = 192u << 20);

    // Starts a new run of n oscillators on grid step h, keeping at least recentSamples at full
    // resolution.
    void reset(std::size_t n, double gridStep, std::size_t recentSamples);
    // Samples the decimated history may hold for the current n (the worker's decimator needs it).
    std::size_t historyCapacity() const { return historyCapacity_; }
    // Appends a raw chunk and its decimated history slice; without a slice the store decimates
    // the chunk itself (same policy). O(chunk) plus a bounded share of a pending thinning.
    void append(const TraceChunkPtr& chunk, const HistorySlicePtr& slice = nullptr);

    // Slow flow of the same run (decimated on arrival: it varies slowly). Samples after
    // truncateSlowFlowAt(τ) are dropped: after a live change the slow flow of the initial
    // parameters no longer describes the run.
    void resetSlowFlow();
    void appendSlowFlow(const SlowFlowChunkPtr& chunk, std::size_t keepEvery = 1);
    void truncateSlowFlowAt(double tau);

    std::size_t n() const { return n_; }
    double gridStep() const { return h_; }
    bool empty() const { return received_ == 0; }
    std::uint64_t receivedSamples() const { return received_; }
    std::uint64_t revision() const { return revision_; }
    double firstTau() const;
    double lastTau() const;
    std::size_t historyStride() const { return stride_; }
    std::size_t historySamples() const { return historyCount_; }
    // True while older blocks still hold samples of a finer stride than historyStride().
    bool thinningPending() const { return thinning_; }
    std::size_t recentSamples() const { return recentCount_; }
    std::size_t memoryBytes() const;
    // The history's blocks, the spare ones (emptied by thinning, kept for new data) included.
    std::size_t historyBytes() const { return historyBytes_ + spareBytes_; }
    // History blocks that came in as new memory (allocated here, or a worker's piece linked).
    std::uint64_t blocksTaken() const { return blocksTaken_; }
    std::size_t spareBlocks() const { return spare_.size(); }

    // The latest sample: τ, X_0, X_1..X_n, V_1..V_n.
    bool latest(double& tau, double& x0, std::vector<double>& X, std::vector<double>& V) const;
    // The stored sample nearest τ (full resolution where kept, else decimated).
    bool sampleNear(double tau, double& tauOut, double& x0, std::vector<double>& X,
                    std::vector<double>& V) const;

    // Curves of positions (oscillator 0 = exciter X_0) or velocities over [tauFrom, end],
    // min/max-decimated to about maxPoints points so oscillations keep their envelope.
    std::vector<TraceCurve> positions(double tauFrom, const std::vector<std::size_t>& which,
                                      std::size_t maxPoints) const;
    std::vector<TraceCurve> velocities(double tauFrom, const std::vector<std::size_t>& which,
                                       std::size_t maxPoints) const;
    // About maxPoints evenly strided samples of the positions over [tauFrom, end], found by
    // index arithmetic: O(maxPoints + blocks), whatever the length of the history.
    std::vector<TraceCurve> stridedPositions(double tauFrom, const std::vector<std::size_t>& which,
                                             std::size_t maxPoints) const;
    // Undecimated samples of the full-resolution tier with τ ≥ tauFrom.
    std::vector<TraceChunkPtr> recentChunks(double tauFrom) const;
    double recentFirstTau() const;

    // The decimated history in time order, one visit per sample (for tests and exports).
    template <class Visit>
    void forEachHistorySample(Visit&& visit) const {
        for (const Block& b : blocks_)
            for (std::size_t s = 0; s < b.data->samples(); ++s)
                visit(b.first + s * b.stride, b.data->tau[s], b.data->x0[s], &b.data->X[s * n_],
                      &b.data->V[s * n_]);
    }

    // Slow flow: τ, a_i, φ_i (oscillator i = 1..n), samples 0..slowSamples()-1. Kept as the
    // chunks delivered (no copy: one growing array would be copied whole as it grows).
    std::size_t slowSamples() const { return slowCount_; }
    double slowTau(std::size_t sample) const {
        const SlowAt at = slowAt(sample);
        return at.chunk->tau[at.s];
    }
    double slowA(std::size_t sample, std::size_t i) const {
        const SlowAt at = slowAt(sample);
        return at.chunk->a[at.s * n_ + i - 1];
    }
    double slowPhi(std::size_t sample, std::size_t i) const {
        const SlowAt at = slowAt(sample);
        return at.chunk->phi[at.s * n_ + i - 1];
    }
    // Visits samples first, first + stride, ... below last (at most slowSamples()) in one pass
    // over the chunks: visit(τ, a row, φ row), rows of n values (a_1..a_n, φ_1..φ_n). O(samples
    // visited + chunks), where the indexed accessors above pay a search of the chunks each.
    template <class Visit>
    void forEachSlowSample(std::size_t first, std::size_t last, std::size_t stride,
                           Visit&& visit) const {
        last = std::min(last, slowCount_);
        stride = std::max<std::size_t>(1, stride);
        if (first >= last) return;
        std::size_t c = slowAt(first).c;
        for (std::size_t sample = first; sample < last; sample += stride) {
            while (sample >= slowStarts_[c] + slowChunks_[c]->samples()) ++c;
            const SlowFlowChunk& chunk = *slowChunks_[c];
            const std::size_t s = sample - slowStarts_[c];
            visit(chunk.tau[s], &chunk.a[s * n_], &chunk.phi[s * n_]);
        }
    }
    // The first slow-flow sample with τ ≥ tau (lower) or τ > tau (upper); slowSamples() if none.
    std::size_t slowLowerBound(double tau) const;
    std::size_t slowUpperBound(double tau) const;
    // Linear interpolation of a_i, φ_i at τ; false outside the computed range. A caller asking
    // at increasing τ passes a cursor (start at 0): the search then starts from the last interval
    // instead of bisecting every time (same result).
    bool slowFlowAt(double tau, std::size_t i, double& a, double& phi,
                    std::size_t* cursor = nullptr) const;

    // Writes the stored trace (decimated history, then full-resolution recent samples) as CSV.
    bool writeCsv(const std::string& path, std::string* error) const;

  private:
    // A uniform run of the decimated history: global indices first + k·stride.
    struct Block {
        std::uint64_t first = 0;
        std::size_t stride = 1;
        std::shared_ptr<TraceChunk> data;  // the store's own: thinned in place
        std::uint64_t end() const { return first + data->samples() * stride; }
    };

    template <class Visit>
    void forEachSample(double tauFrom, Visit&& visit) const;
    std::vector<TraceCurve> curves(double tauFrom, const std::vector<std::size_t>& which,
                                   std::size_t maxPoints, bool velocity) const;
    void addPiece(const HistorySlice::Piece& piece);
    void closeTail();
    void beginThinning(std::size_t stride);
    void thinSome(std::size_t budgetSamples);
    // An empty block for new data: a spare one if any, else a fresh one of blockSamples_.
    std::shared_ptr<TraceChunk> takeBlock();
    static std::size_t chunkBytes(const TraceChunk& c);
    // First block whose last τ is ≥ tau (blocks_.size() if none).
    std::size_t blockAtOrAfter(double tau) const;
    // The stored samples with τ ≥ tauFrom in time order, as index ranges of blocks and chunks.
    struct Segment {
        const TraceChunk* chunk;
        std::size_t begin, end;
    };
    std::vector<Segment> segments(double tauFrom) const;
    struct SlowAt {
        const SlowFlowChunk* chunk;
        std::size_t s;
        std::size_t c;  // the chunk's index
        double tau() const { return chunk->tau[s]; }
    };
    // The samples after and before `at` (which must exist).
    SlowAt nextSlow(const SlowAt& at) const;
    SlowAt previousSlow(const SlowAt& at) const;
    std::size_t slowTotal() const;  // samples held, the truncated ones included
    template <class Bound>
    std::size_t slowBound(double tau, Bound bound) const;
    SlowAt slowAt(std::size_t sample) const {
        const std::size_t c = static_cast<std::size_t>(
            std::upper_bound(slowStarts_.begin(), slowStarts_.end(), sample) - slowStarts_.begin() -
            1);
        return {slowChunks_[c].get(), sample - slowStarts_[c], c};
    }

    std::size_t budget_;
    std::size_t n_ = 0;
    double h_ = 0.0;
    std::size_t recentCapacity_ = 0;
    std::uint64_t received_ = 0, revision_ = 0;

    std::deque<TraceChunkPtr> recent_;
    std::size_t recentCount_ = 0, recentBytes_ = 0;

    HistoryDecimator decimator_;  // used only for appends without a slice
    std::size_t stride_ = 1, historyCapacity_ = 0, blockSamples_ = 0;
    std::vector<Block> blocks_;
    std::shared_ptr<TraceChunk> tail_;  // blocks_.back().data while it is still filling
    std::vector<std::shared_ptr<TraceChunk>> spare_;  // emptied blocks, capacity kept
    std::size_t historyCount_ = 0, historyBytes_ = 0, spareBytes_ = 0;
    std::uint64_t blocksTaken_ = 0;
    bool thinning_ = false;       // some blocks are finer than stride_
    std::size_t thinCursor_ = 0;  // while thinning: blocks before it are at stride_

    std::vector<SlowFlowChunkPtr> slowChunks_;
    std::vector<std::size_t> slowStarts_;  // sample index of each chunk's first sample
    std::size_t slowCount_ = 0, slowBytes_ = 0;
    std::uint64_t slowSeen_ = 0;
    double slowLimit_ = 0.0;
};

}  // namespace chainlab::ui
