// runBatch and runAnalysed (batch.hpp): observers, progress, cancel, failures that stay in their
// run, and the end state at exactly τ_end.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <set>
#include <vector>

#include "chainlab/batch/batch.hpp"
#include "chainlab/model/model.hpp"

namespace {

using namespace chainlab;

Scenario shortRun(std::size_t n, double Omega, double tauEnd) {
    Scenario s = basicScenario(n);
    s.excitation.Omega = Omega;
    s.run.tauEnd = tauEnd;
    return s;
}

TEST(RunBatch, ReportsEveryRunOnceWithTheProgressCountingUp) {
    // Short chains (lanes), a long one (one by one) and friction (Rosenbrock) in one batch.
    std::vector<Scenario> runs;
    for (double Omega : {0.4, 1.0, 2.0736}) runs.push_back(shortRun(3, Omega, 200));
    runs.push_back(shortRun(12, 1.0, 150));
    Scenario friction = shortRun(3, 1.0, 100);
    friction.friction.enabled = true;
    runs.push_back(friction);
    std::vector<int> calls(runs.size(), 0);
    std::vector<std::size_t> done;
    BatchOptions options;
    options.threads = 2;
    options.onResult = [&](std::size_t index, const BatchResult& result, const BatchProgress& p) {
        ++calls.at(index);
        EXPECT_EQ(result.outcome.status, RunStatus::Finished);
        EXPECT_EQ(p.total, runs.size());
        done.push_back(p.done);
    };
    const std::vector<BatchResult> results = runBatch(runs, options);
    ASSERT_EQ(results.size(), runs.size());
    for (int c : calls) EXPECT_EQ(c, 1);
    ASSERT_EQ(done.size(), runs.size());
    for (std::size_t k = 0; k < done.size(); ++k) EXPECT_EQ(done[k], k + 1);
    // Each result is that of the run alone, whatever path the batch took.
    for (std::size_t k = 0; k < runs.size(); ++k) {
        const BatchResult alone = runAnalysed(runs[k]);
        EXPECT_EQ(results[k].endState, alone.endState) << k;
        EXPECT_EQ(results[k].outcome.stats.steps, alone.outcome.stats.steps) << k;
    }
}

TEST(RunBatch, AnInvalidRunFailsAloneNamingTheField) {
    std::vector<Scenario> runs{shortRun(3, 1.0, 200), shortRun(3, 1.0, 200), shortRun(3, 2.0, 200)};
    runs[1].chain.alpha = -1.0;
    const std::vector<BatchResult> results = runBatch(runs, 2);
    EXPECT_EQ(results[0].outcome.status, RunStatus::Finished);
    EXPECT_EQ(results[2].outcome.status, RunStatus::Finished);
    ASSERT_EQ(results[1].outcome.status, RunStatus::Failed);
    EXPECT_NE(results[1].outcome.message.find("chain.uniform.alpha"), std::string::npos)
        << results[1].outcome.message;
}

TEST(RunBatch, ACancelledBatchEndsEveryRunCancelledAndReportsThem) {
    std::vector<Scenario> runs{shortRun(3, 1.0, 1e6), shortRun(3, 2.0, 1e6),
                               shortRun(12, 1.0, 1e6)};
    const std::atomic<bool> cancel{true};
    BatchOptions options;
    options.cancel = &cancel;
    std::set<std::size_t> reported;
    options.onResult = [&](std::size_t index, const BatchResult&, const BatchProgress&) {
        reported.insert(index);
    };
    const std::vector<BatchResult> results = runBatch(runs, options);
    for (const BatchResult& r : results) EXPECT_EQ(r.outcome.status, RunStatus::Cancelled);
    EXPECT_EQ(reported.size(), runs.size());
}

TEST(RunAnalysed, ACancelStopsTheWindowOnlyRunAtItsNextStep) {
    // n = 12 takes the window-only path (no lanes); a raised flag stops it at once.
    const std::atomic<bool> cancel{true};
    const BatchResult r = runAnalysed(shortRun(12, 1.0, 1e7), &cancel);
    EXPECT_EQ(r.outcome.status, RunStatus::Cancelled);
    EXPECT_LT(r.outcome.stats.steps, 2u);
    EXPECT_EQ(r.endState.size(), 24u);
}

TEST(RunAnalysed, ARunAloneEqualsTheBatchRun) {
    // Its window's pages and transform plans prepared on a second thread, and a long chain's
    // analysis in two halves on two threads: the same numbers.
    for (const Scenario& s : {shortRun(3, 2.0736, 300), shortRun(200, 1.0, 160)}) {
        const BatchResult alone = runAnalysedAlone(s), batch = runAnalysed(s);
        ASSERT_EQ(alone.outcome.status, RunStatus::Finished);
        EXPECT_EQ(alone.endState, batch.endState);
        EXPECT_EQ(alone.outcome.stats.rhsEvaluations, batch.outcome.stats.rhsEvaluations);
        ASSERT_EQ(alone.summary.oscillators.size(), batch.summary.oscillators.size());
        for (std::size_t i = 0; i < batch.summary.oscillators.size(); ++i) {
            EXPECT_EQ(alone.summary.oscillators[i].rMax, batch.summary.oscillators[i].rMax);
            EXPECT_EQ(alone.summary.oscillators[i].dtauMax, batch.summary.oscillators[i].dtauMax);
            EXPECT_EQ(alone.summary.oscillators[i].harmonicAmplitude,
                      batch.summary.oscillators[i].harmonicAmplitude);
            EXPECT_EQ(alone.summary.oscillators[i].rMaxNeighbour,
                      batch.summary.oscillators[i].rMaxNeighbour);
            EXPECT_EQ(alone.summary.oscillators[i].dtauMaxNeighbour,
                      batch.summary.oscillators[i].dtauMaxNeighbour);
        }
    }
}

TEST(RunAnalysed, TheEndStateIsAtTauEndNotAtTheLastGridSample) {
    // τ_end between two grid samples: the end state is the dense output at τ_end, so it equals
    // a run that ends there with a grid through τ_end (samplesPerPeriod chosen so that
    // τ_end = k h), within the integrators' agreement.
    Scenario s = shortRun(3, 2.0736, 100.0);
    const double T = s.excitation.period();
    s.run.samplesPerPeriod = 200;
    const double h = T / 200;
    s.run.tauEnd = (std::floor(100.0 / h) + 0.5) * h;  // half a grid step past a sample
    const BatchResult r = runAnalysed(s);
    ASSERT_EQ(r.outcome.status, RunStatus::Finished);
    EXPECT_LT(r.outcome.tau, s.run.tauEnd);
    const BatchResult traced = runAnalysedTrace(s);
    EXPECT_EQ(r.endState, traced.endState);
    // The state at the last grid sample differs from the one at τ_end by about h·V.
    Scenario gridEnd = s;
    gridEnd.run.tauEnd = r.outcome.tau;
    const BatchResult atSample = runAnalysed(gridEnd);
    double largestDifference = 0.0;
    for (std::size_t k = 0; k < 3; ++k) {
        largestDifference =
            std::max(largestDifference, std::fabs(r.endState[k] - atSample.endState[k]));
    }
    EXPECT_GT(largestDifference, 1e-4);
}

}  // namespace
