// Internal: the Dormand–Prince 8(5,3) pair of Hairer's DOP853 (Hairer, Nørsett, Wanner,
// "Solving ODEs I", §II.10) with its 7th-order dense output, as an odeint dense-output stepper
// (stepper_category dense_output_stepper_tag: initialize, do_step(system), calc_state,
// current_state/time/time_step), so odeint's integrate_* functions and ChainLab's grid sampler
// drive it like odeint's own. 12 evaluations per accepted step (FSAL); the 3 extra stages of the
// dense output are computed only for steps in which a sample is taken. The step control is
// DOP853's (the 5th-order estimate weighted against the 3rd-order one) in the max norm over
// components, as GSL's, not Hairer's RMS norm: for n = 1000 the RMS norm lets the error per
// component grow by up to sqrt(2n).
// M > 0 fixes the state size at compile time (loops unroll for n = 3), M = 0 takes it from x0.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <boost/numeric/odeint/stepper/stepper_categories.hpp>

#include "integrate/steppers/fast_math.hpp"

// The loops over components: vectorised also at -O2, whose cost model would keep them scalar
// (needs OpenMP's simd directive: -fopenmp or -fopenmp-simd, as chainlab_core is built). Only
// independent per-component operations and max-reductions (exact in any order) are in them.
#if defined(_OPENMP)
#define CHAINLAB_SIMD _Pragma("omp simd")
#define CHAINLAB_SIMD_ERRORS _Pragma("omp simd reduction(max : e5max, e3max)")
#else
#define CHAINLAB_SIMD
#define CHAINLAB_SIMD_ERRORS
#endif
// A try's stages inlined whole, and (GCC) no libc calls made of its short copy loops: GCC's
// loop-pattern replacement would turn a run-time n's dX = V copy into a memcpy per stage.
#if defined(__GNUC__) && !defined(__clang__)
#define CHAINLAB_FLAT_STAGES __attribute__((flatten, optimize("no-tree-loop-distribute-patterns")))
#else
#define CHAINLAB_FLAT_STAGES __attribute__((flatten))
#endif

namespace chainlab::detail {

struct Dop853Tableau {
    static constexpr int kStages = 12;
    static constexpr double c[16] = {0.0,
                                     0.526001519587677318785587544488e-01,
                                     0.789002279381515978178381316732e-01,
                                     0.118350341907227396726757197510,
                                     0.281649658092772603273242802490,
                                     0.333333333333333333333333333333,
                                     0.25,
                                     0.307692307692307692307692307692,
                                     0.651282051282051282051282051282,
                                     0.6,
                                     0.857142857142857142857142857142,
                                     1.0,
                                     1.0,
                                     0.1,
                                     0.2,
                                     0.777777777777777777777777777778};
    // Rows 1..15 of the (extended) Butcher matrix; row 12 is the 8th-order solution b.
    static constexpr double a[16][16] = {
        {},
        {5.26001519587677318785587544488e-2},
        {1.97250569845378994544595329183e-2, 5.91751709536136983633785987549e-2},
        {2.95875854768068491816892993775e-2, 0.0, 8.87627564304205475450678981324e-2},
        {2.41365134159266685502369798665e-1, 0.0, -8.84549479328286085344864962717e-1,
         9.24834003261792003115737966543e-1},
        {3.7037037037037037037037037037e-2, 0.0, 0.0, 1.70828608729473871279604482173e-1,
         1.25467687566822425016691814123e-1},
        {3.7109375e-2, 0.0, 0.0, 1.70252211019544039314978060272e-1,
         6.02165389804559606850219397283e-2, -1.7578125e-2},
        {3.70920001185047927108779319836e-2, 0.0, 0.0, 1.70383925712239993810214054705e-1,
         1.07262030446373284651809199168e-1, -1.53194377486244017527936158236e-2,
         8.27378916381402288758473766002e-3},
        {6.24110958716075717114429577812e-1, 0.0, 0.0, -3.36089262944694129406857109825,
         -8.68219346841726006818189891453e-1, 2.75920996994467083049415600797e1,
         2.01540675504778934086186788979e1, -4.34898841810699588477366255144e1},
        {4.77662536438264365890433908527e-1, 0.0, 0.0, -2.48811461997166764192642586468,
         -5.90290826836842996371446475743e-1, 2.12300514481811942347288949897e1,
         1.52792336328824235832596922938e1, -3.32882109689848629194453265587e1,
         -2.03312017085086261358222928593e-2},
        {-9.3714243008598732571704021658e-1, 0.0, 0.0, 5.18637242884406370830023853209,
         1.09143734899672957818500254654, -8.14978701074692612513997267357,
         -1.85200656599969598641566180701e1, 2.27394870993505042818970056734e1,
         2.49360555267965238987089396762, -3.0467644718982195003823669022},
        {2.27331014751653820792359768449, 0.0, 0.0, -1.05344954667372501984066689879e1,
         -2.00087205822486249909675718444, -1.79589318631187989172765950534e1,
         2.79488845294199600508499808837e1, -2.85899827713502369474065508674,
         -8.87285693353062954433549289258, 1.23605671757943030647266201528e1,
         6.43392746015763530355970484046e-1},
        {5.42937341165687622380535766363e-2, 0.0, 0.0, 0.0, 0.0, 4.45031289275240888144113950566,
         1.89151789931450038304281599044, -5.8012039600105847814672114227,
         3.1116436695781989440891606237e-1, -1.52160949662516078556178806805e-1,
         2.01365400804030348374776537501e-1, 4.47106157277725905176885569043e-2},
        {5.61675022830479523392909219681e-2, 0.0, 0.0, 0.0, 0.0, 0.0,
         2.53500210216624811088794765333e-1, -2.46239037470802489917441475441e-1,
         -1.24191423263816360469010140626e-1, 1.5329179827876569731206322685e-1,
         8.20105229563468988491666602057e-3, 7.56789766054569976138603589584e-3, -8.298e-3},
        {3.18346481635021405060768473261e-2, 0.0, 0.0, 0.0, 0.0, 2.83009096723667755288322961402e-2,
         5.35419883074385676223797384372e-2, -5.49237485713909884646569340306e-2, 0.0, 0.0,
         -1.08347328697249322858509316994e-4, 3.82571090835658412954920192323e-4,
         -3.40465008687404560802977114492e-4, 1.41312443674632500278074618366e-1},
        {-4.28896301583791923408573538692e-1, 0.0, 0.0, 0.0, 0.0, -4.69762141536116384314449447206,
         7.68342119606259904184240953878, 4.06898981839711007970213554331,
         3.56727187455281109270669543021e-1, 0.0, 0.0, 0.0, -1.39902416515901462129418009734e-3,
         2.9475147891527723389556272149, -9.15095847217987001081870187138}};
    // b − b̂ of the 3rd-order estimate (non-zero entries at stages 1, 9, 12).
    static constexpr double bhh1 = 0.244094488188976377952755905512;
    static constexpr double bhh9 = 0.733846688281611857341361741547;
    static constexpr double bhh12 = 0.220588235294117647058823529412e-1;
    static constexpr double e5[12] = {0.1312004499419488073250102996e-1,
                                      0.0,
                                      0.0,
                                      0.0,
                                      0.0,
                                      -0.1225156446376204440720569753e1,
                                      -0.4957589496572501915214079952,
                                      0.1664377182454986536961530415e1,
                                      -0.3503288487499736816886487290,
                                      0.3341791187130174790297318841,
                                      0.8192320648511571246570742613e-1,
                                      -0.2235530786388629525884427845e-1};
    // Dense output: the 4 higher coefficients of the continuous extension, over stages 1..16.
    static constexpr double d[4][16] = {
        {-0.84289382761090128651353491142e1, 0.0, 0.0, 0.0, 0.0, 0.56671495351937776962531783590,
         -0.30689499459498916912797304727e1, 0.23846676565120698287728149680e1,
         0.21170345824450282767155149946e1, -0.87139158377797299206789907490,
         0.22404374302607882758541771650e1, 0.63157877876946881815570249290,
         -0.88990336451333310820698117400e-1, 0.18148505520854727256656404962e2,
         -0.91946323924783554000451984436e1, -0.44360363875948939664310572000e1},
        {0.10427508642579134603413151009e2, 0.0, 0.0, 0.0, 0.0, 0.24228349177525818288430175319e3,
         0.16520045171727028198505394887e3, -0.37454675472269020279518312152e3,
         -0.22113666853125306036270938578e2, 0.77334326684722638389603898808e1,
         -0.30674084731089398182061213626e2, -0.93321305264302278729567221706e1,
         0.15697238121770843886131091075e2, -0.31139403219565177677282850411e2,
         -0.93529243588444783865713862664e1, 0.35816841486394083752465898540e2},
        {0.19985053242002433820987653617e2, 0.0, 0.0, 0.0, 0.0, -0.38703730874935176555105901742e3,
         -0.18917813819516756882830838328e3, 0.52780815920542364900561016686e3,
         -0.11573902539959630126141871134e2, 0.68812326946963000169666922661e1,
         -0.10006050966910838403183860980e1, 0.77771377980534432092869265740,
         -0.27782057523535084065932004339e1, -0.60196695231264120758267380846e2,
         0.84320405506677161018159903784e2, 0.11992291136182789328035130030e2},
        {-0.25693933462703749003312586129e2, 0.0, 0.0, 0.0, 0.0, -0.15418974869023643374053993627e3,
         -0.23152937917604549567536039109e3, 0.35763911791061412378285349910e3,
         0.93405324183624310003907691704e2, -0.37458323136451633156875139351e2,
         0.10409964950896230045147246184e3, 0.29840293426660503123344363579e2,
         -0.43533456590011143754432175058e2, 0.96324553959188282948394950600e2,
         -0.39177261675615439165231486172e2, -0.14972683625798562581422125276e3}};
};

// A system may offer beginStep(t, h) (called before the stages of each try) and stage(y, f, s)
// (f at t + c_s h): the chain's exciter then costs one sincos per step instead of one per stage.
// stageRaw(const double* y, double* f, int s) is the same on raw arrays: the stepper then writes
// the stages straight into its contiguous stage storage (no copies).
template <class S, class = void>
struct HasStageHooks : std::false_type {};
template <class S>
struct HasStageHooks<S, std::void_t<decltype(std::declval<S&>().beginStep(0.0, 0.0))>>
    : std::true_type {};
// beginDense(t, h) (before the dense output's stages 13..15 of the step (t, h)): then beginStep
// need only prepare the stages of a try (1..12).
template <class S, class = void>
struct HasDenseHook : std::false_type {};
template <class S>
struct HasDenseHook<S, std::void_t<decltype(std::declval<S&>().beginDense(0.0, 0.0))>>
    : std::true_type {};
// A second-order system y = [X, V], X' = V (the chain): stageSecondOrder(X, V, A, s) writes
// only A = V' at stage s, from X and V in separate arrays. The stepper then writes a stage's
// velocities straight into the first half of its derivative, K_s^X = V_s, instead of a copy of
// them made by the right-hand side at every stage (the same numbers).
template <class S, class = void>
struct HasSecondOrderStage : std::false_type {};
template <class S>
struct HasSecondOrderStage<S, std::void_t<decltype(std::declval<S&>().stageSecondOrder(
                                  std::declval<const double*>(), std::declval<const double*>(),
                                  std::declval<double*>(), 0))>> : std::true_type {};
// stageSecondOrderRange(X, V, A, lo, hi, s): A = V' of the oscillators lo ≤ i < hi only, with
// X[j], V[j], A[j] those of oscillator lo + j (X[−1], V[−1] read if lo > 0, X[hi − lo],
// V[hi − lo] if hi < n: nearest neighbours only). Then a long chain's stages can run in blocks
// of oscillators (Dop853Dense::setBlock).
template <class S, class = void>
struct HasStageRange : std::false_type {};
template <class S>
struct HasStageRange<S, std::void_t<decltype(std::declval<S&>().stageSecondOrderRange(
                            std::declval<const double*>(), std::declval<const double*>(),
                            std::declval<double*>(), std::size_t{}, std::size_t{}, 0))>>
    : std::true_type {};
template <class S, class = void>
struct HasRawStageHooks : std::false_type {};
template <class S>
struct HasRawStageHooks<
    S, std::void_t<decltype(std::declval<S&>().beginStep(0.0, 0.0)),
                   decltype(std::declval<S&>().stageRaw(std::declval<const double*>(),
                                                        std::declval<double*>(), 0))>>
    : std::true_type {};

// The stage combinations y = base + h Σ_j a_{row,j} K_j, unrolled at compile time over the
// non-zero entries of the tableau (in the order of j, the first term a_{row,0} K_0 being
// non-zero in every row), one pass over the components. K holds stage j at K + j m, except
// K_0 = f(t_old) at k0 and K_12 = f(t_new) at k12: the two take turns in slots 0 and 12, so that
// FSAL needs no copy. The
// arithmetic per component is that of the plain loops (same operations, same order), so the
// results do not depend on how the loop over components is vectorised.
namespace dop853 {
using T = Dop853Tableau;

template <int J>
inline double stageValue(const double* __restrict k0, const double* __restrict k12,
                         const double* __restrict K, std::size_t m, std::size_t i) {
    if constexpr (J == 0) {
        return k0[i];
    } else if constexpr (J == 12) {
        return k12[i];
    } else {
        return K[static_cast<std::size_t>(J) * m + i];
    }
}
// Part: all components [0, m), the first half [0, half) or the second [half, m) (y[i] for those
// i only; m is also the stride of K).
enum class Part { All, First, Second };
// Components [from, to) into out[i − from].
template <int Row, int... J>
inline void combineRange(double* __restrict out, std::size_t from, std::size_t to,
                         const double* __restrict base, const double* __restrict k0,
                         const double* __restrict k12, const double* __restrict K, std::size_t m,
                         double h, std::integer_sequence<int, J...>) {
    static_cast<void>(k12);  // row 1 reads neither
    static_cast<void>(K);
    static_cast<void>(m);
    CHAINLAB_SIMD
    for (std::size_t i = from; i < to; ++i) {
        double sum = T::a[Row][0] * k0[i];
        // J + 1 = 1..Row-1; the zeros of the tableau drop out at compile time.
        ((T::a[Row][J + 1] != 0.0
              ? void(sum += T::a[Row][J + 1] * stageValue<J + 1>(k0, k12, K, m, i))
              : void()),
         ...);
        out[i - from] = base[i] + h * sum;
    }
}
template <int Row>
inline void combineRange(double* __restrict out, std::size_t from, std::size_t to,
                         const double* __restrict base, const double* __restrict k0,
                         const double* __restrict k12, const double* __restrict K, std::size_t m,
                         double h) {
    combineRange<Row>(out, from, to, base, k0, k12, K, m, h,
                      std::make_integer_sequence<int, Row - 1>{});
}
// y[i] for the components of P (for Part::Second, y[half] is the first one written).
template <int Row, std::size_t M, Part P = Part::All>
inline void combine(double* __restrict y, const double* __restrict base,
                    const double* __restrict k0, const double* __restrict k12,
                    const double* __restrict K, std::size_t m, double h, std::size_t half = 0) {
    const std::size_t mm = M > 0 ? M : m;
    const std::size_t from = P == Part::Second ? half : 0, to = P == Part::First ? half : mm;
    combineRange<Row>(y + from, from, to, base, k0, k12, K, mm, h);
}

// 8th-order solution and the two error estimates of one try (row 12 of a, e5, bhh) for the
// components [from, to): err5, err3 become the max of themselves and the components' squared
// scaled errors. A max is exact in any order (a NaN term is skipped in every order), so the
// components may come in any grouping (blocks of oscillators) with the same result.
template <std::size_t M, int... J>
inline void solutionRange(double* __restrict xn, const double* __restrict x,
                          const double* __restrict k0, const double* __restrict K, std::size_t m,
                          double h, double atol, double rtol, std::size_t from, std::size_t to,
                          double& err5, double& err3, std::integer_sequence<int, J...>) {
    const std::size_t mm = M > 0 ? M : m;
    double e5max = 0.0, e3max = 0.0;
    CHAINLAB_SIMD_ERRORS
    for (std::size_t i = from; i < to; ++i) {
        const auto k = [&](int j) {
            return j == 0 ? k0[i] : K[static_cast<std::size_t>(j) * mm + i];
        };
        double b = T::a[12][0] * k(0), e = T::e5[0] * k(0);
        ((T::a[12][J + 1] != 0.0 ? void(b += T::a[12][J + 1] * k(J + 1)) : void()), ...);
        ((T::e5[J + 1] != 0.0 ? void(e += T::e5[J + 1] * k(J + 1)) : void()), ...);
        const double e3 = b - T::bhh1 * k(0) - T::bhh9 * k(8) - T::bhh12 * k(11);
        const double xi = x[i];
        const double v = xi + h * b;
        xn[i] = v;
        const double sk = atol + rtol * std::max(std::fabs(xi), std::fabs(v));
        e5max = std::max(e5max, (e / sk) * (e / sk));
        e3max = std::max(e3max, (e3 / sk) * (e3 / sk));
    }
    err5 = std::max(err5, e5max);
    err3 = std::max(err3, e3max);
}
// All components.
template <std::size_t M, int... J>
inline void solution(double* __restrict xn, const double* __restrict x, const double* __restrict k0,
                     const double* __restrict K, std::size_t m, double h, double atol, double rtol,
                     double& err5, double& err3, std::integer_sequence<int, J...> rows) {
    err5 = 0.0;
    err3 = 0.0;
    solutionRange<M>(xn, x, k0, K, m, h, atol, rtol, 0, M > 0 ? M : m, err5, err3, rows);
}

// The 7 coefficients of the continuous extension from the 16 stages (K_0 = f(t_old),
// K_12 = f(t_new)) for the components from ≤ i < count; cont holds coefficient r at cont + r m.
template <std::size_t M, int... J>
inline void denseCoefficients(double* __restrict cont, const double* __restrict xOld,
                              const double* __restrict x, const double* __restrict k0,
                              const double* __restrict k12, const double* __restrict K,
                              std::size_t m, std::size_t from, std::size_t count, double h,
                              std::integer_sequence<int, J...>) {
    const std::size_t mm = M > 0 ? M : m;
    // h d_{r,j} first, as the plain loops did; d_{r,0} is non-zero in every row.
    constexpr auto D = [](int r, int j) { return T::d[r][j]; };
    CHAINLAB_SIMD
    for (std::size_t i = from; i < count; ++i) {
        const auto k = [&](int j) {
            return j == 0 ? k0[i] : j == 12 ? k12[i] : K[static_cast<std::size_t>(j) * mm + i];
        };
        const double dy = x[i] - xOld[i];
        const double bspl = h * k(0) - dy;
        cont[i] = dy;
        cont[mm + i] = bspl;
        cont[2 * mm + i] = dy - h * k(12) - bspl;
        double o0 = (h * D(0, 0)) * k(0), o1 = (h * D(1, 0)) * k(0), o2 = (h * D(2, 0)) * k(0),
               o3 = (h * D(3, 0)) * k(0);
        ((D(0, J + 1) != 0.0 ? void(o0 += (h * D(0, J + 1)) * k(J + 1)) : void()), ...);
        ((D(1, J + 1) != 0.0 ? void(o1 += (h * D(1, J + 1)) * k(J + 1)) : void()), ...);
        ((D(2, J + 1) != 0.0 ? void(o2 += (h * D(2, J + 1)) * k(J + 1)) : void()), ...);
        ((D(3, J + 1) != 0.0 ? void(o3 += (h * D(3, J + 1)) * k(J + 1)) : void()), ...);
        cont[3 * mm + i] = o0;
        cont[4 * mm + i] = o1;
        cont[5 * mm + i] = o2;
        cont[6 * mm + i] = o3;
    }
}
// PI step-size control (Gustafsson's stabilisation, DOP853's parameter β; Hairer, Wanner,
// "Solving ODEs II" §IV.2): h_new = h / (err^(1/8 − β/5) / err_old^β / safe). With β = 0
// (DOP853's default) the elementary controller overshoots the error's swing over the drive's
// period and many tries are rejected. β = 5/128, next to the 0.04 Hairer gives for DOPRI5. The
// powers in log2, by fastmath's log2Approx / exp2Approx (factors within ~1e-3; vectorised; the
// same in the lanes): the next try waits for them, and pow is a long dependency chain.
// DOP853's estimate (5th order against 3rd) is less conservative than the 7th-order one of
// GSL's rk8pd: at equal rtol/atol its global error is larger. Tolerances scaled by 0.2 give a
// smaller error than rk8pd's at fewer evaluations (compare_peers.sh; 8th order: the steps grow
// by 5^(1/8) = 1.22). The scalar stepper and the SIMD lanes both scale by it.
constexpr double kTolScale = 0.2;
constexpr double kLogSafe = -0.15200309344504995;   // log2 0.9
constexpr double kLogFacc1 = 1.5864059175908247;    // log2 (1 / 0.333): the largest decrease
constexpr double kLogFacc2 = -2.584962500721156;    // log2 (1 / 6): the largest increase
constexpr double kLogOldMin = -13.287712379549449;  // log2 1e-4: err_old taken at least 1e-4
// log2 (err_old^β safe) from an accepted try's l = log2 err.
inline double piLogDivisor(double l) {
    return (5.0 / 128.0) * (l < kLogOldMin ? kLogOldMin : l) + kLogSafe;
}
// h_new = h / piFactor after an accepted try (l = log2 err), h / piRejectFactor after a
// rejected one (Hairer's h / min(facc1, err^(1/8 − β/5) / safe)).
inline double piFactor(double l, double logDivisor) {
    const double q = (15.0 / 128.0) * l - logDivisor;
    return fastmath::exp2Approx(q < kLogFacc2 ? kLogFacc2 : q < kLogFacc1 ? q : kLogFacc1);
}
inline double piRejectFactor(double l) {
    const double q = (15.0 / 128.0) * l - kLogSafe;
    return fastmath::exp2Approx(q < kLogFacc1 ? q : kLogFacc1);
}
}  // namespace dop853

template <std::size_t M = 0>
class Dop853Dense {
  public:
    using state_type = std::vector<double>;
    using deriv_type = std::vector<double>;
    using value_type = double;
    using time_type = double;
    using order_type = unsigned short;
    using stepper_category = boost::numeric::odeint::dense_output_stepper_tag;
    static constexpr order_type order_value = 8;

    Dop853Dense(double atol, double rtol, double maxStep = 0.0)
        : atol_(atol * dop853::kTolScale), rtol_(rtol * dop853::kTolScale), maxStep_(maxStep) {}

    order_type order() const { return order_value; }

    // Long chains (M = 0, a system with stageSecondOrderRange): the stages of a try and of the
    // dense output in a wavefront over blocks of `oscillators` (0: stage after stage over the
    // whole chain). Stage s at oscillator i needs stage s − 1 at i − 1..i + 1 only, so stage s
    // runs one oscillator behind stage s − 1 and a block's stages stay in the cache instead of
    // streaming 12 vectors of 2n doubles from memory per stage. Every value is computed by the
    // same operations as stage after stage: the results are the same, bit for bit.
    void setBlock(std::size_t oscillators) { block_ = oscillators; }
    std::size_t block() const { return block_; }
    // Steps of the wavefront that end before t keep their stages 2..12 only in a few blocks'
    // buffer, not in the stage rows (2n doubles each, from memory at every step): the caller
    // takes no dense output of them (a run's transient before its window). The dense output of
    // such a step all the same repeats its stages first (the same values). −∞ (the default):
    // every step keeps them.
    void setDenseFrom(double t) { denseFrom_ = t; }

    template <class State>
    void initialize(const State& x0, double t0, double dt0) {
        m_ = M > 0 ? M : static_cast<std::size_t>(x0.size());
        // x0 may be current_state() itself (odeint's integrate_times re-initialises so).
        state_type start(m_);
        for (std::size_t i = 0; i < m_; ++i) start[i] = x0[i];
        x_ = std::move(start);
        xOld_.assign(m_, 0.0);
        tmp_.assign(m_, 0.0);
        K_.assign(16 * m_, 0.0);
        cont_.assign(7 * m_, 0.0);
        Kx_.clear();
        t_ = tOld_ = t0;
        h_ = dt0;
        haveDerivative_ = false;
        denseCount_ = 0;
        cur_ = 0;
        old_ = 12;
        reject_ = false;
        stagesKept_ = true;
        piLogDivisor_ = dop853::piLogDivisor(dop853::kLogOldMin);
    }

    // One accepted step (after as many rejected tries as needed): returns [t_old, t_new]. The
    // system by reference, not by value as odeint's steppers take it: the chain's system with
    // its stage offsets is ~300 bytes, which a copy at every step would cost; its hooks' cache is
    // keyed by the try (KernelSystem::beginDense), so sharing one system is safe.
    template <class System>
    std::pair<double, double> do_step(System&& system) {
        const std::size_t m = M > 0 ? M : m_;
        double* K = K_.data();
        double* k0 = K + cur_ * m;  // f(t_), FSAL from the last step
        if (!haveDerivative_) {
            evaluate(system, x_.data(), k0, t_, -1);
            haveDerivative_ = true;
        }
        for (;;) {
            if (maxStep_ > 0.0 && h_ > maxStep_) h_ = maxStep_;
            const double h = h_;
            double err5 = 0.0, err3 = 0.0;
            bool kept = true;
            if (blocked(system)) {
                kept = !(t_ + h < denseFrom_);
                blockedTry(system, x_.data(), k0, K, t_, h, err5, err3, kept);
            } else {
                stages(system, x_.data(), k0, K, t_, h);
                dop853::solution<M>(tmp_.data(), x_.data(), k0, K, m, h, atol_, rtol_, err5, err3,
                                    std::make_integer_sequence<int, 11>{});
            }
            double deno = err5 + 0.01 * err3;
            if (deno <= 0.0) deno = 1.0;
            const double err = std::fabs(h) * err5 / std::sqrt(deno);
            if (!std::isfinite(err)) {  // blow-up inside the step: retry much smaller
                h_ = 0.1 * h;
                reject_ = true;
                checkUnderflow();
                continue;
            }
            const double logErr = fastmath::log2Approx(err);  // as the lanes
            double hNew = h / dop853::piFactor(logErr, piLogDivisor_);
            if (err <= 1.0) {
                piLogDivisor_ = dop853::piLogDivisor(logErr);
                tOld_ = t_;
                std::swap(xOld_, x_);
                std::swap(x_, tmp_);
                t_ = tOld_ + h;
                // f(t_new) (stage 12, c_12 = 1) into the other slot: K_0 of the next step; the
                // dense output of this step reads f(t_old) from the old one.
                old_ = cur_;
                cur_ = 12 - cur_;
                evaluate(system, x_.data(), K + cur_ * m, t_, 12);
                denseCount_ = 0;
                stagesKept_ = kept;
                if (reject_) hNew = std::min(hNew, h);
                reject_ = false;
                lastStep_ = h;
                h_ = hNew;
                return {tOld_, t_};
            }
            hNew = h / dop853::piRejectFactor(logErr);
            reject_ = true;
            h_ = hNew;
            checkUnderflow();
        }
    }

    // The dense output's stages and coefficients of the last step if not done yet (calc_state
    // does it through the bound system; this on the caller's, e.g. from a clone for another ISA).
    template <class System>
    void prepareDenseWith(System& system) {
        const std::size_t m = M > 0 ? M : m_;
        if (denseCount_ < m) prepareWith(system, m);
    }
    // Those of the components i < count only (the positions of a chain: what an analysis
    // window takes), for calcComponents.
    template <class System>
    void prepareDenseWith(System& system, std::size_t count) {
        if (denseCount_ < count) prepareWith(system, count);
    }
    // calc_state's dense output for the components i < count, after prepareDenseWith(count).
    void calcComponents(double t, double* x, std::size_t count) const {
        interpolate(t, x, 0, count);
    }
    // The dense output of the components first..first + count − 1 into x[0..count).
    void interpolate(double t, double* x, std::size_t first, std::size_t count) const {
        const std::size_t m = M > 0 ? M : m_;
        const double s = (t - tOld_) / lastStep_;
        const double s1 = 1.0 - s;
        const double* c = cont_.data() + first;
        const double *c0 = c, *c1 = c + m, *c2 = c + 2 * m, *c3 = c + 3 * m, *c4 = c + 4 * m,
                     *c5 = c + 5 * m, *c6 = c + 6 * m;
        const double* xo = xOld_.data() + first;
        CHAINLAB_SIMD
        for (std::size_t i = 0; i < count; ++i) {
            x[i] = xo[i] +
                   s * (c0[i] +
                        s1 * (c1[i] +
                              s * (c2[i] + s1 * (c3[i] + s * (c4[i] + s1 * (c5[i] + s * c6[i]))))));
        }
    }

    // calcComponents at the `count` times ts of the last step into out[i stride + s] (the
    // window's samples of a step, for a store of one column per component): the coefficients
    // are read once per step, not once per sample; the same arithmetic per value.
    void calcComponentsAt(const double* ts, std::size_t count, double* out, std::size_t stride,
                          std::size_t comps) const {
        const std::size_t m = M > 0 ? M : m_;
        const double* c = cont_.data();
        const double *c0 = c, *c1 = c + m, *c2 = c + 2 * m, *c3 = c + 3 * m, *c4 = c + 4 * m,
                     *c5 = c + 5 * m, *c6 = c + 6 * m;
        const double* xo = xOld_.data();
        constexpr std::size_t kTimes = 16, kComps = 8;  // a tile of values, then transposed
        for (std::size_t s0 = 0; s0 < count; s0 += kTimes) {
            const std::size_t ns = std::min(kTimes, count - s0);
            double sv[kTimes], s1v[kTimes];
            for (std::size_t k = 0; k < ns; ++k) {
                sv[k] = (ts[s0 + k] - tOld_) / lastStep_;
                s1v[k] = 1.0 - sv[k];
            }
            for (std::size_t i0 = 0; i0 < comps; i0 += kComps) {
                const std::size_t ni = std::min(kComps, comps - i0);
                double tile[kTimes][kComps];
                for (std::size_t k = 0; k < ns; ++k) {
                    const double s = sv[k], s1 = s1v[k];
                    CHAINLAB_SIMD
                    for (std::size_t j = 0; j < ni; ++j) {
                        const std::size_t i = i0 + j;
                        tile[k][j] =
                            xo[i] +
                            s * (c0[i] +
                                 s1 *
                                     (c1[i] +
                                      s * (c2[i] +
                                           s1 * (c3[i] + s * (c4[i] + s1 * (c5[i] + s * c6[i]))))));
                    }
                }
                for (std::size_t j = 0; j < ni; ++j) {
                    double* column = out + (i0 + j) * stride + s0;
                    for (std::size_t k = 0; k < ns; ++k) column[k] = tile[k][j];
                }
            }
        }
    }

    // calc_state at the `count` times ts of the last step, after prepareDenseWith(system), as
    // rows of a chain's trace: the first half of each state (the positions) at x[s·half + i],
    // the second (the velocities) at v[s·half + i]. The same arithmetic per value.
    // Vectorised over the times (a short state fills no vector): tiles of 16 times per
    // component, or 8 for the last few; whole tiles also where fewer times are left (the extra
    // lanes are not stored).
    void calcRowsAt(const double* ts, std::size_t count, double* x, double* v) const {
        std::size_t s0 = 0;
        for (; s0 + 8 < count; s0 += 16)
            rowsTile<16>(ts, s0, std::min<std::size_t>(16, count - s0), x, v);
        if (s0 < count) rowsTile<8>(ts, s0, count - s0, x, v);
    }
    // Dense output (7th order) at t in [t_old, t_new] of the last step.
    template <class State>
    void calc_state(double t, State& x) {
        const std::size_t m = M > 0 ? M : m_;
        if (denseCount_ < m) prepareDense();
        calcComponents(t, &x[0], m);
    }

    // The state at t in (t_old, t_new] of the last step as a step of its own from t_old (the
    // 8th-order solution, 11 evaluations), not the 7th-order interpolant, whose error is 10–30
    // times the step's: for the end of a run, where a peer's step lands exactly. The stepper's
    // own state, stages and dense output are not changed.
    template <class State>
    void exactStateAt(double t, State& x) {
        const std::size_t m = M > 0 ? M : m_;
        const double h = t - tOld_;
        if (t == t_ || !(h > 0.0) || h > lastStep_ || denseSystem_ == nullptr) {
            if (t == t_) {
                for (std::size_t i = 0; i < m; ++i) x[i] = x_[i];
            } else {
                calc_state(t, x);
            }
            return;
        }
        exactCall_(denseSystem_, *this, h);
        for (std::size_t i = 0; i < m; ++i) x[i] = tmp2_[i];
    }

    // One step of size h from (t, x), f(t, x) = k0, into out (the 8th-order solution, 11
    // evaluations), on separate stage storage: exactStateAt's step, also for callers that hold
    // the start of a step themselves (the SIMD lanes' end of a run). The stepper's own state,
    // stages and dense output are not changed.
    template <class System>
    void stepFrom(System& system, const double* x, const double* k0, double t, double h,
                  double* out) {
        const std::size_t m = M > 0 ? M : m_;
        Kx_.resize(12 * m);  // K_1..K_11 (K_0 is k0): stages writes no other row
        tmp_.resize(m);      // a stage's argument (after a step it holds nothing that is used)
        stages(system, x, k0, Kx_.data(), t, h);
        double err5 = 0.0, err3 = 0.0;
        dop853::solution<M>(out, x, k0, Kx_.data(), m, h, atol_, rtol_, err5, err3,
                            std::make_integer_sequence<int, 11>{});
    }

    const state_type& current_state() const { return x_; }
    double current_time() const { return t_; }
    double current_time_step() const { return h_; }
    double previous_time() const { return tOld_; }

    // The extra stages need the system: bound by whoever drives the stepper (see makeEngine).
    template <class System>
    void bind(System* system) {
        denseSystem_ = system;
        denseCall_ = [](void* sys, Dop853Dense& self) {
            self.prepareWith(*static_cast<System*>(sys));
        };
        exactCall_ = [](void* sys, Dop853Dense& self, double h) {
            self.exactWith(*static_cast<System*>(sys), h);
        };
    }

  private:
    static constexpr std::size_t kSecondOrderFrom = 128;  // components (n = 64)

    // calcRowsAt's times s0 .. s0 + ns − 1 (ns ≤ Times).
    template <std::size_t Times>
    void rowsTile(const double* ts, std::size_t s0, std::size_t ns, double* x, double* v) const {
        const std::size_t m = M > 0 ? M : m_;
        const std::size_t half = m / 2;
        const double* c = cont_.data();
        const double *c0 = c, *c1 = c + m, *c2 = c + 2 * m, *c3 = c + 3 * m, *c4 = c + 4 * m,
                     *c5 = c + 5 * m, *c6 = c + 6 * m;
        const double* xo = xOld_.data();
        constexpr std::size_t kComps = 8;
        double sv[Times], s1v[Times];
        const double tOld = tOld_, step = lastStep_;
        CHAINLAB_SIMD
        for (std::size_t k = 0; k < ns; ++k) sv[k] = (ts[s0 + k] - tOld) / step;
        for (std::size_t k = ns; k < Times; ++k) sv[k] = 0.0;
        for (std::size_t k = 0; k < Times; ++k) s1v[k] = 1.0 - sv[k];
        for (std::size_t i0 = 0; i0 < m; i0 += kComps) {
            const std::size_t ni = std::min(kComps, m - i0);
            double tile[kComps][Times];
            for (std::size_t j = 0; j < ni; ++j) {
                const std::size_t i = i0 + j;
                CHAINLAB_SIMD
                for (std::size_t k = 0; k < Times; ++k) {
                    const double s = sv[k], s1 = s1v[k];
                    tile[j][k] =
                        xo[i] +
                        s * (c0[i] +
                             s1 * (c1[i] +
                                   s * (c2[i] +
                                        s1 * (c3[i] + s * (c4[i] + s1 * (c5[i] + s * c6[i]))))));
                }
            }
            for (std::size_t k = 0; k < ns; ++k) {
                const std::size_t row = (s0 + k) * half;
                for (std::size_t j = 0; j < ni; ++j) {
                    const std::size_t i = i0 + j;
                    if (i < half) {
                        x[row + i] = tile[j][k];
                    } else {
                        v[row + i - half] = tile[j][k];
                    }
                }
            }
        }
    }

    // f = f(y) as stage s (s < 0: at time t with the system's own exciter).
    template <class System>
    void evaluate(System& system, const double* y, double* f, double t, int s) {
        const std::size_t m = M > 0 ? M : m_;
        if constexpr (HasRawStageHooks<System>::value) {
            if (s >= 0) {
                system.stageRaw(y, f, s);
                return;
            }
        }
        // Generic systems take vectors: through scratch copies (tests, small systems).
        yv_.assign(y, y + m);
        fv_.resize(m);
        if constexpr (HasStageHooks<System>::value && !HasRawStageHooks<System>::value) {
            if (s >= 0) {
                system.stage(yv_, fv_, s);
                std::copy(fv_.begin(), fv_.end(), f);
                return;
            }
        }
        system(yv_, fv_, s >= 0 ? tStage_ + Dop853Tableau::c[s] * hStage_ : t);
        std::copy(fv_.begin(), fv_.end(), f);
    }

    template <class System>
    void begin(System& system, double t, double h) {
        tStage_ = t;
        hStage_ = h;
        if constexpr (HasStageHooks<System>::value) system.beginStep(t, h);
    }

    // Stage Row (≠ 0, 12) into K + Row m.
    template <int Row, class System>
    void stage(System& system, const double* base, const double* k0, const double* k12, double* K,
               double h) {
        const std::size_t m = M > 0 ? M : m_;
        double* f = K + static_cast<std::size_t>(Row) * m;
        if constexpr (HasSecondOrderStage<System>::value && M == 0) {
            // Long states only: for short ones two loops cost more than the copy.
            if (m >= kSecondOrderFrom) {
                // The positions into tmp_, the velocities straight into f's first half
                // (f − n + i for component i ≥ n): they are K_Row^X.
                const std::size_t n = m / 2;
                dop853::combine<Row, M, dop853::Part::First>(tmp_.data(), base, k0, k12, K, m, h,
                                                             n);
                dop853::combine<Row, M, dop853::Part::Second>(f - n, base, k0, k12, K, m, h, n);
                system.stageSecondOrder(tmp_.data(), f, f + n, Row);
                return;
            }
        }
        dop853::combine<Row, M>(tmp_.data(), base, k0, k12, K, m, h);
        evaluate(system, tmp_.data(), f, 0.0, Row);
    }

    // Stages 2..12 (rows 1..11) of a try from (t, base) with K_0 = f(t, base) at k0. Flattened:
    // the system's stage hooks and the kernel inline into it (for n = 3 a call per stage costs as
    // much as the stage's arithmetic). No memcpy calls for the kernel's dX = V copies of a
    // run-time n (GCC's loop-pattern replacement would make them a libc call per stage).
    template <class System>
    CHAINLAB_FLAT_STAGES void stages(System& system, const double* base, const double* k0,
                                     double* K, double t, double h) {
        begin(system, t, h);
        stage<1>(system, base, k0, nullptr, K, h);
        stage<2>(system, base, k0, nullptr, K, h);
        stage<3>(system, base, k0, nullptr, K, h);
        stage<4>(system, base, k0, nullptr, K, h);
        stage<5>(system, base, k0, nullptr, K, h);
        stage<6>(system, base, k0, nullptr, K, h);
        stage<7>(system, base, k0, nullptr, K, h);
        stage<8>(system, base, k0, nullptr, K, h);
        stage<9>(system, base, k0, nullptr, K, h);
        stage<10>(system, base, k0, nullptr, K, h);
        stage<11>(system, base, k0, nullptr, K, h);
    }

    template <class System>
    bool blocked(const System&) const {
        if constexpr (M == 0 && HasStageRange<System>::value &&
                      HasSecondOrderStage<System>::value) {
            return block_ > 0 && m_ >= kSecondOrderFrom;
        } else {
            return false;
        }
    }

    // Where the wavefront keeps the stage rows: component i of row j's positions at
    // x[j stride + i − off], of its velocities at v[j stride + i − off]. The stage rows
    // themselves (K_), or a buffer of a few blocks that slides along the chain (off > 0).
    struct Rows {
        double* x;
        double* v;
        std::size_t stride, off;
    };
    // The buffer keeps the oscillators from kBehind before the front on: the stages read their
    // predecessors at most 12 oscillators behind it.
    static constexpr std::size_t kBehind = 16;

    // Stage Row on oscillators [lo, hi) of the wavefront (see setBlock): its argument's
    // positions on [lo − 1, hi + 1) into xs (the neighbours the accelerations read; the ends
    // recomputed by the next block, the same values), its velocities straight into K_Row^X on
    // [lo, hi + 1), then the accelerations K_Row^V on [lo, hi). The arrays indexed by component
    // are offset by rows.off, so that the sums are those over the whole rows.
    template <int Row, class System>
    void blockStage(System& system, const double* base, const double* k0, const double* k12,
                    const Rows& rows, double h, std::size_t lo, std::size_t hi, double* xs) {
        const std::size_t n = m_ / 2, off = rows.off, S = rows.stride;
        double* fx = rows.x + static_cast<std::size_t>(Row) * S;
        double* fv = rows.v + static_cast<std::size_t>(Row) * S;
        const std::size_t from = lo > 0 ? lo - 1 : 0, to = std::min(hi + 1, n);
        const double* k12x = k12 != nullptr ? k12 + off : nullptr;
        const double* k12v = k12 != nullptr ? k12 + n + off : nullptr;
        dop853::combineRange<Row>(xs, from - off, to - off, base + off, k0 + off, k12x, rows.x, S,
                                  h);
        dop853::combineRange<Row>(fx + (lo - off), lo - off, to - off, base + n + off, k0 + n + off,
                                  k12v, rows.v, S, h);
        system.stageSecondOrderRange(xs + (lo - from), fx + (lo - off), fv + (lo - off), lo, hi,
                                     Row);
    }

    // The wavefront of rows First..Last (each a row of the tableau): at front w, row First + r
    // covers the oscillators [w B − r, (w + 1) B − r) within the chain; finish(lo, hi, rows)
    // then takes the oscillators the last row has completed. slide: rows is a buffer of
    // stride ≥ B + 2 kBehind, moved on at each front (its rows First..Last).
    template <int First, int... R, class System, class Finish>
    void wavefront(System& system, const double* base, const double* k0, const double* k12,
                   Rows rows, bool slide, double h, Finish&& finish,
                   std::integer_sequence<int, R...>) {
        constexpr int kRows = sizeof...(R);
        const auto n = static_cast<std::ptrdiff_t>(m_ / 2);
        const auto B = static_cast<std::ptrdiff_t>(block_);
        const std::size_t stride = block_ + 2;
        xs_.resize(kRows * stride);
        const auto clampToChain = [n](std::ptrdiff_t i) {
            return static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(i, 0, n));
        };
        for (std::ptrdiff_t front = 0; front * B - (kRows - 1) < n; ++front) {
            if (slide) {
                const auto behind = static_cast<std::ptrdiff_t>(kBehind);
                const auto off =
                    static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, front * B - behind));
                const std::size_t shift = off - rows.off;
                if (shift > 0) {
                    for (int j = First; j < First + kRows; ++j) {
                        double* x = rows.x + static_cast<std::size_t>(j) * rows.stride;
                        double* v = rows.v + static_cast<std::size_t>(j) * rows.stride;
                        std::copy(x + shift, x + rows.stride, x);
                        std::copy(v + shift, v + rows.stride, v);
                    }
                    rows.off = off;
                }
            }
            (
                [&] {
                    const std::size_t lo = clampToChain(front * B - R);
                    const std::size_t hi = clampToChain((front + 1) * B - R);
                    if (lo < hi) {
                        blockStage<First + R>(system, base, k0, k12, rows, h, lo, hi,
                                              xs_.data() + static_cast<std::size_t>(R) * stride);
                    }
                }(),
                ...);
            const std::size_t lo = clampToChain(front * B - (kRows - 1));
            const std::size_t hi = clampToChain((front + 1) * B - (kRows - 1));
            if (lo < hi) finish(lo, hi, rows);
        }
    }

    // A try's stages 2..12 and its solution and error estimates in one wavefront; tmp_ takes
    // the solution (x and K_0 are not written: a rejected try leaves the state as it was).
    // keep: the stages into the stage rows K (for the dense output), else into the buffer.
    template <class System>
    CHAINLAB_FLAT_STAGES void blockedTry(System& system, const double* x, const double* k0,
                                         double* K, double t, double h, double& err5, double& err3,
                                         bool keep) {
        if constexpr (M == 0 && HasStageRange<System>::value) {
            const std::size_t m = m_, n = m / 2;
            begin(system, t, h);
            double* xn = tmp_.data();
            Rows rows{K, K + n, m, 0};
            if (!keep) {
                const std::size_t S = block_ + 2 * kBehind;
                stageBuffer_.resize(2 * 12 * S);
                rows = Rows{stageBuffer_.data(), stageBuffer_.data() + 12 * S, S, 0};
            }
            const auto finish = [&](std::size_t lo, std::size_t hi, const Rows& r) {
                const std::size_t o = r.off;
                dop853::solutionRange<M>(xn + o, x + o, k0 + o, r.x, r.stride, h, atol_, rtol_,
                                         lo - o, hi - o, err5, err3,
                                         std::make_integer_sequence<int, 11>{});
                dop853::solutionRange<M>(xn + n + o, x + n + o, k0 + n + o, r.v, r.stride, h, atol_,
                                         rtol_, lo - o, hi - o, err5, err3,
                                         std::make_integer_sequence<int, 11>{});
            };
            wavefront<1>(system, x, k0, nullptr, rows, !keep, h, finish,
                         std::make_integer_sequence<int, 11>{});
        } else {
            static_cast<void>(system), static_cast<void>(x), static_cast<void>(k0);
            static_cast<void>(K), static_cast<void>(t), static_cast<void>(h);
            static_cast<void>(err5), static_cast<void>(err3), static_cast<void>(keep);
        }
    }

    // The dense output's stages 13..15 and the coefficients of the components i < count in one
    // wavefront.
    template <class System>
    CHAINLAB_FLAT_STAGES void blockedDense(System& system, const double* k0, const double* k12,
                                           double* K, double h, std::size_t count) {
        if constexpr (M == 0 && HasStageRange<System>::value) {
            const std::size_t m = m_, n = m / 2;
            const double* xOld = xOld_.data();
            const auto finish = [&](std::size_t lo, std::size_t hi, const Rows&) {
                dop853::denseCoefficients<M>(cont_.data(), xOld, x_.data(), k0, k12, K, m, lo,
                                             std::min(hi, count), h,
                                             std::make_integer_sequence<int, 15>{});
                dop853::denseCoefficients<M>(cont_.data(), xOld, x_.data(), k0, k12, K, m, n + lo,
                                             std::min(n + hi, count), h,
                                             std::make_integer_sequence<int, 15>{});
            };
            wavefront<13>(system, xOld, k0, k12, Rows{K, K + n, m, 0}, false, h, finish,
                          std::make_integer_sequence<int, 3>{});
        } else {
            static_cast<void>(system), static_cast<void>(k0), static_cast<void>(k12);
            static_cast<void>(K), static_cast<void>(h), static_cast<void>(count);
        }
    }

    void prepareDense() {
        if (denseCall_ == nullptr) throw std::logic_error("Dop853Dense: no system bound");
        denseCall_(denseSystem_, *this);
    }

    // After a step, f(t_old) and f(t_new) are in slots old_ and cur_, K_1..K_11 are the stages
    // of the step: add stages 13..15 (from x_old) and the coefficients.
    template <class System>
    void prepareWith(System& system) {
        prepareWith(system, M > 0 ? M : m_);
    }
    template <class System>
    void prepareWith(System& system, std::size_t count) {
        const std::size_t m = M > 0 ? M : m_;
        const double h = lastStep_;
        double* K = K_.data();
        const double *k0 = K + old_ * m, *k12 = K + cur_ * m;
        if (blocked(system) && !stagesKept_) {
            // The step's stages again, into the stage rows: the same values (the solution into
            // tmp_, which after a step holds nothing that is used, and the error estimates are
            // the step's own).
            double err5 = 0.0, err3 = 0.0;
            blockedTry(system, xOld_.data(), k0, K, tOld_, h, err5, err3, true);
            stagesKept_ = true;
        }
        if constexpr (HasDenseHook<System>::value) {
            tStage_ = tOld_;
            hStage_ = h;
            system.beginDense(tOld_, h);
        } else {
            begin(system, tOld_, h);
        }
        if (blocked(system)) {
            blockedDense(system, k0, k12, K, h, count);
        } else {
            stage<13>(system, xOld_.data(), k0, k12, K, h);
            stage<14>(system, xOld_.data(), k0, k12, K, h);
            stage<15>(system, xOld_.data(), k0, k12, K, h);
            dop853::denseCoefficients<M>(cont_.data(), xOld_.data(), x_.data(), k0, k12, K, m, 0,
                                         count, h, std::make_integer_sequence<int, 15>{});
        }
        denseCount_ = count;
    }

    // One step of size h from (t_old, x_old) into tmp2_.
    template <class System>
    void exactWith(System& system, double h) {
        const std::size_t m = M > 0 ? M : m_;
        tmp2_.resize(m);
        stepFrom(system, xOld_.data(), K_.data() + old_ * m, tOld_, h, tmp2_.data());
    }

    void checkUnderflow() const {
        if (std::fabs(h_) < 1e-14 * std::max(1.0, std::fabs(t_))) {
            throw std::runtime_error("DOP853 step size underflow at τ = " + std::to_string(t_));
        }
    }

    double atol_, rtol_, maxStep_;
    std::size_t m_ = 0;
    state_type x_, xOld_, tmp_, tmp2_;
    std::vector<double> K_;            // stage j at K_ + j m (16 stages)
    std::vector<double> cont_;         // dense-output coefficient r at cont_ + r m
    std::vector<double> Kx_;           // stages of exactStateAt's step
    std::vector<double> yv_, fv_;      // vector scratch for generic systems
    std::vector<double> xs_;           // the wavefront's stage positions, block_ + 2 per row
    std::vector<double> stageBuffer_;  // the wavefront's stages of a step whose are not kept
    std::size_t block_ = 0;            // oscillators per block of the wavefront (0: none)
    double t_ = 0.0, tOld_ = 0.0, h_ = 0.0, lastStep_ = 0.0;
    double piLogDivisor_ = 0.0;           // log2 (err_old^β safe) of the PI control
    double tStage_ = 0.0, hStage_ = 0.0;  // the try whose stages are being computed
    std::size_t cur_ = 0, old_ = 12;      // slots of f(t_) and f(t_old): 0 and 12 in turn
    std::size_t denseCount_ = 0;          // components of the last step's dense output ready
    bool haveDerivative_ = false, reject_ = false;
    double denseFrom_ = -std::numeric_limits<double>::infinity();  // see setDenseFrom
    bool stagesKept_ = true;  // K_1..K_11 of the last step are in K_
    void* denseSystem_ = nullptr;
    void (*denseCall_)(void*, Dop853Dense&) = nullptr;
    void (*exactCall_)(void*, Dop853Dense&, double) = nullptr;
};

}  // namespace chainlab::detail

#undef CHAINLAB_SIMD
#undef CHAINLAB_SIMD_ERRORS
