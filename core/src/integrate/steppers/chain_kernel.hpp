// Internal: the right-hand side of Eq. 7 (+ Eq. 43) as an inline kernel on raw arrays, so that
// steppers can inline it (no call through a function pointer or std::function per stage) and
// the loop over the interior oscillators vectorises: every oscillator 1 < i < n reads only
// X_{i-1}, X_i, X_{i+1}, so the first and last are peeled off. N > 0 fixes n at compile time
// (fully unrolled for the short chains of maps); N = 0 takes n at run time.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "chainlab/model/dynamics.hpp"
#include "integrate/steppers/fast_math.hpp"

// The exciter's loop over stage offsets: one offset per SIMD lane, also at -O2 (OpenMP's simd
// directive, as chainlab_core is built; plain loop otherwise).
#if defined(_OPENMP)
#define CHAINLAB_KERNEL_SIMD _Pragma("omp simd")
#else
#define CHAINLAB_KERNEL_SIMD
#endif

namespace chainlab::detail {

// t[k] = (−1)^(k/2) / k!, the Taylor coefficient of d^k in sin d (k odd) and cos d (k even).
struct TaylorTable {
    double t[23];
};
constexpr TaylorTable makeTaylorTable() {
    TaylorTable table{};
    double f = 1.0;
    for (int k = 0; k < 23; ++k) {
        if (k > 1) f *= k;
        table.t[k] = ((k / 2) % 2 == 0 ? 1.0 : -1.0) / f;
    }
    return table;
}
inline constexpr TaylorTable kTaylor = makeTaylorTable();

// The Taylor polynomials of sin d and cos d for |d| ≤ |w|: sin up to d^top, cos up to d^(top+1),
// top odd, the smallest whose next term |w|^(top+2)/(top+2)! is below 1e-18 (the bounds are
// ((top+2)! 1e-18)^(1/(top+2)), rounded down); 21 up to kTaylorMaxOffset, libm beyond.
constexpr double kTaylorMaxOffset = 1.6;
inline __attribute__((always_inline)) double taylorTop(double w) {
    const double a = std::fabs(w);  // selects, no branches: vectorises over lanes
    double top = 21.0;
    top = a <= 1.206 ? 19.0 : top;
    top = a <= 0.895 ? 17.0 : top;
    top = a <= 0.6267 ? 15.0 : top;
    top = a <= 0.4052 ? 13.0 : top;
    top = a <= 0.2337 ? 11.0 : top;
    top = a <= 0.1134 ? 9.0 : top;
    top = a <= 0.04147 ? 7.0 : top;
    return top;
}

// ps ← t_q + z ps, pc ← t_{q+1} + z pc for q = Q, Q − 2, ..., 3.
template <int Q>
inline __attribute__((always_inline)) void taylorHorner(double z, double& ps, double& pc) {
    if constexpr (Q >= 3) {
        ps = kTaylor.t[Q] + z * ps;
        pc = kTaylor.t[Q + 1] + z * pc;
        taylorHorner<Q - 2>(z, ps, pc);
    }
}

struct ChainKernel {
    std::size_t n = 0;
    const double *aL = nullptr, *aR = nullptr, *bL = nullptr, *bR = nullptr, *gL = nullptr,
                 *gR = nullptr;
    double a0 = 0.0, Omega = 0.0, phase = 0.0;
    bool friction = false;
    double frictionScale = 0.0;  // 2μ/π
    double eta = 0.0;
    // Every interior oscillator 0 < i < n − 1 has the same six coefficients (a uniform chain):
    // its loop then reads them from registers, not six arrays per stage (for n = 1000, 48 KB of
    // the ~200 KB a stage reads). The same operations on the same values: the same results.
    bool uniformInterior = false;
    double alpha = 0.0, beta = 0.0, gamma = 0.0;

    // Points into dynamics' own coefficient vectors: the kernel lives no longer than it.
    explicit ChainKernel(const ChainDynamics& dynamics)
        : n(dynamics.size()),
          aL(dynamics.chain().alphaLeft.data()),
          aR(dynamics.chain().alphaRight.data()),
          bL(dynamics.chain().betaLeft.data()),
          bR(dynamics.chain().betaRight.data()),
          gL(dynamics.chain().gammaLeft.data()),
          gR(dynamics.chain().gammaRight.data()),
          a0(dynamics.excitation().a0),
          Omega(dynamics.excitation().Omega),
          phase(dynamics.excitation().phase),
          friction(dynamics.friction().enabled),
          frictionScale(2.0 * dynamics.friction().mu / M_PI),
          eta(dynamics.friction().eta) {
        if (n < 3) return;
        alpha = aL[1];
        beta = bL[1];
        gamma = gL[1];
        uniformInterior = true;
        for (std::size_t i = 1; i + 1 < n && uniformInterior; ++i) {
            uniformInterior = aL[i] == alpha && aR[i] == alpha && bL[i] == beta && bR[i] == beta &&
                              gL[i] == gamma && gR[i] == gamma;
        }
    }
    ChainKernel() = default;

    // y = [X_1..X_n, V_1..V_n], f = dy/dτ; y and f do not alias.
    template <std::size_t N>
    void rhs(const double* __restrict y, double* __restrict f, double tau) const {
        const double psi = Omega * tau + phase;
        rhsWithExciter<N>(y, f, a0 * std::cos(psi), -a0 * Omega * std::sin(psi));
    }

    // X_0, X_0' at the times t + c_s h, s < count, from one sincos at t: the offsets Ω c_s h
    // are small (|Ω h| ≤ π/2 for steps of at most T/4), so their sin/cos are short Taylor
    // polynomials (truncation < 1e-18, degree by |Ω h|) and angle addition does the rest (a few
    // ulp). The phase's sincos is fastmath's, as in the SIMD lanes (bit-identical to them).
    void exciterAt(double t, double h, const double* c, int count, double* xe, double* ve) const {
        double S, C;
        exciterPhase(t, S, C);
        exciterOffsets(h, c, count, C, S, xe, ve);
    }
    // exciterAt in two parts: sin, cos of the phase Ω t + φ at the step's start, then the stage
    // offsets from them (a stepper adds its dense-output stages later from the same phase).
    void exciterPhase(double t, double& S, double& C) const {
        fastmath::sinCos(Omega * t + phase, S, C);
    }
    void exciterOffsets(double h, const double* c, int count, double C, double S, double* xe,
                        double* ve) const {
        const double w = Omega * h;
        if (std::fabs(w) <= kTaylorMaxOffset) {
            switch (static_cast<int>(taylorTop(w))) {
                case 7:
                    return offsets<7>(w, c, count, C, S, xe, ve);
                case 9:
                    return offsets<9>(w, c, count, C, S, xe, ve);
                case 11:
                    return offsets<11>(w, c, count, C, S, xe, ve);
                case 13:
                    return offsets<13>(w, c, count, C, S, xe, ve);
                case 15:
                    return offsets<15>(w, c, count, C, S, xe, ve);
                case 17:
                    return offsets<17>(w, c, count, C, S, xe, ve);
                case 19:
                    return offsets<19>(w, c, count, C, S, xe, ve);
                default:
                    return offsets<21>(w, c, count, C, S, xe, ve);
            }
        }
        for (int s = 0; s < count; ++s) {
            const double d = w * c[s];
            const double sd = std::sin(d), cd = std::cos(d);
            xe[s] = a0 * (C * cd - S * sd);
            ve[s] = -a0 * Omega * (S * cd + C * sd);
        }
    }

    // exciterAt's offsets with sin up to d^Top, cos up to d^(Top+1): one offset per SIMD lane,
    // the Horner steps unrolled (the lanes' sums, dop853_lanes_group.hpp, are the same).
    template <int Top>
    void offsets(double w, const double* c, int count, double C, double S, double* xe,
                 double* ve) const {
        CHAINLAB_KERNEL_SIMD
        for (int s = 0; s < count; ++s) {
            const double d = w * c[s];
            const double z = d * d;
            double ps = kTaylor.t[Top], pc = kTaylor.t[Top + 1];
            taylorHorner<Top - 2>(z, ps, pc);
            pc = kTaylor.t[2] + z * pc;
            const double sd = d + d * z * ps;
            const double cd = 1.0 + z * pc;
            xe[s] = a0 * (C * cd - S * sd);
            ve[s] = -a0 * Omega * (S * cd + C * sd);
        }
    }

    // Inlined into every stage of the steppers (a call per stage costs as much as n = 3's
    // arithmetic).
    template <std::size_t N>
    inline __attribute__((always_inline)) void rhsWithExciter(const double* __restrict y,
                                                              double* __restrict f, double xe,
                                                              double ve) const {
        const std::size_t m = N > 0 ? N : n;
        rhsParts<N, true>(y, y + m, f, f + m, xe, ve);
    }
    // The second half of the right-hand side, A = V' (X, V of the n oscillators apart).
    template <std::size_t N>
    inline __attribute__((always_inline)) void accelerations(const double* __restrict X,
                                                             const double* __restrict V,
                                                             double* __restrict A, double xe,
                                                             double ve) const {
        rhsParts<N, false>(X, V, nullptr, A, xe, ve);
    }
    // dX = V (if Velocities) and dV = V'.
    template <std::size_t N, bool Velocities>
    inline __attribute__((always_inline)) void rhsParts(const double* __restrict X,
                                                        const double* __restrict V,
                                                        double* __restrict dX,
                                                        double* __restrict dV, double xe,
                                                        double ve) const {
        const std::size_t m = N > 0 ? N : n;
        if constexpr (Velocities) {
            for (std::size_t i = 0; i < m; ++i) dX[i] = V[i];
        } else {
            static_cast<void>(dX);
        }
        if (m == 1) {
            const double dl = X[0] - xe;
            dV[0] = -aL[0] * dl - bL[0] * dl * dl * dl - gL[0] * (V[0] - ve);
        } else {
            {
                const double dl = X[0] - xe, dr = X[1] - X[0];
                dV[0] = -aL[0] * dl + aR[0] * dr - bL[0] * dl * dl * dl + bR[0] * dr * dr * dr -
                        gL[0] * (V[0] - ve) + gR[0] * (V[1] - V[0]);
            }
            if (uniformInterior) {
                const double a = alpha, b = beta, g = gamma;
                for (std::size_t i = 1; i + 1 < m; ++i) {
                    const double dl = X[i] - X[i - 1], dr = X[i + 1] - X[i];
                    dV[i] = -a * dl + a * dr - b * dl * dl * dl + b * dr * dr * dr -
                            g * (V[i] - V[i - 1]) + g * (V[i + 1] - V[i]);
                }
            } else {
                for (std::size_t i = 1; i + 1 < m; ++i) {
                    const double dl = X[i] - X[i - 1], dr = X[i + 1] - X[i];
                    dV[i] = -aL[i] * dl + aR[i] * dr - bL[i] * dl * dl * dl + bR[i] * dr * dr * dr -
                            gL[i] * (V[i] - V[i - 1]) + gR[i] * (V[i + 1] - V[i]);
                }
            }
            const std::size_t k = m - 1;  // no right link
            const double dl = X[k] - X[k - 1];
            dV[k] = -aL[k] * dl - bL[k] * dl * dl * dl - gL[k] * (V[k] - V[k - 1]);
        }
        if (friction) {
            for (std::size_t i = 0; i < m; ++i) dV[i] -= frictionScale * std::atan(eta * V[i]);
        }
    }

    // accelerations for the oscillators lo ≤ i < hi only: X[j], V[j], A[j] are those of
    // oscillator lo + j, X[−1], V[−1] are read if lo > 0 and X[hi − lo], V[hi − lo] if hi < n.
    // Each A_i by the same operations as rhsParts, so blocks of any size give its values.
    inline __attribute__((always_inline)) void accelerationsRange(const double* __restrict X,
                                                                  const double* __restrict V,
                                                                  double* __restrict A,
                                                                  std::size_t lo, std::size_t hi,
                                                                  double xe, double ve) const {
        if (n == 1) {
            const double dl = X[0] - xe;
            A[0] = -aL[0] * dl - bL[0] * dl * dl * dl - gL[0] * (V[0] - ve);
        } else {
            std::size_t i = lo;
            if (i == 0) {
                const double dl = X[0] - xe, dr = X[1] - X[0];
                A[0] = -aL[0] * dl + aR[0] * dr - bL[0] * dl * dl * dl + bR[0] * dr * dr * dr -
                       gL[0] * (V[0] - ve) + gR[0] * (V[1] - V[0]);
                ++i;
            }
            // j: the offset from lo (signed: X[−1] is oscillator lo − 1).
            const auto first = static_cast<std::ptrdiff_t>(i - lo);
            const auto end = static_cast<std::ptrdiff_t>((hi < n ? hi : n - 1) - lo);
            if (uniformInterior) {
                const double al = alpha, be = beta, ga = gamma;
                for (std::ptrdiff_t j = first; j < end; ++j) {
                    const double dl = X[j] - X[j - 1], dr = X[j + 1] - X[j];
                    A[j] = -al * dl + al * dr - be * dl * dl * dl + be * dr * dr * dr -
                           ga * (V[j] - V[j - 1]) + ga * (V[j + 1] - V[j]);
                }
            } else {
                const double *cL = aL + lo, *cR = aR + lo, *dL = bL + lo, *dR = bR + lo,
                             *eL = gL + lo, *eR = gR + lo;
                for (std::ptrdiff_t j = first; j < end; ++j) {
                    const double dl = X[j] - X[j - 1], dr = X[j + 1] - X[j];
                    A[j] = -cL[j] * dl + cR[j] * dr - dL[j] * dl * dl * dl + dR[j] * dr * dr * dr -
                           eL[j] * (V[j] - V[j - 1]) + eR[j] * (V[j + 1] - V[j]);
                }
            }
            if (hi == n) {
                const auto j = static_cast<std::ptrdiff_t>(n - 1 - lo);  // no right link
                const double dl = X[j] - X[j - 1];
                const std::size_t k = n - 1;
                A[j] = -aL[k] * dl - bL[k] * dl * dl * dl - gL[k] * (V[j] - V[j - 1]);
            }
        }
        if (friction) {
            for (std::size_t j = 0; j < hi - lo; ++j) A[j] -= frictionScale * std::atan(eta * V[j]);
        }
    }

    // The lower blocks of J = [[0, I], [A, B]]: A (∂V'/∂X) and B (∂V'/∂V) are tridiagonal,
    // stored as sub/diag/super diagonals of length n (sub[0], super[n-1] unused = 0), and the
    // only explicit time dependence ∂V_1'/∂τ through X_0, X_0'.
    void jacobian(const double* y, double tau, double* aSub, double* aDiag, double* aSup,
                  double* bSub, double* bDiag, double* bSup, double& dV1dt) const {
        const double* X = y;
        const double* V = y + n;
        const double psi = Omega * tau + phase;
        const double xe = a0 * std::cos(psi);
        for (std::size_t i = 0; i < n; ++i) {
            const bool last = i + 1 == n;
            const double dl = X[i] - (i == 0 ? xe : X[i - 1]);
            const double dr = last ? 0.0 : X[i + 1] - X[i];
            const double kl = aL[i] + 3.0 * bL[i] * dl * dl;
            const double kr = aR[i] + 3.0 * bR[i] * dr * dr;
            aSub[i] = i > 0 ? kl : 0.0;
            aDiag[i] = -kl - kr;
            aSup[i] = last ? 0.0 : kr;
            double dv = -gL[i] - gR[i];
            if (friction) {
                const double ev = eta * V[i];
                dv -= frictionScale * eta / (1.0 + ev * ev);
            }
            bSub[i] = i > 0 ? gL[i] : 0.0;
            bDiag[i] = dv;
            bSup[i] = last ? 0.0 : gR[i];
        }
        const double ve = -a0 * Omega * std::sin(psi);
        const double ae = -Omega * Omega * xe;
        const double dl = X[0] - xe;
        dV1dt = (aL[0] + 3.0 * bL[0] * dl * dl) * ve + gL[0] * ae;
    }
};

}  // namespace chainlab::detail

#undef CHAINLAB_KERNEL_SIMD
