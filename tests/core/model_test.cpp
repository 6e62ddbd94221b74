// SPEC §2 (dimensional → non-dimensional), §3 (uniform chain, last link doubled) and validate().
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "chainlab/model/model.hpp"
#include "chainlab/model/predictions.hpp"

namespace chainlab {
namespace {

DimensionalChain fig2Data() {
    DimensionalChain d;
    d.m = {1, 4, 1};
    d.k = {20, 40, 80};
    d.kp = {10, 20, 10};
    d.c = {0.2, 0.2, 0.2};
    return d;
}

TEST(Eq7Coefficients, Fig2DimensionalDataGiveThePaperValues) {
    const Chain c = chainFromDimensional(fig2Data());
    // SPEC §2 check values (5 significant digits).
    EXPECT_NEAR(c.alphaRight[0], 2.0, 1e-12);      // α12
    EXPECT_NEAR(c.betaRight[0], 0.24059, 5e-6);    // β12
    EXPECT_NEAR(c.gammaRight[0], 0.044721, 5e-7);  // γ12
    EXPECT_NEAR(c.alphaLeft[1], 0.5, 1e-12);       // α21
    EXPECT_NEAR(c.betaLeft[1], 0.060148, 5e-7);    // β21
    EXPECT_NEAR(c.gammaLeft[1], 0.011180, 5e-7);   // γ21
    EXPECT_EQ(c.alphaRight[2], 0.0);               // no link beyond the last oscillator
    const Excitation e = excitationFromDimensional(fig2Data(), 9.81 / 20.0, 2 * M_PI);
    EXPECT_NEAR(e.Omega, 1.40496, 5e-6);
    EXPECT_NEAR(e.a0, 1.0, 1e-12);
}

TEST(Eq31Corrected, UniformChainHasIdenticalDetunings) {
    const Chain c = uniformChain(5, 1.3, 0.2, 0.03);
    EXPECT_DOUBLE_EQ(c.alphaLeft[4], 2.6);
    EXPECT_DOUBLE_EQ(c.betaLeft[4], 0.4);
    EXPECT_DOUBLE_EQ(c.gammaLeft[4], 0.06);
    // Eq. 32: every ω_i² = 2α, which only the corrected form gives.
    for (std::size_t i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(c.omegaSquared(i), 2.6);
}

TEST(Chain, SameChainComparesEveryCoefficient) {
    const Chain c = uniformChain(3, 1.0, 0.1, 0.02);
    EXPECT_TRUE(sameChain(c, uniformChain(3, 1.0, 0.1, 0.02)));
    EXPECT_FALSE(sameChain(c, uniformChain(4, 1.0, 0.1, 0.02)));
    std::vector<double> Chain::*const coefficients[] = {&Chain::alphaLeft, &Chain::alphaRight,
                                                        &Chain::betaLeft,  &Chain::betaRight,
                                                        &Chain::gammaLeft, &Chain::gammaRight};
    for (auto coefficient : coefficients) {
        Chain d = c;
        (d.*coefficient)[1] += 1e-12;
        EXPECT_FALSE(sameChain(c, d));
    }
}

TEST(Eq35, AntiPhasePredictionOfTheBasicSet) {
    EXPECT_NEAR(antiPhasePredictionUniform(1.0, 0.1, 0.5), 2.0736, 5e-5);
    EXPECT_NEAR(antiPhasePredictionUniform(1.0, 0.1, 0.8), 2.1836, 5e-5);
    // Eq. 29 per oscillator coincides with Eq. 35 on the uniform chain.
    for (double w : antiPhasePredictions(uniformChain(7, 1.0, 0.1, 0.02), 0.5)) {
        EXPECT_NEAR(w, 2.0736, 5e-5);
    }
}

bool mentions(const std::vector<Problem>& problems, const std::string& field) {
    return std::any_of(problems.begin(), problems.end(),
                       [&](const Problem& p) { return p.field == field; });
}

TEST(Validate, BasicScenarioIsValid) {
    EXPECT_TRUE(validate(basicScenario(3)).empty());
}

TEST(Validate, ReportsEveryProblemByField) {
    Scenario s = basicScenario(3);
    s.chain.alpha = -1;
    s.excitation.Omega = 0;
    s.excitation.a0 = std::nan("");
    s.run.tauEnd = 0;
    s.friction.enabled = true;
    s.friction.eta = 0;
    s.initialX = {1, 2};
    const auto problems = validate(s);
    EXPECT_TRUE(mentions(problems, "chain.uniform.alpha"));
    EXPECT_TRUE(mentions(problems, "excitation.Omega"));
    EXPECT_TRUE(mentions(problems, "excitation.a0"));
    EXPECT_TRUE(mentions(problems, "run.tau_end"));
    EXPECT_TRUE(mentions(problems, "friction.eta"));
    EXPECT_TRUE(mentions(problems, "initial.X0"));
    EXPECT_EQ(problems.size(), 6u);
}

TEST(Validate, ChainSizeLimits) {
    Scenario s = basicScenario(3);
    s.chain.n = 0;
    EXPECT_TRUE(mentions(validate(s), "chain.n"));
    s.chain.n = kMaxOscillators + 1;
    EXPECT_TRUE(mentions(validate(s), "chain.n"));
}

TEST(Validate, NegativeMassIsNamed) {
    Scenario s = basicScenario(3);
    s.chain.kind = ChainKind::Dimensional;
    s.chain.dimensional = fig2Data();
    s.chain.dimensional.m[1] = -4;
    const auto problems = validate(s);
    EXPECT_TRUE(mentions(problems, "chain.dimensional.m[1]"));
}

TEST(Validate, LinkArraysOfTheWrongLength) {
    Scenario s = basicScenario(3);
    s.chain.kind = ChainKind::Links;
    s.chain.links = uniformChain(3, 1, 0.1, 0.02);
    s.chain.links.betaRight.pop_back();
    EXPECT_TRUE(mentions(validate(s), "chain.links.beta_right"));
}

}  // namespace
}  // namespace chainlab
