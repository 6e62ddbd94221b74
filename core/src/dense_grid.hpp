// Internal: odeint dense-output steppers behind one small interface, and the loop that samples
// them onto the uniform grid τ_I = I h. Shared by the full simulation and the slow flow.
#pragma once

#include <atomic>
#include <cmath>
#include <cstdint>
#include <exception>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "chainlab/simulate.hpp"

namespace chainlab::detail {

class DenseEngine {
public:
    virtual ~DenseEngine() = default;
    virtual void initialize(const double* y, double tau, double dt) = 0;
    virtual std::pair<double, double> step() = 0;  // one accepted step: [τ_old, τ_new]
    virtual void stateAt(double tau, double* y) = 0;  // dense output in the last step
    virtual const double* currentState() const = 0;
    virtual double currentTime() const = 0;
    virtual double currentStep() const = 0;
    virtual std::size_t stateSize() const = 0;
};

// Adapts any odeint dense-output stepper whose state is a contiguous vector type.
template <class Dense, class State, class System>
class OdeintDenseEngine final : public DenseEngine {
public:
    OdeintDenseEngine(Dense stepper, System system, std::size_t size)
        : stepper_(std::move(stepper)), system_(std::move(system)), y_(size), out_(size) {}

    void initialize(const double* y, double tau, double dt) override {
        for (std::size_t i = 0; i < y_.size(); ++i) y_[i] = y[i];
        stepper_.initialize(y_, tau, dt);
    }
    std::pair<double, double> step() override { return stepper_.do_step(system_); }
    void stateAt(double tau, double* y) override {
        stepper_.calc_state(tau, out_);
        for (std::size_t i = 0; i < out_.size(); ++i) y[i] = out_[i];
    }
    const double* currentState() const override { return &stepper_.current_state()[0]; }
    double currentTime() const override { return stepper_.current_time(); }
    double currentStep() const override { return stepper_.current_time_step(); }
    std::size_t stateSize() const override { return y_.size(); }

private:
    Dense stepper_;
    System system_;
    State y_, out_;
};

using SampleSink = std::function<void(double tau, const double* y)>;

struct GridPosition {
    double h = 0.0;               // grid step
    std::int64_t nextSample = 0;  // index of the next sample to deliver
    double tau() const { return static_cast<double>(nextSample) * h; }
};

struct GridResult {
    RunStatus status = RunStatus::Finished;
    std::string message;
    std::uint64_t steps = 0;
};

// Steps `engine` and delivers every grid sample up to tauTarget (inclusive, within rounding).
// The engine must have been initialised at or before grid.tau().
inline GridResult sampleOnGrid(DenseEngine& engine, GridPosition& grid, double tauTarget,
                               const SampleSink& sink, const std::atomic<bool>* cancel,
                               std::vector<double>& scratch) {
    GridResult result;
    scratch.resize(engine.stateSize());
    const auto lastSample = static_cast<std::int64_t>(std::floor(tauTarget / grid.h + 1e-9));
    try {
        while (grid.nextSample <= lastSample) {
            const double tauSample = grid.tau();
            if (engine.currentTime() >= tauSample) {
                engine.stateAt(tauSample, scratch.data());
                sink(tauSample, scratch.data());
                ++grid.nextSample;
                continue;
            }
            if (cancel != nullptr && cancel->load(std::memory_order_relaxed)) {
                result.status = RunStatus::Cancelled;
                return result;
            }
            engine.step();
            ++result.steps;
            const double* y = engine.currentState();
            for (std::size_t i = 0; i < engine.stateSize(); ++i) {
                if (!std::isfinite(y[i])) {
                    result.status = RunStatus::Failed;
                    result.message = "the solution became non-finite near τ = " +
                                     std::to_string(engine.currentTime()) +
                                     " (blow-up or singular state)";
                    return result;
                }
            }
            const double t = engine.currentTime();
            if (engine.currentStep() < 1e-13 * std::max(1.0, std::fabs(t))) {
                result.status = RunStatus::Failed;
                result.message = "step size underflow near τ = " + std::to_string(t);
                return result;
            }
        }
    } catch (const std::exception& error) {
        result.status = RunStatus::Failed;
        result.message = std::string("the integrator failed near τ = ") +
                         std::to_string(engine.currentTime()) + ": " + error.what();
    }
    return result;
}

}  // namespace chainlab::detail
