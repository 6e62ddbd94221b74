// The space–time grid (spacetime.hpp): columns of consecutive samples, bins of consecutive
// oscillators, each cell the signed sample of largest |X|; repeated samples taken once; a
// rolling window keeps the newest columns.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "chainlab/analyse/spacetime.hpp"
#include "chainlab/integrate/simulate.hpp"

namespace chainlab {
namespace {

// Samples s = first..first+count−1 at τ = s h, X_i = f(s, i).
template <class F>
TraceChunk makeChunk(std::size_t n, std::size_t first, std::size_t count, double h, F f) {
    TraceChunk c;
    c.n = n;
    for (std::size_t s = first; s < first + count; ++s) {
        c.tau.push_back(double(s) * h);
        c.x0.push_back(0.0);
        for (std::size_t i = 0; i < n; ++i) {
            c.X.push_back(f(s, i));
            c.V.push_back(0.0);
        }
    }
    return c;
}

TEST(SpaceTime, CellsKeepTheSignedExtremeOfTheirSamplesAndOscillators) {
    const std::size_t n = 10;
    // 3 oscillator bins of 10: [0,3) [3,6) [6,10); 4 samples per column.
    SpaceTimeAccumulator grid(n, 3, 4);
    const auto f = [](std::size_t s, std::size_t i) {
        return (s % 2 ? -1.0 : 1.0) * double(s + 1) * double(i + 1) * 1e-3;
    };
    grid.add(makeChunk(n, 0, 6, 0.5, f));
    grid.add(makeChunk(n, 6, 6, 0.5, f));
    grid.finish();
    ASSERT_EQ(grid.oscillatorBins(), 3u);
    ASSERT_EQ(grid.columns().size(), 3u);
    const std::size_t binEnd[] = {3, 6, 10};
    for (std::size_t k = 0; k < 3; ++k) {
        const SpaceTimeColumn& c = grid.columns()[k];
        EXPECT_DOUBLE_EQ(c.tauFrom, 0.5 * double(4 * k));
        EXPECT_DOUBLE_EQ(c.tauTo, 0.5 * double(4 * k + 3));
        for (std::size_t b = 0; b < 3; ++b) {
            // Largest |X| of the cell: its last (odd, negative) sample, last oscillator.
            const std::size_t s = 4 * k + 3;
            EXPECT_DOUBLE_EQ(c.X[b], f(s, binEnd[b] - 1)) << k << " " << b;
        }
    }
}

TEST(SpaceTime, WindowStartRepeatsAndRollingColumns) {
    const std::size_t n = 4;
    SpaceTimeAccumulator grid(n, 100, 2, 1.0, 3);  // from τ = 1, at most 3 columns
    EXPECT_EQ(grid.oscillatorBins(), 4u);          // never more bins than oscillators
    const auto f = [](std::size_t s, std::size_t i) { return double(s) + 0.1 * double(i); };
    grid.add(makeChunk(n, 0, 8, 0.25, f));  // τ = 0 .. 1.75: samples 4..7 in the window
    grid.add(makeChunk(n, 6, 8, 0.25, f));  // 6, 7 again, then 8..13
    grid.finish();
    EXPECT_EQ(grid.completedColumns(), 5u);  // samples 4..13, two per column
    ASSERT_EQ(grid.columns().size(), 3u);
    EXPECT_DOUBLE_EQ(grid.columns().front().tauFrom, 8 * 0.25);
    EXPECT_DOUBLE_EQ(grid.columns().back().X[2], 13.2);
}

// A rolling grid reuses its dropped columns' storage: what it keeps is the newest columns of a
// grid that keeps them all, whatever the chunking.
TEST(SpaceTime, RollingColumnsAreTheNewestOfAllColumns) {
    const std::size_t n = 7;
    const auto f = [](std::size_t s, std::size_t i) {
        return std::sin(0.37 * double(s) + double(i)) * double(i + 1);
    };
    for (std::size_t perColumn : {1u, 3u}) {
        SpaceTimeAccumulator all(n, 4, perColumn), rolling(n, 4, perColumn, 0.0, 5);
        for (std::size_t first = 0; first < 200; first += 13) {
            const TraceChunk c = makeChunk(n, first, 13, 0.1, f);
            all.add(c);
            rolling.add(c);
        }
        ASSERT_EQ(rolling.columns().size(), 5u);
        ASSERT_EQ(rolling.completedColumns(), all.completedColumns());
        const std::size_t skip = all.columns().size() - 5;
        for (std::size_t k = 0; k < 5; ++k) {
            const SpaceTimeColumn& a = all.columns()[skip + k];
            const SpaceTimeColumn& r = rolling.columns()[k];
            EXPECT_EQ(r.tauFrom, a.tauFrom);
            EXPECT_EQ(r.tauTo, a.tauTo);
            EXPECT_EQ(r.X, a.X);
        }
    }
}

// Chunks handed together are taken as one by one, though the columns the rolling grid would
// drop again are not filled: the same columns, counts and open column (seen by what follows).
TEST(SpaceTime, ChunksHandedTogetherAsOneByOne) {
    const std::size_t n = 5;
    const auto f = [](std::size_t s, std::size_t i) {
        return std::cos(0.21 * double(s) * double(i + 1)) * double(s % 7 + 1);
    };
    for (std::size_t perColumn : {1u, 3u, 4u}) {
        for (std::size_t batch : {1u, 2u, 5u}) {
            // From τ = 0.95 (inside the first chunk), 4 columns kept; chunks of 11 that repeat
            // their predecessor's last 2 samples.
            SpaceTimeAccumulator single(n, 3, perColumn, 0.95, 4),
                together(n, 3, perColumn, 0.95, 4);
            std::vector<TraceChunk> chunks;
            for (std::size_t first = 0; first < 300; first += 9)
                chunks.push_back(makeChunk(n, first, 11, 0.1, f));
            for (std::size_t k = 0; k < chunks.size(); k += batch) {
                std::vector<const TraceChunk*> handed;
                for (std::size_t j = k; j < std::min(chunks.size(), k + batch); ++j) {
                    single.add(chunks[j]);
                    handed.push_back(&chunks[j]);
                }
                together.add(handed);
                ASSERT_EQ(together.completedColumns(), single.completedColumns());
                ASSERT_EQ(together.columns().size(), single.columns().size());
                for (std::size_t c = 0; c < single.columns().size(); ++c) {
                    EXPECT_EQ(together.columns()[c].tauFrom, single.columns()[c].tauFrom);
                    EXPECT_EQ(together.columns()[c].tauTo, single.columns()[c].tauTo);
                    EXPECT_EQ(together.columns()[c].X, single.columns()[c].X);
                }
            }
            single.finish();
            together.finish();
            ASSERT_EQ(together.completedColumns(), single.completedColumns());
            EXPECT_EQ(together.columns().back().tauFrom, single.columns().back().tauFrom);
            EXPECT_EQ(together.columns().back().X, single.columns().back().X);
        }
    }
}

// A grid made from the later part of a run, aligned to the run's index of its first sample,
// has the columns of a grid that took the run from its start, whichever sample that part begins
// at and however its chunks are handed.
TEST(SpaceTime, AlignedGridOfARunsTailHasTheColumnsOfTheWholeRun) {
    const std::size_t n = 6, perColumn = 4, kept = 5;
    const auto f = [](std::size_t s, std::size_t i) {
        return std::sin(0.29 * double(s) * double(i + 1)) * double(s % 5 + 1);
    };
    std::vector<TraceChunk> run;
    for (std::size_t first = 0; first < 120; first += 10)
        run.push_back(makeChunk(n, first, 10, 0.1, f));
    SpaceTimeAccumulator whole(n, 3, perColumn, 0.0, kept);
    for (const TraceChunk& c : run) whole.add(c);
    for (std::size_t tailFrom : {0u, 41u, 43u, 44u, 58u}) {
        // The run's tail from sample tailFrom on, in the chunks a store would hold.
        std::vector<TraceChunk> tail;
        for (std::size_t first = tailFrom; first < 120; first += 10)
            tail.push_back(makeChunk(n, first, std::min<std::size_t>(10, 120 - first), 0.1, f));
        SpaceTimeAccumulator single(n, 3, perColumn, 0.0, kept),
            together(n, 3, perColumn, 0.0, kept);
        single.alignColumns(tailFrom);
        together.alignColumns(tailFrom);
        std::vector<const TraceChunk*> handed;
        for (const TraceChunk& c : tail) {
            single.add(c);
            handed.push_back(&c);
        }
        together.add(handed);
        for (const SpaceTimeAccumulator* grid : {&single, &together}) {
            ASSERT_EQ(grid->columns().size(), kept) << tailFrom;
            for (std::size_t k = 0; k < kept; ++k) {
                EXPECT_EQ(grid->columns()[k].tauFrom, whole.columns()[k].tauFrom) << tailFrom;
                EXPECT_EQ(grid->columns()[k].tauTo, whole.columns()[k].tauTo) << tailFrom;
                EXPECT_EQ(grid->columns()[k].X, whole.columns()[k].X) << tailFrom;
            }
        }
        // The next sample continues the same open column in both.
        const TraceChunk next = makeChunk(n, 120, 3, 0.1, f);
        SpaceTimeAccumulator wholeNext = whole;
        wholeNext.add(next);
        single.add(next);
        wholeNext.finish();
        single.finish();
        EXPECT_EQ(single.columns().back().tauFrom, wholeNext.columns().back().tauFrom);
        EXPECT_EQ(single.columns().back().X, wholeNext.columns().back().X);
    }
    // Unaligned, a grid of the tail from sample 43 starts its columns there instead.
    SpaceTimeAccumulator unaligned(n, 3, perColumn, 0.0, kept);
    for (std::size_t first = 43; first < 120; first += 10)
        unaligned.add(makeChunk(n, first, std::min<std::size_t>(10, 120 - first), 0.1, f));
    EXPECT_NE(unaligned.columns().back().tauFrom, whole.columns().back().tauFrom);
}

TEST(SpaceTime, DecimationFitsTheWindowIntoTheColumns) {
    EXPECT_EQ(samplesPerColumnFor(1000, 800), 2u);
    EXPECT_EQ(samplesPerColumnFor(800, 800), 1u);
    EXPECT_EQ(samplesPerColumnFor(10, 800), 1u);
    EXPECT_EQ(samplesPerColumnFor(100001, 1000), 101u);
}

TEST(SpaceTime, GridOfARunHasTheRequestedSizeAndTheRunsExtremes) {
    Scenario s = basicScenario(50);
    s.run.tauEnd = 4 * s.excitation.period();
    s.run.samplesPerPeriod = 32;
    const std::size_t samples = 4 * 32 + 1;
    SpaceTimeAccumulator grid(50, 7, samplesPerColumnFor(samples, 20));
    double largest = 0.0;
    std::size_t seen = 0;
    const RunOutcome outcome = simulate(s, [&](TraceChunkPtr c) {
        grid.add(*c);
        seen += c->samples();
        for (double x : c->X) largest = std::max(largest, std::fabs(x));
    });
    grid.finish();
    ASSERT_EQ(outcome.status, RunStatus::Finished);
    ASSERT_EQ(seen, samples);
    EXPECT_LE(grid.columns().size(), 20u);
    EXPECT_EQ(grid.columns().size(),
              (samples + grid.samplesPerColumn() - 1) / grid.samplesPerColumn());
    double gridLargest = 0.0;
    for (const SpaceTimeColumn& c : grid.columns()) {
        ASSERT_EQ(c.X.size(), 7u);
        for (double x : c.X) gridLargest = std::max(gridLargest, std::fabs(x));
    }
    EXPECT_EQ(gridLargest, largest);  // no extreme lost to the decimation
}

}  // namespace
}  // namespace chainlab
