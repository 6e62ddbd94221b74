// The stroboscopic (Poincaré) section of the forced chain: the state [X_1..X_n, V_1..V_n] of the
// full equations of motion (Eq. 7, with Eq. 43 when friction is on) at τ_k = τ_s + (P + k)T,
// T = 2π/Ω, k = 0..K−1, after a transient of P periods, taken from dense output (no extra
// steps). A T-periodic response is one point of the section, a period-p response (subharmonic)
// p points visited in turn, a quasi-periodic one a closed curve, a chaotic one a fractal set.
// The response is classified from the points by response.hpp.
#pragma once

#include <atomic>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "chainlab/analyse/response.hpp"
#include "chainlab/integrate/simulate.hpp"
#include "chainlab/model/model.hpp"

namespace chainlab {

struct SectionSettings {
    int transientPeriods = 200;  // P: periods integrated before the first point
    int periods = 64;            // K: points taken, one per period
    double phase = 0.0;          // τ_s / T in [0, 1): where in the period the points are taken
};

// Every problem of the settings by option name ("transient_periods", "periods", "phase").
std::vector<Problem> validateSectionSettings(const SectionSettings& settings);

struct StroboscopicSection {
    std::size_t n = 0;
    double Omega = 0.0;
    double a0 = 0.0;
    std::vector<double> tau;     // τ_k, K of them
    std::vector<double> states;  // K × 2n: [X_1..X_n, V_1..V_n] of point k at 2n k
    // The state at τ = (P + K)T, a whole number of periods: the exciter is back at its phase
    // there, so a following run (a continuation in a bifurcation diagram) starts in step.
    std::vector<double> endState;
    RunOutcome outcome;  // Finished when every point was taken

    std::size_t points() const { return tau.size(); }
    double X(std::size_t k, std::size_t i) const { return states[2 * n * k + i]; }
    double V(std::size_t k, std::size_t i) const { return states[2 * n * k + n + i]; }
};

// Integrates the scenario from its initial state (run.tauEnd is not used: the run ends at
// (P + K)T). The points up to a failure or cancel are kept.
StroboscopicSection stroboscopicSection(const Scenario& scenario, const SectionSettings& settings,
                                        const std::atomic<bool>* cancel = nullptr);

// The section's points classified (response.hpp).
ResponseClassification classifyResponse(const StroboscopicSection& section,
                                        const ClassificationSettings& settings = {},
                                        std::optional<double> largestLyapunov = std::nullopt);

// {"settings", "classification", "points", "solver"} summary of a section (`section --json`).
nlohmann::json sectionSummaryToJson(const StroboscopicSection& section,
                                    const SectionSettings& settings,
                                    const ResponseClassification& classification);

}  // namespace chainlab
