// The batch's stroboscopic probe (batch.hpp): it sees each run's state at every whole period,
// the states are the section's, taking them changes no step, and stopping a run ends it there,
// in the SIMD lanes and in the scalar path alike.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <mutex>

#include "chainlab/analyse/section.hpp"
#include "chainlab/batch/batch.hpp"

namespace chainlab {
namespace {

// n = 3 basic set (lanes), n = 5 (scalar DOP853) and n = 3 with friction (Rosenbrock).
std::vector<Scenario> mixedBatch() {
    std::vector<Scenario> scenarios;
    for (double x0 : {0.1, 0.25, 0.5}) {
        Scenario s = basicScenario(3);
        s.initialX = {x0};
        s.run.tauEnd = 40 * s.excitation.period();
        s.analysis.windowPeriods = 4;
        scenarios.push_back(s);
    }
    Scenario five = basicScenario(5);
    five.run.tauEnd = 30 * five.excitation.period();
    five.analysis.windowPeriods = 4;
    scenarios.push_back(five);
    Scenario friction = basicScenario(3);
    friction.friction.enabled = true;
    friction.friction.eta = 100.0;
    friction.run.tauEnd = 20 * friction.excitation.period();
    friction.analysis.windowPeriods = 4;
    scenarios.push_back(friction);
    return scenarios;
}

TEST(StroboscopicProbe, ANeverStoppingProbeChangesNoStepOfAnyRun) {
    const std::vector<Scenario> scenarios = mixedBatch();
    const std::vector<BatchResult> plain = runBatch(scenarios, 2);
    BatchOptions options;
    options.threads = 2;
    std::mutex mutex;
    std::map<std::size_t, std::int64_t> lastK;
    options.probe = [&](std::size_t index, std::int64_t k, const double*) {
        const std::lock_guard<std::mutex> lock(mutex);
        EXPECT_EQ(k, lastK[index] + 1) << "run " << index;
        lastK[index] = k;
        return false;
    };
    const std::vector<BatchResult> probed = runBatch(scenarios, options);
    ASSERT_EQ(plain.size(), probed.size());
    for (std::size_t r = 0; r < plain.size(); ++r) {
        ASSERT_EQ(probed[r].outcome.status, RunStatus::Finished) << r;
        EXPECT_FALSE(probed[r].stoppedByProbe);
        EXPECT_EQ(probed[r].outcome.stats.steps, plain[r].outcome.stats.steps) << r;
        EXPECT_EQ(probed[r].endState, plain[r].endState) << r;  // bit for bit
        ASSERT_EQ(probed[r].summary.oscillators.size(), plain[r].summary.oscillators.size());
        for (std::size_t i = 0; i < plain[r].summary.oscillators.size(); ++i) {
            EXPECT_EQ(probed[r].summary.oscillators[i].amplitude,
                      plain[r].summary.oscillators[i].amplitude);
        }
        // Every whole period before τ_end.
        const double periods = scenarios[r].run.tauEnd / scenarios[r].excitation.period();
        EXPECT_EQ(lastK[r], static_cast<std::int64_t>(std::llround(periods)) - 1) << r;
    }
}

TEST(StroboscopicProbe, TheStatesAreTheStroboscopicSection) {
    const std::vector<Scenario> scenarios = mixedBatch();
    std::vector<std::vector<double>> seen(scenarios.size());
    BatchOptions options;
    options.threads = 2;
    options.probe = [&](std::size_t index, std::int64_t k, const double* state) {
        if (k == 7) seen[index].assign(state, state + 2 * scenarios[index].size());
        return false;
    };
    runBatch(scenarios, options);
    for (std::size_t r = 0; r < scenarios.size(); ++r) {
        SectionSettings settings;
        settings.transientPeriods = 7;
        settings.periods = 1;
        const StroboscopicSection section = stroboscopicSection(scenarios[r], settings);
        ASSERT_EQ(section.points(), 1u);
        ASSERT_EQ(seen[r].size(), section.states.size());
        for (std::size_t i = 0; i < seen[r].size(); ++i) {
            EXPECT_NEAR(seen[r][i], section.states[i], 1e-9) << "run " << r << ", component " << i;
        }
    }
}

TEST(StroboscopicProbe, StoppingARunEndsItAtThatPeriodWithThatState) {
    const std::vector<Scenario> scenarios = mixedBatch();
    std::vector<std::vector<double>> seen(scenarios.size());
    BatchOptions options;
    options.threads = 2;
    options.probe = [&](std::size_t index, std::int64_t k, const double* state) {
        if (k < 5) return false;
        seen[index].assign(state, state + 2 * scenarios[index].size());
        return true;
    };
    const std::vector<BatchResult> results = runBatch(scenarios, options);
    for (std::size_t r = 0; r < scenarios.size(); ++r) {
        EXPECT_EQ(results[r].outcome.status, RunStatus::Finished);
        EXPECT_TRUE(results[r].stoppedByProbe);
        EXPECT_EQ(results[r].outcome.tau, 5 * scenarios[r].excitation.period());
        EXPECT_EQ(results[r].endState, seen[r]);
        EXPECT_FALSE(results[r].summary.valid);
        EXPECT_GT(results[r].outcome.stats.steps, 0u);
    }
}

}  // namespace
}  // namespace chainlab
