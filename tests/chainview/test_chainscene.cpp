// ChainScene: the geometry of one instant of the chain, without GL.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ChainScene.hpp"
#include "GoldenStates.hpp"
#include "Palette.hpp"
#include "chainlab/integrate/simulate.hpp"

using namespace chainlab::ui;

namespace {

const QSizeF kSize(1280, 360);

ChainFrame restFrame(std::size_t n) {
    ChainFrame f;
    f.X.assign(n, 0.0);
    f.V.assign(n, 0.1);
    return f;
}

// The paper's Fig. 6b set (Eqs. 33–34, Ω at the anti-phase prediction 2.074) for n
// oscillators, integrated to tauEnd: every sample as a frame.
std::vector<ChainFrame> fig6bTrace(std::size_t n, double tauEnd) {
    chainlab::Scenario s = chainlab::basicScenario(n);
    s.chain.alpha = 1.0;
    s.chain.beta = 0.1;
    s.chain.gamma = 0.02;
    s.excitation.a0 = 0.5;
    s.excitation.Omega = 2.074;
    s.initialX = {0.25};
    s.run.samplesPerPeriod = 24;
    s.run.tauEnd = tauEnd;
    std::vector<ChainFrame> frames;
    chainlab::Simulator simulator(s);
    const chainlab::RunOutcome outcome =
        simulator.advanceTo(tauEnd, [&](const chainlab::TraceChunkPtr& chunk) {
            for (std::size_t k = 0; k < chunk->samples(); ++k) {
                ChainFrame f;
                f.tau = chunk->tau[k];
                f.x0 = chunk->x0[k];
                f.X.assign(chunk->X.begin() + static_cast<long>(k * n),
                           chunk->X.begin() + static_cast<long>((k + 1) * n));
                f.V.assign(chunk->V.begin() + static_cast<long>(k * n),
                           chunk->V.begin() + static_cast<long>((k + 1) * n));
                frames.push_back(std::move(f));
            }
        });
    EXPECT_EQ(outcome.status, chainlab::RunStatus::Finished) << outcome.message;
    return frames;
}

double luminance(const QColor& c) {
    return 0.2126 * c.redF() + 0.7152 * c.greenF() + 0.0722 * c.blueF();
}

}  // namespace

TEST(ChainScene, InPhaseAndAntiPhaseMassesGetOppositeEndsOfThePhaseScale) {
    ChainFrame f = restFrame(2);
    f.phase = {0.0, M_PI};
    const ChainGeometry g = buildChainGeometry(f, {}, SceneStyle{}, kSize);
    ASSERT_EQ(g.massFill.size(), 2u);
    EXPECT_EQ(g.massFill[0], phaseColour(0.0));
    EXPECT_EQ(g.massFill[1], phaseColour(M_PI));
    EXPECT_GT(luminance(g.massFill[0]) - luminance(g.massFill[1]), 0.6);
}

TEST(ChainScene, UnknownPhaseIsDrawnNeutralAndSaidInTheLegend) {
    const ChainGeometry g = buildChainGeometry(restFrame(3), {}, SceneStyle{}, kSize);
    EXPECT_EQ(g.massFill[0], g.massFill[2]);
    bool said = false;
    for (const TextLabel& l : g.labels) said = said || l.text.contains(QStringLiteral("unknown"));
    EXPECT_TRUE(said);
}

TEST(ChainScene, AtRestBlocksAreEquallySpacedWithCoilsBetweenNeighbours) {
    const ChainGeometry g = buildChainGeometry(restFrame(4), {}, SceneStyle{}, kSize);
    ASSERT_EQ(g.massRects.size(), 4u);
    for (std::size_t i = 1; i < 4; ++i)
        EXPECT_NEAR(g.massRects[i].center().x() - g.massRects[i - 1].center().x(), g.spacing, 1e-9);
    ASSERT_EQ(g.coils.size(), 4u);  // exciter–1, 1–2, 2–3, 3–4; the last mass is free
    EXPECT_NEAR(g.coils[0].xFrom, g.exciterRect.right(), 1e-3);
    EXPECT_NEAR(g.coils[0].xTo, g.massRects[0].left(), 1e-3);
    for (std::size_t i = 1; i < 4; ++i) {
        EXPECT_NEAR(g.coils[i].xFrom, g.massRects[i - 1].right(), 1e-3);
        EXPECT_NEAR(g.coils[i].xTo, g.massRects[i].left(), 1e-3);
    }
}

TEST(ChainScene, CoilsStretchAndCompressWithTheNeighboursButKeepTheirTurns) {
    ChainFrame f = restFrame(2);
    const std::vector<double> amplitude{1.0, 1.0, 1.0};
    const ChainGeometry rest = buildChainGeometry(f, amplitude, SceneStyle{}, kSize);
    f.X = {-1.0, 1.0};  // link 1–2 stretched, exciter–1 compressed
    const ChainGeometry moved = buildChainGeometry(f, amplitude, SceneStyle{}, kSize);
    const auto length = [](const CoilInstance& c) { return c.xTo - c.xFrom; };
    EXPECT_LT(length(moved.coils[0]), length(rest.coils[0]) - 10.0);
    EXPECT_GT(length(moved.coils[1]), length(rest.coils[1]) + 10.0);
    EXPECT_EQ(moved.coils[1].turns, rest.coils[1].turns);
}

TEST(ChainScene, AutoScaleNormalisesEachMassTrueScaleKeepsTheRatios) {
    // X_2 is a thousandth of X_1, as X_8..X_10 against X_0 in the paper's Fig. 12.
    ChainFrame f = restFrame(2);
    f.X = {1.0, 1e-3};
    const std::vector<double> amplitude{1.0, 1.0, 1e-3};
    SceneStyle style;
    const ChainGeometry rest = buildChainGeometry(restFrame(2), amplitude, style, kSize);
    auto shift = [&](const ChainGeometry& g, std::size_t i) {
        return g.massRects[i].center().x() - rest.massRects[i].center().x();
    };
    style.scale = DisplacementScale::Auto;
    const ChainGeometry automatic = buildChainGeometry(f, amplitude, style, kSize);
    EXPECT_GT(shift(automatic, 0), 10.0);
    EXPECT_NEAR(shift(automatic, 1), shift(automatic, 0), 1e-9);

    style.scale = DisplacementScale::True;
    const ChainGeometry truth = buildChainGeometry(f, amplitude, style, kSize);
    EXPECT_NEAR(shift(truth, 1) / shift(truth, 0), 1e-3, 1e-9);

    style.scale = DisplacementScale::Fixed;
    style.fixedFactor = 100.0;
    const ChainGeometry fixed = buildChainGeometry(f, amplitude, style, kSize);
    EXPECT_NEAR(shift(fixed, 1), 100.0 * shift(truth, 1), 1e-9);
    // The large one is clipped short of its neighbours instead of running through them.
    EXPECT_LT(shift(fixed, 0), 0.5 * fixed.spacing);
    EXPECT_LT(fixed.massRects[0].right(), fixed.massRects[1].left());
}

TEST(ChainScene, TheScaleModeIsLabelledAutoAsPerMassNormalised) {
    const ChainGeometry g = buildChainGeometry(restFrame(3), {}, SceneStyle{}, kSize);
    ASSERT_FALSE(g.labels.empty());
    EXPECT_TRUE(g.labels[0].text.contains(QStringLiteral("auto")));
    EXPECT_TRUE(g.labels[0].text.contains(QStringLiteral("per-mass normalised")));
}

TEST(ChainScene, FrictionOnDrawsRoughGroundAndMarksExactlyTheStuckMasses) {
    ChainFrame f = restFrame(4);
    f.V = {0.5, 0.0, -5e-4, 2e-3};
    SceneStyle style;
    style.stuckThreshold = 1e-3;
    const ChainGeometry off = buildChainGeometry(f, {}, style, kSize);
    EXPECT_FALSE(off.roughGround);
    EXPECT_EQ(off.stuck, std::vector<bool>(4, false));
    f.frictionEnabled = true;
    const ChainGeometry on = buildChainGeometry(f, {}, style, kSize);
    EXPECT_TRUE(on.roughGround);
    EXPECT_EQ(on.stuck, (std::vector<bool>{false, true, true, false}));
    EXPECT_GT(on.lines.size(), off.lines.size() + 50);  // the hatching of the rough ground
}

TEST(ChainScene, ThousandMassesMakeFlatInstanceArrays) {
    const auto states = golden::goldenStates();
    const golden::GoldenState& big = states.back();
    ASSERT_EQ(big.frame.X.size(), 1000u);
    const ChainGeometry g = buildChainGeometry(big.frame, big.frame.amplitude, SceneStyle{}, kSize);
    EXPECT_EQ(g.massRects.size(), 1000u);
    EXPECT_LT(g.rects.size(), 1200u);  // no per-mass decorations at sub-pixel sizes
    EXPECT_LT(g.labels.size(), 40u);
    // Every mass stays inside the picture.
    for (const QRectF& r : g.massRects) {
        EXPECT_GE(r.left(), 0.0);
        EXPECT_LE(r.right(), kSize.width());
    }
}

TEST(ChainScene, InstantaneousPhaseRecoversTheHarmonicPhaseRelativeToTheExciter) {
    const double Omega = 2.074, psi = 0.3, a = 0.27;
    for (double phi : {0.0, 1.0, M_PI, 4.0}) {
        for (double tau : {0.0, 1.7, 123.4}) {
            const double theta = Omega * tau + psi + phi;
            const double got = instantaneousPhase(a * std::cos(theta), -a * Omega * std::sin(theta),
                                                  tau, Omega, psi);
            const double wrapped = std::remainder(got - phi, 2.0 * M_PI);
            EXPECT_NEAR(wrapped, 0.0, 1e-9) << "phi " << phi << " tau " << tau;
        }
    }
}

// Anti-phase (Fig. 6b): neighbours swing towards each other. In every scale mode, with the
// amplitudes the view tracks or none (each block then at its full drawn swing), no two blocks
// touch and every spring is drawn with a length, for a short and a long chain.
TEST(ChainScene, AntiPhaseNeighboursNeverTouchAndEverySpringKeepsALength) {
    for (const std::size_t n : {std::size_t(3), std::size_t(100)}) {
        const std::vector<ChainFrame> frames = fig6bTrace(n, n == 3 ? 600.0 : 300.0);
        ASSERT_GT(frames.size(), 2000u);
        // The running envelope of |X_i| over the trace, as the view keeps one.
        std::vector<double> envelope(n + 1, 0.0);
        SceneStyle fixed, huge, truth;
        fixed.scale = huge.scale = DisplacementScale::Fixed;
        huge.fixedFactor = 1e4;
        truth.scale = DisplacementScale::True;
        const SceneStyle styles[] = {SceneStyle{}, fixed, huge, truth};
        double smallestGap = 1e9, smallestSpring = 1e9;
        std::size_t checked = 0;
        for (std::size_t k = 0; k < frames.size(); ++k) {
            const ChainFrame& f = frames[k];
            envelope[0] = std::max(envelope[0], std::abs(f.x0));
            for (std::size_t i = 0; i < n; ++i)
                envelope[i + 1] = std::max(envelope[i + 1], std::abs(f.X[i]));
            if (k % 3 != 0) continue;
            for (const SceneStyle& style : styles)
                for (const QSizeF size : {kSize, QSizeF(700, 260)})
                    for (const bool tracked : {true, false}) {
                        const ChainGeometry g = buildChainGeometry(
                            f, tracked ? envelope : std::vector<double>{}, style, size);
                        ASSERT_EQ(g.massRects.size(), n);
                        ASSERT_EQ(g.coils.size(), n) << "a spring is not drawn";
                        smallestGap =
                            std::min(smallestGap, g.massRects[0].left() - g.exciterRect.right());
                        for (std::size_t i = 1; i < n; ++i)
                            smallestGap = std::min(
                                smallestGap, g.massRects[i].left() - g.massRects[i - 1].right());
                        for (const CoilInstance& c : g.coils)
                            smallestSpring =
                                std::min(smallestSpring, static_cast<double>(c.xTo - c.xFrom));
                        ++checked;
                    }
        }
        EXPECT_GT(checked, 10000u);
        EXPECT_GT(smallestGap, 0.0) << "n = " << n;
        EXPECT_GT(smallestSpring, 0.0) << "n = " << n;
        // The blocks do move: at the true scale of n = 3 the largest swing reaches the limit.
        if (n == 3) {
            const ChainGeometry rest = buildChainGeometry(restFrame(3), {}, SceneStyle{}, kSize);
            EXPECT_GT(rest.displacementLimit, 0.1 * rest.spacing);
        }
    }
}
