// Helpers shared by the physics tests: run a scenario and analyse its steady-state window.
#pragma once

#include <random>
#include <vector>

#include "chainlab/analyse/analysis.hpp"
#include "chainlab/integrate/simulate.hpp"
#include "chainlab/model/model.hpp"

namespace chainlab::testing {

struct AnalysedRun {
    RunOutcome outcome;
    SteadyStateSummary summary;
    SeriesWindow window;
};

// A chain with independent random coefficients on every link side (no masses behind it, so
// not symmetrisable in general): α in [lo, hi], β = betaScale·U, γ = 0.05·U.
inline Chain randomLinkChain(std::size_t n, std::mt19937& rng, double lo, double hi,
                             double betaScale) {
    std::uniform_real_distribution<double> u(lo, hi);
    Chain c;
    for (std::size_t i = 0; i < n; ++i) {
        const bool last = i + 1 == n;
        c.alphaLeft.push_back(u(rng));
        c.alphaRight.push_back(last ? 0.0 : u(rng));
        c.betaLeft.push_back(betaScale * u(rng));
        c.betaRight.push_back(last ? 0.0 : betaScale * u(rng));
        c.gammaLeft.push_back(0.05 * u(rng));
        c.gammaRight.push_back(last ? 0.0 : 0.05 * u(rng));
    }
    return c;
}

inline AnalysedRun runAndAnalyse(const Scenario& scenario) {
    AnalysedRun run;
    Simulator simulator(scenario);
    WindowCollector collector(scenario.size(), analysisWindowStart(scenario), simulator.gridStep());
    run.outcome = simulator.advanceTo(scenario.run.tauEnd,
                                      [&](TraceChunkPtr chunk) { collector.add(*chunk); });
    run.window = collector.window();
    run.summary = analyseSteadyState(run.window, scenario.run.samplesPerPeriod,
                                     scenario.analysis.windowPeriods, scenario.excitation.Omega);
    return run;
}

}  // namespace chainlab::testing
