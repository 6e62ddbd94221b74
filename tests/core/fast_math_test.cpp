// The inline elementary functions shared by the scalar DOP853 and its SIMD lanes
// (core/src/integrate/steppers/fast_math.hpp) against libm in long double, and the exciter X_0,
// X_0' at the stage times (ChainKernel::exciterAt: one sincos per step, Taylor offsets of degree by
// Ω h), which feeds the physics: within a few ulp over a wide range of τ, Ω and step sizes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "integrate/steppers/chain_kernel.hpp"
#include "integrate/steppers/dop853.hpp"
#include "integrate/steppers/fast_math.hpp"

namespace chainlab {
namespace {

// |got − ref| in units of the last place of the double nearest to ref.
double ulps(double got, long double ref) {
    const double r = static_cast<double>(ref);
    const double ulp = std::nextafter(std::fabs(r), INFINITY) - std::fabs(r);
    if (ulp == 0.0 || !std::isfinite(ulp)) return 0.0;
    return static_cast<double>(std::fabs(static_cast<long double>(got) - ref) / ulp);
}

// The arguments the steppers see, Ω τ + φ, plus the hard cases of the reduction.
std::vector<double> phaseArguments() {
    std::vector<double> xs;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> tau(0.0, 2e5), omega(0.01, 8.0), phase(-M_PI, M_PI);
    for (int k = 0; k < 200000; ++k) xs.push_back(omega(rng) * tau(rng) + phase(rng));
    std::uniform_real_distribution<double> small(-4.0, 4.0);
    for (int k = 0; k < 20000; ++k) xs.push_back(small(rng));
    // Next to multiples of π/2 (cancellation in the reduction) and the range's ends.
    for (int q = -2000; q <= 2000; q += 7) {
        const double x = q * (M_PI / 2);
        xs.push_back(x);
        xs.push_back(std::nextafter(x, INFINITY));
        xs.push_back(std::nextafter(x, -INFINITY));
    }
    for (double x : {0.0, -0.0, 1e-300, 1e-8, 0.785398163397448, detail::fastmath::kSinCosLimit,
                     -detail::fastmath::kSinCosLimit, 1.0e6 + 0.5}) {
        xs.push_back(x);
    }
    return xs;
}

TEST(FastMath, SinCosIsWithinOneUlpOfLibmLongDouble) {
    double worstS = 0.0, worstC = 0.0;
    for (double x : phaseArguments()) {
        double s, c;
        detail::fastmath::sinCos(x, s, c);
        const long double lx = x;
        worstS = std::max(worstS, ulps(s, std::sin(lx)));
        worstC = std::max(worstC, ulps(c, std::cos(lx)));
        ASSERT_LE(std::fabs(s), 1.0) << x;
        ASSERT_LE(std::fabs(c), 1.0) << x;
    }
    // fdlibm's bound (< 1 ulp); measured 0.75.
    EXPECT_LT(worstS, 1.0);
    EXPECT_LT(worstC, 1.0);
}

TEST(FastMath, SinCosBeyondItsRangeIsLibmAndNonFiniteStaysNonFinite) {
    for (double x : {1.7e6, -3.3e7, 1e15, 1e300}) {
        double s, c;
        detail::fastmath::sinCos(x, s, c);
        EXPECT_EQ(s, std::sin(x)) << x;
        EXPECT_EQ(c, std::cos(x)) << x;
    }
    double s, c;
    detail::fastmath::sinCos(NAN, s, c);
    EXPECT_TRUE(std::isnan(s) && std::isnan(c));
    detail::fastmath::sinCos(INFINITY, s, c);
    EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

// X_0 = a0 cos(ψ + Ω c_s h), X_0' = −a0 Ω sin(ψ + Ω c_s h), ψ = fl(Ω t + φ) as the kernel rounds
// it (the phase's own rounding is the argument's, common to every way of computing X_0).
TEST(FastMath, ExciterAtTheStageTimesIsWithinAFewUlpOfLongDouble) {
    detail::ChainKernel kernel;
    kernel.a0 = 0.5;
    std::mt19937_64 rng(13);
    std::uniform_real_distribution<double> tau(0.0, 1e5), omega(0.05, 6.0), phase(-M_PI, M_PI),
        unit(0.0, 1.0);
    const double* c = detail::Dop853Tableau::c;
    double worstX = 0.0, worstV = 0.0;
    for (int k = 0; k < 20000; ++k) {
        kernel.Omega = omega(rng);
        kernel.phase = phase(rng);
        const double t = tau(rng);
        // Ω h over every Taylor degree's range, up to the T/4 step bound (|Ω h| ≤ π/2).
        const double w = (M_PI / 2) * std::pow(unit(rng), 2.0);
        const double h = w / kernel.Omega;
        double xe[16], ve[16];
        kernel.exciterAt(t, h, c, 16, xe, ve);
        const long double psi = kernel.Omega * t + kernel.phase;
        const long double C = std::cos(psi), S = std::sin(psi);
        for (int s = 0; s < 16; ++s) {
            // By angle addition: psi + d in long double would round at 1e-19 |psi| (6e-14).
            const long double d = static_cast<long double>(kernel.Omega) * h * c[s];
            const long double cd = std::cos(d), sd = std::sin(d);
            const long double x = 0.5L * (C * cd - S * sd);
            const long double v = -0.5L * kernel.Omega * (S * cd + C * sd);
            // In ulps of the amplitude (a0, a0 Ω): X_0 itself passes through zero.
            worstX = std::max(worstX,
                              static_cast<double>(std::fabs(xe[s] - x) /
                                                  (0.5L * std::numeric_limits<double>::epsilon())));
            worstV =
                std::max(worstV, static_cast<double>(std::fabs(ve[s] - v) /
                                                     (0.5L * kernel.Omega *
                                                      std::numeric_limits<double>::epsilon())));
        }
    }
    EXPECT_LT(worstX, 4.0);  // measured 1.6 (of a0 ε / 2)
    EXPECT_LT(worstV, 4.0);
}

}  // namespace
}  // namespace chainlab
