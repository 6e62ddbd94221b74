// Continuation of periodic orbits of the full equations (periodic_orbit.hpp) in one scenario
// parameter p (a0, Omega, alpha, beta, gamma, mu, eta or a link coefficient such as
// beta_right.2: continuation_parameter.hpp's names) by the
// pseudo-arclength engine of continuation.hpp. The problem: u = the M segments' states
// [x_0, ..., x_{M−1}] (x_0 the orbit's state at τ = 0 mod L), F(u, p) = the matching conditions
// Φ_j(x_j; p) − x_{j+1 mod M} (F = P(x; p) − x for single shooting), F_u = their block-cyclic
// Jacobian from the variational equations (M_P − I for M = 1), F_p by central differences of
// F (the period L = kT = 2πk/Ω follows Ω). The corrector is Newton–chord (continuation.hpp):
// its iterations integrate the state alone, the variational equations run once per point. The
// spectrum of a point is its Floquet multipliers,
// the eigenvalues of G_{M−1}···G_0: stable when every |μ| < 1; the engine reports fold (a real
// μ through +1, where the branch turns back in p), period_doubling (a real μ through −1) and
// neimark_sacker (a complex pair through |μ| = 1) with the located parameter.
#pragma once

#include <complex>
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "chainlab/model/parsed.hpp"
#include "chainlab/nonlinear/continuation.hpp"
#include "chainlab/nonlinear/continuation_parameter.hpp"
#include "chainlab/nonlinear/periodic_orbit.hpp"

namespace chainlab {

struct OrbitContinuationSettings {
    std::string parameter = "Omega";  // a parseContinuationParameter name in the equations
    double from = 0.0, to = 1.0;      // the branch starts at `from` and runs towards `to`
    ShootingSettings shooting;        // periods k, segments M, the flow; the start's Newton
    // Step control and events; parameterMin, parameterMax and direction are set from
    // from and to. Defaults here suit orbits: the corrector's tolerance above the period map's
    // integration error, events located to 1e-6 in arclength.
    ContinuationOptions continuation = defaultContinuationOptions();
    int amplitudeSamples = 64;  // per point, for the amplitudes (half ranges of X_i)

    static ContinuationOptions defaultContinuationOptions();
};

// Problems by field name: "parameter", "from", "to" (and the shooting's).
std::vector<Problem> validateOrbitContinuation(const Scenario& scenario,
                                               const OrbitContinuationSettings& settings);

struct OrbitBranchPoint {
    double parameter = 0.0;
    std::vector<double> state;                      // x_0: [X, V] at τ = 0 mod L
    std::vector<double> amplitude;                  // (max − min)/2 of each X_i over the orbit
    std::vector<std::complex<double>> multipliers;  // by decreasing modulus
    bool stable = false;
    int newtonIterations = 0;
    std::string event;  // "" or the event located at this point
};

struct OrbitContinuationResult {
    bool ok = false;              // the start converged and the branch was followed
    std::string message;          // why not, or why the branch stopped early
    std::string parameter;        // canonical name
    double from = 0.0, to = 0.0;  // the settings' interval
    ShootingSettings shooting;
    double newtonTolerance = 0.0;          // the corrector's, from the settings
    PeriodicOrbit start;                   // the orbit at `from` the branch starts with
    ContinuationBranch branch;             // the engine's branch (u: all segments' states)
    std::vector<OrbitBranchPoint> points;  // the branch's points, in arclength order
    double newtonIterationsPerPoint() const { return branch.newtonIterationsPerPoint(); }
};

// The branch through the orbit near `guess` (the state at τ = 0 mod L at p = from; empty: the
// scenario's run at p = from carried to a period start, guessFromRun). The scenario's value of
// the parameter is replaced by `from`.
OrbitContinuationResult continueOrbits(const Scenario& scenario, std::vector<double> guess,
                                       const OrbitContinuationSettings& settings);

// The ContinuationProblem itself, for callers that drive the engine themselves: dimension
// M·2n, multipliers as the spectrum. The scenario and parameter are copied.
ContinuationProblem orbitContinuationProblem(const Scenario& scenario,
                                             const ContinuationParameter& parameter,
                                             const ShootingSettings& shooting);

// CSV: parameter, A1..An (amplitudes), stable, max_modulus, newton_iterations, event.
std::string orbitContinuationCsv(const OrbitContinuationResult& result);
// JSON: schema 1, kind "chainlab-continuation", method "orbit", parameter, from, to, periods,
// segments, ok, status, message, newton_iterations, newton_iterations_per_point,
// rejected_steps, branches [{points: [{parameter, amplitude, state {X, V}, multipliers
// [[re, im]], stable, newton_iterations, event}]}], events [{type, parameter, index, state {X,
// V}, multipliers, angle}], solver {method, rtol, atol, newton_tolerance}, scenario.
nlohmann::json orbitContinuationToJson(const Scenario& scenario,
                                       const OrbitContinuationResult& result);
// The result back from orbitContinuationToJson's document (a CLI --json file, a session); the
// problems name the key ("kind", "branches[0].points[3].state", "events[1].index", …). The
// file keeps x_0 of each point only: the branch's points have it as u, and the start orbit is
// the first point. A document without "kind" is read by its method "orbit" (the CLI wrote
// none before).
Parsed<OrbitContinuationResult> orbitContinuationFromJson(const nlohmann::json& json);

}  // namespace chainlab
