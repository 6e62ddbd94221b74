// The JSON summary of a run (`simulate --json`) and of its transmission along the chain.
#pragma once

#include <cstdio>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "chainlab/analyse/analysis.hpp"
#include "chainlab/analyse/transmission.hpp"
#include "chainlab/integrate/simulate.hpp"

namespace chainlab {

// penetration_depth (null when none), decay_per_oscillator, fit_oscillators [first, last] and
// the definition in words: the "transmission" of a run summary.
nlohmann::json transmissionToJson(const Transmission& transmission);

// JSON summary of a run, as documented in the README (`simulate --json`): tauEnd is the
// scenario's τ_end, finalTau the time of finalState (τ_end for a finished run).
nlohmann::json runSummaryToJson(const SteadyStateSummary& summary, const RunOutcome& outcome,
                                double tauEnd, const std::vector<double>& finalState,
                                double finalTau, double wallTimeSeconds);

// runSummaryToJson(...) with the members of the object `extra` added (e.g. the provenance;
// they replace summary members of the same name), written to file as that document's
// dump(indent) would write it, byte for byte, without building the document: a long chain's
// summary has tens of thousands of values. False when the file reports a write error.
bool writeRunSummaryJson(std::FILE* file, const SteadyStateSummary& summary,
                         const RunOutcome& outcome, double tauEnd,
                         const std::vector<double>& finalState, double finalTau,
                         double wallTimeSeconds, const nlohmann::json& extra, int indent);

}  // namespace chainlab
