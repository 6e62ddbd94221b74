// The slow-flow plot's curves, kept between frames: a_i and θ_i = φ_i − φ_{i−1} at the
// slow-flow samples s ≡ 0 (mod stride), and the averaging error e_i = X_i − a_i cos(Ωτ + φ_i)
// at the stored trace samples nearest the times start + j·step. A frame adds only what the run
// computed since the last one; when the curves outgrow their budget every other point goes and
// the stride (or step) doubles. A frame thus costs O(new points), not O(history), which reading
// a long history at thousands of scattered places every frame did. Another slow flow (a new run,
// a live edit that cuts it), other oscillators or other starting excitation start them over.
#pragma once

#include <QVector>
#include <cstddef>
#include <vector>

#include "live/TraceStore.hpp"

namespace chainlab::ui {

class SlowFlowCurves {
  public:
    explicit SlowFlowCurves(std::size_t maxPoints)
        : maxPoints_(std::max<std::size_t>(2, maxPoints)) {}

    struct Curve {
        QVector<double> t, a, theta;  // at slow-flow samples
        QVector<double> errorT, error;
    };
    // Brings the curves of `chosen` up to the store (Ω and the phase of the starting
    // excitation, which e_i's reconstruction uses).
    void update(const TraceStore& store, const std::vector<std::size_t>& chosen, double Omega,
                double phase0);
    void clear();
    const std::vector<Curve>& curves() const { return curves_; }
    std::size_t stride() const { return stride_; }
    double errorStep() const { return step_; }

  private:
    void start(const TraceStore& store, const std::vector<std::size_t>& chosen, double Omega,
               double phase0);
    void extendSlowFlow(const TraceStore& store, std::size_t shown);
    void extendError(const TraceStore& store, double until);

    std::size_t maxPoints_;
    std::vector<std::size_t> chosen_;
    std::vector<Curve> curves_;
    double Omega_ = 0.0, phase0_ = 0.0;
    std::size_t n_ = 0;
    std::size_t slowSeen_ = 0;  // slow-flow samples held at the last update
    double slowStart_ = 0.0;    // τ of the first slow-flow sample
    std::size_t stride_ = 1, next_ = 0;
    double step_ = 0.0;
    std::size_t nextStep_ = 0;  // the next time is slowStart_ + nextStep_·step_
    std::vector<std::size_t> cursors_;
    bool started_ = false;
};

}  // namespace chainlab::ui
