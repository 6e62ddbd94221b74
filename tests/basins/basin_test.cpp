// Basin maps (basins.hpp): a single Duffing oscillator's two attractors inside its bistable band
// against harmonic balance and one outside it, the linear chain's single attractor (the complex
// steady-state solve), the n = 3 basic set's two steady states, the not-settled and diverged
// classes, the basin boundary and the independence from the thread count.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <complex>

#include <nlohmann/json.hpp>

#include "basins/duffing_harmonic_balance.hpp"
#include "chainlab/batch/basins.hpp"
#include "chainlab/model/modes.hpp"

namespace chainlab {
namespace {

using testing::duffingOscillator;
using testing::harmonicBalanceAmplitudes;
using testing::sectionAmplitude;

BasinMapDefinition duffingBasins(double Omega, double step) {
    BasinMapDefinition d;
    d.base = duffingOscillator(Omega);
    d.x = {"X0.1", rangeValues(-1.0, 1.0, step)};
    d.y = {"V0.1", rangeValues(-1.0, 1.0, step)};
    return d;
}

std::vector<const Attractor*> periodic(const BasinMap& map) {
    std::vector<const Attractor*> out;
    for (const Attractor& a : map.attractors) {
        if (a.kind == AttractorKind::Periodic) out.push_back(&a);
    }
    return out;
}

TEST(DuffingBasins, InsideTheBandTwoAttractorsOnTheStableHarmonicBalanceBranches) {
    const double Omega = 1.12;
    const std::vector<double> hb = harmonicBalanceAmplitudes(Omega);
    ASSERT_EQ(hb.size(), 3u);
    const BasinMap coarse = runBasinMap(duffingBasins(Omega, 1.0 / 7.0));
    const BasinMap fine = runBasinMap(duffingBasins(Omega, 1.0 / 14.0));
    for (const BasinMap* map : {&coarse, &fine}) {
        const auto found = periodic(*map);
        ASSERT_EQ(found.size(), 2u);
        std::vector<double> amplitude;
        for (const Attractor* a : found) {
            EXPECT_EQ(a->period, 1);
            amplitude.push_back(sectionAmplitude(*a, Omega));
        }
        std::sort(amplitude.begin(), amplitude.end());
        // Harmonic balance drops the third harmonic, of relative size ~βA²/32: 1.4 % on the
        // large branch (0.6023 against 0.6110), 0.1 % on the small one.
        EXPECT_NEAR(amplitude[0], hb[0], 0.005 * hb[0]);
        EXPECT_NEAR(amplitude[1], hb[2], 0.02 * hb[2]);
        // The large one is not the saddle (0.530) between the branches.
        EXPECT_LT(std::fabs(amplitude[1] - hb[2]), 0.2 * std::fabs(amplitude[1] - hb[1]));
        EXPECT_EQ(map->attractor(kNotSettledId)->cells, 0u);
        EXPECT_EQ(map->attractor(kDivergedId)->cells, 0u);
    }
    // The basins' sizes converge with the grid.
    for (std::size_t a = 0; a < 2; ++a) {
        const auto c = periodic(coarse), f = periodic(fine);
        EXPECT_NEAR(c[a]->fraction, f[a]->fraction, 0.02);
    }
}

TEST(DuffingBasins, OutsideTheBandOneAttractorOnTheSingleBranch) {
    for (double Omega : {0.9, 1.3}) {
        const std::vector<double> hb = harmonicBalanceAmplitudes(Omega);
        ASSERT_EQ(hb.size(), 1u);
        const BasinMap map = runBasinMap(duffingBasins(Omega, 0.25));
        const auto found = periodic(map);
        ASSERT_EQ(found.size(), 1u) << "Ω = " << Omega;
        EXPECT_DOUBLE_EQ(found[0]->fraction, 1.0);
        EXPECT_NEAR(sectionAmplitude(*found[0], Omega), hb[0], 0.01 * hb[0]) << "Ω = " << Omega;
        for (std::size_t c = 0; c < map.cells.size(); ++c) EXPECT_FALSE(map.onBoundary(c));
    }
}

TEST(LinearChainBasins, OneAttractorEverywhereTheComplexSteadyState) {
    BasinMapDefinition d;
    d.base = basicScenario(3);
    d.base.chain.beta = 0.0;
    d.base.chain.gamma = 0.2;
    d.base.excitation.Omega = 1.3;
    d.x = {"X0.2", rangeValues(-2.0, 2.0, 1.0)};
    d.y = {"V0", rangeValues(-2.0, 2.0, 1.0)};
    const BasinMap map = runBasinMap(d);
    const auto found = periodic(map);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0]->cells, map.cells.size());
    EXPECT_EQ(found[0]->period, 1);
    // X_i = Re(Z_i e^{iΩτ}): at τ = kT, X_i = Re Z_i and V_i = −Ω Im Z_i.
    const auto Z = linearResponse(d.base.buildChain(), d.base.excitation.a0, 1.3);
    for (std::size_t i = 0; i < 3; ++i) {
        const double scale = std::abs(Z[i]);
        EXPECT_NEAR(found[0]->cycle[i], Z[i].real(), 1e-3 * scale) << "X" << i + 1;
        EXPECT_NEAR(found[0]->cycle[3 + i], -1.3 * Z[i].imag(), 1.3e-3 * scale) << "V" << i + 1;
        EXPECT_NEAR(found[0]->harmonicAmplitude.at(i), scale, 1e-3 * scale) << "X" << i + 1;
    }
}

// Fig. 6b's bistability (SPEC §8): the basic set at the anti-phase prediction Ω = 2.0736 from
// X_i0 = 0.25 and from X_i0 = 0.5 settles on two steady states, X3 at 0.247 and at 0.968.
TEST(BasicSetBasins, Fig6bInitialStatesLandInDifferentBasins) {
    BasinMapDefinition d;
    d.base = basicScenario(3);
    // γ = 0.02: the slowest free mode decays over ~1000 periods; settled by the points alone.
    d.settings.maxPeriods = 2000;
    d.settings.extrapolationTolerance = 0.0;
    d.x = {"X0", {0.25, 0.5}};
    d.y = {"V0", {0.0}};
    const BasinMap map = runBasinMap(d);
    ASSERT_EQ(map.cells.size(), 2u);
    ASSERT_GE(map.cells[0], 0);
    ASSERT_GE(map.cells[1], 0);
    EXPECT_NE(map.cells[0], map.cells[1]);
    EXPECT_TRUE(map.onBoundary(0));
    EXPECT_NEAR(map.attractor(map.cells[0])->harmonicAmplitude.at(2), 0.247, 0.003);
    EXPECT_NEAR(map.attractor(map.cells[1])->harmonicAmplitude.at(2), 0.968, 0.003);
}

// Within the 300 periods of the default the points have not settled, but their extrapolated
// fixed points have: the same two attractors, to the extrapolation's accuracy.
TEST(BasicSetBasins, Fig6bStatesIdentifiedByExtrapolationWithin300Periods) {
    BasinMapDefinition d;
    d.base = basicScenario(3);
    d.x = {"X0", {0.25, 0.5}};
    d.y = {"V0", {0.0}};
    const BasinMap map = runBasinMap(d);
    ASSERT_GE(map.cells[0], 0);
    ASSERT_GE(map.cells[1], 0);
    EXPECT_NE(map.cells[0], map.cells[1]);
    EXPECT_LE(map.settledAt[0], 300);
    EXPECT_LE(map.settledAt[1], 300);
    // The strict values above: X3 at 0.2487 and 0.9677.
    EXPECT_NEAR(map.attractor(map.cells[0])->harmonicAmplitude.at(2), 0.2487, 2e-3);
    EXPECT_NEAR(map.attractor(map.cells[1])->harmonicAmplitude.at(2), 0.9677, 2e-3);
}

// Recurrence to the scouts' orbits settles the cells of the basic set's map far earlier, on the
// attractor each reaches when identified by its own points: the same in every cell that both
// identify, and no more cells left not settled.
TEST(BasicSetBasins, RecurrenceSettlesCellsEarlierOnTheSameAttractors) {
    BasinMapDefinition d;
    d.base = basicScenario(3);
    d.x = {"X0.1", rangeValues(-3.0, 3.0, 0.4)};
    d.y = {"V0.1", rangeValues(-3.0, 3.0, 0.4)};
    const BasinMap fast = runBasinMap(d);
    d.settings.recurrenceRadius = 0.0;
    const BasinMap own = runBasinMap(d);
    ASSERT_EQ(fast.cells.size(), own.cells.size());
    const auto x3 = [](const BasinMap& map, std::size_t c) {
        return map.attractor(map.cells[c])->harmonicAmplitude.at(2);
    };
    double periodsFast = 0.0, periodsOwn = 0.0;
    std::size_t both = 0;
    for (std::size_t c = 0; c < fast.cells.size(); ++c) {
        periodsFast += static_cast<double>(fast.settledAt[c]);
        periodsOwn += static_cast<double>(own.settledAt[c]);
        EXPECT_LE(fast.settledAt[c], own.settledAt[c]) << "cell " << c;
        if (own.cells[c] < 0) continue;
        ASSERT_GE(fast.cells[c], 0) << "cell " << c;
        ++both;
        // X3 at 0.2487 on one attractor, 0.9677 on the other.
        EXPECT_NEAR(x3(fast, c), x3(own, c), 0.01) << "cell " << c;
    }
    EXPECT_GT(both, fast.cells.size() * 9 / 10);
    EXPECT_LE(fast.attractor(kNotSettledId)->cells, own.attractor(kNotSettledId)->cells);
    EXPECT_LT(periodsFast, 0.6 * periodsOwn);
}

// An undamped linear oscillator forced off resonance never settles: its section points circle
// the forced response's point for ever (a torus). Extrapolation finds that centre, but the
// points do not close in on it, so the run stays not settled.
TEST(BasinMapRun, AnUndampedTorusIsNotExtrapolatedToAFixedPoint) {
    BasinMapDefinition d;
    d.base = oneOscillatorScenario(1.0, 0.0, 0.0, 0.03, 1.3);
    d.settings.maxPeriods = 200;
    d.x = {"X0.1", {0.5}};
    d.y = {"V0.1", {0.0}};
    const BasinMap map = runBasinMap(d);
    EXPECT_EQ(map.cells[0], kNotSettledId);
    EXPECT_EQ(map.settledAt[0], 200);
}

TEST(BasinMapRun, TheMapDoesNotDependOnTheThreadCount) {
    BasinMapDefinition d = duffingBasins(1.12, 0.25);
    BasinOptions one, two;
    one.threads = 1;
    two.threads = 2;
    const BasinMap a = runBasinMap(d, one), b = runBasinMap(d, two);
    EXPECT_EQ(a.cells, b.cells);
    EXPECT_EQ(a.settledAt, b.settledAt);
    ASSERT_EQ(a.attractors.size(), b.attractors.size());
    for (std::size_t k = 0; k < a.attractors.size(); ++k) {
        EXPECT_EQ(a.attractors[k].cycle, b.attractors[k].cycle);  // bit for bit
        EXPECT_EQ(a.attractors[k].cells, b.attractors[k].cells);
        EXPECT_EQ(a.attractors[k].amplitude, b.attractors[k].amplitude);
    }
    EXPECT_EQ(basinCsv(a), basinCsv(b));
}

// A start at X_1 = 1e100 overflows the cubic spring (the integration fails), one beyond the
// divergence bound leaves it: diverged. A nearly undamped run stopped after a few periods: not
// settled. Both are classes of the table, and the cells that settle are still mapped.
TEST(BasinMapRun, DivergedAndNotSettledCellsAreClassesOfTheirOwn) {
    BasinMapDefinition d = duffingBasins(1.3, 1.0);
    d.x = {"X0.1", {0.0, 1e100, 0.5}};
    d.y = {"V0.1", {0.0}};
    BasinMap map = runBasinMap(d);
    ASSERT_EQ(map.cells.size(), 3u);
    EXPECT_EQ(map.cells[0], 0);
    EXPECT_EQ(map.cells[1], kDivergedId);
    EXPECT_EQ(map.cells[2], 0);
    EXPECT_EQ(map.attractor(kDivergedId)->cells, 1u);
    EXPECT_DOUBLE_EQ(map.attractor(kDivergedId)->fraction, 1.0 / 3.0);

    d.settings.divergenceBound = 2.0;
    d.x = {"X0.1", {0.0, 50.0}};
    map = runBasinMap(d);
    ASSERT_EQ(map.cells.size(), 2u);
    EXPECT_EQ(map.cells[0], 0);
    EXPECT_EQ(map.cells[1], kDivergedId);

    d.base = duffingOscillator(1.12);
    d.base.chain.links.gammaLeft = {1e-4};
    d.settings.maxPeriods = 40;
    d.x = {"X0.1", {0.5}};
    map = runBasinMap(d);
    ASSERT_EQ(map.cells.size(), 1u);
    EXPECT_EQ(map.cells[0], kNotSettledId);
    EXPECT_DOUBLE_EQ(map.attractor(kNotSettledId)->fraction, 1.0);
    double total = 0.0;
    for (const Attractor& a : map.attractors) total += a.fraction;
    EXPECT_DOUBLE_EQ(total, 1.0);
}

TEST(BasinMapRun, BadAxesAreNamed) {
    BasinMapDefinition d = duffingBasins(1.12, 0.5);
    d.x.parameter = "Omega";
    std::vector<Problem> problems = validateBasinMap(d);
    ASSERT_FALSE(problems.empty());
    EXPECT_EQ(problems[0].field, "x");
    d = duffingBasins(1.12, 0.5);
    d.y.parameter = "X0.2";  // n = 1
    problems = validateBasinMap(d);
    ASSERT_FALSE(problems.empty());
    EXPECT_EQ(problems[0].field, "y");
    d = duffingBasins(1.12, 0.5);
    d.y.parameter = "X0";  // X0 of all with X0.1
    problems = validateBasinMap(d);
    ASSERT_FALSE(problems.empty());
    EXPECT_EQ(problems[0].field, "y");
}

TEST(BasinMapRun, CancelledCellsAreInNoClassAndTheJsonListsEveryClass) {
    const std::atomic<bool> cancel{true};
    BasinOptions options;
    options.cancel = &cancel;
    const BasinMap map = runBasinMap(duffingBasins(1.12, 0.5), options);
    EXPECT_EQ(map.cancelledCells(), map.cells.size());
    const nlohmann::json j = basinMapToJson(map);
    ASSERT_EQ(j["attractors"].size(), 2u);
    EXPECT_EQ(j["attractors"][0]["label"], "not settled");
    EXPECT_EQ(j["attractors"][1]["label"], "diverged");
    EXPECT_EQ(j["cells"]["id"].size(), map.cells.size());
}

// The JSON (a session's, a CLI file) reads back as the same map, orbits included.
TEST(BasinMapRun, TheJsonReadsBackAsTheSameMap) {
    const BasinMap map = runBasinMap(duffingBasins(1.12, 0.5));
    const nlohmann::json j = basinMapToJson(map);
    const Parsed<BasinMap> back = basinMapFromJson(j);
    ASSERT_TRUE(back.ok()) << (back.problems.empty() ? "" : back.problems[0].message);
    EXPECT_EQ(basinMapToJson(*back.value), j);
    EXPECT_EQ(basinCsv(*back.value), basinCsv(map));
    EXPECT_EQ(back.value->attractors[0].orbit.multipliers, map.attractors[0].orbit.multipliers);
    nlohmann::json bad = j;
    bad["cells"]["id"][0] = 7;
    const Parsed<BasinMap> wrong = basinMapFromJson(bad);
    ASSERT_FALSE(wrong.ok());
    EXPECT_EQ(wrong.problems[0].field, "cells.id");
}

}  // namespace
}  // namespace chainlab
