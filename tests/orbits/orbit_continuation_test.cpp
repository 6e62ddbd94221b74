// Continuation of periodic orbits in Ω: the single Duffing oscillator's branch through its
// bistable band turns at two folds within 2 % of the harmonic-balance folds, the middle part is
// unstable, and the folds bracket the jumps of the bifurcation tool's up and down sweeps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include <nlohmann/json.hpp>

#include "analysis/one_oscillator.hpp"
#include "chainlab/batch/bifurcation.hpp"
#include "chainlab/nonlinear/orbit_continuation.hpp"
#include "chainlab/nonlinear/steady_state_continuation.hpp"
#include "orbits/harmonic_balance.hpp"

namespace chainlab {
namespace {

OrbitContinuationResult duffingBranch(const HarmonicBalanceDuffing& hb,
                                      OrbitContinuationSettings settings = {}) {
    const Scenario s = oneOscillatorScenario(hb.alpha, hb.beta, hb.gamma, hb.a0, 1.0);
    settings.parameter = "Omega";
    settings.from = 1.0;
    settings.to = 1.25;
    settings.amplitudeSamples = 32;
    Scenario start = s;
    start.excitation.Omega = settings.from;
    return continueOrbits(s, hb.guess(start, hb.amplitudes(settings.from).front()), settings);
}

std::vector<double> foldsOf(const OrbitContinuationResult& r) {
    std::vector<double> folds;
    for (const ContinuationEvent& e : r.branch.events) {
        if (e.name == "fold") folds.push_back(e.parameter);
    }
    std::sort(folds.begin(), folds.end());
    return folds;
}

TEST(OrbitContinuation, DuffingFoldsAreTheHarmonicBalanceFolds) {
    const HarmonicBalanceDuffing hb;
    const std::vector<double> hbFolds = hb.folds();
    ASSERT_EQ(hbFolds.size(), 2u);
    const OrbitContinuationResult r = duffingBranch(hb);
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_EQ(r.branch.status, ContinuationStatus::ReachedEnd);
    const std::vector<double> folds = foldsOf(r);
    ASSERT_EQ(folds.size(), 2u);
    EXPECT_NEAR(folds[0], hbFolds[0], 0.02 * hbFolds[0]);
    EXPECT_NEAR(folds[1], hbFolds[1], 0.02 * hbFolds[1]);
    // Stable up to the upper fold, unstable between the folds, stable after the lower one.
    std::size_t events = 0;
    for (const OrbitBranchPoint& p : r.points) {
        if (!p.event.empty()) {
            ++events;
            continue;
        }
        EXPECT_EQ(p.stable, events != 1) << "Ω = " << p.parameter;
        if (events == 1) {
            EXPECT_GT(p.multipliers.front().real(), 1.0);
        }
    }
    EXPECT_EQ(events, 2u);
    // The chord corrector: a few evaluations of the period map per point, and the variational
    // equations once per point besides the start, the end and the folds' location.
    EXPECT_LT(r.newtonIterationsPerPoint(), 8.0);
    EXPECT_LT(r.branch.jacobianEvaluations, 2 * static_cast<long>(r.points.size()));
    // The JSON lists both folds with their parameter.
    const nlohmann::json j =
        orbitContinuationToJson(oneOscillatorScenario(hb.alpha, hb.beta, hb.gamma, hb.a0, 1.0), r);
    ASSERT_EQ(j.at("events").size(), 2u);
    EXPECT_EQ(j["events"][0]["type"], "fold");
    EXPECT_EQ(j["events"][0]["parameter"].get<double>(), r.branch.events[0].parameter);
    EXPECT_EQ(j["branches"][0]["points"].size(), r.points.size());
}

// The reader gives back what the writer wrote: the document again, key for key, and the
// branch's folds and points exactly; a broken document is refused naming its key.
TEST(OrbitContinuation, TheJsonReadsBackExactly) {
    const HarmonicBalanceDuffing hb;
    const OrbitContinuationResult r = duffingBranch(hb);
    ASSERT_TRUE(r.ok) << r.message;
    const Scenario s = oneOscillatorScenario(hb.alpha, hb.beta, hb.gamma, hb.a0, 1.0);
    const nlohmann::json j = orbitContinuationToJson(s, r);
    EXPECT_EQ(j["kind"], "chainlab-continuation");
    EXPECT_EQ(j["from"].get<double>(), 1.0);
    EXPECT_EQ(j["to"].get<double>(), 1.25);
    // Through text, as a file holds it.
    const Parsed<OrbitContinuationResult> back =
        orbitContinuationFromJson(nlohmann::json::parse(j.dump(1)));
    ASSERT_TRUE(back.ok()) << toString(back.problems.front());
    EXPECT_EQ(orbitContinuationToJson(s, *back.value), j);
    EXPECT_EQ(foldsOf(*back.value), foldsOf(r));
    ASSERT_EQ(back.value->points.size(), r.points.size());
    for (std::size_t k = 0; k < r.points.size(); ++k) {
        EXPECT_EQ(back.value->points[k].parameter, r.points[k].parameter);
        EXPECT_EQ(back.value->points[k].state, r.points[k].state);
        EXPECT_EQ(back.value->points[k].amplitude, r.points[k].amplitude);
        EXPECT_EQ(back.value->points[k].multipliers, r.points[k].multipliers);
        EXPECT_EQ(back.value->points[k].stable, r.points[k].stable);
    }
    EXPECT_EQ(back.value->newtonIterationsPerPoint(), r.newtonIterationsPerPoint());
    EXPECT_EQ(back.value->branch.status, r.branch.status);
    EXPECT_EQ(back.value->shooting.periods, r.shooting.periods);

    // Without "kind" (an older CLI file) it is still read by its method.
    nlohmann::json old = j;
    old.erase("kind");
    old.erase("schema");
    EXPECT_TRUE(orbitContinuationFromJson(old).ok());
    const auto problemOf = [&](const std::function<void(nlohmann::json&)>& spoil) {
        nlohmann::json bad = j;
        spoil(bad);
        const Parsed<OrbitContinuationResult> p = orbitContinuationFromJson(bad);
        return p.ok() ? std::string("(accepted)") : p.problems.front().field;
    };
    EXPECT_EQ(problemOf([](nlohmann::json& b) { b["method"] = "slowflow"; }), "kind");
    EXPECT_EQ(problemOf([](nlohmann::json& b) { b["parameter"] = "kappa"; }), "parameter");
    EXPECT_EQ(problemOf([](nlohmann::json& b) { b["branches"][0]["points"][2]["state"]["V"] = 1; }),
              "branches[0].points[2].state");
    EXPECT_EQ(problemOf([](nlohmann::json& b) { b["events"][1]["index"] = 100000; }),
              "events[1].index");
    EXPECT_EQ(problemOf([](nlohmann::json& b) { b["status"] = "done"; }), "status");
}

TEST(OrbitContinuation, FastSettingsFindTheFoldsOfFullNewtonWithShortSteps) {
    // The defaults keep the last point's Jacobian with Broyden's updates (F alone per
    // iteration) and take long steps away from the unit circle; the reference evaluates the
    // monodromy at every iterate with steps of at most 2 % of |u|∞. Both converge to the same
    // branch (to the corrector's 1e-8) and locate its folds to 1e-6 in arclength, where p is
    // stationary: the folds' parameters agree far below the 2 % of harmonic balance.
    const HarmonicBalanceDuffing hb;
    const OrbitContinuationResult fast = duffingBranch(hb);
    OrbitContinuationSettings reference;
    reference.continuation.chordCorrector = false;
    reference.continuation.broydenUpdates = false;
    reference.continuation.maxStepRelative = 0.02;
    reference.continuation.spectralStepControl = 0.0;
    const OrbitContinuationResult newton = duffingBranch(hb, reference);
    ASSERT_TRUE(fast.ok) << fast.message;
    ASSERT_TRUE(newton.ok) << newton.message;
    const std::vector<double> a = foldsOf(fast), b = foldsOf(newton);
    ASSERT_EQ(a.size(), 2u);
    ASSERT_EQ(b.size(), 2u);
    EXPECT_NEAR(a[0], b[0], 1e-7);
    EXPECT_NEAR(a[1], b[1], 1e-7);
    EXPECT_EQ(fast.branch.events.size(), newton.branch.events.size());
    EXPECT_LT(fast.branch.jacobianEvaluations, newton.branch.jacobianEvaluations);
}

double cellAmplitude(const BifurcationCell& cell) {
    double a = 0.0;
    for (std::size_t k = 0; k < cell.X[0].size(); ++k) {
        a = std::max(a, std::hypot(cell.X[0][k], cell.V[0][k] / cell.value));
    }
    return a;
}

// The last cell's value before the largest change of amplitude, and the next cell's.
std::pair<double, double> jumpOf(const std::vector<BifurcationCell>& cells) {
    double largest = 0.0;
    std::pair<double, double> at{NAN, NAN};
    for (std::size_t c = 0; c + 1 < cells.size(); ++c) {
        const double change = std::fabs(cellAmplitude(cells[c + 1]) - cellAmplitude(cells[c]));
        if (change > largest) {
            largest = change;
            at = {cells[c].value, cells[c + 1].value};
        }
    }
    return at;
}

TEST(OrbitContinuation, FoldsBracketTheJumpsOfTheUpAndDownSweeps) {
    const HarmonicBalanceDuffing hb;
    const std::vector<double> folds = foldsOf(duffingBranch(hb));
    ASSERT_EQ(folds.size(), 2u);
    BifurcationDefinition d;
    d.base = oneOscillatorScenario(hb.alpha, hb.beta, hb.gamma, hb.a0, 1.0);
    d.base.initialX = {0.0};
    d.parameter = "Omega";
    d.values = rangeValues(1.04, 1.21, 0.005);
    d.oscillators = {1};
    d.section.transientPeriods = 120;
    d.section.periods = 4;
    const BifurcationResult b = runBifurcation(d);
    ASSERT_EQ(b.count(CellStatus::Ok), 2 * b.up.size());
    // Sweeping up the resonant branch survives to the upper fold and falls off past it;
    // sweeping down the small branch survives to the lower fold.
    const auto [upBefore, upAfter] = jumpOf(b.upCells);
    EXPECT_LE(upBefore, folds[1]);
    EXPECT_GE(upAfter, folds[1]);
    const auto [downBefore, downAfter] = jumpOf(b.downCells);
    EXPECT_GE(downBefore, folds[0]);
    EXPECT_LE(downAfter, folds[0]);
}

TEST(OrbitContinuation, BasicSetFoldsAroundTheAntiPhaseFrequencyAgreeWithTheSlowFlow) {
    // n = 3: the bistable band that holds the two attractors at Ω = 2.0736, from the full
    // equations and from the averaged ones (whose error is of the order of the coupling's
    // effect on the harmonics: a few 1e-4 here).
    OrbitContinuationSettings settings;
    settings.from = 2.0;
    settings.to = 2.15;
    settings.amplitudeSamples = 16;
    Scenario s = basicScenario(3);
    s.run.tauEnd = 1500;
    const OrbitContinuationResult orbits = continueOrbits(s, {}, settings);
    ASSERT_TRUE(orbits.ok) << orbits.message;
    const std::vector<double> folds = foldsOf(orbits);
    ASSERT_EQ(folds.size(), 2u);
    EXPECT_LT(folds[0], 2.0736);
    EXPECT_GT(folds[1], 2.0736);
    const SteadyStateContinuationResult slow =
        continueSteadyStates(basicScenario(3), "Omega", 2.0, 2.15);
    ASSERT_TRUE(slow.problems.empty());
    std::vector<double> slowFolds;
    for (const SteadyStateBranch& b : slow.branches) {
        for (const ContinuationEvent& e : b.events) {
            if (e.name == "fold") slowFolds.push_back(e.parameter);
        }
    }
    std::sort(slowFolds.begin(), slowFolds.end());
    slowFolds.erase(std::unique(slowFolds.begin(), slowFolds.end(),
                                [](double a, double b) { return std::abs(a - b) < 1e-6; }),
                    slowFolds.end());
    ASSERT_EQ(slowFolds.size(), 2u);
    EXPECT_NEAR(folds[0], slowFolds[0], 1e-3 * slowFolds[0]);
    EXPECT_NEAR(folds[1], slowFolds[1], 1e-3 * slowFolds[1]);
}

TEST(OrbitContinuation, BadInputIsReportedByField) {
    OrbitContinuationSettings settings;
    settings.parameter = "X0";
    settings.from = 1.0;
    settings.to = 1.1;
    OrbitContinuationResult r = continueOrbits(basicScenario(3), {}, settings);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.message.find("parameter"), std::string::npos) << r.message;
    settings.parameter = "Omega";
    settings.to = -1.0;
    r = continueOrbits(basicScenario(3), {}, settings);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.message.find("Omega"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace chainlab
