// One-sided amplitude spectrum of the displacements X_i over a whole number P of forcing periods
// of the steady state, sampled on the run's uniform grid (samplesPerPeriod S per period): the
// N = P S samples are transformed without a window, so the bins ω_k = k Ω / P fall on the
// harmonics kΩ (bin k P) and a component a cos(ω_k τ + φ) at a bin frequency gives amplitude a
// exactly: A_0 = |c_0| / N, A_k = 2 |c_k| / N for 0 < k < N/2, A_{N/2} = |c_{N/2}| / N.
#pragma once

#include <atomic>
#include <cstddef>
#include <string>
#include <vector>

#include "chainlab/integrate/trace.hpp"
#include "chainlab/model/model.hpp"

namespace chainlab {

struct AmplitudeSpectrum {
    double Omega = 0.0;                          // forcing frequency
    int periods = 0;                             // P
    int samplesPerPeriod = 0;                    // S
    std::vector<double> omega;                   // bin frequencies k Ω / P, k = 0..N/2 (τ⁻¹)
    std::vector<std::vector<double>> amplitude;  // amplitude[i][k], i = 0..n-1 for X_1..X_n

    std::size_t oscillators() const { return amplitude.size(); }
    std::size_t bins() const { return omega.size(); }
    // Amplitude of X_{i+1} at the harmonic hΩ (0 above the Nyquist frequency).
    double harmonic(std::size_t i, int h) const;
};

// The spectrum of the last `periods` whole periods of a column-major window (trace.hpp: X[0] is
// the exciter, X[i] oscillator i), whose samples are S per period. Empty (no bins) when the
// window holds fewer than periods · S samples or periods < 1.
AmplitudeSpectrum amplitudeSpectrum(const SeriesWindow& window, int samplesPerPeriod, int periods,
                                    double Omega);

struct SpectralPeak {
    double omega = 0.0;  // bin frequency
    double amplitude = 0.0;
    double harmonic = 0.0;    // ω / Ω
    bool isHarmonic = false;  // ω is a whole multiple of Ω (the bin is k P)
};
// The local maxima of oscillator i's spectrum (index 0 = X_1) at or above relativeFloor times
// its largest amplitude (DC excluded from the maximum and the peaks), largest first, at most
// maxPeaks.
std::vector<SpectralPeak> spectralPeaks(const AmplitudeSpectrum& spectrum, std::size_t i,
                                        double relativeFloor = 1e-4, std::size_t maxPeaks = 20);

struct SpectrumSettings {
    int transientPeriods = 0;  // periods integrated and discarded
    int periods = 20;          // periods transformed
};
std::vector<Problem> validateSpectrum(const Scenario& scenario, const SpectrumSettings& settings);

struct SpectrumRun {
    bool finished = false;
    std::string message;  // why not (solver failure, cancel, problems)
    AmplitudeSpectrum spectrum;
};
// Integrates the scenario (its method, tolerances and grid) for transientPeriods + periods
// periods and transforms the last `periods`; the scenario's tauEnd is not used.
SpectrumRun runSpectrum(const Scenario& scenario, const SpectrumSettings& settings,
                        const std::atomic<bool>* cancel = nullptr);

}  // namespace chainlab
