// The bounded history of a run, kept in the GUI thread (PlotJuggler's "one shared store").
// Two tiers: the most recent samples at full resolution, held as the worker's own immutable
// chunks (no copy), enough for the analysis window and the sliding plots; and the whole history
// decimated — every stride-th sample, the stride doubling whenever the history outgrows its
// memory budget — so a run of 1e7 samples stays within a few hundred MB.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "chainlab/trace.hpp"

namespace chainlab::ui {

// One plotted curve: abscissa and ordinate.
struct TraceCurve {
    std::vector<double> t, y;
};

class TraceStore {
  public:
    explicit TraceStore(std::size_t historyBudgetBytes = 192u << 20);

    // Starts a new run of n oscillators on grid step h, keeping at least recentSamples at full
    // resolution.
    void reset(std::size_t n, double gridStep, std::size_t recentSamples);
    void append(const TraceChunkPtr& chunk);

    // Slow flow of the same run (decimated on arrival: it varies slowly). Samples after
    // truncateSlowFlowAt(τ) are dropped: after a live change the slow flow of the initial
    // parameters no longer describes the run.
    void resetSlowFlow();
    void appendSlowFlow(const SlowFlowChunk& chunk, std::size_t keepEvery);
    void truncateSlowFlowAt(double tau);

    std::size_t n() const { return n_; }
    double gridStep() const { return h_; }
    bool empty() const { return received_ == 0; }
    std::uint64_t receivedSamples() const { return received_; }
    std::uint64_t revision() const { return revision_; }
    double firstTau() const;
    double lastTau() const;
    std::size_t historyStride() const { return stride_; }
    std::size_t historySamples() const { return histTau_.size(); }
    std::size_t recentSamples() const { return recentCount_; }
    std::size_t memoryBytes() const;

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
    // index arithmetic: O(maxPoints), whatever the length of the history.
    std::vector<TraceCurve> stridedPositions(double tauFrom, const std::vector<std::size_t>& which,
                                             std::size_t maxPoints) const;
    // Undecimated samples of the full-resolution tier with τ ≥ tauFrom.
    std::vector<TraceChunkPtr> recentChunks(double tauFrom) const;
    double recentFirstTau() const;

    // Slow flow: τ, a_i, φ_i (oscillator i = 1..n).
    const std::vector<double>& slowTau() const { return slowTau_; }
    double slowA(std::size_t sample, std::size_t i) const { return slowA_[sample * n_ + i - 1]; }
    double slowPhi(std::size_t sample, std::size_t i) const {
        return slowPhi_[sample * n_ + i - 1];
    }
    // Linear interpolation of a_i, φ_i at τ; false outside the computed range.
    bool slowFlowAt(double tau, std::size_t i, double& a, double& phi) const;

    // Writes the stored trace (decimated history, then full-resolution recent samples) as CSV.
    bool writeCsv(const std::string& path, std::string* error) const;

  private:
    template <class Visit>
    void forEachSample(double tauFrom, Visit&& visit) const;
    std::vector<TraceCurve> curves(double tauFrom, const std::vector<std::size_t>& which,
                                   std::size_t maxPoints, bool velocity) const;
    void compactHistory();

    std::size_t budget_;
    std::size_t n_ = 0;
    double h_ = 0.0;
    std::size_t recentCapacity_ = 0;
    std::uint64_t received_ = 0, revision_ = 0;

    std::deque<TraceChunkPtr> recent_;
    std::size_t recentCount_ = 0;

    std::size_t stride_ = 1, historyCapacity_ = 0;
    std::vector<double> histTau_, histX0_, histX_, histV_;

    std::vector<double> slowTau_, slowA_, slowPhi_;
    std::uint64_t slowSeen_ = 0;
    double slowLimit_ = 0.0;
};

}  // namespace chainlab::ui
