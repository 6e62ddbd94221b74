// Steady states of the averaged slow flow (Eqs. 18–19 with the Eq. 19 correction of SPEC §5):
// its fixed points, solved in Cartesian amplitudes so that a_i = 0 is a regular point. With
// z_i = p_i + i q_i = a_i e^{iφ_i} (X_i ≈ Re z_i e^{iΩτ}), z_0 = a0 e^{i·phase} and the link
// differences w_{i,j} = z_j − z_i, first-order averaging of Eq. 7 gives
//   z_i' = −(i/Ω) G_i,
//   G_i = (Ω² − ω_i²) z_i/2 + α_{i,i-1} z_{i-1}/2 + α_{i,i+1} z_{i+1}/2
//         + (3/8) β_{i,i-1} |w_{i,i-1}|² w_{i,i-1} + (3/8) β_{i,i+1} |w_{i,i+1}|² w_{i,i+1}
//         + (iΩ/2) (γ_{i,i-1} w_{i,i-1} + γ_{i,i+1} w_{i,i+1}),
// which is Eqs. 18–19 written for z_i (a_i' + i a_i φ_i' = e^{−iφ_i} z_i'). Its fixed points are
// the one-harmonic balance of Eq. 7. The averaged model has no friction term: with friction on
// there are no slow-flow steady states (a problem naming friction.enabled).
//
// The fixed points are found by Newton's method with the analytic Jacobian from many starts
// (the linear response, the scenario's initial state, rest, and seeded random states scaled by
// the linear amplitudes), each start repeated with every solution found so far deflated
// (Farrell, Birkisson & Funke, SIAM J. Sci. Comput. 37, 2015: Newton on
// Π_r (1/|u − r|² + 1) F(u), which cannot converge to r again).
#pragma once

#include <atomic>
#include <complex>
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json_fwd.hpp>

#include "chainlab/model/model.hpp"

namespace chainlab {

// The slow flow in Cartesian amplitudes, u = [p_1, q_1, p_2, q_2, ..., p_n, q_n].
class CartesianSlowFlow {
  public:
    CartesianSlowFlow(const Chain& chain, const Excitation& excitation);
    std::size_t size() const { return chain_.size(); }  // n; the state has 2n components

    void rhs(const double* u, double* du) const;
    // ∂(du)/∂u, 2n x 2n (block tridiagonal).
    void jacobian(const double* u, Eigen::MatrixXd& J) const;
    void rhs(const Eigen::VectorXd& u, Eigen::VectorXd& du) const { rhs(u.data(), du.data()); }
    void jacobian(const Eigen::VectorXd& u, Eigen::MatrixXd& J) const { jacobian(u.data(), J); }

  private:
    Chain chain_;
    Excitation excitation_;
};

// [p, q] interleaved from amplitudes and phases, and back (a_i ≥ 0, φ_i in (−π, π]).
Eigen::VectorXd cartesianFromPolar(const std::vector<double>& a, const std::vector<double>& phi);
void polarFromCartesian(const Eigen::VectorXd& u, std::vector<double>& a, std::vector<double>& phi);

// Stable: every Re λ < 0. Saddle: a real eigenvalue λ > 0 (as between two folds). Unstable:
// unstable only through complex pairs (an unstable focus, as past a Hopf point: the slow flow
// then leaves the fixed point for a limit cycle, a modulated response).
enum class SteadyStability { Stable, Saddle, Unstable };
const char* steadyStabilityName(SteadyStability stability);  // "stable", "saddle", "unstable"
// From Jacobian eigenvalues, Re λ > tolerance counting as positive.
SteadyStability classifySteadyState(const Eigen::VectorXcd& eigenvalues, double tolerance,
                                    int* unstableCount = nullptr);

struct SteadyState {
    std::vector<double> a, phi;                     // X_i ≈ a_i cos(Ωτ + φ_i)
    Eigen::VectorXd cartesian;                      // [p_1, q_1, ...]
    std::vector<std::complex<double>> eigenvalues;  // of the Cartesian Jacobian, by Re descending
    SteadyStability stability = SteadyStability::Stable;
    int unstableCount = 0;  // eigenvalues with Re λ > 0
    double residual = 0.0;  // |u'|_∞ at the solution
    int newtonIterations = 0;
    std::string start;  // where its Newton run began: "linear response", "random 7", ...
};

struct SteadyStateOptions {
    int randomStarts = 24;
    unsigned seed = 1;
    int maxNewtonIterations = 80;
    int deflationsPerStart = 6;  // a start is retried, deflated, until it finds nothing new
    double tolerance = 1e-11;    // on |u'|_∞ relative to max(1, |u|_∞)
    double stabilityTolerance = 1e-9;
    const std::atomic<bool>* cancel = nullptr;
};

struct SteadyStatesResult {
    std::vector<Problem> problems;    // not empty: nothing was computed (invalid, friction on)
    std::vector<SteadyState> states;  // distinct, by Σ a_i ascending
    int starts = 0;
    long newtonIterations = 0;
    bool cancelled = false;
};

// Why the scenario has no slow flow to solve (validate() problems, friction on); empty if none.
std::vector<Problem> slowFlowSteadyStateProblems(const Scenario& scenario);

// The slow flow's steady state nearest a start by plain Newton (no deflation), or none.
bool refineSteadyState(const CartesianSlowFlow& flow, Eigen::VectorXd& u,
                       const SteadyStateOptions& options, int* iterations = nullptr);
// Eigenvalues, stability, polar form and residual of a converged Cartesian state.
SteadyState describeSteadyState(const CartesianSlowFlow& flow, const Eigen::VectorXd& u,
                                double stabilityTolerance = 1e-9);

SteadyStatesResult findSteadyStates(const Scenario& scenario,
                                    const SteadyStateOptions& options = {});

// {"a": [...], "phi": [...], "stable", "stability", "unstable_count", "eigenvalues": [[re, im],
// ...], "residual", "newton_iterations", "start"}.
nlohmann::json steadyStateToJson(const SteadyState& state);
// {"schema": 1, "kind": "chainlab-steady-states", "model", "starts", "newton_iterations",
// "states": [...]} (the caller adds the scenario).
nlohmann::json steadyStatesToJson(const SteadyStatesResult& result);

}  // namespace chainlab
