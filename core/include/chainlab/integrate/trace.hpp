// Sampled trajectories on the uniform grid τ_I = τ_start + I h, h = T / samplesPerPeriod.
// A TraceChunk is immutable once delivered, so it can be shared between threads by pointer.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

namespace chainlab {

struct TraceChunk {
    std::size_t n = 0;        // oscillators
    std::vector<double> tau;  // sample times
    std::vector<double> x0;   // exciter X_0(τ)
    std::vector<double> X;    // row-major [sample][oscillator], X_1..X_n
    std::vector<double> V;    // row-major [sample][oscillator], dX_i/dτ

    std::size_t samples() const { return tau.size(); }
    double position(std::size_t sample, std::size_t oscillator) const {
        return X[sample * n + oscillator];
    }
    double velocity(std::size_t sample, std::size_t oscillator) const {
        return V[sample * n + oscillator];
    }
};
using TraceChunkPtr = std::shared_ptr<const TraceChunk>;

// Averaged (slow-flow) samples: a_i(τ) and φ_i(τ), row-major [sample][oscillator].
struct SlowFlowChunk {
    std::size_t n = 0;
    std::vector<double> tau;
    std::vector<double> a;
    std::vector<double> phi;

    std::size_t samples() const { return tau.size(); }
};
using SlowFlowChunkPtr = std::shared_ptr<const SlowFlowChunk>;

// Column-major series of one window of samples (the steady-state analysis window), one vector
// per oscillator; index 0 of X is the exciter X_0.
struct SeriesWindow {
    double h = 0.0;  // grid step
    std::vector<double> tau;
    std::vector<std::vector<double>> X;  // X[0] = X_0, X[i] = X_i
    std::vector<std::vector<double>> V;  // V[0] = X_0', V[i] = X_i'

    std::size_t samples() const { return tau.size(); }
};

}  // namespace chainlab
