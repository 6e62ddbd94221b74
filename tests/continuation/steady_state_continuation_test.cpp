// Branches of slow-flow steady states: the single Duffing oscillator's frequency response is
// its harmonic-balance curve with the folds of the closed form (Ω = 1.0823, 1.1718) and the
// middle branch a saddle between them; the n = 3 basic set's folds bracket its bistability at
// the anti-phase frequency; a linear chain's branch is the linear response, with no event;
// Hopf points have a complex pair on the imaginary axis; bad parameters are named; the JSON
// writer's reader gives back the same branches, and refuses broken ones.
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "analysis/one_oscillator.hpp"
#include "chainlab/model/averaging.hpp"
#include "chainlab/model/modes.hpp"
#include "chainlab/nonlinear/steady_state_continuation.hpp"

namespace chainlab {
namespace {

constexpr double kAlpha = 1.0, kBeta = 1.0, kGamma = 0.05, kA0 = 0.03;

// Harmonic balance of u = X_1 − X_0 ≈ A cos(Ωτ − θ): with s = A², b = ¾β, d = α − Ω²,
// b² s³ + 2db s² + (d² + γ²Ω²) s − a0²Ω⁴ = 0; three real roots where its discriminant is
// positive, the folds at its zeros.
double cubicDiscriminant(double Omega) {
    const double b = 0.75 * kBeta, d = kAlpha - Omega * Omega;
    const double c3 = b * b, c2 = 2 * d * b, c1 = d * d + std::pow(kGamma * Omega, 2);
    const double c0 = -std::pow(kA0 * Omega * Omega, 2);
    return 18 * c3 * c2 * c1 * c0 - 4 * std::pow(c2, 3) * c0 + c2 * c2 * c1 * c1 -
           4 * c3 * std::pow(c1, 3) - 27 * c3 * c3 * c0 * c0;
}

std::vector<double> harmonicBalanceFolds() {
    std::vector<double> folds;
    const double step = 1e-3;
    for (double W = 1.0 + step; W < 1.5; W += step) {
        if ((cubicDiscriminant(W - step) > 0) == (cubicDiscriminant(W) > 0)) continue;
        double lo = W - step, hi = W;
        for (int k = 0; k < 60; ++k) {
            const double mid = 0.5 * (lo + hi);
            ((cubicDiscriminant(mid) > 0) == (cubicDiscriminant(lo) > 0) ? lo : hi) = mid;
        }
        folds.push_back(lo);
    }
    return folds;
}

std::vector<const ContinuationEvent*> eventsOf(const SteadyStateBranch& branch,
                                               const std::string& name) {
    std::vector<const ContinuationEvent*> out;
    for (const ContinuationEvent& e : branch.events) {
        if (e.name == name) out.push_back(&e);
    }
    return out;
}

TEST(SteadyStateContinuation, SingleDuffingFrequencyResponseAndFoldsAreHarmonicBalance) {
    const std::vector<double> hb = harmonicBalanceFolds();
    ASSERT_EQ(hb.size(), 2u);
    EXPECT_NEAR(hb[0], 1.0823, 1e-4);
    EXPECT_NEAR(hb[1], 1.1718, 1e-4);
    const Scenario s = oneOscillatorScenario(kAlpha, kBeta, kGamma, kA0, 0.5);
    const SteadyStateContinuationResult r = continueSteadyStates(s, "Omega", 0.5, 1.5);
    ASSERT_TRUE(r.problems.empty());
    ASSERT_EQ(r.branches.size(), 1u);  // the state at 1.5 is on the branch from 0.5
    const SteadyStateBranch& b = r.branches[0];
    ASSERT_EQ(b.status, ContinuationStatus::ReachedEnd) << b.message;
    const auto folds = eventsOf(b, "fold");
    ASSERT_EQ(folds.size(), 2u);
    EXPECT_EQ(b.events.size(), 2u);  // nothing else on a one-oscillator branch
    // Along the branch: the upper fold first, then back to the lower one.
    EXPECT_NEAR(folds[0]->parameter, hb[1], 0.003 * hb[1]);
    EXPECT_NEAR(folds[1]->parameter, hb[0], 0.003 * hb[0]);
    EXPECT_NEAR(folds[0]->parameter, hb[1], 1e-7);  // the same equations: to rounding
    EXPECT_NEAR(folds[1]->parameter, hb[0], 1e-7);
    for (std::size_t k = 0; k < b.points.size(); ++k) {
        const SteadyStateBranchPoint& point = b.points[k];
        const double W = point.parameter;
        const double A2 =
            std::norm(std::complex<double>(point.cartesian[0] - kA0, point.cartesian[1]));
        const double d = kAlpha - W * W + 0.75 * kBeta * A2;
        const double residual = (d * d + std::pow(kGamma * W, 2)) * A2 - std::pow(kA0 * W * W, 2);
        EXPECT_NEAR(residual / std::pow(kA0 * W * W, 2), 0.0, 1e-7) << W;
        if (!point.event.empty()) continue;
        const bool middle = k > folds[0]->index && k < folds[1]->index;
        EXPECT_EQ(point.stability, middle ? SteadyStability::Saddle : SteadyStability::Stable) << W;
        EXPECT_EQ(point.stable, !middle);
    }
    EXPECT_GT(b.points[folds[0]->index].a[0], 0.6);  // the resonant peak, a ≈ 0.70
    EXPECT_NEAR(b.points.front().parameter, 0.5, 1e-15);
    EXPECT_NEAR(b.points.back().parameter, 1.5, 1e-15);
    EXPECT_LT(b.newtonIterationsPerPoint, 5.0);
}

// Fig. 6b's bistability (two stable states at Ω = 2.074) lies between two folds of the branch
// from the small state at Ω = 2.3 (the third mode's resonance bent over by the hardening links).
TEST(SteadyStateContinuation, BasicSetN3FoldsBracketTheBistableAntiPhaseFrequency) {
    Scenario s = basicScenario(3);
    SteadyStateContinuationOptions options;
    options.fromBothEnds = false;
    const SteadyStateContinuationResult r = continueSteadyStates(s, "Omega", 2.3, 1.9, options);
    ASSERT_TRUE(r.problems.empty());
    ASSERT_GE(r.branches.size(), 1u);            // the lower modes' resonances bent up to Ω too
    const SteadyStateBranch& b = r.branches[0];  // from the smallest state
    EXPECT_EQ(b.start.rfind("state 1 of", 0), 0u);
    ASSERT_EQ(b.status, ContinuationStatus::ReachedEnd) << b.message;
    const auto folds = eventsOf(b, "fold");
    ASSERT_EQ(folds.size(), 2u);
    const double lower = std::min(folds[0]->parameter, folds[1]->parameter);
    const double upper = std::max(folds[0]->parameter, folds[1]->parameter);
    EXPECT_LT(lower, 2.074);
    EXPECT_GT(upper, 2.074);
    EXPECT_NEAR(lower, 2.0583, 1e-3);
    EXPECT_NEAR(upper, 2.1146, 1e-3);
    // Three states at 2.074 on the branch: two stable, the saddle between the folds.
    int stable = 0, saddle = 0;
    for (std::size_t k = 1; k < b.points.size(); ++k) {
        const auto& p0 = b.points[k - 1];
        const auto& p1 = b.points[k];
        if ((p0.parameter - 2.074) * (p1.parameter - 2.074) > 0) continue;
        (p0.stable ? stable : saddle) += 1;
    }
    EXPECT_EQ(stable, 2);
    EXPECT_EQ(saddle, 1);
}

TEST(SteadyStateContinuation, LinearChainBranchIsTheLinearResponse) {
    Scenario s = basicScenario(4);
    s.chain.beta = 0.0;
    const SteadyStateContinuationResult r = continueSteadyStates(s, "Omega", 0.3, 2.5);
    ASSERT_TRUE(r.problems.empty());
    ASSERT_EQ(r.branches.size(), 1u);
    const SteadyStateBranch& b = r.branches[0];
    EXPECT_TRUE(b.events.empty());
    EXPECT_GT(b.points.size(), 40u);
    const Chain chain = s.buildChain();
    for (const SteadyStateBranchPoint& point : b.points) {
        const auto Z = linearResponse(chain, s.excitation.a0, point.parameter);
        for (std::size_t i = 0; i < 4; ++i) {
            EXPECT_NEAR(point.a[i], std::abs(Z[i]), 1e-9 * std::max(1.0, std::abs(Z[i])));
        }
        EXPECT_TRUE(point.stable);
    }
}

// A Hopf point of the n = 4 basic chain's slow flow: a complex pair of the Jacobian (computed
// again from the located state) on the imaginary axis, with the frequency reported, and the
// unstable count changing by two across it.
TEST(SteadyStateContinuation, HopfPointsHaveAComplexPairOnTheImaginaryAxis) {
    Scenario s = basicScenario(4);
    SteadyStateContinuationOptions options;
    options.fromBothEnds = false;
    const SteadyStateContinuationResult r = continueSteadyStates(s, "Omega", 1.95, 1.7, options);
    ASSERT_TRUE(r.problems.empty());
    int hopfCount = 0;
    for (const SteadyStateBranch& b : r.branches) {
        for (const ContinuationEvent* e : eventsOf(b, "hopf")) {
            ++hopfCount;
            Scenario at = s;
            at.excitation.Omega = e->parameter;
            const CartesianSlowFlow flow(at.buildChain(), at.excitation);
            const SteadyState state = describeSteadyState(flow, b.points[e->index].cartesian);
            EXPECT_LT(state.residual, 1e-9);
            double closest = 1e9, frequency = 0.0;
            for (const auto& l : state.eigenvalues) {
                if (l.imag() > 0 && std::fabs(l.real()) < closest) {
                    closest = std::fabs(l.real());
                    frequency = l.imag();
                }
            }
            EXPECT_LT(closest, 1e-7);
            EXPECT_NEAR(frequency, e->frequency, 1e-6);
            ASSERT_GT(e->index, 0u);
            ASSERT_LT(e->index + 1, b.points.size());
            EXPECT_EQ(std::abs(b.points[e->index + 1].unstableCount -
                               b.points[e->index - 1].unstableCount),
                      2);
        }
    }
    EXPECT_GE(hopfCount, 1);
}

TEST(SteadyStateContinuation, LinkCoefficientIsAParameter) {
    // The single oscillator at Ω = 1.12 swept in its link stiffness: the resonance moves over Ω,
    // with two folds in α; every point on the harmonic-balance curve of its α.
    const Scenario s = oneOscillatorScenario(kAlpha, kBeta, kGamma, kA0, 1.12);
    const SteadyStateContinuationResult r = continueSteadyStates(s, "alpha_left.1", 0.8, 1.3);
    ASSERT_TRUE(r.problems.empty());
    ASSERT_FALSE(r.branches.empty());
    EXPECT_EQ(r.parameter.name, "alpha_left.1");
    EXPECT_EQ(continuationParameterSymbol(r.parameter), "α_{1,0}");
    std::size_t folds = 0;
    for (const SteadyStateBranch& b : r.branches) {
        folds += eventsOf(b, "fold").size();
        for (const SteadyStateBranchPoint& point : b.points) {
            const double A2 =
                std::norm(std::complex<double>(point.cartesian[0] - kA0, point.cartesian[1]));
            const double W = 1.12;
            const double d = point.parameter - W * W + 0.75 * kBeta * A2;
            const double residual =
                (d * d + std::pow(kGamma * W, 2)) * A2 - std::pow(kA0 * W * W, 2);
            EXPECT_NEAR(residual / std::pow(kA0 * W * W, 2), 0.0, 1e-7);
        }
    }
    EXPECT_EQ(folds, 2u);
}

// A branch point as a scenario to run: the slow-flow state at τ = 0 is the point again.
TEST(SteadyStateContinuation, ScenarioAtABranchPointStartsOnIt) {
    Scenario s = basicScenario(3);
    SteadyStateContinuationOptions options;
    options.fromBothEnds = false;
    const SteadyStateContinuationResult r = continueSteadyStates(s, "Omega", 2.3, 1.9, options);
    ASSERT_FALSE(r.branches.empty());
    const SteadyStateBranchPoint& point = r.branches[0].points[r.branches[0].points.size() / 2];
    const Parsed<Scenario> at =
        scenarioAtSteadyState(s, r.parameter, point.parameter, point.cartesian);
    ASSERT_TRUE(at.ok());
    EXPECT_EQ(at.value->excitation.Omega, point.parameter);
    const std::vector<double> slow = slowFlowInitialState(*at.value);
    std::vector<double> a, phi;
    polarFromCartesian(
        cartesianFromPolar({slow.begin(), slow.begin() + 3}, {slow.begin() + 3, slow.end()}), a,
        phi);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_NEAR(a[i], point.a[i], 1e-14);
        EXPECT_NEAR(phi[i], point.phi[i], 1e-12);
    }
    EXPECT_FALSE(scenarioAtSteadyState(s, r.parameter, 2.0, Eigen::VectorXd::Zero(4)).ok());
}

TEST(SteadyStateContinuation, BadParametersAreNamed) {
    const Scenario s = basicScenario(3);
    auto firstProblem = [&](const Scenario& sc, const std::string& name, double from, double to) {
        const SteadyStateContinuationResult r = continueSteadyStates(sc, name, from, to);
        EXPECT_TRUE(r.branches.empty());
        return r.problems.empty() ? Problem{} : r.problems.front();
    };
    EXPECT_EQ(firstProblem(s, "Omegaa", 1, 2).field, "--param");
    EXPECT_NE(firstProblem(s, "Omegaa", 1, 2).message.find("unknown"), std::string::npos);
    EXPECT_NE(firstProblem(s, "mu", 0.01, 0.1).message.find("no friction term"), std::string::npos);
    EXPECT_NE(firstProblem(s, "n", 1, 5).message.find("not a parameter"), std::string::npos);
    EXPECT_EQ(firstProblem(s, "Omega", 1, 1).field, "--from/--to");
    EXPECT_EQ(firstProblem(s, "beta_left.7", 0.1, 0.2).field, "--param");
    EXPECT_EQ(firstProblem(s, "Omega", -1, 1).field, "excitation.Omega");
    Scenario friction = s;
    friction.friction.enabled = true;
    EXPECT_EQ(firstProblem(friction, "Omega", 1, 2).field, "friction.enabled");
}

TEST(SteadyStateContinuation, JsonReaderInvertsTheWriter) {
    const Scenario s = oneOscillatorScenario(kAlpha, kBeta, kGamma, kA0, 0.9);
    const SteadyStateContinuationResult r = continueSteadyStates(s, "Omega", 0.9, 1.4);
    ASSERT_FALSE(r.branches.empty());
    const nlohmann::json written = steadyStateContinuationToJson(r);
    // Through text, as a session file holds it: doubles come back bit for bit.
    const Parsed<SteadyStateContinuationResult> read =
        steadyStateContinuationFromJson(nlohmann::json::parse(written.dump()));
    ASSERT_TRUE(read.ok()) << (read.problems.empty() ? "" : toString(read.problems.front()));
    const SteadyStateContinuationResult& q = *read.value;
    EXPECT_EQ(q.parameter.name, "Omega");
    EXPECT_EQ(q.from, 0.9);
    EXPECT_EQ(q.to, 1.4);
    ASSERT_EQ(q.branches.size(), r.branches.size());
    std::size_t folds = 0;
    for (std::size_t b = 0; b < r.branches.size(); ++b) {
        const SteadyStateBranch &x = r.branches[b], &y = q.branches[b];
        EXPECT_EQ(y.status, x.status);
        EXPECT_EQ(y.start, x.start);
        ASSERT_EQ(y.points.size(), x.points.size());
        for (std::size_t k = 0; k < x.points.size(); ++k) {
            EXPECT_EQ(y.points[k].parameter, x.points[k].parameter);
            EXPECT_EQ(y.points[k].a, x.points[k].a);
            EXPECT_EQ(y.points[k].phi, x.points[k].phi);
            EXPECT_EQ(y.points[k].stable, x.points[k].stable);
            EXPECT_EQ(y.points[k].stability, x.points[k].stability);
            EXPECT_EQ(y.points[k].event, x.points[k].event);
            EXPECT_LT((y.points[k].cartesian - x.points[k].cartesian).norm(), 1e-12);
        }
        ASSERT_EQ(y.events.size(), x.events.size());
        for (std::size_t k = 0; k < x.events.size(); ++k) {
            EXPECT_EQ(y.events[k].type, x.events[k].type);
            EXPECT_EQ(y.events[k].name, x.events[k].name);
            EXPECT_EQ(y.events[k].parameter, x.events[k].parameter);
            EXPECT_EQ(y.events[k].index, x.events[k].index);
            if (x.events[k].type == ContinuationEventType::Fold) ++folds;
        }
    }
    EXPECT_EQ(folds, 2u);
    EXPECT_EQ(steadyStateContinuationToJson(q), written);

    auto refused = [](nlohmann::json j) { return !steadyStateContinuationFromJson(j).ok(); };
    EXPECT_TRUE(refused(nlohmann::json::object()));
    nlohmann::json bad = written;
    bad["kind"] = "chainlab-basins";
    EXPECT_TRUE(refused(bad));
    bad = written;
    bad["parameter"] = "Omegaa";
    EXPECT_TRUE(refused(bad));
    bad = written;
    bad["branches"][0]["points"][0]["a"] = "x";
    EXPECT_TRUE(refused(bad));
    bad = written;
    bad["branches"][0]["points"][1].erase("stable");
    EXPECT_TRUE(refused(bad));
    bad = written;
    bad["branches"][0]["status"] = "finished";
    EXPECT_TRUE(refused(bad));
    bad = written;
    bad["branches"][0]["events"] = {{{"type", "fold"}, {"parameter", 1.1}, {"index", 100000}}};
    EXPECT_TRUE(refused(bad));
}

}  // namespace
}  // namespace chainlab
