// The peer workloads W1–W5 of ../shared/peers/README.md as ChainLab scenarios (uniform chain,
// SPEC §3), shared by the side-by-side runner and the Google Benchmark suite.
#pragma once

#include <time.h>

#include <cmath>
#include <string>
#include <vector>

#include "chainlab/model/model.hpp"

namespace chainlab::bench {

struct Workload {
    std::string name;
    std::vector<Scenario> cells;  // one run, or the 32 × 32 map of W5
};

inline Scenario peerScenario(std::size_t n, double alpha, double Omega, double tauEnd) {
    Scenario s = basicScenario(n);
    s.chain.alpha = alpha;
    s.excitation.Omega = Omega;
    s.run.tauEnd = tauEnd;
    s.run.rtol = 1e-8;
    s.run.atol = 1e-10;
    s.run.samplesPerPeriod = 200;
    return s;
}

// tauScale shortens every run (for the quick Google Benchmark cases); 1 = the peers' horizon.
inline Workload makeWorkload(const std::string& name, double tauScale = 1.0) {
    Workload w{name, {}};
    if (name == "W1") w.cells.push_back(peerScenario(3, 1.0, 2.0736, 3000 * tauScale));
    if (name == "W2") w.cells.push_back(peerScenario(10, 1.0, 2.0736, 20000 * tauScale));
    if (name == "W3") {
        Scenario s = peerScenario(10, 1.0, 0.1, 1000 * tauScale);
        s.friction.enabled = true;
        s.friction.mu = 0.05;
        s.friction.eta = 1e5;
        s.excitation.a0 = 2.5;
        s.initialX = {0.0};
        w.cells.push_back(s);
    }
    if (name == "W4") w.cells.push_back(peerScenario(1000, 1.0, 1.0, 500 * tauScale));
    if (name == "W5") {
        const int G = 32;
        const double h = (3.0 - 0.1) / (G - 1);
        for (int k = 0; k < G * G; ++k) {  // the peers' order: α slow, Ω fast
            w.cells.push_back(
                peerScenario(3, 0.1 + h * (k / G), 0.1 + h * (k % G), 3000 * tauScale));
        }
    }
    return w;
}

// CPU seconds of the whole process (all threads): unlike wall time, not inflated by a busy machine.
inline double cpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

}  // namespace chainlab::bench
