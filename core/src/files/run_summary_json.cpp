#include "chainlab/files/run_summary_json.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

namespace chainlab {

using nlohmann::json;

json transmissionToJson(const Transmission& t) {
    json j;
    j["penetration_depth"] = t.penetrationDepth ? json(*t.penetrationDepth) : json(nullptr);
    j["decay_per_oscillator"] = t.decayPerOscillator;
    j["fit_oscillators"] = {t.fitFirst, t.fitLast};
    j["definition"] =
        "e-folding length in oscillators: -1/slope of the least-squares line of "
        "ln(harmonic_amplitude_i) against i over fit_oscillators (from i = 1 while it falls, "
        "within the first half of the chain); null when it does not decay";
    return j;
}

json runSummaryToJson(const SteadyStateSummary& summary, const RunOutcome& outcome, double tauEnd,
                      const std::vector<double>& finalState, double finalTau,
                      double wallTimeSeconds) {
    json j;
    json oscillators = json::array();
    for (const OscillatorSummary& o : summary.oscillators) {
        oscillators.push_back({{"i", o.i},
                               {"amplitude", o.amplitude},
                               {"harmonic_amplitude", o.harmonicAmplitude},
                               {"harmonic_phase", o.harmonicPhase},
                               {"min", o.minX},
                               {"max", o.maxX},
                               {"range", o.range},
                               {"dtau_max", o.dtauMax},
                               {"r_max", o.rMax},
                               {"dtau_max_neighbour", o.dtauMaxNeighbour},
                               {"r_max_neighbour", o.rMaxNeighbour},
                               {"regime", regimeName(o.regime)},
                               {"regime_vs_exciter", regimeName(o.regimeVsExciter)}});
    }
    j["oscillators"] = oscillators;
    j["regime"] = regimeName(summary.chainRegime);
    j["analysis_valid"] = summary.valid;
    if (summary.valid) j["response"] = classificationToJson(summary.response);
    if (summary.valid) j["transmission"] = transmissionToJson(transmissionAlongChain(summary));
    j["window_samples"] = summary.windowSamples;
    j["status"] = runStatusName(outcome.status);
    j["tau_end"] = tauEnd;
    if (!outcome.message.empty()) j["message"] = outcome.message;
    j["solver"] = {{"method", methodName(outcome.stats.method)},
                   {"steps", outcome.stats.steps},
                   {"rhs_evaluations", outcome.stats.rhsEvaluations},
                   {"jacobian_evaluations", outcome.stats.jacobianEvaluations}};
    const std::size_t n = finalState.size() / 2;
    j["final"] = {{"tau", finalTau},
                  {"X", std::vector<double>(finalState.begin(), finalState.begin() + long(n))},
                  {"V", std::vector<double>(finalState.begin() + long(n), finalState.end())}};
    j["wall_time_s"] = wallTimeSeconds;
    return j;
}

}  // namespace chainlab
