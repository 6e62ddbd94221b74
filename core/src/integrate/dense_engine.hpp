// Internal: a dense-output stepper behind one small interface (step, state by dense output in
// the last step), so that the grid sampler (grid_sampler.hpp) serves every method: DOP853 on the
// inline kernel, odeint's dopri5 and Rosenbrock 4 (OdeintDenseEngine below). One virtual call
// per step or sample; the loops over components stay inside each engine.
#pragma once

#include <cstddef>
#include <utility>

namespace chainlab::detail {

class DenseEngine {
  public:
    virtual ~DenseEngine() = default;
    virtual void initialize(const double* y, double tau, double dt) = 0;
    virtual std::pair<double, double> step() = 0;     // one accepted step: [τ_old, τ_new]
    virtual void stateAt(double tau, double* y) = 0;  // dense output in the last step
    // The first half of the state (the positions) at least, for an analysis window.
    virtual void positionsAt(double tau, double* y) { stateAt(tau, y); }
    // The positions at the `count` times taus of the last step (none at the run's end) into
    // out[i stride + s], i < n: the samples of a step at once, into one column per oscillator.
    // False: not offered (then positionsAt, sample by sample).
    virtual bool positionsBatch(const double* taus, std::size_t count, double* out,
                                std::size_t stride) {
        static_cast<void>(taus), static_cast<void>(count), static_cast<void>(out);
        static_cast<void>(stride);
        return false;
    }
    // positionsBatch taken (but for the end step): short chains and those of the wavefront on
    // DOP853.
    virtual bool offersBatches() const { return false; }
    // The whole states at the `count` times taus of the last step (none at the run's end) as
    // rows: positions at x[s n + i], velocities at v[s n + i] (a TraceChunk's layout). False:
    // not offered (then stateAt, sample by sample).
    virtual bool statesBatch(const double* taus, std::size_t count, double* x, double* v) {
        static_cast<void>(taus), static_cast<void>(count), static_cast<void>(x);
        static_cast<void>(v);
        return false;
    }
    // statesBatch taken (but for the end step): chains of n ≤ 4 on DOP853.
    virtual bool offersStateBatches() const { return false; }
    // No dense output will be asked of the steps that end before tau (the transient before an
    // analysis window): an engine may then keep less of them. A hint: asked all the same, the
    // dense output is the same.
    virtual void denseFrom(double tau) { static_cast<void>(tau); }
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

}  // namespace chainlab::detail
