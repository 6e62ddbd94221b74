// Internal: the loop that steps a dense-output engine (dense_engine.hpp) and delivers its
// solution on the uniform grid τ_I = I h, by dense output, so that sampling never changes the
// step sequence, as odeint's integrate_const drives a stepper for an observer. The engine and
// the observers are template parameters: no type-erased call per step or sample (a run reaches
// the loop through AnyEngine, any_engine.hpp, once per slice of the run). Shared by the full
// simulation, the window-only runs and the slow flow.
#pragma once

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <vector>

#include "chainlab/integrate/simulate.hpp"

namespace chainlab::detail {

// Every y[i], i < size, finite. The sampler checks each step's state: long states in one pass
// vectorised for the CPU at hand (simulate.cpp), short ones inline (a call costs more than the
// check).
bool allFiniteLong(const double* y, std::size_t size);
constexpr std::size_t kAllFiniteLongFrom = 64;  // components
inline bool allFinite(const double* y, std::size_t size) {
    if (size >= kAllFiniteLongFrom) return allFiniteLong(y, size);
    bool finite = true;
    for (std::size_t i = 0; i < size; ++i) finite &= std::isfinite(y[i]);
    return finite;
}

// A sampler without a batch observer (see sampleOnGrid).
struct NoBatches {
    template <class Engine>
    bool operator()(Engine&, std::int64_t, const double*, std::size_t) const {
        return false;
    }
};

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

// Steps `engine` and delivers every grid sample up to tauTarget (inclusive, within rounding)
// to sink(tau, const double* y). The engine must have been initialised at or before grid.tau().
// positionsOnly: the sink reads the positions only (the engine's positionsAt).
// batch (optional): batch(engine, first, taus, count) takes the samples of a step at once (grid
// indices first .. first + count − 1, taus[k] = τ_{first + k}), or returns false and they go one
// by one to the sink.
template <class Engine, class Sink, class Batch = NoBatches>
GridResult sampleOnGrid(Engine& engine, GridPosition& grid, double tauTarget, Sink& sink,
                        const std::atomic<bool>* cancel, std::vector<double>& scratch,
                        bool positionsOnly = false, Batch* batch = nullptr) {
    GridResult result;
    const std::size_t size = engine.stateSize();
    scratch.resize(size);
    const auto lastSample = static_cast<std::int64_t>(std::floor(tauTarget / grid.h + 1e-9));
    std::vector<double> taus;
    try {
        while (grid.nextSample <= lastSample) {
            const double tauSample = grid.tau();
            if (batch != nullptr && engine.currentTime() >= tauSample) {
                // Counted first, then written: no push_back call per sample.
                GridPosition end = grid;
                while (end.nextSample <= lastSample && !(end.tau() > engine.currentTime())) {
                    ++end.nextSample;
                }
                taus.resize(static_cast<std::size_t>(end.nextSample - grid.nextSample));
                for (GridPosition g = grid; g.nextSample < end.nextSample; ++g.nextSample) {
                    taus[static_cast<std::size_t>(g.nextSample - grid.nextSample)] = g.tau();
                }
                if ((*batch)(engine, grid.nextSample, taus.data(), taus.size())) {
                    grid.nextSample += static_cast<std::int64_t>(taus.size());
                    continue;
                }
            }
            if (engine.currentTime() >= tauSample) {
                if (positionsOnly) {
                    engine.positionsAt(tauSample, scratch.data());
                } else {
                    engine.stateAt(tauSample, scratch.data());
                }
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
            const bool finite = allFinite(y, size);  // the message only when it failed
            for (std::size_t i = 0; i < size && !finite; ++i) {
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

// sampleOnGrid for an observer with a member batch(engine, first, taus, count), which it is given
// only where `batches` (the engine offers the batches this observer takes): the sampler would
// otherwise list a step's sample times again at every sample, for a refusal.
template <class Engine, class Observer>
GridResult sampleOnGridInto(Engine& engine, GridPosition& grid, double tauTarget,
                            Observer& observer, const std::atomic<bool>* cancel,
                            std::vector<double>& scratch, bool positionsOnly, bool batches) {
    auto batch = [&observer](Engine& e, std::int64_t first, const double* taus, std::size_t count) {
        return observer.batch(e, first, taus, count);
    };
    return sampleOnGrid(engine, grid, tauTarget, observer, cancel, scratch, positionsOnly,
                        batches ? &batch : nullptr);
}

// The state at tau (at or after the engine's time, within the last step or beyond) into
// y[0 .. stateSize), stepping on as far as needed: a grid whose only sample is tau, so that the
// steps and their failure checks are the sampler's.
template <class Engine>
GridResult sampleStateAt(Engine& engine, double tau, double* y, const std::atomic<bool>* cancel,
                         std::vector<double>& scratch) {
    GridPosition only;  // τ = 0: sample 0 of any grid
    only.h = tau != 0.0 ? tau : 1.0;
    only.nextSample = tau != 0.0 ? 1 : 0;
    const std::int64_t after = only.nextSample + 1;
    const std::size_t size = engine.stateSize();
    auto take = [&](double, const double* state) { std::copy(state, state + size, y); };
    GridResult result = sampleOnGrid(engine, only, tau, take, cancel, scratch);
    if (result.status == RunStatus::Finished && only.nextSample != after) {
        result.status = RunStatus::Failed;
        result.message = "τ = " + std::to_string(tau) + " not reached";
    }
    return result;
}

}  // namespace chainlab::detail
