// Bifurcation diagrams: the jumps of a single Duffing oscillator's resonance curve swept up and
// down at the folds of its harmonic-balance closed form, continuation, failures, cancel.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "chainlab/batch/bifurcation.hpp"

namespace chainlab {
namespace {

constexpr double kAlpha = 1.0, kBeta = 1.0, kGamma = 0.05, kA0 = 0.03;

// One oscillator on a left link (a `links` chain; the uniform n = 1 chain doubles its link):
// with u = X_1 − X_0,  u'' + γu' + αu + βu³ = a0 Ω² cos Ωτ.
Scenario singleDuffing() {
    Scenario s = basicScenario(1);
    s.chain.kind = ChainKind::Links;
    s.chain.links.alphaLeft = {kAlpha};
    s.chain.links.betaLeft = {kBeta};
    s.chain.links.gammaLeft = {kGamma};
    s.chain.links.alphaRight = s.chain.links.betaRight = s.chain.links.gammaRight = {0.0};
    s.excitation.a0 = kA0;
    s.initialX = {0.0};
    return s;
}

// Harmonic balance u ≈ A cos(Ωτ − θ): [(α − Ω² + ¾βA²)² + (γΩ)²] A² = (a0Ω²)², a cubic in
// s = A²: b² s³ + 2db s² + (d² + γ²Ω²) s − a0²Ω⁴ with b = ¾β, d = α − Ω². Three real roots
// (the bistable band) where its discriminant is positive; the folds are its zeros.
double cubicDiscriminant(double Omega) {
    const double b = 0.75 * kBeta, d = kAlpha - Omega * Omega;
    const double c3 = b * b, c2 = 2 * d * b, c1 = d * d + std::pow(kGamma * Omega, 2);
    const double c0 = -std::pow(kA0 * Omega * Omega, 2);
    return 18 * c3 * c2 * c1 * c0 - 4 * std::pow(c2, 3) * c0 + c2 * c2 * c1 * c1 -
           4 * c3 * std::pow(c1, 3) - 27 * c3 * c3 * c0 * c0;
}

// The two folds: the edges of the band of positive discriminant above Ω = sqrt(α).
std::pair<double, double> harmonicBalanceFolds() {
    std::vector<double> edges;
    const double step = 1e-4;
    for (double W = 1.0 + step; W < 2.0; W += step) {
        if ((cubicDiscriminant(W - step) > 0) != (cubicDiscriminant(W) > 0)) {
            double lo = W - step, hi = W;
            for (int k = 0; k < 60; ++k) {
                const double mid = (lo + hi) / 2;
                ((cubicDiscriminant(mid) > 0) == (cubicDiscriminant(lo) > 0) ? lo : hi) = mid;
            }
            edges.push_back(lo);
        }
    }
    EXPECT_EQ(edges.size(), 2u);
    return {edges.at(0), edges.at(1)};
}

double cellAmplitude(const BifurcationCell& cell) {
    double a = 0.0;
    for (std::size_t k = 0; k < cell.X[0].size(); ++k) {
        a = std::max(a, std::hypot(cell.X[0][k], cell.V[0][k] / cell.value));
    }
    return a;
}

// The value of the last cell before the largest change of amplitude between neighbours.
double jumpFrom(const std::vector<BifurcationCell>& cells) {
    double largest = 0.0, at = NAN;
    for (std::size_t c = 0; c + 1 < cells.size(); ++c) {
        const double change = std::fabs(cellAmplitude(cells[c + 1]) - cellAmplitude(cells[c]));
        if (change > largest) {
            largest = change;
            at = cells[c].value;
        }
    }
    return at;
}

BifurcationDefinition duffingSweep() {
    BifurcationDefinition d;
    d.base = singleDuffing();
    d.parameter = "Omega";
    d.values = rangeValues(1.0, 1.26, 0.004);
    d.oscillators = {1};
    d.section.transientPeriods = 120;
    d.section.periods = 8;
    return d;
}

TEST(Bifurcation, DuffingJumpsAtTheHarmonicBalanceFoldsSweepingUpAndDown) {
    const auto [lowerFold, upperFold] = harmonicBalanceFolds();
    EXPECT_NEAR(lowerFold, 1.084, 0.002);  // a clear band: 8 % of Ω wide
    EXPECT_NEAR(upperFold, 1.170, 0.002);
    const BifurcationResult r = runBifurcation(duffingSweep());
    ASSERT_EQ(r.count(CellStatus::Ok), 2 * r.up.size());
    ASSERT_EQ(r.upCells.size(), r.downCells.size());
    EXPECT_EQ(r.threads, 2);
    // Up: the resonant branch is followed to the upper fold and falls off; down: the small
    // branch to the lower fold and jumps up.
    const double up = jumpFrom(r.upCells), down = jumpFrom(r.downCells);
    EXPECT_NEAR(up, upperFold, 0.02 * upperFold);
    EXPECT_NEAR(down, lowerFold, 0.02 * lowerFold);
    // Inside the band the two directions are on different branches (hysteresis).
    const std::size_t mid = r.up.size() / 2;  // Ω ≈ 1.13
    ASSERT_EQ(r.up[mid], r.down[r.down.size() - 1 - mid]);
    EXPECT_GT(cellAmplitude(r.upCells[mid]),
              3 * cellAmplitude(r.downCells[r.down.size() - 1 - mid]));
    // Outside it they agree.
    EXPECT_NEAR(cellAmplitude(r.upCells[0]), cellAmplitude(r.downCells.back()), 1e-6);
    // T-periodic responses everywhere but just past a jump, where the passage by the fold's
    // ghost is slow: there the section is still moving.
    for (const auto* cells : {&r.upCells, &r.downCells}) {
        const double jump = jumpFrom(*cells);
        for (const BifurcationCell& c : *cells) {
            EXPECT_EQ(c.continued, &c != &cells->front());
            if (std::fabs(c.value - jump) < 0.015) continue;
            EXPECT_EQ(responseLabel(c.response), "period-1") << c.value;
        }
    }
}

TEST(Bifurcation, ResultsDoNotDependOnTheThreadCount) {
    BifurcationDefinition d = duffingSweep();
    d.values = rangeValues(1.1, 1.2, 0.02);
    BifurcationOptions one;
    one.threads = 1;
    const BifurcationResult a = runBifurcation(d, one), b = runBifurcation(d);
    EXPECT_EQ(a.threads, 1);
    ASSERT_EQ(a.downCells.size(), b.downCells.size());
    for (std::size_t c = 0; c < a.downCells.size(); ++c) {
        EXPECT_EQ(a.downCells[c].X, b.downCells[c].X);
        EXPECT_EQ(a.upCells[c].V, b.upCells[c].V);
    }
    EXPECT_EQ(bifurcationCsv(a), bifurcationCsv(b));
}

TEST(Bifurcation, AFailingCellIsRecordedAndTheNextContinuesFromTheLastGoodState) {
    BifurcationDefinition d = duffingSweep();
    d.parameter = "a0";
    d.values = {0.01, 0.02, -1.0, 0.03};  // a0 < 0 is invalid
    d.directions = BifurcationDirections::Up;
    const BifurcationResult r = runBifurcation(d);
    ASSERT_EQ(r.up, (std::vector<double>{-1.0, 0.01, 0.02, 0.03}));
    EXPECT_TRUE(r.down.empty());
    EXPECT_EQ(r.upCells[0].status, CellStatus::Failed);
    EXPECT_NE(r.upCells[0].message.find("excitation.a0"), std::string::npos);
    EXPECT_EQ(r.count(CellStatus::Ok), 3u);
    EXPECT_FALSE(r.upCells[1].continued);  // nothing good before it: the scenario's start
    EXPECT_TRUE(r.upCells[2].continued);
    // A solver failure (blow-up) does not stop the rest either.
    d.parameter = "Omega";
    d.values = {1.0, 1.1};
    d.base.initialX = {1e120};
    const BifurcationResult blown = runBifurcation(d);
    EXPECT_EQ(blown.count(CellStatus::Failed), 2u);
    EXPECT_FALSE(blown.upCells[1].message.empty());
}

TEST(Bifurcation, CancelAndProgress) {
    BifurcationDefinition d = duffingSweep();
    std::atomic<bool> cancel{false};
    std::size_t calls = 0, lastDone = 0;
    BifurcationOptions options;
    options.cancel = &cancel;
    options.onCell = [&](const BifurcationCell&, const SweepProgress& p) {
        ++calls;
        EXPECT_EQ(p.done, lastDone + 1);
        lastDone = p.done;
        EXPECT_EQ(p.total, 2 * d.values.size());
        if (p.done == 6) cancel.store(true);
    };
    const BifurcationResult r = runBifurcation(d, options);
    EXPECT_EQ(calls, 2 * d.values.size());
    EXPECT_GE(r.count(CellStatus::Cancelled), 2 * d.values.size() - 8);
    EXPECT_EQ(r.count(CellStatus::Ok) + r.count(CellStatus::Cancelled), 2 * d.values.size());
}

TEST(Bifurcation, DefinitionProblemsByField) {
    BifurcationDefinition d = duffingSweep();
    auto fields = [](const BifurcationDefinition& def) {
        std::vector<std::string> f;
        for (const Problem& p : validateBifurcation(def)) f.push_back(p.field);
        return f;
    };
    EXPECT_TRUE(fields(d).empty());
    for (const char* name : {"n", "X0", "V0.1", "nope"}) {
        d.parameter = name;
        EXPECT_EQ(fields(d), std::vector<std::string>{"param"}) << name;
    }
    d.parameter = "beta";  // a links chain
    EXPECT_EQ(fields(d), std::vector<std::string>{"chain.uniform.beta"});
    d.values = {0.5};
    const BifurcationResult r = runBifurcation(d);
    EXPECT_NE(r.upCells[0].message.find("chain.uniform.beta"), std::string::npos);
    d = duffingSweep();
    d.oscillators = {2};
    d.section.periods = 0;
    d.values.clear();
    EXPECT_EQ(fields(d), (std::vector<std::string>{"values", "oscillators", "section.periods"}));
    EXPECT_EQ(runBifurcation(d).count(CellStatus::Ok), 0u);
}

TEST(Bifurcation, CsvAndJsonHoldEveryPointOfEveryChosenOscillator) {
    BifurcationDefinition d;
    d.base = basicScenario(3);
    d.values = {2.0, 2.05};
    d.oscillators = {1, kLastOscillator};
    d.section.transientPeriods = 20;
    d.section.periods = 5;
    const BifurcationResult r = runBifurcation(d);
    const std::string csv = bifurcationCsv(r);
    EXPECT_EQ(csv.rfind("parameter,direction,oscillator,X,V\n", 0), 0u);
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 2 * 2 * 5);
    EXPECT_NE(csv.find("\n2.05,down,3,"), std::string::npos);
    const nlohmann::json j = bifurcationResultToJson(r);
    EXPECT_EQ(j["kind"], "chainlab-bifurcation");
    EXPECT_EQ(j["definition"]["oscillators"], nlohmann::json::array({1, 3}));
    ASSERT_EQ(j["cells"].size(), 4u);
    EXPECT_EQ(j["cells"][3]["direction"], "down");
    EXPECT_EQ(j["cells"][3]["points"][1]["X"].size(), 5u);
    EXPECT_EQ(j["cells"][3]["points"][1]["X"][4].get<double>(), r.downCells[1].X[1][4]);
    EXPECT_TRUE(j["cells"][0]["classification"].contains("class"));
}

// A short chain not yet settled (a few periods of transient), so that consecutive periods differ
// and the end state is not any section point.
BifurcationDefinition unsettledChainSweep() {
    BifurcationDefinition d;
    d.base = basicScenario(3);
    d.values = {2.0, 2.04, 2.08};
    d.oscillators = {1, kLastOscillator};
    d.section.transientPeriods = 3;
    d.section.periods = 4;
    return d;
}

TEST(Bifurcation, EachCellEndsInTheStateTheContinuedNextCellStartsFrom) {
    const BifurcationDefinition d = unsettledChainSweep();
    const BifurcationResult r = runBifurcation(d);
    ASSERT_EQ(r.count(CellStatus::Ok), 6u);
    const SweepParameter omega = *parseSweepParameter("Omega");
    const std::size_t n = d.base.size();
    for (const auto* cells : {&r.upCells, &r.downCells}) {
        for (std::size_t c = 0; c + 1 < cells->size(); ++c) {
            const BifurcationCell& cell = (*cells)[c];
            const BifurcationCell& next = (*cells)[c + 1];
            ASSERT_EQ(cell.endState.size(), 2 * n);
            ASSERT_TRUE(next.continued);
            // The next cell rerun by hand from this cell's end state gives its stored points.
            Scenario s = d.base;
            ASSERT_FALSE(applySweepParameter(s, omega, next.value));
            s.initialX.assign(cell.endState.begin(), cell.endState.begin() + 3);
            s.initialV.assign(cell.endState.begin() + 3, cell.endState.end());
            const StroboscopicSection rerun = stroboscopicSection(s, d.section);
            ASSERT_EQ(rerun.points(), next.X[0].size());
            for (std::size_t j = 0; j < d.oscillators.size(); ++j) {
                const std::size_t i = j == 0 ? 0 : n - 1;
                for (std::size_t k = 0; k < rerun.points(); ++k) {
                    EXPECT_NEAR(rerun.X(k, i), next.X[j][k], 1e-9) << c << " " << j << " " << k;
                    EXPECT_NEAR(rerun.V(k, i), next.V[j][k], 1e-9) << c << " " << j << " " << k;
                }
            }
            EXPECT_EQ(rerun.endState, next.endState);
        }
    }
}

TEST(Bifurcation, JsonReadsBackToTheSameResult) {
    BifurcationDefinition d = unsettledChainSweep();
    d.values.push_back(-1.0);  // Omega < 0: a failed cell with its message
    const BifurcationResult r = runBifurcation(d);
    ASSERT_EQ(r.count(CellStatus::Failed), 2u);
    const nlohmann::json j = bifurcationResultToJson(r);
    const Parsed<BifurcationResult> back = bifurcationResultFromJson(j);
    ASSERT_TRUE(back.ok()) << toString(back.problems.front());
    EXPECT_EQ(bifurcationCsv(*back.value), bifurcationCsv(r));
    EXPECT_EQ(back.value->up, r.up);
    EXPECT_EQ(back.value->down, r.down);
    EXPECT_EQ(back.value->definition.oscillators, (std::vector<std::size_t>{1, 3}));
    for (std::size_t c = 0; c < r.upCells.size(); ++c) {
        const BifurcationCell& a = r.upCells[c];
        const BifurcationCell& b = back.value->upCells[c];
        EXPECT_EQ(b.status, a.status);
        EXPECT_EQ(b.message, a.message);
        EXPECT_EQ(b.continued, a.continued);
        EXPECT_EQ(b.endState, a.endState);
        EXPECT_EQ(responseLabel(b.response), responseLabel(a.response));
    }
    EXPECT_EQ(bifurcationResultToJson(*back.value), j);
    // Damaged documents are refused by field.
    nlohmann::json bad = j;
    bad["cells"][1]["end_state"].erase(0);
    EXPECT_EQ(bifurcationResultFromJson(bad).problems.at(0).field, "cells[1].end_state");
    bad = j;
    bad["definition"]["oscillators"] = {7};
    EXPECT_EQ(bifurcationResultFromJson(bad).problems.at(0).field, "definition.oscillators");
    bad = j;
    bad["definition"]["direction"] = 3;
    EXPECT_EQ(bifurcationResultFromJson(bad).problems.at(0).field, "bifurcation");
    EXPECT_EQ(bifurcationResultFromJson(nlohmann::json::object()).problems.at(0).field, "kind");
}

}  // namespace
}  // namespace chainlab
