// DOP853 in SIMD lanes (core/src/integrate/steppers/dop853_lanes.hpp) against the scalar path:
// every cell of a lane batch gives runAnalysed's steps, end state and steady-state summary; lanes
// are refilled when cells finish or fail, a failing cell does not disturb the others, ineligible
// cells go through runAnalysed, and runBatch takes the lanes for short chains.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <vector>

#include "chainlab/batch/batch.hpp"
#include "chainlab/model/dynamics.hpp"
#include "integrate/steppers/dop853_chain.hpp"
#include "integrate/steppers/dop853_lanes.hpp"

namespace chainlab {
namespace {

// A small map like W5 (α × Ω, basic set) on a shorter run, plus chains of 1, 2 and 4.
std::vector<Scenario> smallMap() {
    std::vector<Scenario> cells;
    for (double alpha : {0.1, 0.8, 1.5, 3.0}) {
        for (double Omega : {0.6, 1.3, 2.0736, 3.0}) {
            Scenario s = basicScenario(3);
            s.chain.alpha = alpha;
            s.excitation.Omega = Omega;
            s.run.tauEnd = 300.0;
            cells.push_back(s);
        }
    }
    for (std::size_t n : {1u, 2u, 4u, 4u}) {
        Scenario s = basicScenario(n);
        s.excitation.Omega = 0.9 + 0.3 * static_cast<double>(n);
        s.excitation.phase = 0.3;
        s.initialX = std::vector<double>(n, 0.1);
        s.initialX[0] = -0.2;
        s.run.tauEnd = 250.0;
        cells.push_back(s);
    }
    return cells;
}

// The brief's bounds: summaries within 1e-6, end states within 10 × rtol (relative to the
// state's scale); on x86-64 both paths round alike, so the steps are the same too.
void expectSameRun(const BatchResult& lane, const BatchResult& ref, const Scenario& s) {
    ASSERT_EQ(lane.outcome.status, ref.outcome.status);
    ASSERT_EQ(lane.endState.size(), ref.endState.size());
    double scale = 1.0;
    for (double v : ref.endState) scale = std::max(scale, std::fabs(v));
    for (std::size_t i = 0; i < ref.endState.size(); ++i) {
        EXPECT_NEAR(lane.endState[i], ref.endState[i], 10.0 * s.run.rtol * scale) << i;
    }
#if defined(__x86_64__)
    EXPECT_EQ(lane.outcome.stats.steps, ref.outcome.stats.steps);
    EXPECT_EQ(lane.outcome.stats.rhsEvaluations, ref.outcome.stats.rhsEvaluations);
    EXPECT_EQ(lane.endState, ref.endState);
#endif
    EXPECT_EQ(lane.outcome.tau, ref.outcome.tau);
    ASSERT_EQ(lane.summary.valid, ref.summary.valid);
    ASSERT_EQ(lane.summary.oscillators.size(), ref.summary.oscillators.size());
    EXPECT_EQ(lane.summary.windowSamples, ref.summary.windowSamples);
    EXPECT_EQ(lane.summary.chainRegime, ref.summary.chainRegime);
    for (std::size_t i = 0; i < ref.summary.oscillators.size(); ++i) {
        const OscillatorSummary &a = lane.summary.oscillators[i], &b = ref.summary.oscillators[i];
        EXPECT_NEAR(a.dtauMax, b.dtauMax, 1e-6) << i;
        EXPECT_NEAR(a.dtauMaxNeighbour, b.dtauMaxNeighbour, 1e-6) << i;
        EXPECT_NEAR(a.rMax, b.rMax, 1e-6) << i;
        EXPECT_NEAR(a.amplitude, b.amplitude, 1e-6) << i;
        EXPECT_NEAR(a.harmonicAmplitude, b.harmonicAmplitude, 1e-6) << i;
        EXPECT_NEAR(a.minX, b.minX, 1e-6) << i;
        EXPECT_NEAR(a.maxX, b.maxX, 1e-6) << i;
        EXPECT_EQ(a.regime, b.regime) << i;
    }
}

TEST(Lanes, EveryCellEqualsItsScalarRunAndThreadsDoNotMatter) {
    const std::vector<Scenario> cells = smallMap();
    detail::LaneRunStats stats;
    const std::vector<BatchResult> one = detail::runBatchLanes(cells, 1, &stats);
    ASSERT_EQ(one.size(), cells.size());
    // More cells than lanes: lanes were refilled; nothing went the scalar way.
    EXPECT_EQ(stats.laneCells, cells.size());
    EXPECT_GT(cells.size(), static_cast<std::size_t>(detail::kLanes));
    EXPECT_EQ(stats.laneFailures, 0u);
    EXPECT_EQ(stats.scalarCells, 0u);
    EXPECT_GT(stats.busyLaneTries, stats.iterations);  // lanes did run side by side
    for (std::size_t k = 0; k < cells.size(); ++k) {
        SCOPED_TRACE(k);
        expectSameRun(one[k], runAnalysed(cells[k]), cells[k]);
    }
    const std::vector<BatchResult> two = detail::runBatchLanes(cells, 2);
    for (std::size_t k = 0; k < cells.size(); ++k) {
        EXPECT_EQ(two[k].endState, one[k].endState);
        EXPECT_EQ(two[k].outcome.stats.steps, one[k].outcome.stats.steps);
        EXPECT_EQ(two[k].summary.oscillators[0].dtauMax, one[k].summary.oscillators[0].dtauMax);
    }
}

// One group of lanes whose steps need different Taylor degrees for the exciter's offsets
// (Ω h from ~0.01 to ~1): the lanes with a lower degree than the group's still compute exactly
// the scalar stepper's sums.
TEST(Lanes, LanesOfDifferentExciterDegreesEqualTheirScalarRuns) {
    std::vector<Scenario> cells;
    for (double Omega : {0.1, 0.25, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0}) {
        Scenario s = basicScenario(3);
        s.chain.alpha = 0.2 + 0.3 * Omega;
        s.excitation.Omega = Omega;
        s.run.tauEnd = 40.0 * s.excitation.period();
        s.analysis.windowPeriods = 10;
        cells.push_back(s);
    }
    detail::LaneRunStats stats;
    const std::vector<BatchResult> out = detail::runBatchLanes(cells, 1, &stats);
    EXPECT_EQ(stats.laneCells, cells.size());
    for (std::size_t k = 0; k < cells.size(); ++k) {
        SCOPED_TRACE(k);
        expectSameRun(out[k], runAnalysed(cells[k]), cells[k]);
    }
}

TEST(Lanes, AFailingLaneDoesNotDisturbTheOthers) {
    std::vector<Scenario> cells = smallMap();
    cells.resize(10);
    // The cubic coupling overflows at once: every try is non-finite until the step underflows.
    cells[3].initialX = {1e200};
    // Blows up later: a softening link is not allowed, so a huge but finite start.
    cells[6].initialX = {1e60};
    detail::LaneRunStats stats;
    const std::vector<BatchResult> out = detail::runBatchLanes(cells, 1, &stats);
    EXPECT_EQ(stats.laneFailures, 2u);
    for (std::size_t k = 0; k < cells.size(); ++k) {
        SCOPED_TRACE(k);
        const BatchResult ref = runAnalysed(cells[k]);
        if (k == 3 || k == 6) {
            EXPECT_EQ(out[k].outcome.status, RunStatus::Failed);
            EXPECT_EQ(out[k].outcome.message, ref.outcome.message);
            continue;
        }
        expectSameRun(out[k], ref, cells[k]);
    }
}

TEST(Lanes, IneligibleCellsGoTheScalarWayAndRunBatchUsesLanes) {
    std::vector<Scenario> cells = smallMap();
    cells.resize(5);
    Scenario friction = basicScenario(3);
    friction.friction.enabled = true;
    friction.friction.eta = 30.0;
    friction.run.tauEnd = 150.0;
    Scenario longChain = basicScenario(6);
    longChain.run.tauEnd = 150.0;
    Scenario invalid = basicScenario(3);
    invalid.run.tauEnd = -1.0;
    cells.insert(cells.begin() + 1, friction);
    cells.push_back(longChain);
    cells.push_back(invalid);
    EXPECT_FALSE(detail::laneEligible(friction));
    EXPECT_FALSE(detail::laneEligible(longChain));
    EXPECT_FALSE(detail::laneEligible(invalid));
    EXPECT_TRUE(detail::laneEligible(cells[0]));
    detail::LaneRunStats stats;
    const std::vector<BatchResult> lanes = detail::runBatchLanes(cells, 2, &stats);
    EXPECT_EQ(stats.scalarCells, 3u);
    EXPECT_EQ(stats.laneCells, 5u);
    const std::vector<BatchResult> batch = runBatch(cells, 2);
    for (std::size_t k = 0; k < cells.size(); ++k) {
        SCOPED_TRACE(k);
        const BatchResult ref = runAnalysed(cells[k]);
        if (k + 1 == cells.size()) {
            EXPECT_EQ(lanes[k].outcome.status, RunStatus::Failed);
            continue;
        }
        expectSameRun(lanes[k], ref, cells[k]);
        EXPECT_EQ(batch[k].endState, lanes[k].endState);
    }
}

TEST(Lanes, EveryFinishedCellIsReportedOnceAndCancelStopsTheBatch) {
    const std::vector<Scenario> cells = smallMap();
    std::vector<int> seen(cells.size(), 0);
    detail::LaneBatchOptions options;
    options.onResult = [&](std::size_t k, const BatchResult& r) {
        ++seen[k];
        EXPECT_EQ(r.outcome.status, RunStatus::Finished);
    };
    detail::runBatchLanes(cells, 2, nullptr, options);
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), static_cast<long>(cells.size()));

    std::atomic<bool> cancel{false};
    std::fill(seen.begin(), seen.end(), 0);
    int reported = 0;
    options.cancel = &cancel;
    options.onResult = [&](std::size_t k, const BatchResult&) {
        ++seen[k];
        if (++reported == 3) cancel = true;
    };
    const std::vector<BatchResult> out = detail::runBatchLanes(cells, 1, nullptr, options);
    std::size_t finished = 0;
    for (std::size_t k = 0; k < cells.size(); ++k) {
        const bool ok = out[k].outcome.status == RunStatus::Finished;
        finished += ok ? 1 : 0;
        EXPECT_EQ(seen[k], ok ? 1 : 0) << k;
        if (!ok) {
            EXPECT_EQ(out[k].outcome.status, RunStatus::Cancelled) << k;
        }
    }
    EXPECT_GE(finished, 3u);
    EXPECT_LT(finished, cells.size());
}

// Dop853Engine's stepper for cell s, stepped past τ_end: the end state as a step of its own from
// the last step's start (exactStateAt), the 7th-order interpolant there, and a reference for
// that last stretch (the same start, 1e-14 tolerances).
template <std::size_t N>
void endStates(const Scenario& s, std::vector<double>& exact, std::vector<double>& dense,
               std::vector<double>& reference) {
    const ChainDynamics dynamics(s.buildChain(), s.excitation, s.friction);
    std::uint64_t count = 0;
    detail::KernelSystem<N> system{detail::ChainKernel(dynamics), &count};
    detail::Dop853Dense<2 * N> stepper(s.run.atol, s.run.rtol, s.excitation.period() / 4.0);
    stepper.bind(&system);
    std::vector<double> y0(2 * N, 0.0);
    const std::vector<double> x0 = s.initialDisplacements();
    std::copy(x0.begin(), x0.end(), y0.begin());
    stepper.initialize(y0, 0.0, s.excitation.period() / s.run.samplesPerPeriod / 16.0);
    while (stepper.current_time() < s.run.tauEnd) stepper.do_step(system);
    exact.resize(2 * N);
    dense.resize(2 * N);
    stepper.exactStateAt(s.run.tauEnd, exact);
    stepper.calc_state(s.run.tauEnd, dense);
    std::vector<double> start(2 * N);
    stepper.calc_state(stepper.previous_time(), start);  // x_old exactly (s = 0)
    detail::Dop853Dense<2 * N> fine(1e-14, 1e-14, 0.0);
    fine.bind(&system);
    fine.initialize(start, stepper.previous_time(), 1e-3);
    while (fine.current_time() < s.run.tauEnd) fine.do_step(system);
    reference.resize(2 * N);
    fine.exactStateAt(s.run.tauEnd, reference);
}

// The state at τ_end is a step of its own to τ_end (where a peer's last step lands), not the
// interpolant (10-30x the step's error): in the lanes and in the scalar path for n ≤ 4 alike.
TEST(Lanes, EndStateIsAStepOfItsOwnToTauEnd) {
    std::vector<Scenario> cells = smallMap();
    cells.resize(12);
    const std::vector<BatchResult> lanes = detail::runBatchLanes(cells, 1);
    double errExact = 0.0, errDense = 0.0;
    for (std::size_t k = 0; k < cells.size(); ++k) {
        SCOPED_TRACE(k);
        ASSERT_EQ(cells[k].size(), 3u);
        std::vector<double> exact, dense, reference;
        endStates<3>(cells[k], exact, dense, reference);
        EXPECT_EQ(lanes[k].endState, exact);
        EXPECT_EQ(runAnalysed(cells[k]).endState, exact);
        EXPECT_NE(exact, dense);
        for (std::size_t i = 0; i < exact.size(); ++i) {
            errExact = std::max(errExact, std::fabs(exact[i] - reference[i]));
            errDense = std::max(errDense, std::fabs(dense[i] - reference[i]));
        }
    }
    EXPECT_LT(errExact, 0.3 * errDense);
}

TEST(Lanes, ReportsTheInstructionSetItUses) {
    const std::string isa = detail::laneIsa();
    EXPECT_TRUE(isa == "avx512" || isa == "avx2" || isa == "x86-64" || isa == "generic") << isa;
}

}  // namespace
}  // namespace chainlab
