// Periodic orbits of the full equations of motion (Eq. 7, with Eq. 43 when friction is on) and
// their Floquet multipliers. The exciter X_0 = a0 cos(Ωτ + phase) has the period T = 2π/Ω; an
// orbit of period L = kT (k = 1 harmonic, k > 1 subharmonic) is a fixed point of the period
// map P: y(0) ↦ y(L), the flow over L from τ = 0 (flow_map.hpp), so the orbit's state is the
// one at τ = 0 mod L, where the exciter's phase is its own phase.
//
// Shooting: Newton on the segments' matching conditions. Single shooting (M = 1) solves
// P(x) − x = 0 with the Jacobian M_P − I, M_P = ∂P/∂x the monodromy matrix. Multiple shooting
// splits L into M equal segments τ_j = jL/M with unknown states x_j and solves
// Φ_j(x_j) − x_{j+1 mod M} = 0 (Φ_j the flow over segment j) with its block-cyclic Jacobian,
// for long periods and stiff friction runs, whose single-segment map is badly conditioned; the
// segments integrate independently, in parallel. The monodromy is G_{M−1}···G_0 of the
// segments' Jacobians at the converged states. A backtracking line search halves a Newton step
// that does not decrease the largest matching error.
//
// Converged: the largest matching error max_j ‖Φ_j(x_j) − x_{j+1}‖∞ ≤ tolerance·max(1, ‖x‖∞).
// Floquet multipliers: the eigenvalues μ of the monodromy (Eigen); the orbit is stable when
// every |μ| < 1. A forced (non-autonomous) system has no trivial multiplier 1, so all 2n count;
// without friction their product is exp(−L Σ_i (γ_{i,i-1} + γ_{i,i+1})) (Liouville).
#pragma once

#include <complex>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "chainlab/integrate/flow_map.hpp"
#include "chainlab/model/model.hpp"

namespace chainlab {

struct ShootingSettings {
    int periods = 1;           // k: the orbit's period is k·T
    int segments = 1;          // M: 1 single shooting, more for multiple shooting
    int maxIterations = 40;    // Newton iterations
    double tolerance = 1e-10;  // on the largest matching error, relative to max(1, ‖x‖∞)
    FlowSettings flow;         // the integration's rtol, atol, column blocks and threads
};

// Problems with the settings, by field name: "periods", "segments", "max_iterations",
// "tolerance", "rtol", "atol".
std::vector<Problem> validateShooting(const ShootingSettings& settings);

struct PeriodicOrbit {
    bool converged = false;
    std::string message;        // why not converged
    std::vector<double> state;  // [X_1..X_n, V_1..V_n] at τ = 0 mod L
    double period = 0.0;        // L = kT
    int periods = 1;            // k
    int segments = 1;           // M
    int iterations = 0;         // Newton iterations done
    double residual = 0.0;      // the largest matching error at `state` (absolute)
    double tolerance = 0.0;     // the absolute bound it met: tolerance·max(1, ‖x‖∞)
    Eigen::MatrixXd monodromy;  // ∂P/∂x at `state`, 2n × 2n
    std::vector<std::complex<double>> multipliers;  // by decreasing modulus
    bool stable = false;                            // every |μ| < 1
    std::uint64_t steps = 0;                        // accepted integration steps, all iterations
};

// Eigenvalues of a monodromy matrix by decreasing modulus (then by argument).
std::vector<std::complex<double>> floquetMultipliers(const Eigen::MatrixXd& monodromy);
bool multipliersStable(const std::vector<std::complex<double>>& multipliers);

// Newton from `guess` (2n values, the state at τ = 0 mod L). The scenario's initial state and
// τ_end are not used. On failure the orbit holds the last iterate and its residual.
PeriodicOrbit shootPeriodicOrbit(const Scenario& scenario, const std::vector<double>& guess,
                                 const ShootingSettings& settings = {});

// Starting guesses.
// The state a run reached at time tau carried on to the next τ = 0 mod T (within 1e-9 T of a
// multiple it is taken as at it): where a period-T orbit's state is. Empty when the
// integration fails.
std::vector<double> stateAtPeriodStart(const Scenario& scenario, const std::vector<double>& state,
                                       double tau, const FlowSettings& flow = {});
// The scenario's own run to τ_end (batch.hpp's runAnalysed), carried on to a period start.
struct OrbitGuess {
    std::vector<double> state;  // empty when the run failed
    double tau = 0.0;           // the time of `state`, a multiple of T
    std::string message;        // why it failed
};
OrbitGuess guessFromRun(const Scenario& scenario, const FlowSettings& flow = {});
// The slow flow's harmonic X_i ≈ a_i cos(Ωτ + phase + φ_i) (averaging.hpp) at τ = 0:
// X_i = a_i cos(phase + φ_i), V_i = −Ω a_i sin(phase + φ_i).
std::vector<double> stateFromSlowFlow(const Scenario& scenario, const std::vector<double>& a,
                                      const std::vector<double>& phi);

// Half the range (max − min)/2 of each X_i over the orbit, sampled at `samples` points of its
// period: the amplitude a frequency-response diagram shows. Empty when the integration fails.
std::vector<double> orbitAmplitudes(const Scenario& scenario, const PeriodicOrbit& orbit,
                                    int samples = 128);

// The `floquet --json` document: converged (message when not), state {X, V}, period, periods,
// segments, multipliers [[re, im], ...], moduli, stable, iterations, residual, tolerance,
// solver {method, rtol, atol, steps}.
nlohmann::json periodicOrbitToJson(const Scenario& scenario, const ShootingSettings& settings,
                                   const PeriodicOrbit& orbit);

}  // namespace chainlab
