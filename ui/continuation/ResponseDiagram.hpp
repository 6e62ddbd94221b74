// What the frequency-response view draws, whatever computed it: branches of steady states over
// one parameter, each point with the amplitude of every oscillator, its stability, and the
// state a run started at τ = 0 would need to follow it; the located events. Qt-free.
#pragma once

#include <complex>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "chainlab/model/model.hpp"
#include "chainlab/nonlinear/continuation_parameter.hpp"
#include "chainlab/nonlinear/orbit_continuation.hpp"
#include "chainlab/nonlinear/steady_state_continuation.hpp"

namespace chainlab::ui {

struct ResponsePoint {
    double parameter = 0.0;
    std::vector<double> amplitude;  // per oscillator 1..n
    bool stable = false;
    int newtonIterations = 0;
    std::string event;  // "fold", "hopf", ... at located points
    // The slow flow's a_i, φ_i (X_i ≈ a_i cos(Ωτ + φ_i)); empty for an orbit.
    std::vector<double> a, phi;
    // An orbit's state [X, V] at τ = 0 mod T and its Floquet multipliers; empty for the slow flow.
    std::vector<double> state;
    std::vector<std::complex<double>> multipliers;
};

struct ResponseBranch {
    std::vector<ResponsePoint> points;
};

struct ResponseEventMark {
    std::string type;  // continuationEventTypeName
    double parameter = 0.0;
    std::size_t branch = 0, index = 0;  // the point it is at
};

struct ResponseDiagram {
    std::string method;  // "slowflow" or "orbit"
    ContinuationParameter parameter;
    double from = 0.0, to = 0.0;
    std::vector<ResponseBranch> branches;
    std::vector<ResponseEventMark> events;

    bool empty() const { return branches.empty(); }
};

ResponseDiagram diagramFromSlowFlow(const SteadyStateContinuationResult& result);
ResponseDiagram diagramFromOrbits(const OrbitContinuationResult& result, double from, double to);

// The scenario that runs point `index` of `branch`: the base with the parameter at the point's
// value and the initial state the point's at τ = 0 (an orbit's state, or the slow flow's
// harmonic); nothing when it cannot be applied.
std::optional<Scenario> scenarioAtPoint(const Scenario& base, const ResponseDiagram& diagram,
                                        std::size_t branch, std::size_t index);

// "F" fold, "H" Hopf, "PD" period doubling, "NS" Neimark–Sacker, "BP" branch point.
std::string eventAbbreviation(const std::string& type);

}  // namespace chainlab::ui
