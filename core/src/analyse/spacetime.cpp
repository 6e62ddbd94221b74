#include "chainlab/analyse/spacetime.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace chainlab {

std::size_t oscillatorBinCount(std::size_t n, std::size_t bins) {
    return std::max<std::size_t>(1, std::min(n, bins));
}

std::size_t oscillatorBinFirst(std::size_t n, std::size_t binCount, std::size_t bin) {
    return bin * n / binCount;
}

std::size_t samplesPerColumnFor(std::size_t samples, std::size_t columns) {
    columns = std::max<std::size_t>(1, columns);
    return std::max<std::size_t>(1, (samples + columns - 1) / columns);
}

SpaceTimeAccumulator::SpaceTimeAccumulator(std::size_t n, std::size_t oscillatorBins,
                                           std::size_t samplesPerColumn, double tauFrom,
                                           std::size_t maxColumns)
    : n_(n),
      bins_(oscillatorBinCount(n, oscillatorBins)),
      samplesPerColumn_(std::max<std::size_t>(1, samplesPerColumn)),
      maxColumns_(std::max<std::size_t>(1, maxColumns)),
      tauFrom_(tauFrom),
      binOf_(n) {
    firstOf_.resize(bins_);
    for (std::size_t b = 0; b < bins_; ++b) {
        firstOf_[b] = oscillatorBinFirst(n, bins_, b);
        const std::size_t last = oscillatorBinFirst(n, bins_, b + 1);
        for (std::size_t i = oscillatorBinFirst(n, bins_, b); i < last; ++i) binOf_[i] = b;
    }
    open_.X.assign(bins_, 0.0);
}

void SpaceTimeAccumulator::alignColumns(std::uint64_t firstIndex) {
    const std::uint64_t phase = firstIndex % samplesPerColumn_;
    leadSkip_ = phase == 0 ? 0 : static_cast<std::size_t>(samplesPerColumn_ - phase);
}

void SpaceTimeAccumulator::clear() {
    columns_.clear();
    openSamples_ = completed_ = leadSkip_ = 0;
    seenAny_ = false;
    std::fill(open_.X.begin(), open_.X.end(), 0.0);
}

void SpaceTimeAccumulator::closeColumn() {
    if (openSamples_ == 0) return;
    if (columns_.size() >= maxColumns_) {
        // The dropped column's storage takes the new one: a live run closes a column every
        // sample or few, and an allocation and a free each time would cost more than the rest.
        // (A vector's copy assignment keeps its storage when it is large enough.)
        SpaceTimeColumn recycled = std::move(columns_.front());
        columns_.pop_front();
        recycled = open_;
        columns_.push_back(std::move(recycled));
    } else {
        columns_.push_back(open_);
    }
    ++completed_;
    openSamples_ = 0;
    std::fill(open_.X.begin(), open_.X.end(), 0.0);
}

void SpaceTimeAccumulator::add(const TraceChunk& chunk) {
    addChunk(chunk, leadSkip_, 0);
}

void SpaceTimeAccumulator::add(const std::vector<const TraceChunk*>& chunks) {
    // The samples this call takes (the filter of addChunk, on τ alone), and the columns they
    // close: all but the last maxColumns_ of those would be dropped again before the call ends.
    // τ increases within a chunk (a grid run's), so the samples it has to give are a suffix.
    std::size_t taken = 0;
    bool seen = seenAny_;
    double last = lastTau_;
    for (const TraceChunk* c : chunks) {
        if (c->n != n_) continue;
        const auto first = std::partition_point(c->tau.begin(), c->tau.end(), [&](double tau) {
            return tau < tauFrom_ || (seen && tau <= last);
        });
        if (first == c->tau.end()) continue;
        taken += static_cast<std::size_t>(c->tau.end() - first);
        seen = true;
        last = c->tau.back();
    }
    // The samples before the first aligned column pass by first (nothing is open then).
    const std::size_t lead = std::min(leadSkip_, taken);
    leadSkip_ -= lead;
    taken -= lead;
    const std::size_t closing = (openSamples_ + taken) / samplesPerColumn_;
    std::size_t skip = lead, dropped = 0;
    if (closing > maxColumns_) {
        dropped = closing - maxColumns_;
        skip += dropped * samplesPerColumn_ - openSamples_;
    }
    for (const TraceChunk* c : chunks) addChunk(*c, skip, dropped);
}

void SpaceTimeAccumulator::addChunk(const TraceChunk& chunk, std::size_t& skip,
                                    std::size_t dropped) {
    if (chunk.n != n_) return;
    std::size_t s = 0;
    if (skip > 0) {
        // The samples counted, not read (τ increasing: those taken are a suffix). The open column
        // and the `dropped` ones after it go by: the sample after them starts a column, as it
        // would have.
        s = static_cast<std::size_t>(
            std::partition_point(chunk.tau.begin(), chunk.tau.end(),
                                 [this](double tau) { return !takes(tau); }) -
            chunk.tau.begin());
        const std::size_t counted = std::min(skip, chunk.samples() - s);
        if (counted == 0) return;
        s += counted;
        seenAny_ = true;
        lastTau_ = chunk.tau[s - 1];
        skip -= counted;
        if (skip > 0) return;
        completed_ += dropped;
        openSamples_ = 0;
    }
    double* extreme = open_.X.data();
    for (; s < chunk.samples(); ++s) {
        // A sample seen before (chunks handed again after a catch-up) is skipped.
        if (!takes(chunk.tau[s])) continue;
        seenAny_ = true;
        lastTau_ = chunk.tau[s];
        if (openSamples_ == 0) open_.tauFrom = chunk.tau[s];
        open_.tauTo = chunk.tau[s];
        const double* row = chunk.X.data() + s * n_;
        // The first sample of a column sets every bin; the others replace a smaller |X|.
        if (openSamples_ == 0)
            for (std::size_t b = 0; b < bins_; ++b) extreme[b] = row[firstOf_[b]];
        if (bins_ == n_) {
            // A bin per oscillator (a short chain): the same cells without the bin lookup, and
            // a select rather than a branch the signal's signs would mispredict.
            for (std::size_t i = 0; i < n_; ++i) {
                const double x = row[i], e = extreme[i];
                extreme[i] = std::fabs(x) > std::fabs(e) ? x : e;
            }
        } else {
            for (std::size_t i = 0; i < n_; ++i) {
                double& e = extreme[binOf_[i]];
                e = std::fabs(row[i]) > std::fabs(e) ? row[i] : e;
            }
        }
        if (++openSamples_ == samplesPerColumn_) closeColumn();
    }
}

void SpaceTimeAccumulator::finish() {
    closeColumn();
}

}  // namespace chainlab
