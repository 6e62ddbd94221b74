// Internal: a dense-output engine, the stepper that the grid sampler (grid_sampler.hpp) drives:
// DOP853 on the inline kernel (simulate.cpp), odeint's dopri5 and Rosenbrock 4
// (OdeintDenseEngine below). An engine is a concrete type with these non-virtual members, which
// the sampler's loop, instantiated per engine, calls and inlines:
//   void initialize(const double* y, double tau, double dt);
//   std::pair<double, double> step();           one accepted step: [τ_old, τ_new]
//   void stateAt(double tau, double* y);         dense output in the last step
//   void positionsAt(double tau, double* y);     the first half of the state (the positions) at
//                                                least, for an analysis window
//   bool positionsBatch(taus, count, out, stride);  the positions at the `count` times of the
//       last step (none at the run's end) into out[i stride + s], i < n: one column per
//       oscillator. False: not offered (then positionsAt, sample by sample)
//   bool offersBatches() const;                  positionsBatch taken (but for the end step)
//   bool statesBatch(taus, count, x, v);         the whole states as rows: positions at
//       x[s n + i], velocities at v[s n + i] (a TraceChunk's layout). False: not offered
//   bool offersStateBatches() const;             statesBatch taken (but for the end step)
//   void denseFrom(double tau);   a hint: no dense output will be asked of the steps that end
//                                 before tau, so an engine may keep less of them
//   const double* currentState() const;  double currentTime() const;
//   double currentStep() const;  std::size_t stateSize() const;
// A run holds its engine behind AnyEngine (any_engine.hpp), one virtual call per slice.
#pragma once

#include <cstddef>
#include <utility>

namespace chainlab::detail {

// Adapts any odeint dense-output stepper whose state is a contiguous vector type.
template <class Dense, class State, class System>
class OdeintDenseEngine {
  public:
    OdeintDenseEngine(Dense stepper, System system, std::size_t size)
        : stepper_(std::move(stepper)), system_(std::move(system)), y_(size), out_(size) {}

    void initialize(const double* y, double tau, double dt) {
        for (std::size_t i = 0; i < y_.size(); ++i) y_[i] = y[i];
        stepper_.initialize(y_, tau, dt);
    }
    std::pair<double, double> step() { return stepper_.do_step(system_); }
    void stateAt(double tau, double* y) {
        stepper_.calc_state(tau, out_);
        for (std::size_t i = 0; i < out_.size(); ++i) y[i] = out_[i];
    }
    void positionsAt(double tau, double* y) { stateAt(tau, y); }
    bool positionsBatch(const double*, std::size_t, double*, std::size_t) { return false; }
    bool offersBatches() const { return false; }
    bool statesBatch(const double*, std::size_t, double*, double*) { return false; }
    bool offersStateBatches() const { return false; }
    void denseFrom(double) {}
    const double* currentState() const { return &stepper_.current_state()[0]; }
    double currentTime() const { return stepper_.current_time(); }
    double currentStep() const { return stepper_.current_time_step(); }
    std::size_t stateSize() const { return y_.size(); }

  private:
    Dense stepper_;
    System system_;
    State y_, out_;
};

}  // namespace chainlab::detail
