#include "TraceStore.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "chainlab/io.hpp"

namespace chainlab::ui {

TraceStore::TraceStore(std::size_t historyBudgetBytes) : budget_(historyBudgetBytes) {}

void TraceStore::reset(std::size_t n, double gridStep, std::size_t recentSamples) {
    n_ = n;
    h_ = gridStep;
    recentCapacity_ = std::max<std::size_t>(recentSamples, 16);
    received_ = 0;
    ++revision_;
    recent_.clear();
    recentCount_ = 0;
    stride_ = 1;
    const std::size_t bytesPerSample = (2 + 2 * n) * sizeof(double);
    historyCapacity_ = std::max<std::size_t>(4096, budget_ / bytesPerSample);
    histTau_.clear();
    histX0_.clear();
    histX_.clear();
    histV_.clear();
    histTau_.shrink_to_fit();
    histX0_.shrink_to_fit();
    histX_.shrink_to_fit();
    histV_.shrink_to_fit();
    // Reserved up front (pages are committed only when written): growing a 100 MB vector by
    // reallocation would copy it in the GUI thread.
    histTau_.reserve(historyCapacity_ + 1);
    histX0_.reserve(historyCapacity_ + 1);
    histX_.reserve((historyCapacity_ + 1) * n);
    histV_.reserve((historyCapacity_ + 1) * n);
    resetSlowFlow();
}

void TraceStore::append(const TraceChunkPtr& chunk) {
    if (!chunk || chunk->n != n_ || chunk->samples() == 0) return;
    for (std::size_t s = 0; s < chunk->samples(); ++s, ++received_) {
        if (received_ % stride_ != 0) continue;
        histTau_.push_back(chunk->tau[s]);
        histX0_.push_back(chunk->x0[s]);
        histX_.insert(histX_.end(), chunk->X.begin() + s * n_, chunk->X.begin() + (s + 1) * n_);
        histV_.insert(histV_.end(), chunk->V.begin() + s * n_, chunk->V.begin() + (s + 1) * n_);
        if (histTau_.size() > historyCapacity_) compactHistory();
    }
    recent_.push_back(chunk);
    recentCount_ += chunk->samples();
    while (recent_.size() > 1 && recentCount_ - recent_.front()->samples() >= recentCapacity_) {
        recentCount_ -= recent_.front()->samples();
        recent_.pop_front();
    }
    ++revision_;
}

// Keeps the samples whose global index is a multiple of the doubled stride: the first stored
// sample has index 0, so those are the even positions.
void TraceStore::compactHistory() {
    const std::size_t count = histTau_.size();
    std::size_t w = 0;
    for (std::size_t r = 0; r < count; r += 2, ++w) {
        histTau_[w] = histTau_[r];
        histX0_[w] = histX0_[r];
        std::copy_n(histX_.begin() + r * n_, n_, histX_.begin() + w * n_);
        std::copy_n(histV_.begin() + r * n_, n_, histV_.begin() + w * n_);
    }
    histTau_.resize(w);
    histX0_.resize(w);
    histX_.resize(w * n_);
    histV_.resize(w * n_);
    stride_ *= 2;
}

void TraceStore::resetSlowFlow() {
    slowTau_.clear();
    slowA_.clear();
    slowPhi_.clear();
    slowSeen_ = 0;
    slowLimit_ = std::numeric_limits<double>::infinity();
    ++revision_;
}

void TraceStore::appendSlowFlow(const SlowFlowChunk& chunk, std::size_t keepEvery) {
    if (chunk.n != n_) return;
    keepEvery = std::max<std::size_t>(1, keepEvery);
    for (std::size_t s = 0; s < chunk.samples(); ++s, ++slowSeen_) {
        if (slowSeen_ % keepEvery != 0 || chunk.tau[s] > slowLimit_) continue;
        slowTau_.push_back(chunk.tau[s]);
        slowA_.insert(slowA_.end(), chunk.a.begin() + s * n_, chunk.a.begin() + (s + 1) * n_);
        slowPhi_.insert(slowPhi_.end(), chunk.phi.begin() + s * n_,
                        chunk.phi.begin() + (s + 1) * n_);
    }
    ++revision_;
}

void TraceStore::truncateSlowFlowAt(double tau) {
    slowLimit_ = std::min(slowLimit_, tau);
    const auto end = std::upper_bound(slowTau_.begin(), slowTau_.end(), slowLimit_);
    const std::size_t keep = static_cast<std::size_t>(end - slowTau_.begin());
    slowTau_.resize(keep);
    slowA_.resize(keep * n_);
    slowPhi_.resize(keep * n_);
    ++revision_;
}

bool TraceStore::slowFlowAt(double tau, std::size_t i, double& a, double& phi) const {
    if (slowTau_.size() < 2 || i < 1 || i > n_ || tau < slowTau_.front() || tau > slowTau_.back())
        return false;
    auto it = std::upper_bound(slowTau_.begin(), slowTau_.end(), tau);
    std::size_t k = static_cast<std::size_t>(it - slowTau_.begin());
    k = std::clamp<std::size_t>(k, 1, slowTau_.size() - 1);
    const double t0 = slowTau_[k - 1], t1 = slowTau_[k];
    const double f = t1 > t0 ? (tau - t0) / (t1 - t0) : 0.0;
    a = slowA(k - 1, i) + f * (slowA(k, i) - slowA(k - 1, i));
    phi = slowPhi(k - 1, i) + f * (slowPhi(k, i) - slowPhi(k - 1, i));
    return true;
}

double TraceStore::firstTau() const {
    if (!histTau_.empty()) return histTau_.front();
    return recent_.empty() ? 0.0 : recent_.front()->tau.front();
}

double TraceStore::lastTau() const {
    return recent_.empty() ? 0.0 : recent_.back()->tau.back();
}

double TraceStore::recentFirstTau() const {
    return recent_.empty() ? 0.0 : recent_.front()->tau.front();
}

std::size_t TraceStore::memoryBytes() const {
    std::size_t bytes =
        (histTau_.capacity() + histX0_.capacity() + histX_.capacity() + histV_.capacity() +
         slowTau_.capacity() + slowA_.capacity() + slowPhi_.capacity()) *
        sizeof(double);
    for (const TraceChunkPtr& c : recent_)
        bytes += (c->tau.capacity() + c->x0.capacity() + c->X.capacity() + c->V.capacity()) *
                 sizeof(double);
    return bytes;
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
    if (histTau_.empty()) return false;
    auto it = std::lower_bound(histTau_.begin(), histTau_.end(), tau);
    std::size_t s = static_cast<std::size_t>(it - histTau_.begin());
    if (s >= histTau_.size()) s = histTau_.size() - 1;
    tauOut = histTau_[s];
    x0 = histX0_[s];
    X.assign(histX_.begin() + s * n_, histX_.begin() + (s + 1) * n_);
    V.assign(histV_.begin() + s * n_, histV_.begin() + (s + 1) * n_);
    return true;
}

// Visits (τ, X_0, X row, V row) for every stored sample with τ ≥ tauFrom in time order: the
// decimated history up to where the full-resolution tier begins, then that tier.
template <class Visit>
void TraceStore::forEachSample(double tauFrom, Visit&& visit) const {
    const double recentStart =
        recent_.empty() ? std::numeric_limits<double>::infinity() : recent_.front()->tau.front();
    if (tauFrom < recentStart) {
        auto it = std::lower_bound(histTau_.begin(), histTau_.end(), tauFrom);
        for (std::size_t s = static_cast<std::size_t>(it - histTau_.begin());
             s < histTau_.size() && histTau_[s] < recentStart; ++s)
            visit(histTau_[s], histX0_[s], &histX_[s * n_], &histV_[s * n_]);
    }
    for (const TraceChunkPtr& c : recent_) {
        if (c->tau.back() < tauFrom) continue;
        auto it = std::lower_bound(c->tau.begin(), c->tau.end(), tauFrom);
        for (std::size_t s = static_cast<std::size_t>(it - c->tau.begin()); s < c->samples(); ++s)
            visit(c->tau[s], c->x0[s], &c->X[s * n_], &c->V[s * n_]);
    }
}

std::vector<TraceCurve> TraceStore::curves(double tauFrom, const std::vector<std::size_t>& which,
                                           std::size_t maxPoints, bool velocity) const {
    std::vector<TraceCurve> out(which.size());
    if (empty()) return out;
    // Count first, to choose the bucket size of the min/max decimation.
    std::size_t count = 0;
    forEachSample(tauFrom, [&](double, double, const double*, const double*) { ++count; });
    const std::size_t bucket = maxPoints >= 2 && count > maxPoints ? 2 * count / maxPoints + 1 : 1;
    for (TraceCurve& c : out) {
        c.t.reserve(2 * count / bucket + 2);
        c.y.reserve(2 * count / bucket + 2);
    }
    struct Extremes {
        double tMin = 0, yMin = 0, tMax = 0, yMax = 0;
    };
    std::vector<Extremes> ext(which.size());
    std::size_t inBucket = 0;
    forEachSample(tauFrom, [&](double tau, double x0, const double* X, const double* V) {
        for (std::size_t k = 0; k < which.size(); ++k) {
            const std::size_t i = which[k];
            double y;
            if (i == 0) {
                y = velocity ? std::numeric_limits<double>::quiet_NaN() : x0;
            } else {
                y = velocity ? V[i - 1] : X[i - 1];
            }
            if (bucket == 1) {
                out[k].t.push_back(tau);
                out[k].y.push_back(y);
                continue;
            }
            Extremes& e = ext[k];
            if (inBucket == 0 || y < e.yMin) e.tMin = tau, e.yMin = y;
            if (inBucket == 0 || y > e.yMax) e.tMax = tau, e.yMax = y;
        }
        if (bucket == 1) return;
        if (++inBucket == bucket) {
            for (std::size_t k = 0; k < which.size(); ++k) {
                const Extremes& e = ext[k];
                const bool minFirst = e.tMin <= e.tMax;
                out[k].t.push_back(minFirst ? e.tMin : e.tMax);
                out[k].y.push_back(minFirst ? e.yMin : e.yMax);
                out[k].t.push_back(minFirst ? e.tMax : e.tMin);
                out[k].y.push_back(minFirst ? e.yMax : e.yMin);
            }
            inBucket = 0;
        }
    });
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
    const double recentStart =
        recent_.empty() ? std::numeric_limits<double>::infinity() : recent_.front()->tau.front();
    const std::size_t h0 = static_cast<std::size_t>(
        std::lower_bound(histTau_.begin(), histTau_.end(), tauFrom) - histTau_.begin());
    const std::size_t h1 = static_cast<std::size_t>(
        std::lower_bound(histTau_.begin(), histTau_.end(), recentStart) - histTau_.begin());
    const std::size_t historyCount = h1 > h0 ? h1 - h0 : 0;
    const std::size_t total = historyCount + recentCount_;
    const std::size_t stride =
        std::max<std::size_t>(1, total / std::max<std::size_t>(1, maxPoints));
    auto emit = [&](double tau, double x0, const double* X) {
        for (std::size_t k = 0; k < which.size(); ++k) {
            out[k].t.push_back(tau);
            out[k].y.push_back(which[k] == 0 ? x0 : X[which[k] - 1]);
        }
    };
    for (std::size_t s = h0; s < h1; s += stride) emit(histTau_[s], histX0_[s], &histX_[s * n_]);
    std::size_t offset = 0;  // index into the next chunk of the next strided sample
    for (const TraceChunkPtr& c : recent_) {
        for (std::size_t s = offset; s < c->samples(); s += stride)
            if (c->tau[s] >= tauFrom) emit(c->tau[s], c->x0[s], &c->X[s * n_]);
        const std::size_t past = (c->samples() - offset) % stride;
        offset = past == 0 ? 0 : stride - past;
        if (offset >= stride) offset = 0;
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
