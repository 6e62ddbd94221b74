// Internal: Eq. 39 for many pairs of one window at once (the steady-state analysis correlates
// every oscillator with X_0 and with its left neighbour), by one of three methods that
// Correlator (at the end) chooses between by one cost rule. CrossCorrelator: a real FFT of
// size N ≥ W + lags − 1: the windowed X_i sits at [lags−1, W+lags−1) of a zero-padded buffer,
// the delayed X_j at [0, W+lags−1), and IFFT(A·conj(B))[J] is then exactly the lag-J sum (no
// cyclic wrap reaches the first `lags` outputs). The spectra of a series are cached, so each
// series is transformed once per role. Same results as the direct sum up to rounding. The
// transforms are FFTW's (plans made once per size with FFTW_ESTIMATE, so results do not depend
// on timing; planning under a mutex, since sweeps analyse cells on several threads).
#pragma once

#include <complex>
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "chainlab/analyse/analysis.hpp"
#include "chainlab/analyse/correlation.hpp"

namespace chainlab::detail {

class CrossCorrelator {
  public:
    // The same conditions as crossCorrelation(): an invalid geometry gives empty curves.
    CrossCorrelator(std::size_t count, std::size_t windowSamples, std::size_t lags);
    ~CrossCorrelator();
    CrossCorrelator(const CrossCorrelator&) = delete;
    CrossCorrelator& operator=(const CrossCorrelator&) = delete;

    // xi, xj of length `count`; their data must not change while this object is used (the
    // spectra are cached by address). withShifts false: curve.shift left empty (a caller that
    // reads only the maximum).
    CorrelationCurve correlate(const double* xi, const double* xj, bool withShifts = true);

  private:
    struct Fft;  // FFTW plans and SIMD-aligned buffers (correlation.cpp)
    const std::complex<double>* spectrum(const double* x, bool windowRole);

    std::size_t count_, W_, lags_, N_ = 0;
    bool valid_ = false;
    std::unique_ptr<Fft> fft_;
    struct Cached {
        const double* x = nullptr;
        int slot = 0;  // spectrum storage in Fft
    };
    Cached window_;      // the last windowed series
    Cached delayed_[2];  // the last two delayed series, least recently used replaced (X_0 stays)
    std::size_t lastUse_[2] = {0, 0}, clock_ = 0;
};

// The same curves as CrossCorrelator, for pairs whose delayed series is also, in another pair,
// the windowed one (a chain against its left neighbours): each series is transformed once, over
// its whole segment [count − W − lags + 1, count), zero-padded to N ≥ W + 2 lags − 2 so that
// IFFT(A·conj(B))[J] is the lag-J sum over the whole segment without a cyclic wrap; the terms of
// the window's history (the first lags − 1 samples of xi) are then subtracted, summed directly
// (lags²/2 products, cheaper than a transform). One forward transform per series and one inverse
// per pair, instead of two forward ones and an inverse. Same results up to rounding.
class SegmentCorrelator {
  public:
    SegmentCorrelator(std::size_t count, std::size_t windowSamples, std::size_t lags);
    ~SegmentCorrelator();
    SegmentCorrelator(const SegmentCorrelator&) = delete;
    SegmentCorrelator& operator=(const SegmentCorrelator&) = delete;

    // As CrossCorrelator::correlate; the spectra of the last three series used are kept (by
    // address, least recently used replaced): X_i against X_0 and X_{i−1} transforms only X_i.
    CorrelationCurve correlate(const double* xi, const double* xj, bool withShifts = true);

  private:
    static constexpr int kSlots = 3;
    struct Fft;
    const std::complex<double>* spectrum(const double* x);

    std::size_t count_, W_, lags_, N_ = 0;
    bool valid_ = false;
    std::unique_ptr<Fft> fft_;
    const double* cached_[kSlots] = {nullptr, nullptr, nullptr};
    std::size_t lastUse_[kSlots] = {0, 0, 0}, clock_ = 0;
};

// r_J = (1/W) Σ_{I=first}^{first+W−1} xi[I] xj[I − J] for J < lags by the sums themselves,
// each summed over I in order (the plain loop's rounding, blocked over the lags for speed):
// no transform and no plan, for windows whose sums cost less than making the plans. scratch is
// resized to W + lags − 1 + 40 values; r to lags.
void directCorrelation(const double* xi, const double* xj, std::size_t first, std::size_t W,
                       std::size_t lags, std::vector<double>& scratch, std::vector<double>& r);

// The curves of CrossCorrelator (same geometry, same conditions) by directCorrelation only.
class DirectCorrelator {
  public:
    DirectCorrelator(std::size_t count, std::size_t windowSamples, std::size_t lags);
    CorrelationCurve correlate(const double* xi, const double* xj, bool withShifts = true);

  private:
    std::size_t count_, W_, lags_;
    bool valid_ = false;
    std::vector<double> scratch_;
};

// The cheapest of the three for `curves` curves of this geometry, chosen from the geometry only
// (so that a run's results never depend on what ran before it in the process): the direct sums
// while they cost less than the transforms or than making the transforms' plans, then
// SegmentCorrelator for windows of several periods, CrossCorrelator for shorter ones. The
// results agree to rounding whichever it takes.
class Correlator {
  public:
    Correlator(std::size_t count, std::size_t windowSamples, std::size_t lags, std::size_t curves);
    CorrelationCurve correlate(const double* xi, const double* xj, bool withShifts = true);

  private:
    std::optional<DirectCorrelator> direct_;
    std::optional<CrossCorrelator> cross_;
    std::optional<SegmentCorrelator> segment_;
};

// A window of samples as analyseSteadyState reads it, wherever the series are stored: X[0] the
// exciter X_0, X[i] the series of X_i, each of `count` samples at the times tau.
struct WindowView {
    std::size_t count = 0;
    const double* tau = nullptr;
    std::vector<const double*> X;
};

// analyseSteadyState on a view (the public one makes a view of its SeriesWindow): runs that
// store their window otherwise (runAnalysed) get the same results bit for bit. helperThread: a
// long chain's oscillators are analysed in two halves, the second on another thread (for a
// run alone, whose second core is otherwise idle), with the same results.
SteadyStateSummary analyseWindow(const WindowView& window, int samplesPerPeriod, int windowPeriods,
                                 double Omega, double exciterPhase, bool helperThread = false);

// Makes the transforms' plans that analyseWindow of `count` samples of n oscillators with these
// settings will use (FFTW's planner is slow the first time in a process): e.g. on a second
// thread while the run is still integrating. A no-op when they exist or when the window's
// correlations are summed directly.
void prepareWindowAnalysis(std::size_t count, std::size_t n, int samplesPerPeriod,
                           int windowPeriods);

// Δτ_max and r_max of a curve whose r is filled (shared with crossCorrelation).
void locateMaximum(CorrelationCurve& curve);

}  // namespace chainlab::detail
