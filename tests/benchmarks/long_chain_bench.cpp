// Long chains: the cost per oscillator per unit τ of a run of n = 1e5 (τ = 50, no friction)
// against W4's (n = 1000, τ = 500), and the cost per step with dry friction (η = 1e5, the
// tridiagonal Rosenbrock solver) at n = 1e3 and 1e4; each case in its own process so that its
// peak RSS is its own.
//   long-chain-bench CASE [--reps R] [--spp S] [--window K] [--tau T]
//   CASE: W4 | L100k (window-only run, as simulate without --csv) | L100k-trace (every sample
//         delivered, as simulate --csv / the GUI) | L10k (as L100k at n = 1e4) | F1k | F10k
//         (friction)
//
// Measured (process CPU time of one run, all threads; 2 cores shared with other sessions'
// builds; rounds of W4 then L100k, old and new build alternating; medians, the ratio's of the
// rounds' ratios):
//                         W4 ns/osc/τ  L100k ns/osc/τ  L100k / W4  L100k user, sys  peak RSS
//   load 11.9-13.7, 10 rounds
//   before (daace4b)      166          354             2.13        1.55 s, 0.16 s   427 MB
//   after (branch tip)    160          271             1.73        1.22 s, 0.11 s   411 MB
//   load 4.2-4.3, 15 rounds
//   before (daace4b)      170          317             1.89        1.45 s, 0.12 s   427 MB
//   after (branch tip)    167          268             1.55        1.18 s, 0.10 s   411 MB
//   load 6.4-6.6, 6 rounds (user and sys time not recorded)
//   before (ecb4bbe)      158          261             1.69        -                411 MB
//   after (longchain2)    153          204             1.34        -                412 MB
// (W4's peak RSS 42.6 MB in all.) The last rows: the transient's steps keep their stages in a
// buffer of a block per stage (Dop853Dense::setDenseFrom) instead of streaming 11 stage rows
// of 1.6 MB each through memory at every step; the window's steps still keep them in the rows.
// What remains above W4: those window steps, the window's dense output and samples, and the
// kernel's zeroing of the 322 MB window on the helper thread (0.07-0.8 s of system time from
// run to run; W4's 34 MB: 0-0.01 s).
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "chainlab/batch/batch.hpp"
#include "chainlab/integrate/simulate.hpp"
#include "workloads.hpp"

using namespace chainlab;

namespace {

Scenario frictionChain(std::size_t n) {
    Scenario s = bench::makeWorkload("W3").cells.front();  // W3's friction, a0 = 2.5, Ω = 0.1
    s.chain.n = n;
    s.run.tauEnd = 20;
    s.run.samplesPerPeriod = 200;
    s.analysis.windowPeriods = 1;
    return s;
}

bool makeCase(const std::string& name, Scenario& s, bool& trace) {
    trace = false;
    if (name == "W4" || name == "W4-trace") {
        s = bench::makeWorkload("W4").cells.front();
        trace = name == "W4-trace";
    } else if (name == "L100k" || name == "L100k-trace" || name == "L10k") {
        // W4's chain and settings at n = 1e5 (or 1e4) and τ = 50, with the window W4 has in
        // proportion: W4 analyses 20 + 1 of its 80 periods (26 %), these 1 + 1 of 8 (25 %). 20
        // periods would be longer than the run (and 6.7 GB, window_memory.hpp).
        s = bench::peerScenario(name == "L10k" ? 10000 : 100000, 1.0, 1.0, 50.0);
        s.analysis.windowPeriods = 1;
        trace = name == "L100k-trace";
    } else if (name == "F1k") {
        s = frictionChain(1000);
    } else if (name == "F10k") {
        s = frictionChain(10000);
    } else {
        return false;
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr,
                     "usage: long-chain-bench W4|L100k|L100k-trace|L10k|F1k|F10k [--reps R]\n");
        return 2;
    }
    Scenario s;
    bool trace = false;
    if (!makeCase(argv[1], s, trace)) {
        std::fprintf(stderr, "unknown case %s\n", argv[1]);
        return 2;
    }
    int reps = 1;
    for (int i = 2; i + 1 < argc; i += 2) {
        if (std::strcmp(argv[i], "--reps") == 0) reps = std::max(1, std::atoi(argv[i + 1]));
        if (std::strcmp(argv[i], "--spp") == 0) s.run.samplesPerPeriod = std::atoi(argv[i + 1]);
        if (std::strcmp(argv[i], "--window") == 0)
            s.analysis.windowPeriods = std::atoi(argv[i + 1]);
        if (std::strcmp(argv[i], "--tau") == 0) s.run.tauEnd = std::atof(argv[i + 1]);
    }
    double best = 1e300;
    SolverStats stats;
    for (int r = 0; r < reps; ++r) {
        const double cpu0 = bench::cpuSeconds();
        if (trace) {
            std::size_t samples = 0;
            const RunOutcome o = simulate(s, [&](TraceChunkPtr c) { samples += c->samples(); });
            stats = o.stats;
            if (o.status != RunStatus::Finished) return 3;
        } else {
            // As simulate does it: the window's pages prepared beside the transient.
            const BatchResult b = runAnalysedAlone(s);
            stats = b.outcome.stats;
            if (b.outcome.status != RunStatus::Finished) return 3;
        }
        best = std::min(best, bench::cpuSeconds() - cpu0);
    }
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const double n = double(s.size()), tau = s.run.tauEnd;
    std::printf(
        "%-12s n = %6.0f  tau = %5.0f  %-11s  cpu %8.3f s  steps %7llu  per step %9.3f ms  "
        "per step per oscillator %7.1f ns  per oscillator per tau %7.1f ns  peak RSS %7.1f MB\n",
        argv[1], n, tau, methodName(stats.method), best,
        static_cast<unsigned long long>(stats.steps), 1e3 * best / double(stats.steps),
        1e9 * best / double(stats.steps) / n, 1e9 * best / n / tau, usage.ru_maxrss / 1024.0);
    return 0;
}
