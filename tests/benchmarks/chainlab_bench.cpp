// Runs one peer workload (W1–W5) through ChainLab's core exactly as a real run does it:
// integration with dense output sampled on the uniform grid (200 samples per period, chunks to a
// sink), the steady-state window and its analysis (amplitudes, harmonic, correlations), plus the
// state at exactly τ_end by dense output for the error against the peers' reference.
// Prints one row in the peers' format (`./peer_gsl header`), so one table holds both.
// --trace: single runs through a Simulator delivering every sample to a sink (what a GUI / CLI
// run does); default: runAnalysed / runBatch, which skip the samples before the window (maps).
//   chainlab-bench run W [--method auto|dop853|dopri5|rosenbrock4] [--threads T] [--reps R]
//                        [--trace 1]
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

#include "chainlab/batch/batch.hpp"
#include "workloads.hpp"

using namespace chainlab;

namespace {

using bench::cpuSeconds;

std::vector<double> readRef(const std::string& name, std::size_t count) {
    const char* dir = std::getenv("PEER_REFDIR");
    std::ifstream in(std::string(dir ? dir : "refs") + "/" + name + ".ref");
    std::vector<double> r;
    double v;
    while (r.size() < count && in >> v) r.push_back(v);
    if (r.size() != count) r.clear();
    return r;
}

int usage() {
    std::fprintf(stderr,
                 "usage: chainlab-bench run W1..W5 [--method M] [--threads T] [--reps R]\n"
                 "  env PEER_REFDIR: directory of W*.ref (default refs)\n");
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3 || std::strcmp(argv[1], "run") != 0) return usage();
    const std::string name = argv[2];
    Method method = Method::Automatic;
    int threads = 1, reps = 3;
    bool trace = false;
    for (int i = 3; i + 1 < argc; i += 2) {
        const std::string opt = argv[i];
        if (opt == "--method" && !methodFromName(argv[i + 1], method)) return usage();
        if (opt == "--threads") threads = std::atoi(argv[i + 1]);
        if (opt == "--reps") reps = std::max(1, std::atoi(argv[i + 1]));
        if (opt == "--trace") trace = std::atoi(argv[i + 1]) != 0;
    }
    bench::Workload w = bench::makeWorkload(name);
    if (w.cells.empty()) return usage();
    for (Scenario& s : w.cells) s.run.method = method;

    double best = INFINITY, bestCpu = 0.0;
    std::vector<BatchResult> results;
    for (int r = 0; r < reps; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        const double c0 = cpuSeconds();
        std::vector<BatchResult> out;
        if (w.cells.size() > 1) {
            out = runBatch(w.cells, threads);
        } else {
            out.push_back(trace ? runAnalysedTrace(w.cells[0]) : runAnalysed(w.cells[0]));
        }
        const double secs =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (secs < best) best = secs, bestCpu = cpuSeconds() - c0;
        results = std::move(out);
    }
    // Totals and the error of the end states, interleaved (X_1, X_1', ...) like the peers.
    unsigned long long steps = 0, rhs = 0, jac = 0;
    bool ok = true;
    const std::size_t n = w.cells[0].size();
    std::vector<double> y;
    for (const BatchResult& b : results) {
        steps += b.outcome.stats.steps;
        rhs += b.outcome.stats.rhsEvaluations;
        jac += b.outcome.stats.jacobianEvaluations;
        ok = ok && b.outcome.status == RunStatus::Finished && b.summary.valid;
        for (std::size_t i = 0; i < n; ++i) {
            y.push_back(b.endState[i]);
            y.push_back(b.endState[n + i]);
        }
    }
    const std::vector<double> ref = readRef(name, y.size());
    double errX = NAN, errState = NAN;
    if (!ref.empty()) {
        errX = errState = 0.0;
        for (std::size_t i = 0; i < y.size(); ++i) {
            const double e = std::fabs(y[i] - ref[i]);
            errState = std::max(errState, e);
            if (i % 2 == 0) errX = std::max(errX, e);
        }
    }
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    std::printf(
        "%s\tchainlab\t%s%s\t%.0e\t%.0e\t%s\t%d\t%.4f\t%.4f\t%llu\t-\t%llu\t%llu\t%.2e\t%.2e"
        "\t%.3g\t%s %d, peak RSS %ld MB, %s\n",
        name.c_str(), methodName(results[0].outcome.stats.method),
        w.cells.size() > 1 ? "-batch" : "", w.cells[0].run.rtol, w.cells[0].run.atol,
        ok ? "ok" : "FAIL", reps, best, bestCpu, steps, rhs, jac, errX, errState,
        double(rhs) / best, trace ? "trace thr" : "threads", threads, usage.ru_maxrss / 1024,
        trace ? "every sample to a sink + analysis" : "window samples + analysis");
    return ok ? 0 : 1;
}
