// Internal: the elementary functions of the DOP853 steppers, written once and inlined into both
// the scalar stepper (Dop853Dense, ChainKernel) and the SIMD lanes (dop853_lanes_group.hpp), so
// that the two compute the same numbers bit for bit while the lane loops vectorise (libm's sin,
// cos and pow are calls that do not). Only +, −, ×, ÷, sqrt and integer bit operations, each
// correctly rounded in IEEE double: the same on every ISA as long as a·b + c is not contracted
// into an FMA (dop853_lanes.cpp and the clones of simd_clones.hpp turn contraction off).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

namespace chainlab::detail::fastmath {

// |x| up to which sinCosReduced holds its accuracy: the quadrant q = round(2x/π) must stay below
// 2^20 so that q times the 33-bit parts of π/2 are exact (fdlibm's "medium" range reduction).
constexpr double kSinCosLimit = 1.6e6;

// sin x and cos x for |x| ≤ kSinCosLimit, within 1 ulp (fdlibm / FreeBSD msun: Cody–Waite
// reduction by π/2 to 118 bits, kept as a head and a tail, and the minimax kernels __kernel_sin
// and __kernel_cos on [−π/4, π/4] with the tail's correction). Branch-free, so that a loop over
// arguments vectorises. Beyond the limit the result is not accurate: use sinCos.
inline __attribute__((always_inline)) void sinCosReduced(double x, double& s, double& c) {
    constexpr double kInvPio2 = 6.36619772367581382433e-01;
    constexpr double kPio2_1 = 1.57079632673412561417e+00;   // first 33 bits of π/2
    constexpr double kPio2_2 = 6.07710050630396597660e-11;   // next 33 bits
    constexpr double kPio2_2t = 2.02226624879595063154e-21;  // π/2 − kPio2_1 − kPio2_2
    constexpr double kRound = 6755399441055744.0;  // 1.5 · 2^52: x + it rounds to an integer
    const double shifted = x * kInvPio2 + kRound;
    std::int64_t bits;
    std::memcpy(&bits, &shifted, sizeof bits);
    const double q = shifted - kRound;
    // r = x − q π/2 as y0 + y1 (fdlibm's second iteration, always taken: branch-free).
    const double t = x - q * kPio2_1;  // exact: q kPio2_1 has ≤ 53 bits and cancels with x
    const double w1 = q * kPio2_2;     // exact
    const double r = t - w1;
    const double w = q * kPio2_2t - ((t - r) - w1);
    const double y0 = r - w;
    const double y1 = (r - y0) - w;

    const double z = y0 * y0;
    const double zz = z * z;
    // __kernel_sin(y0, y1, 1)
    constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                     S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                     S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
    const double rs = S2 + z * (S3 + z * S4) + z * zz * (S5 + z * S6);
    const double v = z * y0;
    const double sr = y0 - ((z * (0.5 * y1 - v * rs) - y1) - v * S1);
    // __kernel_cos(y0, y1)
    constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                     C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                     C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
    const double rc = z * (C1 + z * (C2 + z * C3)) + zz * zz * (C4 + z * (C5 + z * C6));
    const double hz = 0.5 * z, wc = 1.0 - hz;
    const double cr = wc + (((1.0 - wc) - hz) + (z * rc - y0 * y1));

    // Quadrant q mod 4 from the low bits of the shifted sum (two's complement: also for q < 0).
    const std::int64_t n = bits & 3;
    const double s0 = (n & 1) ? cr : sr, c0 = (n & 1) ? sr : cr;
    s = (n & 2) ? -s0 : s0;
    c = ((n + 1) & 2) ? -c0 : c0;
}

// sin x and cos x: sinCosReduced, libm beyond its range (and for inf/NaN).
inline void sinCos(double x, double& s, double& c) {
    if (std::fabs(x) <= kSinCosLimit) {
        sinCosReduced(x, s, c);
    } else {
        s = std::sin(x);
        c = std::cos(x);
    }
}

// log2 x for x ≥ 0 within 3.5e-3 (0 and denormals: about −1023): the exponent's bits and a
// cubic of the mantissa (exact at 1 and 2). exp2 y for |y| ≤ 1000 within 6e-5 relative: a
// quartic times 2^round(y). Integer steps by 2^52 tricks (no int64 ↔ double conversion, which
// SSE2 and AVX2 lack): they vectorise. For step-size factors, which need no more.
inline __attribute__((always_inline)) double log2Approx(double x) {
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    const std::uint64_t eb = (b >> 52) | 0x4330000000000000ULL;  // 2^52 + biased exponent
    double e;
    std::memcpy(&e, &eb, sizeof e);
    e -= 4503599627370496.0 + 1023.0;
    b = (b & 0x000FFFFFFFFFFFFFULL) | 0x3FF0000000000000ULL;
    double mantissa;
    std::memcpy(&mantissa, &b, sizeof mantissa);
    const double t = mantissa - 1.0;  // log2(1 + t), t in [0, 1)
    return e + t * (1.4328760 + t * (-0.6257894 + t * 0.1929134));
}
inline __attribute__((always_inline)) double exp2Approx(double y) {
    constexpr double kMagic = 6755399441055744.0;  // 1.5 2^52: y + kMagic rounds y
    const double shifted = y + kMagic;
    const double r = shifted - kMagic;
    const double f = y - r;  // in [−0.5, 0.5]
    const double p = 1.0 + f * (0.6931472 + f * (0.2402265 + f * (0.0555041 + f * 0.0096181)));
    std::uint64_t k;
    std::memcpy(&k, &shifted, sizeof k);
    const std::uint64_t scale = (k + 1023) << 52;  // k's low bits: round(y), two's complement
    double s;
    std::memcpy(&s, &scale, sizeof s);
    return p * s;
}

}  // namespace chainlab::detail::fastmath
