// The W5 map (32 × 32 cells, n = 3) through DOP853 in SIMD lanes against the scalar path
// (runAnalysed per cell, as runBatch did before lanes), alternating, best of R repetitions of
// each: wall and CPU time, steps, evaluations, lane occupancy, and the largest difference of the
// end states and of Δτ_max between the two. The cores of a shared machine are busy: the best
// CPU time is the comparable number.
//   lanes-bench [--tau-scale S] [--threads T] [--reps R] [--scalar 0|1]
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "chainlab/batch/batch.hpp"
#include "integrate/steppers/dop853_lanes.hpp"
#include "workloads.hpp"

using namespace chainlab;

namespace {

using bench::cpuSeconds;

std::vector<BatchResult> runScalar(const std::vector<Scenario>& cells, int threads) {
    std::vector<BatchResult> out(cells.size());
    const int count = static_cast<int>(cells.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (int k = 0; k < count; ++k) out[std::size_t(k)] = runAnalysed(cells[std::size_t(k)]);
    return out;
}

struct Timing {
    double wall = INFINITY, cpu = INFINITY;
};

template <class F>
std::vector<BatchResult> timed(F&& run, Timing& t) {
    const auto w0 = std::chrono::steady_clock::now();
    const double c0 = cpuSeconds();
    std::vector<BatchResult> out = run();
    t.cpu = std::min(t.cpu, cpuSeconds() - c0);
    t.wall = std::min(t.wall,
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count());
    return out;
}

void totals(const std::vector<BatchResult>& r, unsigned long long& steps, unsigned long long& rhs) {
    steps = rhs = 0;
    for (const BatchResult& b : r) {
        steps += b.outcome.stats.steps;
        rhs += b.outcome.stats.rhsEvaluations;
    }
}

}  // namespace

int main(int argc, char** argv) {
    double tauScale = 1.0;
    int threads = 1, reps = 3;
    bool scalar = true;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--tau-scale")) tauScale = std::atof(argv[i + 1]);
        if (!std::strcmp(argv[i], "--threads")) threads = std::max(1, std::atoi(argv[i + 1]));
        if (!std::strcmp(argv[i], "--reps")) reps = std::max(1, std::atoi(argv[i + 1]));
        if (!std::strcmp(argv[i], "--scalar")) scalar = std::atoi(argv[i + 1]) != 0;
    }
    const bench::Workload w = bench::makeWorkload("W5", tauScale);
    Timing tl, ts;
    std::vector<BatchResult> lanes, ref;
    detail::LaneRunStats stats;
    for (int r = 0; r < reps; ++r) {
        lanes = timed([&] { return detail::runBatchLanes(w.cells, threads, &stats); }, tl);
        if (scalar) ref = timed([&] { return runScalar(w.cells, threads); }, ts);
    }
    unsigned long long steps, rhs;
    totals(lanes, steps, rhs);
    std::printf(
        "W5 x%.3g lanes (%s, %d lanes) threads %d: best wall %.3f s, cpu %.3f s; "
        "%llu steps, %llu RHS; lane occupancy %.3f, dense iterations %.3f\n",
        tauScale, stats.isa, detail::kLanes, threads, tl.wall, tl.cpu, steps, rhs,
        double(stats.busyLaneTries) / double(stats.iterations * detail::kLanes),
        double(stats.denseIterations) / double(stats.iterations));
    if (!scalar) return 0;
    totals(ref, steps, rhs);
    double dState = 0.0, dShift = 0.0;
    for (std::size_t k = 0; k < ref.size(); ++k) {
        for (std::size_t i = 0; i < ref[k].endState.size(); ++i) {
            dState = std::max(dState, std::fabs(ref[k].endState[i] - lanes[k].endState[i]));
        }
        for (std::size_t i = 0; i < ref[k].summary.oscillators.size(); ++i) {
            dShift = std::max(dShift, std::fabs(ref[k].summary.oscillators[i].dtauMax -
                                                lanes[k].summary.oscillators[i].dtauMax));
        }
    }
    std::printf(
        "W5 x%.3g scalar threads %d: best wall %.3f s, cpu %.3f s; %llu steps, %llu RHS; "
        "lanes/scalar cpu %.3f; max |Δ end state| %.2e, max |Δ Δτ_max| %.2e\n",
        tauScale, threads, ts.wall, ts.cpu, steps, rhs, tl.cpu / ts.cpu, dState, dShift);
    return 0;
}
