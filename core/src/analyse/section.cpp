#include "chainlab/analyse/section.hpp"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

namespace chainlab {

using nlohmann::json;

namespace {

// Beyond this the points of one run would not fit in memory for long chains anyway.
constexpr int kMaxSectionPeriods = 10000000;

}  // namespace

std::vector<Problem> validateSectionSettings(const SectionSettings& s) {
    std::vector<Problem> problems;
    if (s.transientPeriods < 0 || s.transientPeriods > kMaxSectionPeriods) {
        problems.push_back({"transient_periods", "must be between 0 and 1e7 (is " +
                                                     std::to_string(s.transientPeriods) + ")"});
    }
    if (s.periods < 1 || s.periods > kMaxSectionPeriods) {
        problems.push_back(
            {"periods", "must be between 1 and 1e7 (is " + std::to_string(s.periods) + ")"});
    }
    if (!(s.phase >= 0.0 && s.phase < 1.0)) {
        problems.push_back({"phase", "must be a fraction of the period in [0, 1)"});
    }
    return problems;
}

StroboscopicSection stroboscopicSection(const Scenario& scenario, const SectionSettings& settings,
                                        const std::atomic<bool>* cancel) {
    StroboscopicSection section;
    section.n = scenario.size();
    section.Omega = scenario.excitation.Omega;
    section.a0 = scenario.excitation.a0;
    const std::vector<Problem> problems = validateSectionSettings(settings);
    if (!problems.empty()) {
        section.outcome.status = RunStatus::Failed;
        section.outcome.message = "invalid section settings: " + toString(problems.front());
        return section;
    }
    const double period = scenario.excitation.period();
    const auto K = static_cast<std::size_t>(settings.periods);
    const double P = settings.transientPeriods;
    Scenario run = scenario;
    // The run ends at (P + K)T; the Dop853 engine lands its last step exactly on run.tauEnd.
    run.run.tauEnd = (P + static_cast<double>(K)) * period;
    Simulator simulator(run);
    const std::size_t n = section.n;
    section.tau.reserve(K);
    section.states.reserve(K * 2 * n);
    std::vector<double> y;
    for (std::size_t k = 0; k < K; ++k) {
        // (P + k + phase)T rather than an accumulated sum: no drift over 1e7 periods.
        const double tau = (P + static_cast<double>(k) + settings.phase) * period;
        section.outcome = simulator.skipTo(tau, y, cancel);
        if (section.outcome.status != RunStatus::Finished) return section;
        section.tau.push_back(tau);
        section.states.insert(section.states.end(), y.begin(), y.end());
    }
    section.outcome = simulator.skipTo(run.run.tauEnd, section.endState, cancel);
    if (section.outcome.status != RunStatus::Finished) section.endState.clear();
    return section;
}

ResponseClassification classifyResponse(const StroboscopicSection& section,
                                        const ClassificationSettings& settings,
                                        std::optional<double> largestLyapunov) {
    SectionPoints points;
    points.n = section.n;
    points.Omega = section.Omega;
    points.a0 = section.a0;
    points.count = section.points();
    points.states = section.states.data();
    return classifyResponse(points, settings, largestLyapunov);
}

json sectionSummaryToJson(const StroboscopicSection& section, const SectionSettings& settings,
                          const ResponseClassification& classification) {
    json j;
    j["settings"] = {{"transient_periods", settings.transientPeriods},
                     {"periods", settings.periods},
                     {"phase", settings.phase},
                     {"Omega", section.Omega},
                     {"period", 2.0 * M_PI / section.Omega}};
    j["classification"] = classificationToJson(classification);
    json points = json::array();
    for (std::size_t k = 0; k < section.points(); ++k) {
        json X = json::array(), V = json::array();
        for (std::size_t i = 0; i < section.n; ++i) {
            X.push_back(section.X(k, i));
            V.push_back(section.V(k, i));
        }
        points.push_back({{"k", k}, {"tau", section.tau[k]}, {"X", X}, {"V", V}});
    }
    j["points"] = points;
    j["end_state"] = section.endState;
    j["solver"] = {{"status", runStatusName(section.outcome.status)},
                   {"message", section.outcome.message},
                   {"tau", section.outcome.tau},
                   {"method", methodName(section.outcome.stats.method)},
                   {"steps", section.outcome.stats.steps},
                   {"rhs_evaluations", section.outcome.stats.rhsEvaluations}};
    return j;
}

}  // namespace chainlab
