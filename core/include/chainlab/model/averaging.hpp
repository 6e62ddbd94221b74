// The averaged slow-flow equations (Eqs. 18–19) for X_i ≈ a_i cos(Ωτ + φ_i), with the Eq. 19
// correction of SPEC §5 (the linear terms carry the amplitudes a_{i±1}):
//   φ_i' = Δ_i − α_{i,i-1} a_{i-1} C_i/(2Ω a_i) − α_{i,i+1} a_{i+1} C_{i+1}/(2Ω a_i) + ...
// State s = [a_1..a_n, φ_1..φ_n], θ_i = φ_i − φ_{i-1}, φ_0 = 0, a_0 = a0.
#pragma once

#include <atomic>
#include <cmath>
#include <functional>
#include <vector>

#include "chainlab/integrate/simulate.hpp"
#include "chainlab/integrate/trace.hpp"
#include "chainlab/model/model.hpp"

namespace chainlab {

class SlowFlow {
  public:
    SlowFlow(const Chain& chain, const Excitation& excitation);
    std::size_t size() const { return chain_.size(); }

    // ds/dτ for s = [a, φ]; s and ds hold 2n doubles.
    void rhs(const double* s, double* ds) const;

    template <class State>
    void operator()(const State& s, State& ds, double /*tau*/) const {
        rhs(&s[0], &ds[0]);
    }

  private:
    Chain chain_;
    Excitation excitation_;
};

using SlowFlowSink = std::function<void(SlowFlowChunkPtr)>;

// The slow-flow state [a, φ] at τ = 0 matching the scenario's initial state through Eq. 11 and
// its derivative: a_i cos φ_i = X_i0, −Ω a_i sin φ_i = V_i0. A sign of X_i0 is kept in a_i
// (a_i = ±sqrt(X_i0² + (V_i0/Ω)²), |φ_i| < π/2), so that V_i0 = 0 gives a_i = X_i0, φ_i = 0.
std::vector<double> slowFlowInitialState(const Scenario& scenario);

// Integrates the slow flow from slowFlowInitialState to run.tauEnd on the same grid as the full
// simulation (dopri5, the scenario's tolerances).
RunOutcome simulateSlowFlow(const Scenario& scenario, const SlowFlowSink& sink,
                            const std::atomic<bool>* cancel = nullptr,
                            std::size_t chunkSamples = 4096);

// X_i ≈ a_i cos(Ωτ + φ_i) (Eq. 11); the averaging error of Eq. 21 is X_i(full) minus this.
inline double reconstructedPosition(double a, double phi, double Omega, double tau) {
    return a * std::cos(Omega * tau + phi);
}

}  // namespace chainlab
