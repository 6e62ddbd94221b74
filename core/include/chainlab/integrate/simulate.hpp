// Integration of a Scenario's equations of motion (dynamics.hpp) with Boost.Odeint: dopri5 with
// dense output for smooth runs, rosenbrock4 with dense output and the analytic Jacobian when
// friction makes the system stiff (SPEC §1: ∂f/∂X' ≈ 2μη/π). Dense output is sampled onto the
// uniform grid τ_I = I h, h = T/samplesPerPeriod (T = 2π/Ω at the start), so no extra steps are
// taken for sampling. Samples are delivered in chunks to a callback; a cancel flag is checked
// after every step; a solver failure (non-finite state, step-size underflow, too many steps) is
// returned as a status with the data up to that point already delivered.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "chainlab/integrate/trace.hpp"
#include "chainlab/model/model.hpp"

namespace chainlab {

enum class RunStatus { Finished, Cancelled, Failed };
const char* runStatusName(RunStatus status);

struct SolverStats {
    Method method = Method::Dopri5;
    std::uint64_t steps = 0;  // accepted steps
    std::uint64_t rhsEvaluations = 0;
    std::uint64_t jacobianEvaluations = 0;
};

struct RunOutcome {
    RunStatus status = RunStatus::Finished;
    std::string message;  // why it failed, empty otherwise
    double tau = 0.0;     // time reached
    SolverStats stats;
};

using ChunkSink = std::function<void(TraceChunkPtr)>;

class Simulator {
  public:
    // The scenario must be valid (validate() empty); otherwise the first integration fails
    // with the problems as its message. Chunks hold at most chunkSamples samples and at most
    // about 4 MiB (fewer samples for long chains).
    explicit Simulator(const Scenario& scenario, std::size_t chunkSamples = 4096);
    ~Simulator();
    Simulator(const Simulator&) = delete;
    Simulator& operator=(const Simulator&) = delete;

    // Integrates from the current time to tauTarget, delivering every grid sample in
    // (current, tauTarget] (and the initial sample on the first call). Returns when done,
    // cancelled (cancel != nullptr and set) or failed.
    RunOutcome advanceTo(double tauTarget, const ChunkSink& sink,
                         const std::atomic<bool>* cancel = nullptr);

    // The state at tau by dense output, for tau() ≤ tau < tau() + gridStep(), i.e. between the
    // last delivered sample and the next: e.g. the end state at exactly τ_end to compare with
    // other integrators. Takes the steps needed (counted in stats(); no sample is skipped) and
    // returns false for a tau outside that range or when the integrator fails.
    bool stateAt(double tau, std::vector<double>& y);

    // Integrates from the current time to tauTarget ≥ tau() without sampling the grid, and puts
    // the state at tauTarget (dense output) into y: a stroboscopic section takes one state per
    // period. The steps are those advanceTo() takes; tau() becomes tauTarget and the grid
    // samples up to it are skipped (a later advanceTo() delivers from the next one).
    RunOutcome skipTo(double tauTarget, std::vector<double>& y,
                      const std::atomic<bool>* cancel = nullptr);

    // Live changes, applied from the current state on the next advanceTo(). The exciter phase
    // is kept continuous when Ω changes; n must stay the same.
    void setExcitation(double a0, double Omega);
    void setChain(const Chain& chain);
    void setFriction(const Friction& friction);

    double tau() const;
    double gridStep() const;
    std::size_t size() const;
    const std::vector<double>& state() const;  // [X_1..X_n, V_1..V_n] at tau()
    const Excitation& excitation() const;
    const Chain& chain() const;
    const Friction& friction() const;
    SolverStats stats() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Runs a whole scenario from τ = 0 to run.tauEnd.
RunOutcome simulate(const Scenario& scenario, const ChunkSink& sink,
                    const std::atomic<bool>* cancel = nullptr);

}  // namespace chainlab
