// Lyapunov exponents of a Scenario's equations of motion by Benettin's method: the state and m
// tangent vectors δy (the variational equations δy' = J(y, τ) δy, J the analytic Jacobian of
// dynamics.hpp applied as a product) are integrated together by an adaptive Runge–Kutta
// method; after a transient the tangent vectors are re-orthonormalised (QR) once per forcing
// period T = 2π/Ω and the logarithms of R's diagonal are accumulated. λ_k = Σ log|R_kk| / τ.
// m = 1 gives the largest exponent for any n, m = 2n the whole spectrum, whose sum then equals
// the time average of trace J = −Σ_i (γ_{i,i-1} + γ_{i,i+1}) (Liouville).
// Without friction the system is integrated by odeint's dopri5; dry friction makes the tangent
// dynamics stiff (∂f/∂X' ≈ 2μη/π), so with it the linearly implicit rosenbrock4 runs on the
// whole system with its exact Jacobian, whose block structure keeps a step O(n m).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "chainlab/model/dynamics.hpp"
#include "chainlab/model/model.hpp"

namespace chainlab {

struct LyapunovSettings {
    int exponents = 1;           // m, the leading exponents computed (1 ≤ m ≤ 2n)
    int transientPeriods = 100;  // forcing periods integrated before accumulating
    int periods = 500;           // forcing periods accumulated, one renormalisation each
};

struct LyapunovResult {
    bool finished = false;          // false when cancelled or the integrator failed
    std::string message;            // why not finished
    std::vector<double> exponents;  // λ_1 ≥ λ_2 ≥ … (units of τ⁻¹)
    // convergence[k][p]: the running estimate of exponents[k] after p + 1 periods.
    std::vector<std::vector<double>> convergence;
    // Per exponent: max |running estimate − final value| over the second half of the periods.
    std::vector<double> convergenceBand;
    // The time average of trace J over the accumulated periods (constant without friction):
    // the sum of all 2n exponents.
    double traceJacobian = 0.0;
    int periods = 0;                 // periods accumulated
    Method method = Method::Dopri5;  // Rosenbrock4 with friction
    double tau = 0.0;                // time reached
    std::uint64_t steps = 0;         // accepted steps (transient included)
    std::uint64_t rhsEvaluations = 0;
};

// Problems with the settings for this scenario (and the scenario's own), by field name:
// "exponents", "transient_periods", "periods".
std::vector<Problem> validateLyapunov(const Scenario& scenario, const LyapunovSettings& settings);

// Called on the computing thread after each forcing period (transient included): periods done,
// and their total transientPeriods + periods.
using LyapunovProgress = std::function<void(int done, int total)>;

// The scenario must pass validateLyapunov (otherwise finished = false with the problems as the
// message); the run starts from its initial state and uses its rtol and atol.
LyapunovResult lyapunovExponents(const Scenario& scenario, const LyapunovSettings& settings,
                                 const std::atomic<bool>* cancel = nullptr,
                                 const LyapunovProgress& onPeriod = {});

// The scenario's run continued from its state [X_1..X_n, V_1..V_n] at time tau (the end of a
// run, a whole number of periods or not: the exciter keeps its phase): the scenario with that
// initial state and the exciter's phase advanced by Ωτ, and its largest exponent over
// `periods` periods after a few periods that align the tangent vector. NaN when it fails.
Scenario continuedScenario(const Scenario& scenario, const std::vector<double>& state, double tau);
double largestExponentFrom(const Scenario& scenario, const std::vector<double>& state, double tau,
                           int periods, const std::atomic<bool>* cancel = nullptr);

// out = J(y, τ) dy in O(n), with the exciter prescribed (δX_0 = 0); y, dy, out hold
// stateSize() doubles, out may not alias y or dy.
void tangentProduct(const ChainDynamics& dynamics, const double* y, double tau, const double* dy,
                    double* out);

// Response classification by the largest exponent: chaotic when λ1 exceeds the threshold by
// more than the estimate's convergence band, regular when it is below it by more than the
// band, undecided otherwise (a quasi-periodic response has λ1 = 0 and lands there or in
// regular, as the band allows).
enum class LyapunovVerdict { Regular, Chaotic, Undecided };
const char* lyapunovVerdictName(LyapunovVerdict verdict);  // "regular", "chaotic", "undecided"
constexpr double kChaosThreshold = 1e-3;
LyapunovVerdict classifyByLargestExponent(double largestExponent, double convergenceBand = 0.0,
                                          double threshold = kChaosThreshold);

// The `lyapunov --json` document: lyapunov_exponents, convergence, convergence_band, sum,
// trace_jacobian, verdict, chaos_threshold, finished (message when not), periods,
// transient_periods, period, tau_end, solver {method, rtol, atol, steps, rhs_evaluations}.
nlohmann::json lyapunovSummaryToJson(const Scenario& scenario, const LyapunovSettings& settings,
                                     const LyapunovResult& result);
// The running estimates as CSV: p (periods accumulated), tau, lambda_1 … lambda_m.
std::string lyapunovConvergenceCsv(const Scenario& scenario, const LyapunovSettings& settings,
                                   const LyapunovResult& result);

}  // namespace chainlab
