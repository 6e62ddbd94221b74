// DOP853's stages in a wavefront over blocks of oscillators (Dop853Dense::setBlock) against the
// stages one after the other over the whole chain: the same steps, states, rejected tries,
// dense output and evaluation counts, bit for bit, for uniform and non-uniform chains, with
// friction, and for chains of a block's size, one more, and many blocks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "chainlab/model/dynamics.hpp"
#include "integrate/steppers/dop853.hpp"
#include "integrate/steppers/dop853_chain.hpp"

namespace chainlab {
namespace {

struct Case {
    std::size_t n, block;
    bool uniform, friction;
    // The blocked stepper keeps the stages of the steps ending before this only in its
    // buffer (setDenseFrom): their dense output repeats the stages (11 evaluations more).
    double denseFrom = -INFINITY;
};

ChainDynamics makeDynamics(const Case& c) {
    Chain chain = uniformChain(c.n, 1.0, 0.1, 0.02);
    if (!c.uniform) {
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> u(0.5, 1.5);
        for (std::size_t i = 0; i < c.n; ++i) {
            chain.alphaLeft[i] *= u(rng);
            chain.betaLeft[i] *= u(rng);
            chain.gammaLeft[i] *= u(rng);
            if (i + 1 < c.n) {
                chain.alphaRight[i] = chain.alphaLeft[i + 1] * u(rng);
                chain.betaRight[i] = chain.betaLeft[i + 1];
                chain.gammaRight[i] = chain.gammaLeft[i + 1];
            }
        }
    }
    Excitation e;
    e.a0 = 0.8;
    e.Omega = 1.1;
    e.phase = 0.3;
    Friction f;
    f.enabled = c.friction;
    f.eta = 5.0;
    return ChainDynamics(chain, e, f);
}

void expectBitwiseEqual(const std::vector<double>& a, const std::vector<double>& b,
                        const char* what, std::size_t step) {
    ASSERT_EQ(a.size(), b.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.size(); ++i) differ += a[i] != b[i] ? 1 : 0;
    EXPECT_EQ(differ, 0u) << what << " at step " << step;
}

void expectSameRun(const Case& c) {
    SCOPED_TRACE(::testing::Message()
                 << "n = " << c.n << ", block " << c.block << (c.uniform ? "" : ", non-uniform")
                 << (c.friction ? ", friction" : "") << ", dense from " << c.denseFrom);
    const ChainDynamics dynamics = makeDynamics(c);
    std::uint64_t plainCount = 0, blockedCount = 0;
    detail::KernelSystem<0> plainSystem{detail::ChainKernel(dynamics), &plainCount};
    detail::KernelSystem<0> blockedSystem{detail::ChainKernel(dynamics), &blockedCount};
    ASSERT_EQ(plainSystem.kernel.uniformInterior, c.uniform);
    // Tight tolerances and a first try far too long: tries are rejected.
    detail::Dop853Dense<0> plain(1e-11, 1e-11, 1.5), blocked(1e-11, 1e-11, 1.5);
    plain.bind(&plainSystem);
    blocked.bind(&blockedSystem);
    blocked.setBlock(c.block);
    blocked.setDenseFrom(c.denseFrom);
    const std::size_t n = c.n;
    std::vector<double> y0(2 * n);
    for (std::size_t i = 0; i < 2 * n; ++i) y0[i] = 0.3 * std::sin(0.7 + 1.3 * double(i));
    plain.initialize(y0, 0.0, 1.5);
    blocked.initialize(y0, 0.0, 1.5);
    std::vector<double> a(2 * n), b(2 * n), pa(n), pb(n);
    constexpr std::size_t kSteps = 30;
    std::uint64_t repeated = 0;  // steps whose stages the dense output computed again
    for (std::size_t step = 0; step < kSteps; ++step) {
        const auto sa = plain.do_step(plainSystem);
        const auto sb = blocked.do_step(blockedSystem);
        ASSERT_EQ(sa, sb) << "step " << step;
        ASSERT_EQ(plain.current_time_step(), blocked.current_time_step()) << "step " << step;
        expectBitwiseEqual(plain.current_state(), blocked.current_state(), "state", step);
        const double mid = sa.first + 0.37 * (sa.second - sa.first);
        if ((step % 3 == 0 || step % 2 == 0) && sb.second < c.denseFrom) ++repeated;
        if (step % 3 == 0) {
            // The positions' dense output only (the window's), then the whole state's.
            plain.prepareDenseWith(plainSystem, n);
            blocked.prepareDenseWith(blockedSystem, n);
            plain.calcComponents(mid, pa.data(), n);
            blocked.calcComponents(mid, pb.data(), n);
            expectBitwiseEqual(pa, pb, "positions' dense output", step);
        }
        if (step % 2 == 0) {
            plain.calc_state(mid, a);
            blocked.calc_state(mid, b);
            expectBitwiseEqual(a, b, "dense output", step);
        }
    }
    EXPECT_EQ(plainCount + 11 * repeated, blockedCount);
    if (c.denseFrom > 0.0) {
        EXPECT_GT(repeated, 0u);
    }
    if (c.denseFrom > 0.0 && std::isfinite(c.denseFrom)) {
        EXPECT_GT(plain.current_time(), c.denseFrom);  // steps of both kinds
    }
    // More evaluations than accepted steps need (12 each, +1 at the start): some were rejected.
    EXPECT_GT(plainCount, 12 * kSteps + 1);
    EXPECT_GT(plain.current_time(), 0.5);
}

TEST(BlockedStages, WavefrontEqualsStageAfterStageBitForBit) {
    expectSameRun({100, 16, true, false});
    expectSameRun({1000, 64, true, false});
    expectSameRun({1000, 1024, true, false});  // one block longer than the chain
    expectSameRun({300, 32, false, false});    // non-uniform links
    expectSameRun({256, 64, false, true});     // friction, a chain of whole blocks
    expectSameRun({129, 64, true, false});     // one oscillator into the last block
    expectSameRun({127, 64, true, false});     // one short of whole blocks
    expectSameRun({64, 64, true, false});      // one block exactly
    expectSameRun({200, 1, false, false});     // blocks of one oscillator
}

TEST(BlockedStages, StagesInTheBufferGiveTheSameStepsAndDenseOutput) {
    expectSameRun({1000, 64, true, false, 0.3});
    expectSameRun({300, 32, false, false, 0.3});
    expectSameRun({256, 64, false, true, 0.3});
    expectSameRun({129, 64, true, false, 0.3});
    expectSameRun({200, 1, false, false, 0.3});
    expectSameRun({100, 16, true, false, INFINITY});  // no step keeps its stages
}

}  // namespace
}  // namespace chainlab
