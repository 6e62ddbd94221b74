// Branches of slow-flow steady states (steady_states.hpp: Eqs. 18–19 in Cartesian amplitudes)
// continued in one scenario parameter by the pseudo-arclength engine of continuation.hpp:
// the frequency-response diagram with its folds (saddle-nodes, where up and down sweeps jump),
// Hopf points (the onset of a modulated response, from the Jacobian's eigenvalues) and branch
// points. F_p is taken by central differences: any parameter, one code path.
#pragma once

#include <atomic>
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json_fwd.hpp>

#include "chainlab/model/model.hpp"
#include "chainlab/model/parsed.hpp"
#include "chainlab/nonlinear/continuation.hpp"
#include "chainlab/nonlinear/continuation_parameter.hpp"
#include "chainlab/nonlinear/steady_states.hpp"

namespace chainlab {

struct SteadyStateBranchPoint {
    double parameter = 0.0;
    std::vector<double> a, phi;  // X_i ≈ a_i cos(Ωτ + φ_i)
    Eigen::VectorXd cartesian;   // [p_1, q_1, ...]
    bool stable = false;
    SteadyStability stability = SteadyStability::Stable;
    int unstableCount = 0;
    int newtonIterations = 0;
    std::string event;  // "fold", "hopf", "branch_point" at located points, else empty
};

struct SteadyStateBranch {
    std::vector<SteadyStateBranchPoint> points;  // along the branch
    std::vector<ContinuationEvent> events;       // index into points
    ContinuationStatus status = ContinuationStatus::ReachedEnd;
    std::string message;
    std::string start;  // e.g. "state 2 of 3 at Omega = 0.1"
    long newtonIterations = 0;
    double newtonIterationsPerPoint = 0.0;
};

// The engine's settings for slow-flow branches: steps up to 0.05 in (u, p), or 4 % of the
// state's size on large branches (a chain's resonances bend over to amplitudes of tens).
ContinuationOptions slowFlowContinuationDefaults();

// The engine's problem for the slow flow of `base` with the parameter free (dimension 2n).
ContinuationProblem slowFlowContinuationProblem(const Scenario& base,
                                                const ContinuationParameter& parameter);

// One branch from a slow-flow state (Cartesian, near a steady state of the scenario with the
// parameter at `from`) towards `to`, within [min(from, to), max(from, to)].
SteadyStateBranch continueSteadyStateBranch(
    const Scenario& base, const ContinuationParameter& parameter, const Eigen::VectorXd& start,
    double from, double to, ContinuationOptions options = slowFlowContinuationDefaults());

struct SteadyStateContinuationOptions {
    // Its interval and direction are set from `from` and `to`.
    ContinuationOptions continuation = slowFlowContinuationDefaults();
    SteadyStateOptions search;  // the steady states the branches start from
    bool fromBothEnds = true;   // also continue back from the states at `to` not yet reached
    std::size_t maxBranches = 8;
};

struct SteadyStateContinuationResult {
    std::vector<Problem> problems;  // not empty: nothing computed
    ContinuationParameter parameter;
    double from = 0.0, to = 0.0;
    std::vector<SteadyStateBranch> branches;
    bool cancelled = false;
    std::size_t points() const;
    long newtonIterations() const;
};

// Every steady state at `from` (and, with fromBothEnds, every one at `to` that no branch has
// reached) continued across [from, to]; a start already on a computed branch is skipped.
SteadyStateContinuationResult continueSteadyStates(
    const Scenario& base, const std::string& parameter, double from, double to,
    const SteadyStateContinuationOptions& options = {});

// The scenario at a branch point, to run from it: the parameter set to `parameter` and the
// initial state on the slow-flow state, X_i0 = a_i cos φ_i = p_i, V_i0 = −Ω a_i sin φ_i = −Ω q_i
// (Eq. 11 at τ = 0, the inverse of slowFlowInitialState). A problem when the parameter cannot be
// applied.
Parsed<Scenario> scenarioAtSteadyState(const Scenario& base, const ContinuationParameter& parameter,
                                       double value, const Eigen::VectorXd& cartesian);

// CSV, one row per point: branch (1-based), parameter, a1..an, stable (1/0), stability,
// newton_iterations, event.
std::string steadyStateContinuationCsv(const SteadyStateContinuationResult& result);
// {"schema": 1, "kind": "chainlab-continuation", "method": "slowflow", "parameter", "symbol",
// "from", "to", "branches": [{"start", "status", "message", "newton_iterations",
// "newton_iterations_per_point", "points": [{"parameter", "a", "phi", "stable", "stability",
// "unstable_count", "newton_iterations", "event"}], "events": [...]}], "events": [{"type",
// "parameter", "branch", "index", "a", "phi", "frequency"}], "points", "newton_iterations"}.
nlohmann::json steadyStateContinuationToJson(const SteadyStateContinuationResult& result);
// Its strict inverse (for saved sessions): every field the writer writes, checked; the Cartesian
// states are rebuilt from a and φ. The derived totals ("points", "symbol", the flat "events")
// are not read.
Parsed<SteadyStateContinuationResult> steadyStateContinuationFromJson(const nlohmann::json& json);

}  // namespace chainlab
