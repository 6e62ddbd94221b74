// Stroboscopic sections: the linear steady state as one point, convergence onto a fixed point,
// the two coexisting period-1 responses of the basic data set, and the response classes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>

#include "chainlab/analyse/section.hpp"
#include "chainlab/integrate/simulate.hpp"
#include "chainlab/model/modes.hpp"

namespace chainlab {
namespace {

// u = X_1 − X_0 of a single oscillator on a left link: u'' + γu' + αu + βu³ = a0 Ω² cos Ωτ.
Scenario singleDuffing(double Omega) {
    Scenario s = basicScenario(1);
    s.chain.kind = ChainKind::Links;
    s.chain.links.alphaLeft = {1.0};
    s.chain.links.betaLeft = {1.0};
    s.chain.links.gammaLeft = {0.05};
    s.chain.links.alphaRight = s.chain.links.betaRight = s.chain.links.gammaRight = {0.0};
    s.excitation.a0 = 0.03;
    s.excitation.Omega = Omega;
    s.initialX = {0.0};
    return s;
}

double pointDistance(const StroboscopicSection& s, std::size_t a, std::size_t b) {
    double d = 0.0;
    for (std::size_t i = 0; i < s.n; ++i) {
        d = std::max({d, std::fabs(s.X(a, i) - s.X(b, i)), std::fabs(s.V(a, i) - s.V(b, i))});
    }
    return d;
}

TEST(SkipTo, SameStateAsSamplingToThePointAndTakingTheDenseOutput) {
    Scenario s = basicScenario(3);
    Simulator sampled(s), skipped(s);
    const double tau = 37.3;
    sampled.advanceTo(tau, [](TraceChunkPtr) {});
    std::vector<double> a, b;
    ASSERT_TRUE(sampled.stateAt(tau, a));
    ASSERT_EQ(skipped.skipTo(tau, b).status, RunStatus::Finished);
    EXPECT_EQ(a, b);
    EXPECT_EQ(sampled.stats().steps, skipped.stats().steps);
    EXPECT_EQ(skipped.tau(), tau);
    // Sampling goes on after the skip from the next grid sample.
    double first = NAN;
    skipped.advanceTo(tau + 1.0, [&](TraceChunkPtr c) {
        if (std::isnan(first)) first = c->tau.front();
    });
    EXPECT_GT(first, tau);
    EXPECT_LT(first, tau + skipped.gridStep() * 1.000001);
    EXPECT_EQ(skipped.skipTo(tau, b).status, RunStatus::Failed);  // not backwards
}

TEST(StroboscopicSection, LinearChainIsOnePointAtTheLinearSteadyState) {
    Scenario s = basicScenario(3);
    s.chain.beta = 0.0;
    s.chain.gamma = 0.2;
    s.excitation.Omega = 1.3;
    s.run.rtol = 1e-11;
    s.run.atol = 1e-13;
    SectionSettings settings;
    settings.transientPeriods = 300;
    settings.periods = 8;
    settings.phase = 0.3;
    const StroboscopicSection section = stroboscopicSection(s, settings);
    ASSERT_EQ(section.outcome.status, RunStatus::Finished) << section.outcome.message;
    ASSERT_EQ(section.points(), 8u);
    // X_i = Re(Z_i e^{iΩτ}), and Ωτ_k = 2π(P + k + phase).
    const std::vector<std::complex<double>> Z =
        linearResponse(s.buildChain(), s.excitation.a0, s.excitation.Omega);
    const std::complex<double> rotation = std::polar(1.0, 2 * M_PI * settings.phase);
    for (std::size_t k = 0; k < section.points(); ++k) {
        EXPECT_NEAR(section.tau[k], (300 + k + 0.3) * s.excitation.period(), 1e-9);
        for (std::size_t i = 0; i < 3; ++i) {
            const std::complex<double> z = Z[i] * rotation;
            EXPECT_NEAR(section.X(k, i), z.real(), 1e-10) << k << "," << i;
            EXPECT_NEAR(section.V(k, i), (std::complex<double>(0, s.excitation.Omega) * z).real(),
                        1e-10)
                << k << "," << i;
        }
    }
    const ResponseClassification c = classifyResponse(section);
    EXPECT_EQ(responseLabel(c), "period-1");
    EXPECT_LT(c.mismatch, 1e-10);
    double largest = s.excitation.a0;
    for (const std::complex<double>& z : Z) largest = std::max(largest, std::abs(z));
    EXPECT_NEAR(c.scale, largest, 1e-8);
}

TEST(StroboscopicSection, PeriodicOrbitSectionConvergesToAFixedPoint) {
    // Below the Duffing resonance's bistable band: one attracting T-periodic orbit.
    Scenario s = singleDuffing(0.9);
    s.initialX = {0.4};
    SectionSettings early;
    early.transientPeriods = 0;
    early.periods = 60;
    const StroboscopicSection section = stroboscopicSection(s, early);
    ASSERT_EQ(section.points(), 60u);
    std::vector<double> steps;
    for (std::size_t k = 0; k + 1 < section.points(); ++k) {
        steps.push_back(pointDistance(section, k, k + 1));
    }
    // Contraction by about exp(−γT/2) = 0.84 a period (the linearised decay at this Ω).
    EXPECT_LT(steps.back(), 1e-3 * steps.front());
    for (std::size_t k = 10; k < steps.size(); ++k) EXPECT_LT(steps[k], steps[k - 10]) << k;
    const ResponseClassification transient = classifyResponse(section);
    EXPECT_EQ(transient.kind, ResponseKind::NotSettled) << responseLabel(transient);
    EXPECT_LT(transient.contraction, 0.1);
    // After a long transient the point is fixed, and the same from another start.
    SectionSettings late;
    late.transientPeriods = 400;
    late.periods = 16;
    const StroboscopicSection settled = stroboscopicSection(s, late);
    s.initialX = {-0.3};
    s.initialV = {0.4};
    const StroboscopicSection other = stroboscopicSection(s, late);
    const ResponseClassification c = classifyResponse(settled);
    EXPECT_EQ(responseLabel(c), "period-1");
    EXPECT_LT(c.mismatch, 1e-8);
    EXPECT_NEAR(settled.X(15, 0), other.X(15, 0), 1e-7);
    EXPECT_NEAR(settled.V(15, 0), other.V(15, 0), 1e-7);
    EXPECT_NEAR(settled.X(15, 0), section.X(59, 0), 1e-3);  // where the early points head
}

TEST(StroboscopicSection, BasicSetAtTheAntiPhaseFrequencyHasTwoPeriodOneResponses) {
    // SPEC §8: the basic data set is bistable at Ω = 2.0736: X_i0 = 0.25 and 0.5 settle on
    // different T-periodic responses.
    Scenario s = basicScenario(3);
    s.excitation.Omega = 2.0736;
    SectionSettings settings;
    settings.transientPeriods = 1500;
    settings.periods = 16;
    std::vector<StroboscopicSection> sections;
    for (double x0 : {0.25, 0.5}) {
        s.initialX = {x0};
        sections.push_back(stroboscopicSection(s, settings));
        ASSERT_EQ(sections.back().outcome.status, RunStatus::Finished);
        const ResponseClassification c = classifyResponse(sections.back());
        EXPECT_EQ(responseLabel(c), "period-1") << "X_i0 = " << x0 << ", mismatch " << c.mismatch;
    }
    double apart = 0.0;
    for (std::size_t i = 0; i < 3; ++i) {
        apart = std::max(apart, std::fabs(sections[0].X(15, i) - sections[1].X(15, i)));
    }
    EXPECT_GT(apart, 0.05);
}

TEST(StroboscopicSection, PhaseSelectsWhereInThePeriodThePointsAre) {
    Scenario s = singleDuffing(0.9);
    SectionSettings a, b;
    a.transientPeriods = b.transientPeriods = 100;
    a.periods = b.periods = 4;
    b.phase = 0.5;
    const StroboscopicSection at0 = stroboscopicSection(s, a), atHalf = stroboscopicSection(s, b);
    EXPECT_NEAR(atHalf.tau[0] - at0.tau[0], s.excitation.period() / 2, 1e-9);
    // Half a period later a nearly harmonic response has turned over.
    EXPECT_LT(at0.X(3, 0) * atHalf.X(3, 0), 0.0);
    SectionSettings bad;
    bad.phase = 1.0;
    bad.periods = 0;
    bad.transientPeriods = -1;
    EXPECT_EQ(validateSectionSettings(bad).size(), 3u);
    EXPECT_EQ(stroboscopicSection(s, bad).outcome.status, RunStatus::Failed);
}

TEST(StroboscopicSection, CancelStopsWithThePointsSoFar) {
    std::atomic<bool> cancel{true};
    const StroboscopicSection s = stroboscopicSection(basicScenario(3), {}, &cancel);
    EXPECT_EQ(s.outcome.status, RunStatus::Cancelled);
    EXPECT_EQ(s.points(), 0u);
}

// Synthetic sections for the classifier: points given directly.
StroboscopicSection syntheticSection(const std::vector<std::pair<double, double>>& points) {
    StroboscopicSection s;
    s.n = 1;
    s.Omega = 2.0;
    s.a0 = 0.1;
    for (std::size_t k = 0; k < points.size(); ++k) {
        s.tau.push_back(static_cast<double>(k) * M_PI);
        s.states.push_back(points[k].first);
        s.states.push_back(points[k].second);
    }
    return s;
}

TEST(ResponseClass, PeriodKFromPointsThatCycle) {
    for (int p : {1, 2, 3, 7, 16}) {
        std::vector<std::pair<double, double>> points;
        for (int k = 0; k < 48; ++k) {
            const double angle = 2 * M_PI * (k % p) / p;
            // Returns within 1e-6 of the scale: inside the default tolerance of 1e-4.
            points.push_back({std::cos(angle) + 1e-6 * (k % 2), 2.0 * std::sin(angle)});
        }
        const ResponseClassification c = classifyResponse(syntheticSection(points));
        EXPECT_EQ(c.kind, ResponseKind::Periodic) << p;
        EXPECT_EQ(c.period, p);
        EXPECT_EQ(responseLabel(c), "period-" + std::to_string(p));
        EXPECT_NEAR(c.scale, 1.0, 1e-5);  // hypot(X, V/Ω) of a unit circle
    }
}

TEST(ResponseClass, SlowSpiralWithAMultiplierNearMinusOneIsNotPeriodTwo) {
    // μ = −0.99999: after two periods the points nearly return (within the tolerance), but
    // they approach one fixed point: the transient of a period-1 response.
    std::vector<std::pair<double, double>> points;
    for (int k = 0; k < 64; ++k) {
        const double r = 2e-4 * std::pow(-0.99999, k);
        points.push_back({1.0 + r, 0.0});
    }
    const ResponseClassification c = classifyResponse(syntheticSection(points));
    EXPECT_EQ(c.kind, ResponseKind::NotSettled) << responseLabel(c);
    EXPECT_LT(c.separation, 1e-3);
    // Two points far apart: a true period-2 response.
    for (int k = 0; k < 64; ++k) points[k].first = k % 2 == 0 ? 1.0 : -1.0;
    const ResponseClassification two = classifyResponse(syntheticSection(points));
    EXPECT_EQ(responseLabel(two), "period-2");
    EXPECT_NEAR(two.separation, 2.0, 1e-12);
}

TEST(ResponseClass, ToleranceIsRelativeToTheAmplitudeScale) {
    // The same alternation of 0.1 is period-2 on a scale of 50 (2e-3 of it) and period-1 on a
    // scale of 2000 (5e-5), at the default tolerance of 1e-4; a looser one makes both period-1.
    auto alternating = [](double centre) {
        std::vector<std::pair<double, double>> points;
        for (int k = 0; k < 32; ++k) points.push_back({centre + 0.1 * (k % 2), 0.0});
        return syntheticSection(points);
    };
    EXPECT_EQ(responseLabel(classifyResponse(alternating(50.0))), "period-2");
    EXPECT_EQ(responseLabel(classifyResponse(alternating(2000.0))), "period-1");
    ClassificationSettings loose;
    loose.tolerance = 3e-3;
    EXPECT_EQ(responseLabel(classifyResponse(alternating(50.0), loose)), "period-1");
}

TEST(ResponseClass, QuasiPeriodicNotSettledAndChaoticFromTheExponent) {
    // A torus: rotation by an irrational fraction of a turn never returns.
    std::vector<std::pair<double, double>> torus;
    const double golden = (std::sqrt(5.0) - 1) / 2;
    for (int k = 0; k < 200; ++k) {
        const double angle = 2 * M_PI * golden * k;
        torus.push_back({0.5 * std::cos(angle), std::sin(angle)});
    }
    const StroboscopicSection section = syntheticSection(torus);
    const ResponseClassification c = classifyResponse(section);
    EXPECT_EQ(c.kind, ResponseKind::QuasiPeriodic) << responseLabel(c);
    EXPECT_GT(c.mismatch, 1e-2);
    EXPECT_EQ(classifyResponse(section, {}, 0.05).kind, ResponseKind::Chaotic);
    EXPECT_EQ(classifyResponse(section, {}, 1e-5).kind, ResponseKind::QuasiPeriodic);
    // A spiral into a fixed point: still converging.
    std::vector<std::pair<double, double>> spiral;
    for (int k = 0; k < 60; ++k) {
        const double r = 0.5 * std::pow(0.8, k), angle = 0.9 * k;
        spiral.push_back({0.3 + r * std::cos(angle), r * std::sin(angle)});
    }
    EXPECT_EQ(classifyResponse(syntheticSection(spiral)).kind, ResponseKind::NotSettled);
    EXPECT_EQ(responseLabel(classifyResponse(syntheticSection(spiral))), "not settled");
    EXPECT_EQ(classifyResponse(syntheticSection({{0.1, 0.0}})).kind, ResponseKind::NotSettled);
}

TEST(ResponseClass, SlowlyDecayingBeatOverAShortWindowIsNotSettled) {
    // Two modes beating around a fixed point, decaying by 1.5 % a period: over 20 points the
    // successor distances shrink by a quarter only, but along an exponential.
    const auto points = [](double decay) {
        std::vector<std::pair<double, double>> p;
        for (int k = 0; k < 20; ++k) {
            const double r = 0.2 * std::pow(decay, k);
            p.push_back({0.3 + r * (std::cos(2.1 * k) + 0.6 * std::cos(0.7 * k)),
                         r * (std::sin(2.1 * k) + 0.6 * std::sin(0.7 * k))});
        }
        return syntheticSection(p);
    };
    const ResponseClassification transient = classifyResponse(points(0.985));
    EXPECT_EQ(transient.kind, ResponseKind::NotSettled) << responseLabel(transient);
    EXPECT_GT(transient.contraction, 0.5);  // the halving test alone would miss it
    // The beat scatters the fitted rate about the true one.
    EXPECT_NEAR(transient.decayPerPeriod, 0.985, 0.05);
    // The same beat without decay is an invariant torus of two incommensurate rotations.
    const ResponseClassification torus = classifyResponse(points(1.0));
    EXPECT_EQ(torus.kind, ResponseKind::QuasiPeriodic) << responseLabel(torus);
    EXPECT_NEAR(torus.decayPerPeriod, 1.0, 0.05);
}

}  // namespace
}  // namespace chainlab
