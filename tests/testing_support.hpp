// Helpers shared by the physics tests: run a scenario and analyse its steady-state window.
#pragma once

#include <vector>

#include "chainlab/analysis.hpp"
#include "chainlab/model.hpp"
#include "chainlab/simulate.hpp"

namespace chainlab::testing {

struct AnalysedRun {
    RunOutcome outcome;
    SteadyStateSummary summary;
    SeriesWindow window;
};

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
