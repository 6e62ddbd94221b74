// DOP853 in SIMD lanes (steppers/dop853_lanes.hpp): the driver of the lane groups (refill,
// samples, end state, analysis, failures) around the numerics of steppers/dop853_lanes_group.hpp,
// which are compiled here once per ISA (function multiversioning) and chosen by the CPU.
#include "integrate/steppers/dop853_lanes.hpp"

#include "integrate/exciter_sampler.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>

#include "chainlab/analyse/analysis.hpp"

// FMA would round differently from the scalar path (built for plain x86-64): keep a*b+c as two.
// sqrt need not set errno (its arguments are ≥ 0 or NaN), so that it vectorises.
#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off", "no-math-errno")
#endif

#include "integrate/steppers/dop853_chain.hpp"
#include "integrate/steppers/dop853_lanes_group.hpp"

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__ELF__) && \
    !defined(CHAINLAB_NO_LANE_CLONES)  // CMake option CHAINLAB_LANE_CLONES
#define CHAINLAB_LANE_CLONES \
    __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#define CHAINLAB_LANE_X86 1
#else
#define CHAINLAB_LANE_CLONES
#endif

namespace chainlab::detail {

using lanes::L;
using lanes::LaneGroup;

namespace {

// The bookkeeping of the cell in one lane (scalar code).
struct LaneCell {
    std::size_t index = 0;
    const Scenario* scenario = nullptr;
    Chain chain;
    double gridH = 0.0, tauEnd = 0.0;
    std::int64_t next = 0, last = 0;
    std::uint64_t steps = 0, rhs = 0;
    double denseStep = NAN;  // t_old of the last step whose dense output was counted
    bool haveEnd = false;    // the end state is in the result
    double period = 0.0;
    std::int64_t probeK = 1;  // the next whole period for the probe
    double probeTau = HUGE_VAL;
    SeriesWindow window;
    std::vector<double> rows;
    ExciterSampler exciter;
};

// The numeric parts, one set of clones per n (target_clones does not take templates).
#define CHAINLAB_LANE_FUNCTIONS(NN)                                     \
    CHAINLAB_LANE_CLONES void tryStep##NN(LaneGroup<NN>& g) {           \
        g.tryStep();                                                    \
    }                                                                   \
    CHAINLAB_LANE_CLONES void acceptStep##NN(LaneGroup<NN>& g) {        \
        g.acceptStep();                                                 \
    }                                                                   \
    CHAINLAB_LANE_CLONES void prepareDense##NN(LaneGroup<NN>& g) {      \
        g.prepareDense<NN>();                                           \
    }                                                                   \
    CHAINLAB_LANE_CLONES void prepareDenseState##NN(LaneGroup<NN>& g) { \
        g.prepareDense<2 * NN>();                                       \
    }                                                                   \
    void tryStep(LaneGroup<NN>& g) {                                    \
        tryStep##NN(g);                                                 \
    }                                                                   \
    void acceptStep(LaneGroup<NN>& g) {                                 \
        acceptStep##NN(g);                                              \
    }                                                                   \
    void prepareDense(LaneGroup<NN>& g) {                               \
        prepareDense##NN(g);                                            \
    }                                                                   \
    void prepareDenseState(LaneGroup<NN>& g) {                          \
        prepareDenseState##NN(g);                                       \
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
    std::vector<char>* done = nullptr;
    const LaneBatchOptions* options = nullptr;
};

bool cancelled(const LaneBatchOptions& o) {
    return o.cancel != nullptr && o.cancel->load(std::memory_order_relaxed);
}

void report(const LaneBatchOptions& o, std::size_t index, const BatchResult& result) {
    if (!o.onResult) return;
    // A mutex, not an OpenMP critical section: lanes also run on threads that OpenMP did not
    // start (a GUI dock's worker), and LLVM's libomp faults in a critical section taken on such
    // a thread once an earlier one has ended.
    static std::mutex reporting;
    const std::lock_guard<std::mutex> lock(reporting);
    o.onResult(index, result);
}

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
            if (cancelled(*job_.options)) return;
            ++stats_.iterations;
            stats_.busyLaneTries += static_cast<std::uint64_t>(busy_);
            tryStep(g);
            // A lane refilled clears its bits in the masks (refill), so each loop below takes
            // the mask as it is before it.
            for (std::uint32_t m = g.failedMask; m != 0; m &= m - 1) fail(lowestLane(m));
            if (g.acceptedMask == 0) continue;
            acceptStep(g);
            for (std::uint32_t m = g.failedMask; m != 0; m &= m - 1) fail(lowestLane(m));
            if (g.denseMask != 0) {
                ++stats_.denseIterations;
                prepareDense(g);  // for the positions
                for (std::uint32_t m = g.denseMask; m != 0; m &= m - 1) sample(lowestLane(m));
            }
            if (job_.options->probe != nullptr) probe();
            for (std::uint32_t m = g.endedMask; m != 0; m &= m - 1) end(lowestLane(m));
        }
    }

  private:
    static int lowestLane(std::uint32_t mask) { return __builtin_ctz(mask); }

    // The lane's tries (kStages − 1 evaluations each) and accepted steps (one FSAL evaluation
    // each), counted by the group, into the cell's counts.
    void takeCounts(int l) {
        LaneGroup<N>& g = *g_;
        LaneCell& c = cells_[l];
        const auto tries = static_cast<std::uint64_t>(g.tries[l]);
        const auto accepts = static_cast<std::uint64_t>(g.accepts[l]);
        c.rhs += tries * (lanes::T::kStages - 1) + accepts;
        c.steps += accepts;
        g.tries[l] = g.accepts[l] = 0.0;
    }

    // The samples in the lane's last step from the dense output, a sample at τ_end as the end
    // state (Dop853Engine::stateAt: the exact end step).
    void sample(int l) {
        LaneGroup<N>& g = *g_;
        LaneCell& c = cells_[l];
        double state[N];
        while (c.next <= c.last && static_cast<double>(c.next) * c.gridH <= g.t[l]) {
            const double tau = static_cast<double>(c.next) * c.gridH;
            if (tau == c.tauEnd) {
                endState(l);
                deliver(c, tau, (*job_.results)[c.index].endState.data());
            } else {
                countDense(l);
                g.stateAt(l, tau, state, N);  // the window holds positions only
                deliver(c, tau, state);
            }
            ++c.next;
        }
        g.nextSampleTau[l] = c.next <= c.last ? static_cast<double>(c.next) * c.gridH : HUGE_VAL;
    }

    // The probe (batch.hpp) at the whole periods in the lanes' last steps, by dense output of
    // the whole state; a cell it stops ends there and its lane is refilled.
    void probe() {
        LaneGroup<N>& g = *g_;
        const StroboscopicProbe& look = *job_.options->probe;
        bool prepared = false;
        double state[M];
        for (int l = 0; l < L; ++l) {
            LaneCell& c = cells_[l];
            if (g.accepted[l] == 0.0) continue;
            while (c.probeTau <= g.t[l]) {
                if (!prepared) {
                    prepareDenseState(g);
                    prepared = true;
                }
                countDense(l);
                g.stateAt(l, c.probeTau, state);
                if (look(c.index, c.probeK, state)) {
                    stopByProbe(l, state);
                    break;
                }
                ++c.probeK;
                const double next = static_cast<double>(c.probeK) * c.period;
                c.probeTau = next < c.tauEnd ? next : HUGE_VAL;
            }
        }
    }

    void stopByProbe(int l, const double* state) {
        takeCounts(l);
        LaneCell& c = cells_[l];
        BatchResult& r = (*job_.results)[c.index];
        r.outcome.status = RunStatus::Finished;
        r.outcome.tau = c.probeTau;
        r.outcome.stats.method = Method::Dop853;
        r.outcome.stats.steps = c.steps;
        r.outcome.stats.rhsEvaluations = c.rhs;
        r.outcome.stats.jacobianEvaluations = 0;
        r.endState.assign(state, state + M);
        r.stoppedByProbe = true;
        (*job_.done)[c.index] = 1;
        report(*job_.options, c.index, r);
        --busy_;
        refill(l);
    }

    // The 3 evaluations of the dense output, counted once per step in which it is used, as the
    // scalar stepper prepares it on its first interpolation.
    void countDense(int l) {
        LaneCell& c = cells_[l];
        if (c.denseStep == g_->tOld[l]) return;
        c.rhs += 3;
        c.denseStep = g_->tOld[l];
    }

    // The state at exactly τ_end into the cell's result, as Dop853Dense::exactStateAt takes it:
    // a step of its own from the start of the last step (the scalar stepper's code on this
    // lane's numbers), the interpolant only where that gives up.
    void endState(int l) {
        LaneGroup<N>& g = *g_;
        LaneCell& c = cells_[l];
        if (c.haveEnd) return;
        c.haveEnd = true;
        std::vector<double>& out = (*job_.results)[c.index].endState;
        out.resize(M);
        const double h = c.tauEnd - g.tOld[l];
        if (c.tauEnd == g.t[l]) {
            for (int i = 0; i < M; ++i) out[static_cast<std::size_t>(i)] = g.x[i][l];
        } else if (!(h > 0.0) || h > g.lastStep[l]) {
            prepareDenseState(g);  // the whole state (recomputes the others' the same)
            countDense(l);
            g.stateAt(l, c.tauEnd, out.data());
        } else {
            double xo[M], k0[M];
            for (int i = 0; i < M; ++i) {
                xo[i] = g.xOld[i][l];
                k0[i] = g.k[12][i][l];  // f(t_old) after acceptStep
            }
            KernelSystem<N> system{cellKernel(c), &c.rhs};
            endStepper_.stepFrom(system, xo, k0, g.tOld[l], h, out.data());
        }
    }

    // A lane past τ_end: its end state, the analysis, the lane refilled.
    void end(int l) {
        takeCounts(l);
        endState(l);
        finish(cells_[l]);
        refill(l);
    }

    static ChainKernel cellKernel(const LaneCell& c) {
        const Scenario& s = *c.scenario;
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
        return kernel;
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
        (*job_.done)[c.index] = 1;
        report(*job_.options, c.index, r);
        --busy_;
    }

    void fail(int l) {
        LaneCell& c = cells_[l];
        (*job_.failed)[c.index] = 1;
        ++stats_.laneFailures;
        --busy_;
        refill(l);
    }

    // The next cell into lane l, or an idle lane of zeros (finite, never accepted).
    void refill(int l) {
        LaneGroup<N>& g = *g_;
        LaneCell& c = cells_[l];
        g.accepted[l] = g.failed[l] = g.dense[l] = g.rejected[l] = 0.0;
        const std::uint32_t others = ~(std::uint32_t{1} << l);
        g.acceptedMask &= others;
        g.failedMask &= others;
        g.denseMask &= others;
        g.endedMask &= others;
        g.tries[l] = g.accepts[l] = 0.0;
        g.tauEnd[l] = HUGE_VAL;
        const std::size_t pick = job_.next->fetch_add(1);
        if (pick >= job_.order->size()) {
            clearLane(l);
            return;
        }
        const std::size_t index = (*job_.order)[pick];
        const Scenario& s = (*job_.scenarios)[index];
        ++stats_.laneCells;
        g.busy[l] = 1.0;
        ++busy_;
        c.index = index;
        c.scenario = &s;
        c.chain = s.buildChain();
        const double period = s.excitation.period();
        c.gridH = period / s.run.samplesPerPeriod;
        c.tauEnd = s.run.tauEnd;
        g.tauEnd[l] = c.tauEnd;
        c.steps = 0;
        c.rhs = 1;  // the derivative at τ = 0
        c.denseStep = NAN;
        c.haveEnd = false;
        c.period = period;
        c.probeK = 1;
        c.probeTau = period < c.tauEnd ? period : HUGE_VAL;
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
        g.atol[l] = s.run.atol * dop853::kTolScale;
        g.rtol[l] = s.run.rtol * dop853::kTolScale;
        g.maxStep[l] = period / 4.0;
        g.t[l] = g.tOld[l] = 0.0;
        g.h[l] = c.gridH / 16.0;
        g.piLogDivisor[l] = dop853::piLogDivisor(dop853::kLogOldMin);
        double y0[M] = {}, f0[M];
        const std::vector<double> start = s.initialState();
        for (int i = 0; i < M; ++i) y0[i] = start[static_cast<std::size_t>(i)];
        for (int i = 0; i < M; ++i) g.x[i][l] = y0[i];
        // The first derivative as Dop853Dense takes it: the kernel at τ = 0 with libm's exciter.
        cellKernel(c).rhs<N>(y0, f0, 0.0);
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
        c.exciter = ExciterSampler(s.excitation, c.gridH);
        if (first == 0) deliver(c, 0.0, y0);
        c.next = std::max<std::int64_t>(first, 1);
        g.nextSampleTau[l] = c.next <= c.last ? static_cast<double>(c.next) * c.gridH : HUGE_VAL;
    }

    void clearLane(int l) {
        LaneGroup<N>& g = *g_;
        g.busy[l] = 0.0;
        for (int i = 0; i < M; ++i) {
            g.x[i][l] = g.xOld[i][l] = g.xn[i][l] = 0.0;
            for (auto& ks : g.k) ks[i][l] = 0.0;
        }
        for (int i = 0; i < N; ++i) {
            g.aL[i][l] = g.aR[i][l] = g.bL[i][l] = g.bR[i][l] = g.gL[i][l] = g.gR[i][l] = 0.0;
        }
        g.a0[l] = g.ph[l] = g.t[l] = g.tOld[l] = 0.0;
        g.Om[l] = g.h[l] = g.maxStep[l] = g.lastStep[l] = g.atol[l] = g.rtol[l] = 1.0;
        g.piLogDivisor[l] = 0.0;
        g.nextSampleTau[l] = HUGE_VAL;
    }

    LaneJob job_;
    LaneRunStats& stats_;
    std::unique_ptr<LaneGroup<N>> g_;
    LaneCell cells_[L];
    int busy_ = 0;
    Dop853Dense<M> endStepper_{1.0, 1.0};  // only its stepFrom: the exact end of a cell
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
                                       LaneRunStats* stats, const LaneBatchOptions& options) {
    std::vector<BatchResult> results(scenarios.size());
    std::vector<char> failed(scenarios.size(), 0), done(scenarios.size(), 0);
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
    // One cache line each: the workers count into them every iteration (adjacent counters of
    // two threads in one line went back and forth between the cores at every step).
    struct alignas(64) ThreadStats {
        LaneRunStats s;
    };
    std::vector<ThreadStats> perThread(static_cast<std::size_t>(useThreads));
    for (std::size_t n = 1; n <= kMaxLaneOscillators; ++n) {
        std::vector<std::size_t>& order = byN[n];
        if (order.empty()) continue;
        // Longest first, so that the last lanes to finish hold short cells.
        std::stable_sort(order.begin(), order.end(),
                         [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
        std::atomic<std::size_t> next{0};
        const LaneJob job{&scenarios, &order, &next, &results, &failed, &done, &options};
        const int groups =
            std::max(1, std::min(useThreads, static_cast<int>((order.size() + L - 1) / L)));
#pragma omp parallel num_threads(groups)
        {
            LaneRunStats& st = perThread[static_cast<std::size_t>(omp_get_thread_num())].s;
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
        if (cancelled(options)) continue;
        results[k] = options.probe != nullptr
                         ? runAnalysedProbed(scenarios[k], options.cancel, *options.probe, k)
                         : runAnalysed(scenarios[k], options.cancel);
        done[k] = 1;
        report(options, k, results[k]);
    }
    for (std::size_t k = 0; k < scenarios.size(); ++k) {
        if (done[k]) continue;
        results[k] = BatchResult();
        results[k].outcome.status = RunStatus::Cancelled;
    }
    if (stats != nullptr) {
        LaneRunStats total;
        for (const ThreadStats& t : perThread) {
            const LaneRunStats& s = t.s;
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
