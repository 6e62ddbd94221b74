// DOP853 in SIMD lanes (steppers/dop853_lanes.hpp). Layout: every quantity of the lane group is
// an array [..][kLanes], and the numerics are plain loops over the lanes, which GCC vectorises
// in each clone of the lane functions. The expressions are copied from Dop853Dense and
// ChainKernel in the same order, and contraction into FMA is off, so that a lane computes what
// the scalar stepper computes, bit for bit.
#include "steppers/dop853_lanes.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <numeric>

#include "chainlab/analysis.hpp"
#include "steppers/chain_kernel.hpp"
#include "steppers/dop853.hpp"

// FMA would round differently from the scalar path (built for plain x86-64): keep a*b+c as two.
#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#endif

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__ELF__)
#define CHAINLAB_LANE_CLONES \
    __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#define CHAINLAB_LANE_X86 1
#else
#define CHAINLAB_LANE_CLONES
#endif
#define CHAINLAB_LANE_INLINE inline __attribute__((always_inline))

namespace chainlab::detail {

namespace {

using T = Dop853Tableau;
constexpr int L = kLanes;
// Dop853Dense's tolerance scale and step-control constants (private there; the lanes test
// checks that both give the same steps).
constexpr double kTolScale = 0.2;
constexpr double kSafe = 0.9, kFacc1 = 1.0 / 0.333, kFacc2 = 1.0 / 6.0;

// ExciterSampler of simulate.cpp (the same values of X_0 on the grid).
class GridExciter {
  public:
    GridExciter() = default;
    GridExciter(const Excitation& e, double h)
        : a0_(e.a0),
          Omega_(e.Omega),
          phase_(e.phase),
          h_(h),
          cd_(std::cos(e.Omega * h)),
          sd_(std::sin(e.Omega * h)) {}
    double operator()(double tau) {
        const auto I = static_cast<std::int64_t>(std::llround(tau / h_));
        if (std::fabs(tau - static_cast<double>(I) * h_) > 1e-9 * h_) {
            next_ = -1;
            return a0_ * std::cos(Omega_ * tau + phase_);
        }
        if (I != next_ || I % kAnchor == 0) {
            const std::int64_t anchor = I - I % kAnchor;
            const double psi = Omega_ * (static_cast<double>(anchor) * h_) + phase_;
            c_ = std::cos(psi);
            s_ = std::sin(psi);
            for (std::int64_t k = anchor; k < I; ++k) rotate();
        } else {
            rotate();
        }
        next_ = I + 1;
        return a0_ * c_;
    }

  private:
    static constexpr std::int64_t kAnchor = 64;
    void rotate() {
        const double c = c_ * cd_ - s_ * sd_;
        s_ = s_ * cd_ + c_ * sd_;
        c_ = c;
    }
    double a0_ = 0.0, Omega_ = 1.0, phase_ = 0.0, h_ = 1.0, cd_ = 1.0, sd_ = 0.0;
    double c_ = 1.0, s_ = 0.0;
    std::int64_t next_ = -1;
};

// The bookkeeping of the cell in one lane (scalar code).
struct LaneCell {
    bool busy = false;
    std::size_t index = 0;
    const Scenario* scenario = nullptr;
    Chain chain;
    double gridH = 0.0, tauEnd = 0.0;
    std::int64_t next = 0, last = 0;
    std::uint64_t steps = 0, rhs = 0;
    SeriesWindow window;
    std::vector<double> rows;
    GridExciter exciter;
};

template <int N>
struct LaneGroup {
    static constexpr int M = 2 * N;
    using Block = double[M][L];

    alignas(64) double x[M][L], xOld[M][L], xn[M][L], y[M][L];
    alignas(64) double k[16][M][L];
    alignas(64) double cont[7][M][L];
    alignas(64) double aL[N][L], aR[N][L], bL[N][L], bR[N][L], gL[N][L], gR[N][L];
    alignas(64) double a0[L], Om[L], ph[L], atol[L], rtol[L], maxStep[L];
    alignas(64) double t[L], h[L], hs[L], tOld[L], lastStep[L];
    alignas(64) double xe[16][L], ve[16][L], C[L], S[L];
    alignas(64) double err5[L], err3[L];
    alignas(64) bool acc[L];

    // ChainKernel::rhsWithExciter, lane by lane.
    CHAINLAB_LANE_INLINE void rhs(const Block& Y, Block& F, const double* xs, const double* vs) {
        for (int i = 0; i < N; ++i)
            for (int l = 0; l < L; ++l) F[i][l] = Y[N + i][l];
        if constexpr (N == 1) {
            for (int l = 0; l < L; ++l) {
                const double dl = Y[0][l] - xs[l];
                F[1][l] = -aL[0][l] * dl - bL[0][l] * dl * dl * dl - gL[0][l] * (Y[1][l] - vs[l]);
            }
        } else {
            for (int l = 0; l < L; ++l) {
                const double dl = Y[0][l] - xs[l], dr = Y[1][l] - Y[0][l];
                F[N][l] = -aL[0][l] * dl + aR[0][l] * dr - bL[0][l] * dl * dl * dl +
                          bR[0][l] * dr * dr * dr - gL[0][l] * (Y[N][l] - vs[l]) +
                          gR[0][l] * (Y[N + 1][l] - Y[N][l]);
            }
            for (int i = 1; i + 1 < N; ++i) {
                for (int l = 0; l < L; ++l) {
                    const double dl = Y[i][l] - Y[i - 1][l], dr = Y[i + 1][l] - Y[i][l];
                    F[N + i][l] = -aL[i][l] * dl + aR[i][l] * dr - bL[i][l] * dl * dl * dl +
                                  bR[i][l] * dr * dr * dr -
                                  gL[i][l] * (Y[N + i][l] - Y[N + i - 1][l]) +
                                  gR[i][l] * (Y[N + i + 1][l] - Y[N + i][l]);
                }
            }
            constexpr int q = N - 1;
            for (int l = 0; l < L; ++l) {
                const double dl = Y[q][l] - Y[q - 1][l];
                F[N + q][l] = -aL[q][l] * dl - bL[q][l] * dl * dl * dl -
                              gL[q][l] * (Y[N + q][l] - Y[N + q - 1][l]);
            }
        }
    }

    // ChainKernel::exciterAt(t, hs, c, 16) for every lane.
    CHAINLAB_LANE_INLINE void exciter() {
        alignas(64) double w[L], d[L], z[L], ps[L], pc[L];
        for (int l = 0; l < L; ++l) {
            const double psi = Om[l] * t[l] + ph[l];
            C[l] = std::cos(psi);
            S[l] = std::sin(psi);
        }
        for (int l = 0; l < L; ++l) w[l] = Om[l] * hs[l];
        const double* tt = kTaylor.t;
        for (int s = 0; s < 16; ++s) {
            for (int l = 0; l < L; ++l) {
                d[l] = w[l] * T::c[s];
                z[l] = d[l] * d[l];
                ps[l] = tt[21];
                pc[l] = tt[22];
            }
            for (int q = 19; q >= 3; q -= 2)
                for (int l = 0; l < L; ++l) ps[l] = tt[q] + z[l] * ps[l];
            for (int q = 20; q >= 2; q -= 2)
                for (int l = 0; l < L; ++l) pc[l] = tt[q] + z[l] * pc[l];
            for (int l = 0; l < L; ++l) {
                const double sd = d[l] + d[l] * z[l] * ps[l];
                const double cd = 1.0 + z[l] * pc[l];
                xe[s][l] = a0[l] * (C[l] * cd - S[l] * sd);
                ve[s][l] = -a0[l] * Om[l] * (S[l] * cd + C[l] * sd);
            }
        }
        for (int l = 0; l < L; ++l) {
            if (std::fabs(w[l]) <= 1.6) continue;  // a step beyond T/4: libm for the offsets
            for (int s = 0; s < 16; ++s) {
                const double dd = w[l] * T::c[s];
                const double sd = std::sin(dd), cd = std::cos(dd);
                xe[s][l] = a0[l] * (C[l] * cd - S[l] * sd);
                ve[s][l] = -a0[l] * Om[l] * (S[l] * cd + C[l] * sd);
            }
        }
    }

    // Stage `row` of the tableau from `base` with the stages kp[j], step hh; into out.
    CHAINLAB_LANE_INLINE void stage(int row, const Block& base, const double* hh,
                                    const Block* const* kp, Block& out) {
        for (int i = 0; i < M; ++i) {
            alignas(64) double sum[L];
            for (int l = 0; l < L; ++l) sum[l] = 0.0;
            for (int j = 0; j < row; ++j) {
                const double aj = T::a[row][j];
                if (aj == 0.0) continue;
                const double* kj = (*kp[j])[i];
                for (int l = 0; l < L; ++l) sum[l] += aj * kj[l];
            }
            for (int l = 0; l < L; ++l) y[i][l] = base[i][l] + hh[l] * sum[l];
        }
        rhs(y, out, xe[row], ve[row]);
    }

    // The stages of one try and the 8th-order solution with the two error norms.
    CHAINLAB_LANE_INLINE void tryStep() {
        for (int l = 0; l < L; ++l)
            hs[l] = maxStep[l] > 0.0 && h[l] > maxStep[l] ? maxStep[l] : h[l];
        exciter();
        const Block* kp[16];
        for (int j = 0; j < 16; ++j) kp[j] = &k[j];
        for (int s = 1; s < T::kStages; ++s) stage(s, x, hs, kp, k[s]);
        for (int l = 0; l < L; ++l) err5[l] = err3[l] = 0.0;
        for (int i = 0; i < M; ++i) {
            alignas(64) double b[L], e[L];
            for (int l = 0; l < L; ++l) b[l] = e[l] = 0.0;
            for (int j = 0; j < 12; ++j) {
                const double bj = T::a[12][j], ej = T::e5[j];
                const double* kj = k[j][i];
                if (bj != 0.0)
                    for (int l = 0; l < L; ++l) b[l] += bj * kj[l];
                if (ej != 0.0)
                    for (int l = 0; l < L; ++l) e[l] += ej * kj[l];
            }
            for (int l = 0; l < L; ++l) {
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
    }

    // FSAL stage of the accepted lanes and the swap x_old ← x ← x_new, k_1 ↔ k_13.
    CHAINLAB_LANE_INLINE void acceptStep() {
        rhs(xn, k[12], xe[12], ve[12]);
        for (int i = 0; i < M; ++i) {
            for (int l = 0; l < L; ++l) {
                const bool a = acc[l];
                const double xo = x[i][l], k0 = k[0][i][l], k12 = k[12][i][l];
                xOld[i][l] = a ? xo : xOld[i][l];
                x[i][l] = a ? xn[i][l] : xo;
                k[0][i][l] = a ? k12 : k0;
                k[12][i][l] = a ? k0 : k12;
            }
        }
        for (int l = 0; l < L; ++l) {
            const bool a = acc[l];
            const double t0 = t[l];
            tOld[l] = a ? t0 : tOld[l];
            t[l] = a ? t0 + hs[l] : t0;
            lastStep[l] = a ? hs[l] : lastStep[l];
        }
    }

    // Dop853Dense::prepareWith for every lane (after acceptStep: k[12] = f(t_old), k[0] =
    // f(t_new), the reverse of the tableau's order).
    CHAINLAB_LANE_INLINE void prepareDense() {
        const Block* kp[16];
        for (int j = 0; j < 16; ++j) kp[j] = &k[j];
        kp[0] = &k[12];
        kp[12] = &k[0];
        for (int s = 13; s < 16; ++s) stage(s, xOld, lastStep, kp, k[s]);
        for (int i = 0; i < M; ++i) {
            for (int l = 0; l < L; ++l) {
                const double hh = lastStep[l];
                const double dy = x[i][l] - xOld[i][l];
                const double bspl = hh * k[12][i][l] - dy;
                cont[0][i][l] = dy;
                cont[1][i][l] = bspl;
                cont[2][i][l] = dy - hh * k[0][i][l] - bspl;
            }
        }
        for (int r = 0; r < 4; ++r) {
            for (int i = 0; i < M; ++i) {
                alignas(64) double sum[L];
                for (int l = 0; l < L; ++l) sum[l] = 0.0;
                for (int j = 0; j < 16; ++j) {
                    const double dj = T::d[r][j];
                    if (dj == 0.0) continue;
                    const double* kj = (*kp[j])[i];
                    for (int l = 0; l < L; ++l) sum[l] += lastStep[l] * dj * kj[l];
                }
                for (int l = 0; l < L; ++l) cont[3 + r][i][l] = sum[l];
            }
        }
    }

    // Dop853Dense::calc_state for lane l (scalar).
    void stateAt(int l, double tau, double* out) const {
        const double s = (tau - tOld[l]) / lastStep[l];
        const double s1 = 1.0 - s;
        for (int i = 0; i < M; ++i) {
            out[i] = xOld[i][l] +
                     s * (cont[0][i][l] +
                          s1 * (cont[1][i][l] +
                                s * (cont[2][i][l] +
                                     s1 * (cont[3][i][l] +
                                           s * (cont[4][i][l] +
                                                s1 * (cont[5][i][l] + s * cont[6][i][l]))))));
        }
    }
};

// The numeric parts, one set of clones per n (target_clones does not take templates).
#define CHAINLAB_LANE_FUNCTIONS(NN)                                \
    CHAINLAB_LANE_CLONES void tryStep##NN(LaneGroup<NN>& g) {      \
        g.tryStep();                                               \
    }                                                              \
    CHAINLAB_LANE_CLONES void acceptStep##NN(LaneGroup<NN>& g) {   \
        g.acceptStep();                                            \
    }                                                              \
    CHAINLAB_LANE_CLONES void prepareDense##NN(LaneGroup<NN>& g) { \
        g.prepareDense();                                          \
    }                                                              \
    void tryStep(LaneGroup<NN>& g) {                               \
        tryStep##NN(g);                                            \
    }                                                              \
    void acceptStep(LaneGroup<NN>& g) {                            \
        acceptStep##NN(g);                                         \
    }                                                              \
    void prepareDense(LaneGroup<NN>& g) {                          \
        prepareDense##NN(g);                                       \
    }
CHAINLAB_LANE_FUNCTIONS(1)
CHAINLAB_LANE_FUNCTIONS(2)
CHAINLAB_LANE_FUNCTIONS(3)
CHAINLAB_LANE_FUNCTIONS(4)
#undef CHAINLAB_LANE_FUNCTIONS

struct LaneJob {
    const std::vector<Scenario>* scenarios = nullptr;
    const std::vector<std::size_t>* order = nullptr;  // cells of one n, most expensive first
    std::atomic<std::size_t>* next = nullptr;
    std::vector<BatchResult>* results = nullptr;
    std::vector<char>* failed = nullptr;
};

template <int N>
class LaneWorker {
  public:
    static constexpr int M = 2 * N;

    LaneWorker(const LaneJob& job, LaneRunStats& stats)
        : job_(job), stats_(stats), g_(std::make_unique<LaneGroup<N>>()) {}

    void run() {
        LaneGroup<N>& g = *g_;
        for (int l = 0; l < L; ++l) refill(l);
        while (busy_ > 0) {
            ++stats_.iterations;
            stats_.busyLaneTries += static_cast<std::uint64_t>(busy_);
            tryStep(g);
            bool anyAccepted = false;
            for (int l = 0; l < L; ++l) {
                g.acc[l] = cells_[l].busy && control(l);
                anyAccepted = anyAccepted || g.acc[l];
            }
            if (!anyAccepted) continue;
            acceptStep(g);
            bool anyDense = false;
            bool dense[L] = {};
            for (int l = 0; l < L; ++l) {
                if (!g.acc[l]) continue;
                LaneCell& c = cells_[l];
                ++c.steps;
                ++c.rhs;  // FSAL
                if (!healthy(l)) {
                    fail(l);
                    continue;
                }
                dense[l] = (c.next <= c.last && static_cast<double>(c.next) * c.gridH <= g.t[l]) ||
                           g.t[l] >= c.tauEnd;
                anyDense = anyDense || dense[l];
            }
            if (!anyDense) continue;
            ++stats_.denseIterations;
            prepareDense(g);
            for (int l = 0; l < L; ++l) {
                if (dense[l]) sample(l);
            }
        }
    }

  private:
    // Dop853Dense::do_step's decision for lane l after a try: true when accepted.
    bool control(int l) {
        LaneGroup<N>& g = *g_;
        LaneCell& c = cells_[l];
        c.rhs += T::kStages - 1;
        const double hh = g.hs[l];
        double deno = g.err5[l] + 0.01 * g.err3[l];
        if (deno <= 0.0) deno = 1.0;
        const double err = std::fabs(hh) * g.err5[l] / std::sqrt(deno);
        if (!std::isfinite(err)) {
            g.h[l] = 0.1 * hh;
            reject_[l] = true;
            if (underflow(l)) fail(l);
            return false;
        }
        const double fac11 = std::pow(err, 0.125);
        const double fac = std::max(kFacc2, std::min(kFacc1, fac11 / kSafe));
        double hNew = hh / fac;
        if (err <= 1.0) {
            if (reject_[l]) hNew = std::min(hNew, hh);
            reject_[l] = false;
            g.h[l] = hNew;
            return true;
        }
        g.h[l] = hh / std::min(kFacc1, fac11 / kSafe);
        reject_[l] = true;
        if (underflow(l)) fail(l);
        return false;
    }

    bool underflow(int l) const {
        return std::fabs(g_->h[l]) < 1e-14 * std::max(1.0, std::fabs(g_->t[l]));
    }

    // sampleOnGrid's checks after a step (any doubt: the cell goes back to runAnalysed).
    bool healthy(int l) const {
        const LaneGroup<N>& g = *g_;
        for (int i = 0; i < M; ++i) {
            if (!std::isfinite(g.x[i][l])) return false;
        }
        return !(g.h[l] < 1e-13 * std::max(1.0, std::fabs(g.t[l])));
    }

    void sample(int l) {
        LaneGroup<N>& g = *g_;
        LaneCell& c = cells_[l];
        c.rhs += 3;
        double state[M];
        while (c.next <= c.last && static_cast<double>(c.next) * c.gridH <= g.t[l]) {
            const double tau = static_cast<double>(c.next) * c.gridH;
            g.stateAt(l, tau, state);
            deliver(c, tau, state);
            ++c.next;
        }
        if (g.t[l] >= c.tauEnd) {
            BatchResult& r = (*job_.results)[c.index];
            r.endState.resize(M);
            g.stateAt(l, c.tauEnd, r.endState.data());
            finish(c);
            refill(l);
        }
    }

    static void deliver(LaneCell& c, double tau, const double* state) {
        c.window.tau.push_back(tau);
        c.window.X[0].push_back(c.exciter(tau));
        c.rows.insert(c.rows.end(), state, state + N);
    }

    // runWindowed's end: the window into columns, the analysis, the outcome.
    void finish(LaneCell& c) {
        const Scenario& s = *c.scenario;
        BatchResult& r = (*job_.results)[c.index];
        SeriesWindow& window = c.window;
        const std::size_t count = window.tau.size();
        for (int i = 0; i < N; ++i) {
            std::vector<double>& column = window.X[static_cast<std::size_t>(i) + 1];
            column.resize(count);
            for (std::size_t q = 0; q < count; ++q) column[q] = c.rows[q * N + i];
        }
        r.outcome.status = RunStatus::Finished;
        r.outcome.tau = static_cast<double>(c.last) * c.gridH;
        r.outcome.stats.method = Method::Dop853;
        r.outcome.stats.steps = c.steps;
        r.outcome.stats.rhsEvaluations = c.rhs;
        r.outcome.stats.jacobianEvaluations = 0;
        r.summary = analyseSteadyState(window, s.run.samplesPerPeriod, s.analysis.windowPeriods,
                                       s.excitation.Omega, s.excitation.phase);
        c.busy = false;
        --busy_;
    }

    void fail(int l) {
        LaneCell& c = cells_[l];
        if (!c.busy) return;
        (*job_.failed)[c.index] = 1;
        ++stats_.laneFailures;
        c.busy = false;
        --busy_;
        refill(l);
    }

    // The next cell into lane l, or an idle lane of zeros (finite, never accepted).
    void refill(int l) {
        LaneGroup<N>& g = *g_;
        LaneCell& c = cells_[l];
        const std::size_t pick = job_.next->fetch_add(1);
        if (pick >= job_.order->size()) {
            clearLane(l);
            return;
        }
        const std::size_t index = (*job_.order)[pick];
        const Scenario& s = (*job_.scenarios)[index];
        ++stats_.laneCells;
        c.busy = true;
        ++busy_;
        c.index = index;
        c.scenario = &s;
        c.chain = s.buildChain();
        const double period = s.excitation.period();
        c.gridH = period / s.run.samplesPerPeriod;
        c.tauEnd = s.run.tauEnd;
        c.steps = 0;
        c.rhs = 1;  // the derivative at τ = 0
        for (int i = 0; i < N; ++i) {
            const auto u = static_cast<std::size_t>(i);
            g.aL[i][l] = c.chain.alphaLeft[u];
            g.aR[i][l] = c.chain.alphaRight[u];
            g.bL[i][l] = c.chain.betaLeft[u];
            g.bR[i][l] = c.chain.betaRight[u];
            g.gL[i][l] = c.chain.gammaLeft[u];
            g.gR[i][l] = c.chain.gammaRight[u];
        }
        g.a0[l] = s.excitation.a0;
        g.Om[l] = s.excitation.Omega;
        g.ph[l] = s.excitation.phase;
        g.atol[l] = s.run.atol * kTolScale;
        g.rtol[l] = s.run.rtol * kTolScale;
        g.maxStep[l] = period / 4.0;
        g.t[l] = g.tOld[l] = 0.0;
        g.h[l] = c.gridH / 16.0;
        reject_[l] = false;
        double y0[M] = {}, f0[M];
        const std::vector<double> x0 = s.initialDisplacements();
        for (int i = 0; i < N; ++i) y0[i] = x0[static_cast<std::size_t>(i)];
        for (int i = 0; i < M; ++i) g.x[i][l] = y0[i];
        // The first derivative as Dop853Dense takes it: the kernel at τ = 0 with libm's exciter.
        ChainKernel kernel;
        kernel.n = N;
        kernel.aL = c.chain.alphaLeft.data();
        kernel.aR = c.chain.alphaRight.data();
        kernel.bL = c.chain.betaLeft.data();
        kernel.bR = c.chain.betaRight.data();
        kernel.gL = c.chain.gammaLeft.data();
        kernel.gR = c.chain.gammaRight.data();
        kernel.a0 = s.excitation.a0;
        kernel.Omega = s.excitation.Omega;
        kernel.phase = s.excitation.phase;
        kernel.rhs<N>(y0, f0, 0.0);
        for (int i = 0; i < M; ++i) g.k[0][i][l] = f0[i];

        // The window as runWindowed takes it.
        const double from = analysisWindowStart(s) - 1e-6 * c.gridH;
        auto first = static_cast<std::int64_t>(std::max(0.0, std::ceil(from / c.gridH)));
        while (first > 0 && static_cast<double>(first - 1) * c.gridH >= from) --first;
        while (static_cast<double>(first) * c.gridH < from) ++first;
        c.last = static_cast<std::int64_t>(std::floor(c.tauEnd / c.gridH + 1e-9));
        const auto expected =
            static_cast<std::size_t>(std::max<std::int64_t>(0, c.last - first + 1));
        c.window = SeriesWindow();
        c.window.h = c.gridH;
        c.window.X.assign(N + 1, {});
        c.window.tau.reserve(expected);
        c.window.X[0].reserve(expected);
        c.rows.clear();
        c.rows.reserve(expected * N);
        c.exciter = GridExciter(s.excitation, c.gridH);
        if (first == 0) deliver(c, 0.0, y0);
        c.next = std::max<std::int64_t>(first, 1);
    }

    void clearLane(int l) {
        LaneGroup<N>& g = *g_;
        cells_[l].busy = false;
        for (int i = 0; i < M; ++i) {
            g.x[i][l] = g.xOld[i][l] = g.xn[i][l] = 0.0;
            for (auto& ks : g.k) ks[i][l] = 0.0;
        }
        for (int i = 0; i < N; ++i) {
            g.aL[i][l] = g.aR[i][l] = g.bL[i][l] = g.bR[i][l] = g.gL[i][l] = g.gR[i][l] = 0.0;
        }
        g.a0[l] = g.ph[l] = g.t[l] = g.tOld[l] = 0.0;
        g.Om[l] = g.h[l] = g.maxStep[l] = g.lastStep[l] = g.atol[l] = g.rtol[l] = 1.0;
    }

    LaneJob job_;
    LaneRunStats& stats_;
    std::unique_ptr<LaneGroup<N>> g_;
    LaneCell cells_[L];
    bool reject_[L] = {};
    int busy_ = 0;
};

template <int N>
void runLanes(const LaneJob& job, LaneRunStats& stats) {
    LaneWorker<N>(job, stats).run();
}

// Steps grow with the periods run and with the fastest natural frequency.
double costEstimate(const Scenario& s) {
    const Chain c = s.buildChain();
    double w2 = 0.0;
    for (std::size_t i = 0; i < c.size(); ++i) w2 = std::max(w2, c.omegaSquared(i));
    return s.run.tauEnd * (s.excitation.Omega + std::sqrt(w2) + 0.1);
}

}  // namespace

bool laneEligible(const Scenario& s) {
    return s.size() >= 1 && s.size() <= kMaxLaneOscillators && !s.friction.enabled &&
           s.resolvedMethod() == Method::Dop853 && validate(s).empty();
}

const char* laneIsa() {
#ifdef CHAINLAB_LANE_X86
    __builtin_cpu_init();
    if (__builtin_cpu_supports("x86-64-v4")) return "avx512";
    if (__builtin_cpu_supports("x86-64-v3")) return "avx2";
    return "x86-64";
#else
    return "generic";
#endif
}

std::vector<BatchResult> runBatchLanes(const std::vector<Scenario>& scenarios, int threads,
                                       LaneRunStats* stats) {
    std::vector<BatchResult> results(scenarios.size());
    std::vector<char> failed(scenarios.size(), 0);
    std::vector<std::size_t> byN[kMaxLaneOscillators + 1], scalar;
    std::vector<double> cost(scenarios.size(), 0.0);
    for (std::size_t k = 0; k < scenarios.size(); ++k) {
        if (laneEligible(scenarios[k])) {
            byN[scenarios[k].size()].push_back(k);
            cost[k] = costEstimate(scenarios[k]);
        } else {
            scalar.push_back(k);
        }
    }
    const int useThreads = threads > 0 ? threads : omp_get_max_threads();
    std::vector<LaneRunStats> perThread(static_cast<std::size_t>(useThreads));
    for (std::size_t n = 1; n <= kMaxLaneOscillators; ++n) {
        std::vector<std::size_t>& order = byN[n];
        if (order.empty()) continue;
        // Longest first, so that the last lanes to finish hold short cells.
        std::stable_sort(order.begin(), order.end(),
                         [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
        std::atomic<std::size_t> next{0};
        const LaneJob job{&scenarios, &order, &next, &results, &failed};
        const int groups =
            std::max(1, std::min(useThreads, static_cast<int>((order.size() + L - 1) / L)));
#pragma omp parallel num_threads(groups)
        {
            LaneRunStats& st = perThread[static_cast<std::size_t>(omp_get_thread_num())];
            switch (n) {
                case 1:
                    runLanes<1>(job, st);
                    break;
                case 2:
                    runLanes<2>(job, st);
                    break;
                case 3:
                    runLanes<3>(job, st);
                    break;
                default:
                    runLanes<4>(job, st);
                    break;
            }
        }
    }
    for (std::size_t k = 0; k < scenarios.size(); ++k) {
        if (failed[k]) scalar.push_back(k);
    }
    const int count = static_cast<int>(scalar.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(useThreads)
    for (int q = 0; q < count; ++q) {
        const std::size_t k = scalar[static_cast<std::size_t>(q)];
        results[k] = runAnalysed(scenarios[k]);
    }
    if (stats != nullptr) {
        LaneRunStats total;
        for (const LaneRunStats& s : perThread) {
            total.laneCells += s.laneCells;
            total.laneFailures += s.laneFailures;
            total.iterations += s.iterations;
            total.busyLaneTries += s.busyLaneTries;
            total.denseIterations += s.denseIterations;
        }
        total.scalarCells = scalar.size() - total.laneFailures;
        total.isa = laneIsa();
        *stats = total;
    }
    return results;
}

}  // namespace chainlab::detail
