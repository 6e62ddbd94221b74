// Eq. 39 on signals with a known closed form: for X_i = A cos(Ωτ − 2πs), X_j = B cos(Ωτ),
// r_ij(Δτ) = (AB/2) cos(ΩΔτ − 2πs), so Δτ_max/T = s and r_max = AB/2.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "chainlab/analyse/correlation.hpp"

namespace chainlab {
namespace {

struct Pair {
    std::vector<double> xi, xj;
};

Pair sinusoids(double A, double B, double lag, std::size_t lags, std::size_t periods) {
    Pair p;
    const std::size_t count = (periods + 1) * lags;
    for (std::size_t I = 0; I < count; ++I) {
        const double phase = 2 * M_PI * static_cast<double>(I) / static_cast<double>(lags);
        p.xi.push_back(A * std::cos(phase - 2 * M_PI * lag));
        p.xj.push_back(B * std::cos(phase));
    }
    return p;
}

TEST(Eq39, ShiftOfALaggingSinusoidIsFoundBetweenGridPoints) {
    for (double lag : {0.0, 0.1234, 0.4237, 0.5, 0.9371}) {
        const Pair p = sinusoids(0.3, 0.5, lag, 200, 20);
        const CorrelationCurve c =
            crossCorrelation(p.xi.data(), p.xj.data(), p.xi.size(), 20 * 200, 200);
        EXPECT_NEAR(std::remainder(c.dtauMax - lag, 1.0), 0.0, 1e-4) << "lag " << lag;
        EXPECT_NEAR(c.rMax, 0.3 * 0.5 / 2, 1e-5) << "lag " << lag;
        EXPECT_GE(c.dtauMax, 0.0);
        EXPECT_LT(c.dtauMax, 1.0);
    }
}

TEST(Eq39, CurveIsTheClosedFormAtEveryLag) {
    const Pair p = sinusoids(1.0, 2.0, 0.3, 64, 10);
    const CorrelationCurve c = crossCorrelation(p.xi.data(), p.xj.data(), p.xi.size(), 640, 64);
    ASSERT_EQ(c.r.size(), 64u);
    for (std::size_t J = 0; J < 64; ++J) {
        EXPECT_NEAR(c.r[J], std::cos(2 * M_PI * (c.shift[J] - 0.3)), 1e-12) << J;
    }
}

TEST(Eq39, SwappingTheSignalsGivesOneMinusTheShift) {
    const Pair p = sinusoids(1.0, 1.0, 0.2, 200, 5);
    const auto forward = crossCorrelation(p.xi.data(), p.xj.data(), p.xi.size(), 1000, 200);
    const auto backward = crossCorrelation(p.xj.data(), p.xi.data(), p.xi.size(), 1000, 200);
    EXPECT_NEAR(forward.dtauMax + backward.dtauMax, 1.0, 1e-4);
}

TEST(Eq39, TooShortSeriesGivesAnEmptyCurve) {
    const Pair p = sinusoids(1.0, 1.0, 0.2, 100, 1);
    EXPECT_TRUE(crossCorrelation(p.xi.data(), p.xj.data(), 150, 100, 100).r.empty());
}

TEST(Regime, ClassifiesShiftsCyclically) {
    EXPECT_EQ(classifyShift(0.02), Regime::InPhase);
    EXPECT_EQ(classifyShift(0.97), Regime::InPhase);
    EXPECT_EQ(classifyShift(0.43), Regime::AntiPhase);
    EXPECT_EQ(classifyShift(0.62), Regime::AntiPhase);
    EXPECT_EQ(classifyShift(0.25), Regime::Neither);
    EXPECT_EQ(classifyShift(0.76), Regime::Neither);
}

}  // namespace
}  // namespace chainlab
