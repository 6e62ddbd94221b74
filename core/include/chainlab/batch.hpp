// Many independent runs at once (maps, sweeps): each scenario is integrated to its τ_end with
// the same sampling and steady-state analysis as a single run (simulate.hpp, analysis.hpp), the
// runs spread over the cores with OpenMP. Only the analysis window is held per run.
#pragma once

#include <cstddef>
#include <vector>

#include "chainlab/analysis.hpp"
#include "chainlab/model.hpp"
#include "chainlab/simulate.hpp"

namespace chainlab {

struct BatchResult {
    RunOutcome outcome;
    SteadyStateSummary summary;
    std::vector<double> endState;  // [X_1..X_n, V_1..V_n] at exactly τ_end (dense output)
};

// threads = 0: all cores. Results are in the order of the scenarios and do not depend on the
// number of threads.
std::vector<BatchResult> runBatch(const std::vector<Scenario>& scenarios, int threads = 0);

// One run of the batch: what runBatch does for each scenario. No trace is kept, so the samples
// before the analysis window are not computed (the steps are the same as with a trace).
BatchResult runAnalysed(const Scenario& scenario);

// The same result through a Simulator delivering every sample of the run to a sink, as an
// interactive or CLI run does (for comparison and benchmarks).
BatchResult runAnalysedTrace(const Scenario& scenario);

}  // namespace chainlab
