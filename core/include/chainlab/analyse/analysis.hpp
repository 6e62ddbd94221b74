// Steady-state analysis of a run over the window of its last K whole periods: per oscillator
// the amplitude (half peak-to-peak), the first-harmonic amplitude at Ω, the displacement range
// ΔX_i = max − min (Eq. 44), and Δτ_max, r_max against X_0 and against the left neighbour
// (correlation.hpp); the regime of each oscillator against its neighbour and of the chain.
#pragma once

#include <cstddef>
#include <vector>

#include "chainlab/analyse/correlation.hpp"
#include "chainlab/analyse/response.hpp"
#include "chainlab/integrate/trace.hpp"
#include "chainlab/model/model.hpp"

namespace chainlab {

// Collects the samples with τ ≥ tauFrom from the chunks of a run (column-major, exciter first).
class WindowCollector {
  public:
    WindowCollector(std::size_t n, double tauFrom, double gridStep);
    void add(const TraceChunk& chunk);
    // Room for this many window samples (e.g. windowSamplesExpected()): no regrowth of the
    // 2(n+1) series while collecting (copies and, for long chains, tens of MB of fresh pages).
    void reserve(std::size_t samples);
    const SeriesWindow& window() const { return window_; }
    void clear();

  private:
    double tauFrom_;
    SeriesWindow window_;
};

// Where the analysis window of a run of length tauEnd starts: K periods for the window plus
// one period of history for the delayed signal of the correlation.
double analysisWindowStart(const Scenario& scenario);
// How many grid samples a run of the scenario delivers from analysisWindowStart on (an upper
// bound, for WindowCollector::reserve).
std::size_t windowSamplesExpected(const Scenario& scenario);

struct OscillatorSummary {
    std::size_t i = 0;  // 1..n
    double amplitude = 0.0;
    double harmonicAmplitude = 0.0;
    double harmonicPhase = 0.0;  // of X_i relative to X_0, radians in (−π, π]
    double minX = 0.0, maxX = 0.0, range = 0.0;
    double dtauMax = 0.0, rMax = 0.0;                    // vs X_0
    double dtauMaxNeighbour = 0.0, rMaxNeighbour = 0.0;  // vs X_{i-1}
    Regime regime = Regime::Neither;                     // vs X_{i-1}
    Regime regimeVsExciter = Regime::Neither;
};

struct SteadyStateSummary {
    bool valid = false;  // false when the window holds too few samples
    std::size_t windowSamples = 0;
    std::vector<OscillatorSummary> oscillators;
    Regime chainRegime = Regime::Neither;  // all neighbours in-phase / all anti-phase
    // Period-p, quasi-periodic or not settled, from the window's stroboscopic points (one per
    // period, p up to half the window's periods; the default tolerance of response.hpp).
    ResponseClassification response;
};

// window: column-major series with the exciter at index 0; samplesPerPeriod the grid's lags;
// windowPeriods whole periods are analysed (fewer if the window is short; valid=false if less
// than one period plus history).
SteadyStateSummary analyseSteadyState(const SeriesWindow& window, int samplesPerPeriod,
                                      int windowPeriods, double Omega, double exciterPhase = 0.0);

}  // namespace chainlab
