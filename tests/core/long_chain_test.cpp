// Long chains: the tridiagonal eigen-solvers against the dense one, and the memory of the paths
// a long run takes (validation, the window-only run and its summary, the traced run, the
// transmission, the predictions, the space–time grid) bounded structurally: this executable
// counts the bytes live through operator new, so an n × n table of any kind shows.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <new>
#include <random>
#include <string>

#include <Eigen/Eigenvalues>

#include "chainlab/analyse/spacetime.hpp"
#include "chainlab/analyse/transmission.hpp"
#include "chainlab/batch/batch.hpp"
#include "chainlab/integrate/window_memory.hpp"
#include "chainlab/model/modes.hpp"
#include "chainlab/model/predictions.hpp"

namespace {

std::atomic<std::size_t> liveBytes{0}, peakBytes{0};

void* counted(std::size_t size) {
    // A header in front of each block keeps its size for operator delete.
    void* block = std::malloc(size + 16);
    if (block == nullptr) throw std::bad_alloc();
    *static_cast<std::size_t*>(block) = size;
    const std::size_t now = liveBytes.fetch_add(size) + size;
    std::size_t peak = peakBytes.load();
    while (now > peak && !peakBytes.compare_exchange_weak(peak, now)) {
    }
    return static_cast<char*>(block) + 16;
}

void uncounted(void* p) {
    if (p == nullptr) return;
    void* block = static_cast<char*>(p) - 16;
    liveBytes.fetch_sub(*static_cast<std::size_t*>(block));
    std::free(block);
}

}  // namespace

void* operator new(std::size_t size) {
    return counted(size);
}
void* operator new[](std::size_t size) {
    return counted(size);
}
void operator delete(void* p) noexcept {
    uncounted(p);
}
void operator delete[](void* p) noexcept {
    uncounted(p);
}
void operator delete(void* p, std::size_t) noexcept {
    uncounted(p);
}
void operator delete[](void* p, std::size_t) noexcept {
    uncounted(p);
}

namespace chainlab {
namespace {

Chain randomPhysicalChain(std::size_t n, std::mt19937& rng) {
    std::uniform_real_distribution<double> u(0.5, 2.0);
    DimensionalChain d;
    for (std::size_t i = 0; i < n; ++i) {
        d.m.push_back(u(rng));
        d.k.push_back(10 * u(rng));
        d.kp.push_back(u(rng));
        d.c.push_back(0.1 * u(rng));
    }
    return chainFromDimensional(d);
}

// Ω_k from the dense, general (non-symmetric) eigen-solver of K itself.
std::vector<double> denseFrequencies(const Chain& chain) {
    Eigen::EigenSolver<Eigen::MatrixXd> solver(stiffnessMatrix(chain), false);
    std::vector<double> f;
    for (Eigen::Index k = 0; k < solver.eigenvalues().size(); ++k) {
        EXPECT_NEAR(solver.eigenvalues()(k).imag(), 0.0, 1e-9);
        f.push_back(std::sqrt(std::max(0.0, solver.eigenvalues()(k).real())));
    }
    std::sort(f.begin(), f.end());
    return f;
}

TEST(LongChainModes, TridiagonalFrequenciesEqualTheDenseSolver) {
    std::mt19937 rng(19);
    for (const std::size_t n : {1u, 2u, 3u, 10u, 40u}) {
        for (const Chain& chain : {uniformChain(n, 1.0, 0.1, 0.02), randomPhysicalChain(n, rng)}) {
            const std::vector<double> dense = denseFrequencies(chain);
            const std::vector<double> values = naturalFrequencies(chain);
            const NaturalModes modes = naturalModes(chain);
            ASSERT_EQ(values.size(), n);
            for (std::size_t k = 0; k < n; ++k) {
                const double scale = std::max(1.0, dense.back());
                EXPECT_NEAR(values[k], dense[k], 1e-10 * scale) << "n " << n << " k " << k;
                EXPECT_NEAR(modes.frequencies[k], dense[k], 1e-10 * scale);
                EXPECT_NEAR(naturalFrequency(chain, k + 1), dense[k], 1e-10 * scale)
                    << "Sturm, n " << n << " k " << k;
            }
            EXPECT_NEAR(lowestNaturalFrequency(chain), dense.front(), 1e-10);
        }
    }
}

TEST(LongChainModes, TridiagonalShapesAreEigenvectorsOfTheDenseMatrix) {
    // K v_k = Ω_k² v_k to 1e-10 of |K| for every mode of the tridiagonal path.
    std::mt19937 rng(7);
    const Chain chain = randomPhysicalChain(30, rng);
    const Eigen::MatrixXd K = stiffnessMatrix(chain);
    const NaturalModes modes = naturalModes(chain);
    for (std::size_t k = 0; k < 30; ++k) {
        Eigen::VectorXd v(30);
        for (std::size_t i = 0; i < 30; ++i) v(Eigen::Index(i)) = modes.shapes[k][i];
        const double w2 = modes.frequencies[k] * modes.frequencies[k];
        EXPECT_LT((K * v - w2 * v).norm(), 1e-10 * K.norm() * v.norm()) << k;
    }
}

TEST(LongChainModes, UniformChainBandEdgesAtLargeN) {
    // The uniform chain's modes fill (0, 2√α); Ω_1 of n = 5e4 from O(n) memory.
    const std::size_t n = 50000;
    const Chain chain = uniformChain(n, 1.0, 0.0, 0.0);
    peakBytes = liveBytes.load();
    const std::size_t before = liveBytes.load();
    const double lowest = naturalFrequency(chain, 1);
    const double highest = naturalFrequency(chain, n);
    EXPECT_LT(peakBytes.load() - before, 1024u);  // the Sturm count allocates nothing
    EXPECT_GT(lowest, 0.0);
    EXPECT_LT(lowest, 1e-3);
    EXPECT_NEAR(highest, 2.0, 1e-8);
}

// The bytes a run of n oscillators holds at its peak (operator new), through every path a long
// run takes; the results' sizes checked on the way.
std::size_t peakOfALongRun(std::size_t n) {
    Scenario s = basicScenario(n);
    s.run.samplesPerPeriod = 16;
    s.analysis.windowPeriods = 1;
    s.run.tauEnd = 3 * s.excitation.period();
    peakBytes = liveBytes.load();
    const std::size_t before = liveBytes.load();
    EXPECT_TRUE(validate(s).empty());
    const BatchResult alone = runAnalysed(s);
    EXPECT_EQ(alone.outcome.status, RunStatus::Finished) << alone.outcome.message;
    EXPECT_TRUE(alone.summary.valid);
    EXPECT_EQ(alone.summary.oscillators.size(), n);
    EXPECT_EQ(alone.endState.size(), 2 * n);
    std::size_t chunkValues = 0;
    SpaceTimeAccumulator grid(n, 300, samplesPerColumnFor(3 * 16 + 1, 400));
    const BatchResult traced = runAnalysedTrace(s, nullptr, [&](TraceChunkPtr c) {
        chunkValues = std::max(chunkValues, c->X.size());
        grid.add(*c);
    });
    EXPECT_EQ(traced.outcome.status, RunStatus::Finished);
    EXPECT_EQ(traced.summary.oscillators.size(), n);
    // Chunks of about 4 MiB at most (one sample when a sample is larger).
    EXPECT_LE(chunkValues * sizeof(double), std::max<std::size_t>(n * sizeof(double), 4u << 20));
    EXPECT_EQ(transmissionAlongChain(traced.summary).amplitude.size(), n);
    EXPECT_EQ(antiPhasePredictions(s.buildChain(), s.excitation.a0).size(), n);
    EXPECT_GT(lowestNaturalFrequency(s.buildChain()), 0.0);
    EXPECT_EQ(grid.oscillatorBins(), 300u);
    return peakBytes.load() - before;
}

TEST(LongChainMemory, PeakGrowsLinearlyWithTheChain) {
    // Four times the oscillators: four times the bytes (plus what does not scale), not the
    // sixteen of an n × n table; and far below one such table of doubles (3.2 GB at 2e4).
    const std::size_t small = peakOfALongRun(5000);
    const std::size_t large = peakOfALongRun(20000);
    RecordProperty("peak_bytes_n5000", std::to_string(small));
    RecordProperty("peak_bytes_n20000", std::to_string(large));
    EXPECT_LT(large, 4.4 * double(small)) << small << " -> " << large << " bytes";
    EXPECT_LT(large, std::size_t(20000) * 20000 * sizeof(double) / 50);
}

// The window's estimate: the closed form (K + 1) S samples (+ the half sample of
// analysisWindowStart and 2 of margin) × (τ + X_0..X_n [+ V_0..V_n]) doubles, and what a collector
// then holds.
TEST(LongChainMemory, WindowEstimateIsWhatTheCollectorHolds) {
    Scenario big = basicScenario(100000);  // the defaults: K = 20, S = 200
    big.run.tauEnd = 100 * big.excitation.period();
    ASSERT_EQ(windowSamplesExpected(big), 21u * 200u + 3u);
    EXPECT_DOUBLE_EQ(windowBytes(big, WindowContents::PositionsAndVelocities),
                     4203.0 * (1 + 2 * 100001) * 8);  // 6.7 GB
    EXPECT_DOUBLE_EQ(windowBytes(big, WindowContents::Positions), 4203.0 * (1 + 100001) * 8);

    Scenario s = basicScenario(2000);
    s.run.samplesPerPeriod = 16;
    s.analysis.windowPeriods = 7;
    s.run.tauEnd = 20 * s.excitation.period();
    const std::size_t before = liveBytes.load();
    {
        WindowCollector collector(s.size(), analysisWindowStart(s), s.excitation.period() / 16);
        collector.reserve(windowSamplesExpected(s));
        const double held = double(liveBytes.load() - before);
        const double estimate = windowBytes(s, WindowContents::PositionsAndVelocities);
        EXPECT_NEAR(held, estimate, 0.05 * estimate);
    }

    // Over the limit: refused, naming the fields and the largest window that fits.
    const double estimate = windowBytes(s, WindowContents::Positions);
    EXPECT_EQ(windowTooLarge(s, WindowContents::Positions, estimate), "");
    const std::string message = windowTooLarge(s, WindowContents::Positions, 0.5 * estimate);
    ASSERT_NE(message.find("run.samples_per_period"), std::string::npos) << message;
    const std::size_t at = message.find("analysis.window_periods to at most ");
    ASSERT_NE(at, std::string::npos) << message;
    const int most =
        std::atoi(message.c_str() + at + std::strlen("analysis.window_periods to at most "));
    ASSERT_GE(most, 1) << message;
    s.analysis.windowPeriods = most;
    EXPECT_EQ(windowTooLarge(s, WindowContents::Positions, 0.5 * estimate), "");
    s.analysis.windowPeriods = most + 1;
    EXPECT_NE(windowTooLarge(s, WindowContents::Positions, 0.5 * estimate), "");

    // The limit: half the physical memory, or the environment's.
    const double physical = windowMemoryLimit();
    EXPECT_GT(physical, 1e8);
    ::setenv("CHAINLAB_WINDOW_MEMORY_LIMIT", "12345678", 1);
    EXPECT_EQ(windowMemoryLimit(), 12345678.0);
    ::unsetenv("CHAINLAB_WINDOW_MEMORY_LIMIT");
    EXPECT_EQ(windowMemoryLimit(), physical);
}

}  // namespace
}  // namespace chainlab
