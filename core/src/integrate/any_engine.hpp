// Internal: a run's dense-output engine behind one small virtual interface that is called once
// per slice of the run (the grid samples up to a time, the state at one time), never per step
// or sample: each call runs the grid sampler's loop instantiated on the concrete engine
// (EngineOf below), as odeint's integrate functions are instantiated on stepper and observer.
// The observers that a slice delivers to are a closed set, one overload each; another observer
// is its type with a sampleSlice overload next to it, and a line here and in EngineOf.
#pragma once

#include <atomic>
#include <utility>
#include <vector>

#include "integrate/grid_sampler.hpp"

namespace chainlab::detail {

class TraceWriter;   // the Simulator's trace chunks (simulate.cpp)
class WindowWriter;  // an analysis window's columns (window_writer.hpp)

class AnyEngine {
  public:
    virtual ~AnyEngine() = default;
    virtual void initialize(const double* y, double tau, double dt) = 0;
    virtual void denseFrom(double tau) = 0;  // the engine's hint (dense_engine.hpp)
    // Steps on and delivers the grid's samples up to tauTarget (sampleOnGrid).
    virtual GridResult sample(GridPosition& grid, double tauTarget, TraceWriter& trace,
                              const std::atomic<bool>* cancel) = 0;
    virtual GridResult sample(GridPosition& grid, double tauTarget, WindowWriter& window,
                              const std::atomic<bool>* cancel) = 0;
    // The state at tau into y, stepping on as far as needed (sampleStateAt).
    virtual GridResult stateAt(double tau, double* y, const std::atomic<bool>* cancel) = 0;
    virtual const double* currentState() const = 0;
    virtual double currentTime() const = 0;
};

// AnyEngine on a concrete engine. The observers' sampleSlice overloads are found by
// argument-dependent lookup where EngineOf is instantiated, which must see them all: only
// makeEngine (simulate.cpp) does, so that each engine's loops are compiled once.
template <class Engine>
class EngineOf final : public AnyEngine {
  public:
    template <class... Args>
    explicit EngineOf(Args&&... args) : engine_(std::forward<Args>(args)...) {}

    void initialize(const double* y, double tau, double dt) override {
        engine_.initialize(y, tau, dt);
    }
    void denseFrom(double tau) override { engine_.denseFrom(tau); }
    GridResult sample(GridPosition& grid, double tauTarget, TraceWriter& trace,
                      const std::atomic<bool>* cancel) override {
        return sampleSlice(engine_, grid, tauTarget, trace, cancel, scratch_);
    }
    GridResult sample(GridPosition& grid, double tauTarget, WindowWriter& window,
                      const std::atomic<bool>* cancel) override {
        return sampleSlice(engine_, grid, tauTarget, window, cancel, scratch_);
    }
    GridResult stateAt(double tau, double* y, const std::atomic<bool>* cancel) override {
        return sampleStateAt(engine_, tau, y, cancel, scratch_);
    }
    const double* currentState() const override { return engine_.currentState(); }
    double currentTime() const override { return engine_.currentTime(); }

  private:
    Engine engine_;
    std::vector<double> scratch_;  // the sample handed to an observer
};

}  // namespace chainlab::detail
