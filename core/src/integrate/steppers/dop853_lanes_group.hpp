// Internal to dop853_lanes.cpp: the numerics of one lane group, kLanes cells of n oscillators.
// Every quantity is an array [..][kLanes] and the loops over the lanes are independent, so the
// compiler vectorises them for the ISA of the function they are inlined into (the clones of
// dop853_lanes.cpp). The stage combinations, the 8th-order solution, the error norms, the step
// control and the dense output are Dop853Dense's expressions in the same order (the zeros of the
// tableau drop out at compile time, as they are skipped there) and the right-hand side is
// ChainKernel's, with the same inline elementary functions (fast_math.hpp: the exciter's phase
// by fastmath::sinCos, the step factors by dop853::piFactor), so every lane computes the scalar
// stepper's numbers bit for bit.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>

#include "integrate/steppers/chain_kernel.hpp"
#include "integrate/steppers/dop853.hpp"
#include "integrate/steppers/dop853_lanes.hpp"
#include "integrate/steppers/fast_math.hpp"

#define CHAINLAB_LANE_INLINE inline __attribute__((always_inline))
// The loops over the lanes: independent by construction, vectorised whatever the cost model.
#define CHAINLAB_LANES _Pragma("omp simd") for (int l = 0; l < L; ++l)

namespace chainlab::detail::lanes {

using T = Dop853Tableau;
constexpr int L = kLanes;
template <int N>
struct LaneGroup {
    static constexpr int M = 2 * N;
    using Block = double[M][L];

    alignas(64) double x[M][L], xOld[M][L], xn[M][L];
    alignas(64) double k[16][M][L];
    alignas(64) double cont[7][M][L];
    alignas(64) double aL[N][L], aR[N][L], bL[N][L], bR[N][L], gL[N][L], gR[N][L];
    alignas(64) double a0[L], Om[L], ph[L], atol[L], rtol[L], maxStep[L];
    alignas(64) double t[L], h[L], hs[L], tOld[L], lastStep[L];
    alignas(64) double xe[16][L], ve[16][L];
    alignas(64) double phaseCos[L], phaseSin[L];  // of Ω t + φ at the t of the last try
    alignas(64) double err5[L], err3[L];
    alignas(64) double piLogDivisor[L];  // log2 (err_old^β safe) of the PI control
    // Lane flags as 0/1 doubles (vectorise as masks): a cell in the lane, last try rejected,
    // this try accepted, the lane failed, dense output needed.
    alignas(64) double busy[L], rejected[L], accepted[L], failed[L], dense[L];
    alignas(64) double nextSampleTau[L];  // +inf: no more samples
    alignas(64) double tauEnd[L];         // the cell's τ_end
    // The lanes' tries and accepted steps since the driver last took them into its counts.
    alignas(64) double tries[L], accepts[L];
    // The flags of the last try as bit masks (bit l: lane l), so that the driver visits only
    // the lanes that need it, without a branch and a reload per lane: accepted, failed, dense
    // output needed, past τ_end.
    std::uint32_t acceptedMask = 0, failedMask = 0, denseMask = 0, endedMask = 0;

    // ChainKernel::rhsWithExciter, lane by lane.
    CHAINLAB_LANE_INLINE void rhs(const Block& Y, Block& F, const double* xs, const double* vs) {
        for (int i = 0; i < N; ++i) CHAINLAB_LANES F[i][l] = Y[N + i][l];
        if constexpr (N == 1) {
            CHAINLAB_LANES {
                const double dl = Y[0][l] - xs[l];
                F[1][l] = -aL[0][l] * dl - bL[0][l] * dl * dl * dl - gL[0][l] * (Y[1][l] - vs[l]);
            }
        } else {
            CHAINLAB_LANES {
                const double dl = Y[0][l] - xs[l], dr = Y[1][l] - Y[0][l];
                F[N][l] = -aL[0][l] * dl + aR[0][l] * dr - bL[0][l] * dl * dl * dl +
                          bR[0][l] * dr * dr * dr - gL[0][l] * (Y[N][l] - vs[l]) +
                          gR[0][l] * (Y[N + 1][l] - Y[N][l]);
            }
            for (int i = 1; i + 1 < N; ++i) {
                CHAINLAB_LANES {
                    const double dl = Y[i][l] - Y[i - 1][l], dr = Y[i + 1][l] - Y[i][l];
                    F[N + i][l] = -aL[i][l] * dl + aR[i][l] * dr - bL[i][l] * dl * dl * dl +
                                  bR[i][l] * dr * dr * dr -
                                  gL[i][l] * (Y[N + i][l] - Y[N + i - 1][l]) +
                                  gR[i][l] * (Y[N + i + 1][l] - Y[N + i][l]);
                }
            }
            constexpr int q = N - 1;
            CHAINLAB_LANES {
                const double dl = Y[q][l] - Y[q - 1][l];
                F[N + q][l] = -aL[q][l] * dl - bL[q][l] * dl * dl * dl -
                              gL[q][l] * (Y[N + q][l] - Y[N + q - 1][l]);
            }
        }
    }

    // The phase of ChainKernel::exciterAt at the t of this try, for every lane.
    CHAINLAB_LANE_INLINE void exciterPhase() {
        CHAINLAB_LANES fastmath::sinCosReduced(Om[l] * t[l] + ph[l], phaseSin[l], phaseCos[l]);
        for (int l = 0; l < L; ++l) {  // fastmath::sinCos's libm range (never in practice)
            const double psi = Om[l] * t[l] + ph[l];
            if (!(std::fabs(psi) <= fastmath::kSinCosLimit)) {
                phaseSin[l] = std::sin(psi);
                phaseCos[l] = std::cos(psi);
            }
        }
    }

    // ps ← t_q + z ps, pc ← t_{q+1} + z pc for q = Q, Q − 2, ..., 3 (ChainKernel::exciterAt's
    // Horner loops), with the lane's coefficients cs, cc: zeros above the lane's own top keep the
    // sums at +0 until its top coefficient, so the lane computes exactly the sum that starts
    // there, as the scalar loop does.
    template <int Q>
    static CHAINLAB_LANE_INLINE void horner(double z, const double (*cs)[L], const double (*cc)[L],
                                            int l, double& ps, double& pc) {
        if constexpr (Q >= 3) {
            ps = cs[(Q - 3) / 2][l] + z * ps;
            pc = cc[(Q - 3) / 2][l] + z * pc;
            horner<Q - 2>(z, cs, cc, l, ps, pc);
        }
    }
    template <int Q>
    CHAINLAB_LANE_INLINE void offsets(int from, int to, const double* w, const double* top) {
        alignas(64) double cs[10][L], cc[10][L];  // t_q and t_{q+1} for q = 3, 5, ..., 21
        for (int j = 0; j < 10; ++j) {
            const double q = 3.0 + 2.0 * j;
            const double ts = kTaylor.t[3 + 2 * j], tc = kTaylor.t[4 + 2 * j];
            CHAINLAB_LANES {
                cs[j][l] = q <= top[l] ? ts : 0.0;
                cc[j][l] = q <= top[l] ? tc : 0.0;
            }
        }
        for (int s = from; s < to; ++s) {
            CHAINLAB_LANES {
                const double C = phaseCos[l], S = phaseSin[l];
                const double d = w[l] * T::c[s];
                const double z = d * d;
                double ps = 0.0, pc = 0.0;
                horner<Q>(z, cs, cc, l, ps, pc);
                pc = kTaylor.t[2] + z * pc;
                const double sd = d + d * z * ps;
                const double cd = 1.0 + z * pc;
                xe[s][l] = a0[l] * (C * cd - S * sd);
                ve[s][l] = -a0[l] * Om[l] * (S * cd + C * sd);
            }
        }
    }

    // ChainKernel::exciterAt's X_0, X_0' for the stages from ≤ s < to of every lane, step hh,
    // from the phase of exciterPhase; the Horner sums as long as the highest degree of the lanes.
    CHAINLAB_LANE_INLINE void exciterOffsets(int from, int to, const double* hh) {
        alignas(64) double w[L], top[L];
        CHAINLAB_LANES {
            w[l] = Om[l] * hh[l];
            top[l] = taylorTop(w[l]);
        }
        double kmax = 7.0;
        for (int l = 0; l < L; ++l) kmax = kmax < top[l] ? top[l] : kmax;
        switch (static_cast<int>(kmax)) {
            case 7:
                offsets<7>(from, to, w, top);
                break;
            case 9:
                offsets<9>(from, to, w, top);
                break;
            case 11:
                offsets<11>(from, to, w, top);
                break;
            case 13:
                offsets<13>(from, to, w, top);
                break;
            case 15:
                offsets<15>(from, to, w, top);
                break;
            case 17:
                offsets<17>(from, to, w, top);
                break;
            case 19:
                offsets<19>(from, to, w, top);
                break;
            default:
                offsets<21>(from, to, w, top);
                break;
        }
        for (int l = 0; l < L; ++l) {
            if (std::fabs(w[l]) <= kTaylorMaxOffset) continue;  // beyond T/4: libm, as there
            for (int s = from; s < to; ++s) {
                const double C = phaseCos[l], S = phaseSin[l];
                const double d = w[l] * T::c[s];
                const double sd = std::sin(d), cd = std::cos(d);
                xe[s][l] = a0[l] * (C * cd - S * sd);
                ve[s][l] = -a0[l] * Om[l] * (S * cd + C * sd);
            }
        }
    }

    // The stages of a try: 1..11 and 12 (c_12 = c_11 = 1: the same values); the dense output's
    // 13..15 only in prepareDense. Stage 0 is FSAL's f(t_old).
    CHAINLAB_LANE_INLINE void exciter() {
        exciterPhase();
        exciterOffsets(1, 12, hs);
        CHAINLAB_LANES {
            xe[12][l] = xe[11][l];
            ve[12][l] = ve[11][l];
        }
    }

    // sum += Σ_{J ≤ j < Row} a_{Row,j} K_j[i], the zeros dropped at compile time.
    template <int Row, int J>
    CHAINLAB_LANE_INLINE void addTerms(double (&sum)[L], const Block* const* kp, int i) {
        if constexpr (J < Row) {
            if constexpr (T::a[Row][J] != 0.0) {
                constexpr double aj = T::a[Row][J];
                const double* kj = (*kp[J])[i];
                CHAINLAB_LANES sum[l] += aj * kj[l];
            }
            addTerms<Row, J + 1>(sum, kp, i);
        }
    }

    // Stage Row of the tableau from base with step hh: y = base + hh Σ a K, then f(y). y is a
    // local, not a member, and its loop unrolled, so that it stays in registers from its sums
    // into the right-hand side (a member's stores and reloads cost as much as the sums' loads).
    template <int Row>
    CHAINLAB_LANE_INLINE void stage(const Block& base, const double* hh, const Block* const* kp) {
        alignas(64) double y[M][L];
#pragma GCC unroll 8
        for (int i = 0; i < M; ++i) {
            alignas(64) double sum[L];
            CHAINLAB_LANES sum[l] = 0.0;
            addTerms<Row, 0>(sum, kp, i);
            CHAINLAB_LANES y[i][l] = base[i][l] + hh[l] * sum[l];
        }
        rhs(y, k[Row], xe[Row], ve[Row]);
    }
    template <int... S>
    CHAINLAB_LANE_INLINE void stages(const Block* const* kp, std::integer_sequence<int, S...>) {
        (stage<S + 1>(x, hs, kp), ...);
    }

    template <int J>
    CHAINLAB_LANE_INLINE void addSolution(double (&b)[L], double (&e)[L], int i) {
        if constexpr (J < 12) {
            if constexpr (T::a[12][J] != 0.0) {
                constexpr double bj = T::a[12][J];
                CHAINLAB_LANES b[l] += bj * k[J][i][l];
            }
            if constexpr (T::e5[J] != 0.0) {
                constexpr double ej = T::e5[J];
                CHAINLAB_LANES e[l] += ej * k[J][i][l];
            }
            addSolution<J + 1>(b, e, i);
        }
    }

    // One try of every lane: stages 2..12, the 8th-order solution into xn, the error norms and
    // Dop853Dense::do_step's decision (accepted, next step size, underflow = failure).
    CHAINLAB_LANE_INLINE void tryStep() {
        CHAINLAB_LANES hs[l] = maxStep[l] > 0.0 && h[l] > maxStep[l] ? maxStep[l] : h[l];
        exciter();
        const Block* kp[16];
        for (int j = 0; j < 16; ++j) kp[j] = &k[j];
        stages(kp, std::make_integer_sequence<int, T::kStages - 1>{});
        CHAINLAB_LANES err5[l] = err3[l] = 0.0;
        for (int i = 0; i < M; ++i) {
            alignas(64) double b[L], e[L];
            CHAINLAB_LANES b[l] = e[l] = 0.0;
            addSolution<0>(b, e, i);
            CHAINLAB_LANES {
                const double e3 =
                    b[l] - T::bhh1 * k[0][i][l] - T::bhh9 * k[8][i][l] - T::bhh12 * k[11][i][l];
                const double xv = x[i][l] + hs[l] * b[l];
                xn[i][l] = xv;
                const double ax = std::fabs(x[i][l]), an = std::fabs(xv);
                const double sk = atol[l] + rtol[l] * (ax < an ? an : ax);
                const double q5 = (e[l] / sk) * (e[l] / sk), q3 = (e3 / sk) * (e3 / sk);
                err5[l] = err5[l] < q5 ? q5 : err5[l];
                err3[l] = err3[l] < q3 ? q3 : err3[l];
            }
        }
        alignas(64) double errv[L], logv[L];
        CHAINLAB_LANES {
            double deno = err5[l] + 0.01 * err3[l];
            deno = deno <= 0.0 ? 1.0 : deno;
            const double err = std::fabs(hs[l]) * err5[l] / std::sqrt(deno);
            errv[l] = err;
            logv[l] = fastmath::log2Approx(err);  // Dop853Dense's PI control
        }
        CHAINLAB_LANES {
            const double hh = hs[l], err = errv[l], logErr = logv[l];
            const bool finite = err < HUGE_VAL;  // false for inf and NaN
            double hAccept = hh / dop853::piFactor(logErr, piLogDivisor[l]);
            hAccept = rejected[l] != 0.0 && hh < hAccept ? hh : hAccept;
            const double hReject = finite ? hh / dop853::piRejectFactor(logErr) : 0.1 * hh;
            const bool ok = finite && err <= 1.0 && busy[l] != 0.0;
            piLogDivisor[l] = ok ? dop853::piLogDivisor(logErr) : piLogDivisor[l];
            const double hNext = ok ? hAccept : hReject;
            const double at = std::fabs(t[l]);
            const bool under = !ok && std::fabs(hNext) < 1e-14 * (1.0 < at ? at : 1.0);
            h[l] = busy[l] != 0.0 ? hNext : h[l];
            rejected[l] = ok ? 0.0 : 1.0;
            accepted[l] = ok ? 1.0 : 0.0;
            failed[l] = busy[l] != 0.0 && under ? 1.0 : 0.0;
            tries[l] += busy[l];
        }
        acceptedMask = maskOf(accepted);
        failedMask = maskOf(failed);
    }

    static CHAINLAB_LANE_INLINE std::uint32_t maskOf(const double* flags) {
        std::uint32_t mask = 0;
        _Pragma("omp simd reduction(| : mask)") for (int l = 0; l < L; ++l) {
            mask |= flags[l] != 0.0 ? std::uint32_t{1} << l : std::uint32_t{0};
        }
        return mask;
    }

    // The FSAL stage of the accepted lanes, x_old ← x ← x_new, k_1 ↔ k_13; then the checks of
    // sampleOnGrid (non-finite state, step underflow: failure) and whether the step holds a
    // sample (dense output needed; τ_end is a step of its own, dop853_lanes.cpp).
    CHAINLAB_LANE_INLINE void acceptStep() {
        rhs(xn, k[12], xe[12], ve[12]);
        alignas(64) double bad[L], ended[L];
        CHAINLAB_LANES bad[l] = 0.0;
        for (int i = 0; i < M; ++i) {
            CHAINLAB_LANES {
                const bool a = accepted[l] != 0.0;
                const double xo = x[i][l], xv = xn[i][l], k0 = k[0][i][l], k12 = k[12][i][l];
                xOld[i][l] = a ? xo : xOld[i][l];
                x[i][l] = a ? xv : xo;
                k[0][i][l] = a ? k12 : k0;
                k[12][i][l] = a ? k0 : k12;
                bad[l] = std::fabs(xv) < HUGE_VAL ? bad[l] : 1.0;
            }
        }
        CHAINLAB_LANES {
            const bool a = accepted[l] != 0.0;
            const double t0 = t[l], tn = t0 + hs[l];
            tOld[l] = a ? t0 : tOld[l];
            t[l] = a ? tn : t0;
            lastStep[l] = a ? hs[l] : lastStep[l];
            const double at = std::fabs(tn);
            const bool tiny = h[l] < 1e-13 * (1.0 < at ? at : 1.0);
            failed[l] = a && (bad[l] != 0.0 || tiny) ? 1.0 : failed[l];
            dense[l] = a && nextSampleTau[l] <= tn ? 1.0 : 0.0;
            accepts[l] += a ? 1.0 : 0.0;
            ended[l] = a && tn >= tauEnd[l] ? 1.0 : 0.0;
        }
        failedMask = maskOf(failed);
        denseMask = maskOf(dense);
        endedMask = maskOf(ended);
    }

    template <int R, int J>
    CHAINLAB_LANE_INLINE void addDense(double (&sum)[L], const Block* const* kp, int i) {
        if constexpr (J < 16) {
            if constexpr (T::d[R][J] != 0.0) {
                constexpr double dj = T::d[R][J];
                const double* kj = (*kp[J])[i];
                CHAINLAB_LANES sum[l] += lastStep[l] * dj * kj[l];
            }
            addDense<R, J + 1>(sum, kp, i);
        }
    }
    template <int R, int C>
    CHAINLAB_LANE_INLINE void denseRow(const Block* const* kp) {
        for (int i = 0; i < C; ++i) {
            alignas(64) double sum[L];
            CHAINLAB_LANES sum[l] = 0.0;
            addDense<R, 0>(sum, kp, i);
            CHAINLAB_LANES cont[3 + R][i][l] = sum[l];
        }
    }

    // Dop853Dense::prepareWith for every lane (after acceptStep: k[12] = f(t_old), k[0] =
    // f(t_new), the reverse of the tableau's order), the coefficients of components i < C only
    // (C = N: the positions, all the window's samples take; M: the whole state).
    template <int C>
    CHAINLAB_LANE_INLINE void prepareDense() {
        const Block* kp[16];
        for (int j = 0; j < 16; ++j) kp[j] = &k[j];
        kp[0] = &k[12];
        kp[12] = &k[0];
        exciterOffsets(13, 16, lastStep);  // the phase is still the accepted try's, at t_old
        stage<13>(xOld, lastStep, kp);
        stage<14>(xOld, lastStep, kp);
        stage<15>(xOld, lastStep, kp);
        for (int i = 0; i < C; ++i) {
            CHAINLAB_LANES {
                const double hh = lastStep[l];
                const double dy = x[i][l] - xOld[i][l];
                const double bspl = hh * k[12][i][l] - dy;
                cont[0][i][l] = dy;
                cont[1][i][l] = bspl;
                cont[2][i][l] = dy - hh * k[0][i][l] - bspl;
            }
        }
        denseRow<0, C>(kp);
        denseRow<1, C>(kp);
        denseRow<2, C>(kp);
        denseRow<3, C>(kp);
    }

    // Dop853Dense::calc_state for lane l (scalar): components 0 ≤ i < count (N: the positions,
    // all the window takes).
    void stateAt(int l, double tau, double* out, int count = M) const {
        const double s = (tau - tOld[l]) / lastStep[l];
        const double s1 = 1.0 - s;
        for (int i = 0; i < count; ++i) {
            const double* c[7];
            for (int r = 0; r < 7; ++r) c[r] = &cont[r][i][l];
            out[i] =
                xOld[i][l] +
                s * (*c[0] +
                     s1 * (*c[1] +
                           s * (*c[2] + s1 * (*c[3] + s * (*c[4] + s1 * (*c[5] + s * *c[6]))))));
        }
    }
};

}  // namespace chainlab::detail::lanes
