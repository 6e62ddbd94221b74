// TraceStore's bounded, decimated history: memory within the budget after 1e7 samples, the
// history equal to every stride-th sample of the raw stream, lazy growth, and ordering kept
// while the stride doubles (incrementally, over later appends).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "live/TraceStore.hpp"
#include "plots/DotThinning.hpp"

using namespace chainlab;
using namespace chainlab::ui;

namespace {

constexpr double kH = 0.03125;  // exact in binary: τ = I·h is exact

// Sample I carries values that identify it: X_0 = I/2, X_i = I + 1000 i, V_i = −I − i.
double xOf(std::uint64_t I, std::size_t i) {
    return static_cast<double>(I) + 1000.0 * static_cast<double>(i);
}

TraceChunkPtr makeChunk(std::size_t n, std::uint64_t first, std::size_t count) {
    auto c = std::make_shared<TraceChunk>();
    c->n = n;
    c->tau.resize(count);
    c->x0.resize(count);
    c->X.resize(count * n);
    c->V.resize(count * n);
    for (std::size_t s = 0; s < count; ++s) {
        const std::uint64_t I = first + s;
        c->tau[s] = static_cast<double>(I) * kH;
        c->x0[s] = 0.5 * static_cast<double>(I);
        for (std::size_t i = 1; i <= n; ++i) {
            c->X[s * n + i - 1] = xOf(I, i);
            c->V[s * n + i - 1] = -static_cast<double>(I) - static_cast<double>(i);
        }
    }
    return c;
}

std::size_t bytesPerSample(std::size_t n) {
    return (2 + 2 * n) * sizeof(double);
}

// The history as (index, τ) pairs, checking each sample's values against its index.
std::vector<std::uint64_t> historyIndices(const TraceStore& store) {
    std::vector<std::uint64_t> out;
    const std::size_t n = store.n();
    store.forEachHistorySample(
        [&](std::uint64_t I, double tau, double x0, const double* X, const double* V) {
            EXPECT_EQ(tau, static_cast<double>(I) * kH);
            EXPECT_EQ(x0, 0.5 * static_cast<double>(I));
            EXPECT_EQ(X[n - 1], xOf(I, n));
            EXPECT_EQ(V[0], -static_cast<double>(I) - 1.0);
            out.push_back(I);
        });
    return out;
}

// The stride an independent decimation ends with: the smallest power of two keeping at most
// `capacity` of `received` samples.
std::size_t expectedStride(std::uint64_t received, std::size_t capacity) {
    std::size_t s = 1;
    while ((received + s - 1) / s > capacity) s *= 2;
    return s;
}

// Feeds samples [I, until) in chunks of chunkSize(k) (k = 0, 1, ...), decimated as the worker
// does when `worker` is given, calling after(k) after each append; returns the samples fed.
template <class ChunkSize, class After>
std::uint64_t feed(TraceStore& store, std::uint64_t I, std::uint64_t until, ChunkSize chunkSize,
                   HistoryDecimator* worker, After after) {
    for (std::size_t k = 0; I < until; ++k) {
        const std::size_t count =
            static_cast<std::size_t>(std::min<std::uint64_t>(chunkSize(k), until - I));
        const TraceChunkPtr c = makeChunk(store.n(), I, count);
        store.append(c, worker ? worker->decimate(*c) : nullptr);
        I += count;
        after(k);
    }
    return I;
}

// The history after `received` samples equals an independent decimation: 0, S, 2S, ... below
// `received`, with S the stride that keeps at most the capacity.
void expectIndependentDecimation(const TraceStore& store, std::uint64_t received) {
    ASSERT_FALSE(store.thinningPending());
    const std::size_t S = store.historyStride();
    EXPECT_EQ(S, expectedStride(received, store.historyCapacity()));
    std::vector<std::uint64_t> expected;
    for (std::uint64_t g = 0; g < received; g += S) expected.push_back(g);
    EXPECT_EQ(historyIndices(store), expected);
    EXPECT_EQ(store.historySamples(), expected.size());
    EXPECT_LE(store.historySamples(), store.historyCapacity());
}

// The GUI's chunk size (SimulationWorker: about 2 MB, 16..4096 samples).
std::size_t guiChunkSamples(std::size_t n) {
    return std::clamp<std::size_t>((2u << 20) / bytesPerSample(n), 16, 4096);
}

}  // namespace

TEST(TraceStore, MemoryStaysWithinBudgetAfterTenMillionSamples) {
    const std::size_t n = 2, budget = 16u << 20;
    TraceStore store(budget);
    store.reset(n, kH, 2000);
    const std::size_t chunk = 4096;
    const std::uint64_t total = 10'000'000;
    std::size_t worstHistory = 0, worstTotal = 0;
    feed(
        store, 0, total, [&](std::size_t) { return chunk; }, nullptr,
        [&](std::size_t) {
            worstHistory = std::max(worstHistory, store.historyBytes());
            worstTotal = std::max(worstTotal, store.memoryBytes());
        });
    EXPECT_EQ(store.receivedSamples(), total);
    // A block or two of slack while a thinning is under way, never the whole history twice.
    EXPECT_LE(worstHistory, budget + (3u << 20));
    // The full-resolution tier: at most a chunk over its 2000 samples.
    EXPECT_LE(worstTotal, worstHistory + (2000 + 2 * chunk) * bytesPerSample(n));
    EXPECT_EQ(store.historyStride(), expectedStride(total, store.historyCapacity()));
    EXPECT_GE(store.historyStride(), 8u);
    // The stored samples are bounded by the capacity (pending thinning included, at most ×2).
    EXPECT_LE(store.historySamples(), 2 * store.historyCapacity());
}

TEST(TraceStore, HistoryIsEveryStridethSampleOfTheRawStream) {
    const std::size_t n = 3;
    // A small budget so the stride doubles many times in a fast test.
    TraceStore store(20000 * bytesPerSample(n));
    store.reset(n, kH, 500);
    ASSERT_EQ(store.historyCapacity(), 20000u);
    // Uneven chunk sizes, so doublings fall inside chunks; then on until the thinning is done.
    const auto uneven = [](std::size_t k) { return 700 + 97 * (k % 13); };
    std::uint64_t I = feed(store, 0, 1'500'000, uneven, nullptr, [](std::size_t) {});
    while (store.thinningPending())
        I = feed(store, I, I + 700, uneven, nullptr, [](std::size_t) {});
    EXPECT_GE(store.historyStride(), 64u);
    expectIndependentDecimation(store, I);
}

TEST(TraceStore, WorkerSlicesGiveTheSameHistoryAsTheStoreItself) {
    const std::size_t n = 4;
    TraceStore direct(5000 * bytesPerSample(n)), sliced(5000 * bytesPerSample(n));
    direct.reset(n, kH, 300);
    sliced.reset(n, kH, 300);
    HistoryDecimator worker;  // as SimulationWorker runs it
    worker.reset(n, sliced.historyCapacity());
    std::uint64_t I = 0;
    for (int k = 0; k < 300; ++k) {
        const std::size_t count = 333 + static_cast<std::size_t>(k % 7) * 50;
        TraceChunkPtr c = makeChunk(n, I, count);
        direct.append(c);
        sliced.append(c, worker.decimate(*c));
        I += count;
    }
    EXPECT_EQ(worker.received(), I);
    EXPECT_EQ(sliced.historyStride(), direct.historyStride());
    EXPECT_EQ(historyIndices(sliced), historyIndices(direct));
    EXPECT_GT(sliced.historyStride(), 1u);
}

namespace {

// Once the first doublings are behind it, the store recycles its blocks (thinned in place, the
// emptied ones reused for new data): many more samples take no new block, its memory stays
// within the budget, and the history is still every S-th sample of the stream. Fed as the GUI
// does: the worker's slices, in the GUI's chunk sizes (at n = 100 its pieces are linked first).
void expectSteadyStateTakesNoNewMemory(std::size_t n, std::uint64_t more) {
    const std::size_t budget = 16u << 20;
    TraceStore store(budget);
    store.reset(n, kH, 2000);
    HistoryDecimator worker;
    worker.reset(n, store.historyCapacity());
    // A slice of the worker ends with a part of a chunk: full and partial chunks in turn.
    const std::size_t chunk = guiChunkSamples(n);
    const auto size = [chunk](std::size_t k) {
        return k % 2 == 0 ? chunk : 1 + chunk * (k * 37 % 101) / 101;
    };
    const auto nothing = [](std::size_t) {};
    // Warm-up: past the second doubling and its thinning.
    std::uint64_t I = feed(store, 0, 4 * store.historyCapacity(), size, &worker, nothing);
    while (store.thinningPending()) I = feed(store, I, I + chunk, size, &worker, nothing);
    ASSERT_GE(store.historyStride(), 4u);
    const std::uint64_t taken = store.blocksTaken();
    EXPECT_GE(taken, 8u);  // the budget holds a dozen or so blocks
    std::size_t worst = 0;
    I = feed(store, I, I + more, size, &worker,
             [&](std::size_t) { worst = std::max(worst, store.historyBytes()); });
    while (store.thinningPending()) I = feed(store, I, I + chunk, size, &worker, nothing);
    EXPECT_EQ(store.blocksTaken(), taken) << "n = " << n;
    // Slack: about a block (1 MB) and the worker's pieces linked whole while the store grew.
    EXPECT_LE(worst, budget + (1u << 20) + 2 * chunk * bytesPerSample(n)) << "n = " << n;
    EXPECT_GE(store.historyStride(), 32u);
    expectIndependentDecimation(store, I);
}

}  // namespace

TEST(TraceStore, SteadyStateTakesNoNewMemoryAtSmallN) {
    expectSteadyStateTakesNoNewMemory(3, 10'000'000);
}

TEST(TraceStore, SteadyStateTakesNoNewMemoryAtLargeN) {
    expectSteadyStateTakesNoNewMemory(100, 1'000'000);
}

TEST(TraceStore, ShortRunAllocatesLittle) {
    TraceStore store;  // the GUI's 192 MB budget
    store.reset(3, kH, 2000);
    EXPECT_LT(store.memoryBytes(), 64u << 10);  // nothing reserved up front
    store.append(makeChunk(3, 0, 1000));
    store.append(makeChunk(3, 1000, 1000));
    EXPECT_EQ(store.receivedSamples(), 2000u);
    EXPECT_EQ(store.historySamples(), 2000u);
    // One history block (1 MB) and the two raw chunks, not the budget.
    EXPECT_LT(store.memoryBytes(), 2u << 20);
    EXPECT_EQ(store.historyStride(), 1u);
}

TEST(TraceStore, StrideDoublingKeepsOrderAndTauMonotone) {
    // Many history blocks (about 3000 samples each at n = 20) within the capacity, so that a
    // thinning takes several appends.
    const std::size_t n = 20;
    TraceStore store(40000 * bytesPerSample(n));
    store.reset(n, kH, 1500);
    ASSERT_EQ(store.historyCapacity(), 40000u);
    std::uint64_t I = 0;
    std::size_t lastStride = 1, doublings = 0, pendingAfterDoubling = 0;
    for (int k = 0; k < 1200; ++k) {
        const std::size_t count = 1000 + static_cast<std::size_t>(k % 5) * 111;
        store.append(makeChunk(n, I, count));
        I += count;
        if (store.historyStride() != lastStride) {
            EXPECT_EQ(store.historyStride(), 2 * lastStride);
            lastStride = store.historyStride();
            ++doublings;
            // Thinned over later appends, not in the append that doubled the stride.
            pendingAfterDoubling += store.thinningPending();
        } else if (k % 7 != 0 && !store.thinningPending()) {
            continue;  // the full checks below at doublings, while thinning, and now and then
        }
        // History in strictly increasing index and τ, each a multiple of its block's stride
        // (a multiple of the current stride once thinned).
        std::uint64_t prevI = 0;
        double prevTau = -1.0;
        bool first = true, ok = true;
        store.forEachHistorySample(
            [&](std::uint64_t g, double tau, double, const double* X, const double*) {
                if (!first && (g <= prevI || tau <= prevTau)) ok = false;
                if (X[0] != xOf(g, 1)) ok = false;
                prevI = g;
                prevTau = tau;
                first = false;
            });
        ASSERT_TRUE(ok) << "after chunk " << k;
        // What the plots see: history then the full-resolution tier, τ strictly increasing.
        const std::vector<TraceCurve> all =
            store.positions(-std::numeric_limits<double>::infinity(), {0, 1}, 0);
        ASSERT_EQ(all.size(), 2u);
        ASSERT_FALSE(all[1].t.empty());
        for (std::size_t j = 1; j < all[1].t.size(); ++j)
            ASSERT_LT(all[1].t[j - 1], all[1].t[j]) << "after chunk " << k;
        for (std::size_t j = 0; j < all[1].t.size(); ++j)
            ASSERT_EQ(all[1].y[j], xOf(static_cast<std::uint64_t>(all[1].t[j] / kH), 1));
        EXPECT_EQ(all[1].t.back(), static_cast<double>(I - 1) * kH);
        EXPECT_EQ(store.firstTau(), 0.0);
        EXPECT_EQ(store.lastTau(), static_cast<double>(I - 1) * kH);
    }
    EXPECT_GE(doublings, 5u);
    EXPECT_GE(pendingAfterDoubling, 1u);
    // Strided reads: O(points), in order, at real samples.
    const std::vector<TraceCurve> few = store.stridedPositions(0.0, {1}, 100);
    ASSERT_EQ(few.size(), 1u);
    EXPECT_GE(few[0].t.size(), 50u);
    EXPECT_LE(few[0].t.size(), 250u);
    for (std::size_t j = 1; j < few[0].t.size(); ++j) EXPECT_LT(few[0].t[j - 1], few[0].t[j]);
    // The sample nearest an old τ comes from the decimated history, a multiple of the stride.
    double tauOut = 0.0, x0 = 0.0;
    std::vector<double> X, V;
    ASSERT_TRUE(store.sampleNear(1000.0, tauOut, x0, X, V));
    EXPECT_NEAR(tauOut, 1000.0, store.historyStride() * kH);
    EXPECT_EQ(X[0], xOf(static_cast<std::uint64_t>(tauOut / kH), 1));
}

// The plotted curves of a window: every bucket of consecutive samples gives its smallest and its
// largest value in time order (a trailing partial bucket none), the exciter's velocity NaN.
TEST(TraceStore, CurvesKeepEachBucketsExtremesInTimeOrder) {
    const std::size_t n = 3;
    const auto x = [](std::uint64_t I, std::size_t i) {
        return std::sin(0.7 * static_cast<double>(I) + static_cast<double>(i));
    };
    const auto v = [](std::uint64_t I, std::size_t i) {
        return std::cos(0.45 * static_cast<double>(I) * static_cast<double>(i));
    };
    TraceStore store;
    store.reset(n, kH, 100000);
    for (std::uint64_t first = 0; first < 3370; first += 337) {
        TraceChunkPtr c = makeChunk(n, first, 337);
        auto& chunk = const_cast<TraceChunk&>(*c);
        for (std::size_t s = 0; s < 337; ++s) {
            chunk.x0[s] = x(first + s, 0);
            for (std::size_t i = 1; i <= n; ++i) {
                chunk.X[s * n + i - 1] = x(first + s, i);
                chunk.V[s * n + i - 1] = v(first + s, i);
            }
        }
        store.append(c);
    }
    const std::uint64_t from = 123;
    const std::size_t count = 3370 - from, maxPoints = 200;
    const std::size_t bucket = 2 * count / maxPoints + 1;
    const std::vector<std::size_t> which{0, 2, 3};
    for (bool velocity : {false, true}) {
        const double tauFrom = static_cast<double>(from) * kH - 0.5 * kH;
        const std::vector<TraceCurve> curves = velocity
                                                   ? store.velocities(tauFrom, which, maxPoints)
                                                   : store.positions(tauFrom, which, maxPoints);
        ASSERT_EQ(curves.size(), which.size());
        for (std::size_t k = 0; k < which.size(); ++k) {
            const std::size_t i = which[k];
            const TraceCurve& c = curves[k];
            ASSERT_EQ(c.t.size(), 2 * (count / bucket)) << i;
            ASSERT_EQ(c.y.size(), c.t.size());
            for (std::size_t b = 0; b < count / bucket; ++b) {
                std::uint64_t lo = from + b * bucket, hi = lo;
                double yLo = 0.0, yHi = 0.0;
                for (std::uint64_t I = from + b * bucket; I < from + (b + 1) * bucket; ++I) {
                    const double y = i == 0 ? (velocity ? std::nan("") : x(I, 0))
                                            : (velocity ? v(I, i) : x(I, i));
                    if (I == from + b * bucket || y < yLo) lo = I, yLo = y;
                    if (I == from + b * bucket || y > yHi) hi = I, yHi = y;
                }
                const bool loFirst = lo <= hi;
                const std::uint64_t first = loFirst ? lo : hi, second = loFirst ? hi : lo;
                EXPECT_EQ(c.t[2 * b], static_cast<double>(first) * kH) << i << " " << b;
                EXPECT_EQ(c.t[2 * b + 1], static_cast<double>(second) * kH) << i << " " << b;
                if (i == 0 && velocity) {
                    EXPECT_TRUE(std::isnan(c.y[2 * b]) && std::isnan(c.y[2 * b + 1]));
                } else {
                    EXPECT_EQ(c.y[2 * b], loFirst ? yLo : yHi) << i << " " << b;
                    EXPECT_EQ(c.y[2 * b + 1], loFirst ? yHi : yLo) << i << " " << b;
                }
            }
        }
    }
}

TEST(TraceStore, ResetForgetsTheRun) {
    TraceStore store(0);
    store.reset(2, kH, 100);
    for (std::uint64_t I = 0; I < 50000; I += 1000) store.append(makeChunk(2, I, 1000));
    EXPECT_GT(store.historyStride(), 1u);
    store.reset(2, kH, 100);
    EXPECT_TRUE(store.empty());
    EXPECT_EQ(store.historySamples(), 0u);
    EXPECT_EQ(store.historyStride(), 1u);
    EXPECT_FALSE(store.thinningPending());
    store.append(makeChunk(2, 0, 10));
    EXPECT_EQ(historyIndices(store).size(), 10u);
    EXPECT_EQ(store.firstTau(), 0.0);
}

TEST(TraceStore, SlowFlowKeepsTheChunksTruncatesAndInterpolates) {
    const std::size_t n = 2;
    TraceStore store;
    store.reset(n, kH, 100);
    // Four chunks of 100 samples on τ = s/2: a_i = τ + i, φ_i = −i·τ.
    auto slowChunk = [n](std::size_t first, std::size_t count) {
        auto c = std::make_shared<SlowFlowChunk>();
        c->n = n;
        for (std::size_t s = first; s < first + count; ++s) {
            const double tau = 0.5 * static_cast<double>(s);
            c->tau.push_back(tau);
            for (std::size_t i = 1; i <= n; ++i) {
                c->a.push_back(tau + static_cast<double>(i));
                c->phi.push_back(-static_cast<double>(i) * tau);
            }
        }
        return SlowFlowChunkPtr(c);
    };
    for (std::size_t k = 0; k < 4; ++k) store.appendSlowFlow(slowChunk(100 * k, 100));
    ASSERT_EQ(store.slowSamples(), 400u);
    EXPECT_EQ(store.slowTau(150), 75.0);
    EXPECT_EQ(store.slowA(250, 2), 127.0);
    EXPECT_EQ(store.slowPhi(399, 1), -199.5);
    EXPECT_EQ(store.slowLowerBound(75.0), 150u);
    EXPECT_EQ(store.slowLowerBound(75.1), 151u);
    EXPECT_EQ(store.slowUpperBound(75.0), 151u);
    EXPECT_EQ(store.slowUpperBound(1e9), 400u);
    // The bounds against a scan of the samples: at every sample time (chunk boundaries
    // included), between them, before the first and after the last.
    const auto scanBounds = [&store](double tau) {
        std::size_t lower = 0, upper = 0;
        for (std::size_t s = 0; s < store.slowSamples(); ++s) {
            lower += store.slowTau(s) < tau;
            upper += store.slowTau(s) <= tau;
        }
        return std::make_pair(lower, upper);
    };
    const auto checkBounds = [&] {
        for (double tau = -1.0; tau <= 201.0; tau += 0.25) {
            const auto [lower, upper] = scanBounds(tau);
            EXPECT_EQ(store.slowLowerBound(tau), lower) << tau;
            EXPECT_EQ(store.slowUpperBound(tau), upper) << tau;
        }
    };
    checkBounds();
    // The one-pass visit of strided samples equals the indexed accessors, across chunks, and
    // stops at the samples held.
    const auto checkVisit = [&](std::size_t first, std::size_t stride) {
        std::size_t sample = first, visited = 0;
        store.forEachSlowSample(first, 1000, stride,
                                [&](double tau, const double* amplitude, const double* phase) {
                                    EXPECT_EQ(tau, store.slowTau(sample)) << sample;
                                    for (std::size_t i = 1; i <= n; ++i) {
                                        EXPECT_EQ(amplitude[i - 1], store.slowA(sample, i));
                                        EXPECT_EQ(phase[i - 1], store.slowPhi(sample, i));
                                    }
                                    sample += stride;
                                    ++visited;
                                });
        const std::size_t held = store.slowSamples();
        EXPECT_EQ(visited, first < held ? (held - first + stride - 1) / stride : 0u);
    };
    for (const std::size_t stride : {1u, 7u, 100u, 150u}) {
        checkVisit(0, stride);
        checkVisit(99, stride);
    }
    double a = 0.0, phi = 0.0;
    ASSERT_TRUE(store.slowFlowAt(49.75, 1, a, phi));  // across the first chunk boundary
    EXPECT_DOUBLE_EQ(a, 50.75);
    EXPECT_DOUBLE_EQ(phi, -49.75);
    // With a cursor (a plot asking at increasing τ, then once backwards): the same values as the
    // bisection, the interpolation exact on this linear data, sample times included.
    std::size_t cursor = 0;
    for (double tau : {0.0, 0.2, 0.5, 1.0, 1.25, 49.75, 50.0, 50.1, 120.3, 199.5, 10.25, 10.5}) {
        double ac = 0.0, pc = 0.0;
        ASSERT_TRUE(store.slowFlowAt(tau, 2, a, phi));
        ASSERT_TRUE(store.slowFlowAt(tau, 2, ac, pc, &cursor));
        EXPECT_EQ(ac, a) << tau;
        EXPECT_EQ(pc, phi) << tau;
        EXPECT_DOUBLE_EQ(ac, tau + 2.0) << tau;
    }
    // After a live edit at τ = 100 the later samples are dropped, and later chunks too.
    store.truncateSlowFlowAt(100.0);
    EXPECT_EQ(store.slowSamples(), 201u);
    EXPECT_EQ(store.slowTau(200), 100.0);
    checkBounds();  // the counted samples end inside a chunk
    checkVisit(0, 1);
    checkVisit(150, 13);
    store.appendSlowFlow(slowChunk(400, 100));
    EXPECT_EQ(store.slowSamples(), 201u);
    EXPECT_FALSE(store.slowFlowAt(120.0, 1, a, phi));
    // A recomputed slow flow (restart) starts over, still cut at the edit.
    store.resetSlowFlow();
    EXPECT_EQ(store.slowSamples(), 0u);
    store.truncateSlowFlowAt(100.0);
    store.appendSlowFlow(slowChunk(0, 150));
    store.appendSlowFlow(slowChunk(150, 150));
    EXPECT_EQ(store.slowSamples(), 201u);
    // Every 2nd sample only.
    store.resetSlowFlow();
    store.appendSlowFlow(slowChunk(0, 101), 2);
    store.appendSlowFlow(slowChunk(101, 100), 2);
    ASSERT_EQ(store.slowSamples(), 101u);
    EXPECT_EQ(store.slowTau(51), 51.0);
}

// The slow-flow plot's θ dots thinned to their pixels: the cells the dots cover are the same
// before and after (nothing visible is lost), no two kept dots share a cell, the kept dots are
// a subsequence of the input, and dots off the y range are all kept.
TEST(DotThinning, KeepsOneDotPerCoveredCellAndNothingElse) {
    const DotGrid grid{100.0, 300.0, -3.3, 3.3, 640.0, 180.0, 2.0};
    const auto cellOf = [&](double t, double v) {
        return std::make_pair(std::floor((t - grid.xLower) / (grid.xUpper - grid.xLower) *
                                         grid.widthPx / grid.cellPx),
                              std::floor((v - grid.yLower) / (grid.yUpper - grid.yLower) *
                                         grid.heightPx / grid.cellPx));
    };
    std::mt19937 rng(7);
    std::normal_distribution<double> jitter(0.0, 0.01);
    std::uniform_real_distribution<double> anywhere(-3.2, 3.2);
    QVector<double> t, v;
    // A steady θ (thousands of dots on one row), a drifting one, scattered ones, some off the
    // range (left and right of the view too), and a NaN.
    for (int k = 0; k < 6000; ++k) {
        t.push_back(50.0 + 0.05 * k);
        const double steady = 1.2 + jitter(rng);
        v.push_back(k % 10 < 7 ? steady : k % 10 < 9 ? -2.0 + 0.0007 * k : anywhere(rng));
    }
    v[17] = 5.0;
    v[4000] = -9.0;
    v[4500] = std::numeric_limits<double>::quiet_NaN();
    const QVector<double> t0 = t, v0 = v;
    thinDotsToCells(grid, t, v);

    ASSERT_EQ(t.size(), v.size());
    EXPECT_LT(t.size(), t0.size() / 2);  // most dots were redundant
    std::set<std::pair<double, double>> before, after;
    std::size_t offRangeBefore = 0, offRangeAfter = 0;
    for (int k = 0; k < t0.size(); ++k) {
        if (!(v0[k] >= grid.yLower && v0[k] < grid.yUpper)) {
            ++offRangeBefore;
            continue;
        }
        before.insert(cellOf(t0[k], v0[k]));
    }
    int j = 0;  // kept dots appear in the input in the same order
    for (int k = 0; k < t.size(); ++k) {
        while (j < t0.size() &&
               !(t0[j] == t[k] && (v0[j] == v[k] || (std::isnan(v0[j]) && std::isnan(v[k])))))
            ++j;
        ASSERT_LT(j, t0.size()) << "dot " << k << " is not from the input, in order";
        ++j;
        if (!(v[k] >= grid.yLower && v[k] < grid.yUpper)) {
            ++offRangeAfter;
            continue;
        }
        EXPECT_TRUE(after.insert(cellOf(t[k], v[k])).second) << "two dots in one cell, " << k;
    }
    EXPECT_EQ(after, before);
    EXPECT_EQ(offRangeAfter, offRangeBefore);
    EXPECT_EQ(offRangeBefore, 3u);
}

TEST(DotThinning, AnEmptyOrDegenerateGridKeepsEverything) {
    QVector<double> t{1.0, 1.0, 1.0}, v{0.5, 0.5, 0.5};
    thinDotsToCells(DotGrid{}, t, v);  // not laid out yet: no pixels to thin to
    EXPECT_EQ(t.size(), 3);
    thinDotsToCells(DotGrid{0.0, 1.0, 0.0, 1.0, 100.0, 100.0, 2.0}, t, v);
    EXPECT_EQ(t.size(), 1);
}
