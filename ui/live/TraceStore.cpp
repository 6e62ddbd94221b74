#include "TraceStore.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

#include "chainlab/files/trace_csv.hpp"

namespace chainlab::ui {

namespace {

// A history block aims at about this size: small enough that thinning or freeing one costs well
// under a millisecond in the GUI thread, large enough that the blocks stay few.
constexpr std::size_t kBlockBytes = 1u << 20;

void copySample(const TraceChunk& from, std::size_t s, TraceChunk& to) {
    const std::size_t n = from.n;
    to.tau.push_back(from.tau[s]);
    to.x0.push_back(from.x0[s]);
    to.X.insert(to.X.end(), from.X.begin() + s * n, from.X.begin() + (s + 1) * n);
    to.V.insert(to.V.end(), from.V.begin() + s * n, from.V.begin() + (s + 1) * n);
}

// Samples `to` can hold without reallocating.
std::size_t capacitySamples(const TraceChunk& c) {
    const std::size_t n = std::max<std::size_t>(1, c.n);
    return std::min({c.tau.capacity(), c.x0.capacity(), c.X.capacity() / n, c.V.capacity() / n});
}

// Appends samples [from, ...) of `src` to `to`, as many as its capacity takes (four bulk copies,
// no reallocation); returns how many.
std::size_t fillFrom(const TraceChunk& src, std::size_t from, TraceChunk& to) {
    const std::size_t n = src.n;
    const std::size_t m = std::min(src.samples() - from, capacitySamples(to) - to.samples());
    const auto row = [n](std::size_t s) { return static_cast<std::ptrdiff_t>(s * n); };
    const auto at = [](std::size_t s) { return static_cast<std::ptrdiff_t>(s); };
    to.tau.insert(to.tau.end(), src.tau.begin() + at(from), src.tau.begin() + at(from + m));
    to.x0.insert(to.x0.end(), src.x0.begin() + at(from), src.x0.begin() + at(from + m));
    to.X.insert(to.X.end(), src.X.begin() + row(from), src.X.begin() + row(from + m));
    to.V.insert(to.V.end(), src.V.begin() + row(from), src.V.begin() + row(from + m));
    return m;
}

// Writes sample k of `src` as sample x of `to`: overwritten when x < to.samples(), else
// appended (x == to.samples(), within its capacity). When to is src, x <= k: the thinning only
// moves samples towards lower indices, so rows never overlap.
void putSample(const TraceChunk& src, std::size_t k, TraceChunk& to, std::size_t x) {
    const std::size_t n = src.n;
    if (x < to.samples()) {
        if (&src == &to && x == k) return;
        to.tau[x] = src.tau[k];
        to.x0[x] = src.x0[k];
        std::copy_n(src.X.begin() + static_cast<std::ptrdiff_t>(k * n), n,
                    to.X.begin() + static_cast<std::ptrdiff_t>(x * n));
        std::copy_n(src.V.begin() + static_cast<std::ptrdiff_t>(k * n), n,
                    to.V.begin() + static_cast<std::ptrdiff_t>(x * n));
        return;
    }
    copySample(src, k, to);
}

void resizeSamples(TraceChunk& c, std::size_t samples) {
    c.tau.resize(samples);
    c.x0.resize(samples);
    c.X.resize(samples * c.n);
    c.V.resize(samples * c.n);
}

void reserveSamples(TraceChunk& c, std::size_t samples) {
    c.tau.reserve(samples);
    c.x0.reserve(samples);
    c.X.reserve(samples * c.n);
    c.V.reserve(samples * c.n);
}

// Frees a large history elsewhere: releasing a few hundred MB of pages takes tens of ms.
template <class... Containers>
void releaseElsewhere(std::size_t bytes, Containers&... containers) {
    if (bytes < (32u << 20)) {
        (containers.clear(), ...);
        return;
    }
    std::thread([](auto... owned) { (owned.clear(), ...); }, std::move(containers)...).detach();
    (containers.clear(), ...);
}

}  // namespace

void HistoryDecimator::reset(std::size_t n, std::size_t capacity) {
    n_ = n;
    capacity_ = std::max<std::size_t>(1, capacity);
    stride_ = 1;
    received_ = 0;
}

HistorySlicePtr HistoryDecimator::decimate(const TraceChunk& chunk) {
    auto slice = std::make_shared<HistorySlice>();
    std::shared_ptr<TraceChunk> piece;
    for (std::size_t s = 0; s < chunk.samples(); ++s) {
        if (received_ % stride_ == 0) {
            if (!piece) {
                piece = std::make_shared<TraceChunk>();
                piece->n = n_;
                reserveSamples(*piece, (chunk.samples() - s + stride_ - 1) / stride_);
                slice->pieces.push_back({received_, stride_, piece});
            }
            copySample(chunk, s, *piece);
        }
        ++received_;
        // The samples kept so far are exactly the multiples of the stride below received_.
        if ((received_ + stride_ - 1) / stride_ > capacity_) {
            stride_ *= 2;
            piece.reset();  // a piece is uniform: the next kept sample opens a new one
        }
    }
    slice->receivedAfter = received_;
    slice->strideAfter = stride_;
    return slice;
}

TraceStore::TraceStore(std::size_t historyBudgetBytes) : budget_(historyBudgetBytes) {}

std::size_t TraceStore::chunkBytes(const TraceChunk& c) {
    return (c.tau.capacity() + c.x0.capacity() + c.X.capacity() + c.V.capacity()) * sizeof(double);
}

void TraceStore::reset(std::size_t n, double gridStep, std::size_t recentSamples) {
    releaseElsewhere(historyBytes_ + spareBytes_ + recentBytes_, blocks_, recent_, spare_);
    tail_.reset();
    n_ = n;
    h_ = gridStep;
    recentCapacity_ = std::max<std::size_t>(recentSamples, 16);
    received_ = 0;
    ++revision_;
    recentCount_ = 0;
    recentBytes_ = 0;
    stride_ = 1;
    const std::size_t bytesPerSample = (2 + 2 * n) * sizeof(double);
    historyCapacity_ = std::max<std::size_t>(4096, budget_ / bytesPerSample);
    blockSamples_ = std::clamp<std::size_t>(kBlockBytes / bytesPerSample, 64, historyCapacity_);
    historyCount_ = 0;
    historyBytes_ = 0;
    spareBytes_ = 0;
    blocksTaken_ = 0;
    thinning_ = false;
    thinCursor_ = 0;
    // Nothing is reserved up front: the history grows block by block as the run goes.
    decimator_.reset(n, historyCapacity_);
    resetSlowFlow();
}

void TraceStore::append(const TraceChunkPtr& chunk, const HistorySlicePtr& slice) {
    if (!chunk || chunk->n != n_ || chunk->samples() == 0) return;
    const HistorySlicePtr history = slice ? slice : decimator_.decimate(*chunk);
    std::size_t added = 0;
    for (const HistorySlice::Piece& piece : history->pieces) {
        if (!piece.samples || piece.samples->n != n_) continue;
        addPiece(piece);
        added += piece.samples->samples();
    }
    if (history->strideAfter > stride_) beginThinning(history->strideAfter);
    received_ += chunk->samples();
    // Thinning scans old samples four times as fast as new ones come in (it copies only the
    // kept half, in place): done after a quarter of the way to the next doubling, so the blocks
    // it frees are spare before new data needs them.
    if (thinning_) thinSome(std::max(4 * added, blockSamples_ / 2));

    recent_.push_back(chunk);
    recentCount_ += chunk->samples();
    recentBytes_ += chunkBytes(*chunk);
    while (recent_.size() > 1 && recentCount_ - recent_.front()->samples() >= recentCapacity_) {
        recentCount_ -= recent_.front()->samples();
        recentBytes_ -= chunkBytes(*recent_.front());
        recent_.pop_front();
    }
    ++revision_;
}

void TraceStore::beginThinning(std::size_t stride) {
    if (stride <= stride_) return;
    stride_ = stride;
    closeTail();
    thinning_ = !blocks_.empty();
    thinCursor_ = 0;
}

void TraceStore::closeTail() {
    tail_.reset();
}

std::shared_ptr<TraceChunk> TraceStore::takeBlock() {
    // A pending thinning frees blocks: let it run ahead rather than take fresh memory.
    while (spare_.empty() && thinning_) thinSome(blockSamples_);
    if (!spare_.empty()) {
        std::shared_ptr<TraceChunk> block = std::move(spare_.back());
        spare_.pop_back();
        spareBytes_ -= chunkBytes(*block);
        return block;
    }
    auto block = std::make_shared<TraceChunk>();
    block->n = n_;
    reserveSamples(*block, blockSamples_);
    ++blocksTaken_;
    return block;
}

void TraceStore::addPiece(const HistorySlice::Piece& piece) {
    if (piece.stride > stride_) beginThinning(piece.stride);
    const TraceChunk& p = *piece.samples;
    const std::size_t m = p.samples();
    if (m == 0) return;
    historyCount_ += m;
    if (spare_.empty() && !thinning_ && 2 * m >= blockSamples_) {
        // Growing, and big enough to be a block of its own: linked, not copied (its pages were
        // touched by the worker; fresh ones here would fault in the GUI thread).
        blocks_.push_back({piece.first, piece.stride, piece.samples});
        historyBytes_ += chunkBytes(p);
        tail_.reset();
        ++blocksTaken_;
        return;
    }
    std::size_t done = 0;
    if (tail_ && blocks_.back().stride == piece.stride && blocks_.back().end() == piece.first)
        done = fillFrom(p, 0, *tail_);  // its reserved room: an O(piece) copy
    while (done < m) {
        tail_ = takeBlock();
        blocks_.push_back({piece.first + done * piece.stride, piece.stride, tail_});
        historyBytes_ += chunkBytes(*tail_);
        done += fillFrom(p, done, *tail_);
    }
    if (piece.stride < stride_ && !thinning_) {
        thinning_ = true;
        thinCursor_ = blocks_.size() - 1;
    }
}

// Compacts runs of blocks finer than the stride, in place, to the samples whose index is a
// multiple of it, scanning about budgetSamples samples per call. The kept samples are written
// densely, block after block, from the first block of the run (or the room left in the thinned
// block before it): a write never overtakes the read, so no sample is overwritten unread. The
// blocks left empty become spare.
void TraceStore::thinSome(std::size_t budgetSamples) {
    while (thinning_ && budgetSamples > 0) {
        while (thinCursor_ < blocks_.size() && blocks_[thinCursor_].stride >= stride_)
            ++thinCursor_;
        if (thinCursor_ >= blocks_.size()) {
            thinning_ = false;
            break;
        }
        const std::size_t from = thinCursor_;
        std::size_t to = from, scanned = 0;
        while (to < blocks_.size() && blocks_[to].stride < stride_ && scanned < budgetSamples) {
            if (blocks_[to].data == tail_) closeTail();
            scanned += std::max<std::size_t>(1, blocks_[to].data->samples());
            ++to;
        }
        // The first block written: the thinned one before, while it has room and joins on.
        std::size_t d = from, x = 0;
        if (from > 0) {
            const Block& w = blocks_[from - 1];
            const std::size_t k0 =
                (stride_ - blocks_[from].first % stride_) % stride_ / blocks_[from].stride;
            if (w.stride == stride_ && w.data != tail_ &&
                w.end() == blocks_[from].first + k0 * blocks_[from].stride &&
                w.data->samples() < capacitySamples(*w.data)) {
                d = from - 1;
                x = w.data->samples();
            }
        }
        std::size_t cap = capacitySamples(*blocks_[d].data);
        std::vector<std::uint64_t> firsts(to - from, 0);  // of the written blocks from `from` on
        for (std::size_t r = from; r < to; ++r) {
            const std::uint64_t first = blocks_[r].first;
            const std::size_t stride = blocks_[r].stride, ratio = stride_ / stride;
            const TraceChunk& src = *blocks_[r].data;
            const std::size_t m = src.samples();
            historyCount_ -= m;
            for (std::size_t k = (stride_ - first % stride_) % stride_ / stride; k < m;
                 k += ratio) {
                if (x == cap) {
                    resizeSamples(*blocks_[d].data, x);
                    ++d;  // d <= r: the write is never ahead of the read
                    x = 0;
                    cap = capacitySamples(*blocks_[d].data);
                }
                if (x == 0) firsts[d - from] = first + k * stride;
                putSample(src, k, *blocks_[d].data, x++);
                ++historyCount_;
            }
        }
        // Blocks [from, end) hold the kept samples (end = from: none); the rest of the run is
        // empty now.
        std::size_t end = from;
        if (x > 0) {
            resizeSamples(*blocks_[d].data, x);
            end = std::max(from, d + 1);
        }
        for (std::size_t b = from; b < end; ++b) {
            blocks_[b].first = firsts[b - from];
            blocks_[b].stride = stride_;
        }
        for (std::size_t b = end; b < to; ++b) {
            // Kept, with its capacity, for new data.
            std::shared_ptr<TraceChunk>& data = blocks_[b].data;
            historyBytes_ -= chunkBytes(*data);
            resizeSamples(*data, 0);
            spareBytes_ += chunkBytes(*data);
            spare_.push_back(std::move(data));
        }
        blocks_.erase(blocks_.begin() + static_cast<std::ptrdiff_t>(end),
                      blocks_.begin() + static_cast<std::ptrdiff_t>(to));
        thinCursor_ = end;
        budgetSamples -= std::min(budgetSamples, scanned);
    }
}

void TraceStore::resetSlowFlow() {
    releaseElsewhere(slowBytes_, slowChunks_);
    slowStarts_.clear();
    slowCount_ = 0;
    slowBytes_ = 0;
    slowSeen_ = 0;
    slowLimit_ = std::numeric_limits<double>::infinity();
    ++revision_;
}

void TraceStore::appendSlowFlow(const SlowFlowChunkPtr& chunk, std::size_t keepEvery) {
    if (!chunk || chunk->n != n_ || chunk->samples() == 0) return;
    keepEvery = std::max<std::size_t>(1, keepEvery);
    SlowFlowChunkPtr kept = chunk;  // all samples kept: the worker's chunk itself
    if (keepEvery > 1) {
        auto some = std::make_shared<SlowFlowChunk>();
        some->n = n_;
        for (std::size_t s = 0; s < chunk->samples(); ++s) {
            if ((slowSeen_ + s) % keepEvery != 0) continue;
            some->tau.push_back(chunk->tau[s]);
            some->a.insert(some->a.end(), chunk->a.begin() + s * n_,
                           chunk->a.begin() + (s + 1) * n_);
            some->phi.insert(some->phi.end(), chunk->phi.begin() + s * n_,
                             chunk->phi.begin() + (s + 1) * n_);
        }
        kept = std::move(some);
    }
    slowSeen_ += chunk->samples();
    ++revision_;
    // Samples after the limit are dropped; τ grows, so so are all later chunks.
    if (kept->samples() == 0 || slowCount_ < slowTotal() || kept->tau.front() > slowLimit_) return;
    slowStarts_.push_back(slowTotal());
    slowChunks_.push_back(kept);
    slowBytes_ +=
        (kept->tau.capacity() + kept->a.capacity() + kept->phi.capacity()) * sizeof(double);
    slowCount_ += static_cast<std::size_t>(
        std::upper_bound(kept->tau.begin(), kept->tau.end(), slowLimit_) - kept->tau.begin());
}

void TraceStore::truncateSlowFlowAt(double tau) {
    slowLimit_ = std::min(slowLimit_, tau);
    slowCount_ = slowUpperBound(slowLimit_);
    ++revision_;
}

std::size_t TraceStore::slowTotal() const {
    return slowChunks_.empty() ? 0 : slowStarts_.back() + slowChunks_.back()->samples();
}

// Bisections over the chunks' first τ, then within one chunk's τ array: O(log chunks + log
// chunk) with plain array reads (an index bisection looked up the chunk of every probe).
template <class Bound>
std::size_t TraceStore::slowBound(double tau, Bound bound) const {
    if (slowCount_ == 0) return 0;
    const auto after = std::upper_bound(
        slowChunks_.begin(), slowChunks_.end(), tau,
        [](double t, const SlowFlowChunkPtr& chunk) { return t < chunk->tau.front(); });
    // Chunks are non-empty; the bound lies in the last chunk that starts at or before τ.
    const std::size_t c = after == slowChunks_.begin()
                              ? 0
                              : static_cast<std::size_t>(after - slowChunks_.begin()) - 1;
    const std::vector<double>& t = slowChunks_[c]->tau;
    const auto within = static_cast<std::size_t>(bound(t.begin(), t.end(), tau) - t.begin());
    return std::min(slowStarts_[c] + within, slowCount_);
}

std::size_t TraceStore::slowLowerBound(double tau) const {
    return slowBound(
        tau, [](auto first, auto last, double t) { return std::lower_bound(first, last, t); });
}

std::size_t TraceStore::slowUpperBound(double tau) const {
    return slowBound(
        tau, [](auto first, auto last, double t) { return std::upper_bound(first, last, t); });
}

TraceStore::SlowAt TraceStore::nextSlow(const SlowAt& at) const {
    if (at.s + 1 < at.chunk->samples()) return {at.chunk, at.s + 1, at.c};
    return {slowChunks_[at.c + 1].get(), 0, at.c + 1};
}

TraceStore::SlowAt TraceStore::previousSlow(const SlowAt& at) const {
    if (at.s > 0) return {at.chunk, at.s - 1, at.c};
    const SlowFlowChunk* before = slowChunks_[at.c - 1].get();
    return {before, before->samples() - 1, at.c - 1};
}

bool TraceStore::slowFlowAt(double tau, std::size_t i, double& a, double& phi,
                            std::size_t* cursor) const {
    if (slowCount_ < 2 || i < 1 || i > n_ || tau < slowTau(0) || tau > slowTau(slowCount_ - 1))
        return false;
    // k = the first sample with τ > tau, kept within [1, count − 1] (the interval's right end).
    // With a cursor: a few steps from the last interval, else (a sparse caller on a dense slow
    // flow, or backwards) the bisection — a walk over the whole gap would cost O(samples). The
    // chunk of k is looked up once; the steps and the interval's ends move within the chunks.
    std::size_t k = cursor ? std::clamp<std::size_t>(*cursor, 1, slowCount_ - 1) : 0;
    SlowAt right{};
    const bool inside = [&] {
        if (!cursor) return false;
        right = slowAt(k);
        if (previousSlow(right).tau() > tau) return false;
        for (int steps = 0; steps < 8; ++steps, ++k, right = nextSlow(right)) {
            if (k == slowCount_ - 1 || right.tau() > tau) return true;
        }
        return false;
    }();
    if (!inside) {
        k = std::clamp<std::size_t>(slowUpperBound(tau), 1, slowCount_ - 1);
        right = slowAt(k);
    }
    if (cursor) *cursor = k;
    const SlowAt left = previousSlow(right);
    const double t0 = left.tau(), t1 = right.tau();
    const double f = t1 > t0 ? (tau - t0) / (t1 - t0) : 0.0;
    const std::size_t l = left.s * n_ + i - 1, r = right.s * n_ + i - 1;
    a = left.chunk->a[l] + f * (right.chunk->a[r] - left.chunk->a[l]);
    phi = left.chunk->phi[l] + f * (right.chunk->phi[r] - left.chunk->phi[l]);
    return true;
}

double TraceStore::firstTau() const {
    if (!blocks_.empty()) return blocks_.front().data->tau.front();
    return recent_.empty() ? 0.0 : recent_.front()->tau.front();
}

double TraceStore::lastTau() const {
    return recent_.empty() ? 0.0 : recent_.back()->tau.back();
}

double TraceStore::recentFirstTau() const {
    return recent_.empty() ? 0.0 : recent_.front()->tau.front();
}

std::size_t TraceStore::memoryBytes() const {
    return historyBytes_ + spareBytes_ + recentBytes_ + slowBytes_;
}

std::size_t TraceStore::blockAtOrAfter(double tau) const {
    const auto it = std::partition_point(
        blocks_.begin(), blocks_.end(), [tau](const Block& b) { return b.data->tau.back() < tau; });
    return static_cast<std::size_t>(it - blocks_.begin());
}

bool TraceStore::latest(double& tau, double& x0, std::vector<double>& X,
                        std::vector<double>& V) const {
    if (recent_.empty()) return false;
    const TraceChunk& c = *recent_.back();
    const std::size_t s = c.samples() - 1;
    tau = c.tau[s];
    x0 = c.x0[s];
    X.assign(c.X.begin() + s * n_, c.X.begin() + (s + 1) * n_);
    V.assign(c.V.begin() + s * n_, c.V.begin() + (s + 1) * n_);
    return true;
}

bool TraceStore::sampleNear(double tau, double& tauOut, double& x0, std::vector<double>& X,
                            std::vector<double>& V) const {
    if (empty()) return false;
    if (!recent_.empty() && tau >= recent_.front()->tau.front()) {
        for (const TraceChunkPtr& c : recent_) {
            if (tau > c->tau.back() && c != recent_.back()) continue;
            auto it = std::lower_bound(c->tau.begin(), c->tau.end(), tau);
            std::size_t s = static_cast<std::size_t>(it - c->tau.begin());
            if (s >= c->samples()) s = c->samples() - 1;
            tauOut = c->tau[s];
            x0 = c->x0[s];
            X.assign(c->X.begin() + s * n_, c->X.begin() + (s + 1) * n_);
            V.assign(c->V.begin() + s * n_, c->V.begin() + (s + 1) * n_);
            return true;
        }
    }
    if (blocks_.empty()) return false;
    const std::size_t b = std::min(blockAtOrAfter(tau), blocks_.size() - 1);
    const TraceChunk& c = *blocks_[b].data;
    std::size_t s =
        static_cast<std::size_t>(std::lower_bound(c.tau.begin(), c.tau.end(), tau) - c.tau.begin());
    if (s >= c.samples()) s = c.samples() - 1;
    tauOut = c.tau[s];
    x0 = c.x0[s];
    X.assign(c.X.begin() + s * n_, c.X.begin() + (s + 1) * n_);
    V.assign(c.V.begin() + s * n_, c.V.begin() + (s + 1) * n_);
    return true;
}

std::vector<TraceStore::Segment> TraceStore::segments(double tauFrom) const {
    std::vector<Segment> out;
    const double recentStart =
        recent_.empty() ? std::numeric_limits<double>::infinity() : recent_.front()->tau.front();
    if (tauFrom < recentStart) {
        for (std::size_t b = blockAtOrAfter(tauFrom); b < blocks_.size(); ++b) {
            const TraceChunk& c = *blocks_[b].data;
            if (c.tau.front() >= recentStart) break;
            const auto from = std::lower_bound(c.tau.begin(), c.tau.end(), tauFrom);
            const auto to = std::lower_bound(from, c.tau.end(), recentStart);
            if (from < to)
                out.push_back({&c, static_cast<std::size_t>(from - c.tau.begin()),
                               static_cast<std::size_t>(to - c.tau.begin())});
        }
    }
    for (const TraceChunkPtr& c : recent_) {
        if (c->tau.back() < tauFrom) continue;
        const auto from = std::lower_bound(c->tau.begin(), c->tau.end(), tauFrom);
        out.push_back({c.get(), static_cast<std::size_t>(from - c->tau.begin()), c->samples()});
    }
    return out;
}

// Visits (τ, X_0, X row, V row) for every stored sample with τ ≥ tauFrom in time order: the
// decimated history up to where the full-resolution tier begins, then that tier.
template <class Visit>
void TraceStore::forEachSample(double tauFrom, Visit&& visit) const {
    for (const Segment& g : segments(tauFrom))
        for (std::size_t s = g.begin; s < g.end; ++s)
            visit(g.chunk->tau[s], g.chunk->x0[s], &g.chunk->X[s * n_], &g.chunk->V[s * n_]);
}

std::vector<TraceCurve> TraceStore::curves(double tauFrom, const std::vector<std::size_t>& which,
                                           std::size_t maxPoints, bool velocity) const {
    std::vector<TraceCurve> out(which.size());
    if (empty()) return out;
    // The count, from the segments' bounds, chooses the bucket size of the min/max decimation.
    const std::vector<Segment> segs = segments(tauFrom);
    std::size_t count = 0;
    for (const Segment& g : segs) count += g.end - g.begin;
    const std::size_t bucket = maxPoints >= 2 && count > maxPoints ? 2 * count / maxPoints + 1 : 1;
    // One curve at a time, each a strided walk through the samples' rows.
    for (std::size_t k = 0; k < which.size(); ++k) {
        const std::size_t i = which[k];
        TraceCurve& curve = out[k];
        curve.t.reserve(2 * count / bucket + 2);
        curve.y.reserve(2 * count / bucket + 2);
        double tMin = 0, yMin = 0, tMax = 0, yMax = 0;
        std::size_t inBucket = 0;
        for (const Segment& g : segs) {
            const TraceChunk& c = *g.chunk;
            // The exciter has no velocity in the trace: NaN.
            const double* column = i == 0 ? (velocity ? nullptr : c.x0.data())
                                          : (velocity ? c.V.data() : c.X.data()) + (i - 1);
            const std::size_t stride = i == 0 ? 1 : n_;
            for (std::size_t s = g.begin; s < g.end; ++s) {
                const double tau = c.tau[s];
                const double y =
                    column ? column[s * stride] : std::numeric_limits<double>::quiet_NaN();
                if (bucket == 1) {
                    curve.t.push_back(tau);
                    curve.y.push_back(y);
                    continue;
                }
                if (inBucket == 0 || y < yMin) tMin = tau, yMin = y;
                if (inBucket == 0 || y > yMax) tMax = tau, yMax = y;
                if (++inBucket == bucket) {
                    const bool minFirst = tMin <= tMax;
                    curve.t.push_back(minFirst ? tMin : tMax);
                    curve.y.push_back(minFirst ? yMin : yMax);
                    curve.t.push_back(minFirst ? tMax : tMin);
                    curve.y.push_back(minFirst ? yMax : yMin);
                    inBucket = 0;
                }
            }
        }
    }
    return out;
}

std::vector<TraceCurve> TraceStore::positions(double tauFrom, const std::vector<std::size_t>& which,
                                              std::size_t maxPoints) const {
    return curves(tauFrom, which, maxPoints, false);
}

std::vector<TraceCurve> TraceStore::velocities(double tauFrom,
                                               const std::vector<std::size_t>& which,
                                               std::size_t maxPoints) const {
    return curves(tauFrom, which, maxPoints, true);
}

std::vector<TraceCurve> TraceStore::stridedPositions(double tauFrom,
                                                     const std::vector<std::size_t>& which,
                                                     std::size_t maxPoints) const {
    std::vector<TraceCurve> out(which.size());
    if (empty()) return out;
    const std::vector<Segment> parts = segments(tauFrom);
    std::size_t total = 0;
    for (const Segment& g : parts) total += g.end - g.begin;
    const std::size_t stride =
        std::max<std::size_t>(1, total / std::max<std::size_t>(1, maxPoints));
    for (TraceCurve& c : out) {
        c.t.reserve(total / stride + 1);
        c.y.reserve(total / stride + 1);
    }
    std::size_t offset = 0;  // of the next strided sample into the next segment
    for (const Segment& g : parts) {
        const TraceChunk& c = *g.chunk;
        std::size_t s = g.begin + offset;
        for (; s < g.end; s += stride) {
            for (std::size_t k = 0; k < which.size(); ++k) {
                out[k].t.push_back(c.tau[s]);
                out[k].y.push_back(which[k] == 0 ? c.x0[s] : c.X[s * n_ + which[k] - 1]);
            }
        }
        offset = s - g.end;
    }
    return out;
}

std::vector<TraceChunkPtr> TraceStore::recentChunks(double tauFrom) const {
    std::vector<TraceChunkPtr> out;
    for (const TraceChunkPtr& c : recent_)
        if (c->tau.back() >= tauFrom) out.push_back(c);
    return out;
}

bool TraceStore::writeCsv(const std::string& path, std::string* error) const {
    TraceCsvWriter writer(path, n_);
    if (!writer.open(error)) return false;
    // Re-chunk so the writer sees whole samples in time order, 4096 at a time.
    TraceChunk chunk;
    chunk.n = n_;
    auto flush = [&] {
        if (chunk.samples() > 0) writer.write(chunk);
        chunk.tau.clear();
        chunk.x0.clear();
        chunk.X.clear();
        chunk.V.clear();
    };
    forEachSample(-std::numeric_limits<double>::infinity(),
                  [&](double tau, double x0, const double* X, const double* V) {
                      chunk.tau.push_back(tau);
                      chunk.x0.push_back(x0);
                      chunk.X.insert(chunk.X.end(), X, X + n_);
                      chunk.V.insert(chunk.V.end(), V, V + n_);
                      if (chunk.samples() >= 4096) flush();
                  });
    flush();
    return writer.commit(error);
}

}  // namespace chainlab::ui
