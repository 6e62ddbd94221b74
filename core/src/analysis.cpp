#include "chainlab/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

#include "correlation_engine.hpp"

namespace chainlab {

WindowCollector::WindowCollector(std::size_t n, double tauFrom, double gridStep)
    : tauFrom_(tauFrom) {
    window_.h = gridStep;
    window_.X.assign(n + 1, {});
    window_.V.assign(n + 1, {});
}

void WindowCollector::clear() {
    window_.tau.clear();
    for (auto& x : window_.X) x.clear();
    for (auto& v : window_.V) v.clear();
}

void WindowCollector::add(const TraceChunk& chunk) {
    const std::size_t n = chunk.n;
    const double from = tauFrom_ - 1e-6 * window_.h;
    for (std::size_t s = 0; s < chunk.samples(); ++s) {
        const double tau = chunk.tau[s];
        if (tau < from) continue;
        window_.tau.push_back(tau);
        window_.X[0].push_back(chunk.x0[s]);
        // X_0' is not part of the chunk; it is not needed by the analysis.
        window_.V[0].push_back(0.0);
        for (std::size_t i = 0; i < n; ++i) {
            window_.X[i + 1].push_back(chunk.position(s, i));
            window_.V[i + 1].push_back(chunk.velocity(s, i));
        }
    }
}

double analysisWindowStart(const Scenario& scenario) {
    const double period = scenario.excitation.period();
    const double start = scenario.run.tauEnd - (scenario.analysis.windowPeriods + 1) * period -
                         0.5 * period / scenario.run.samplesPerPeriod;
    return std::max(0.0, start);
}

SteadyStateSummary analyseSteadyState(const SeriesWindow& window, int samplesPerPeriod,
                                      int windowPeriods, double Omega, double exciterPhase) {
    detail::WindowView view;
    view.count = window.samples();
    view.tau = window.tau.data();
    for (const std::vector<double>& x : window.X) {
        if (x.size() < view.count) return SteadyStateSummary{};  // a ragged window
        view.X.push_back(x.data());
    }
    return detail::analyseWindow(view, samplesPerPeriod, windowPeriods, Omega, exciterPhase);
}

namespace detail {

SteadyStateSummary analyseWindow(const WindowView& window, int samplesPerPeriod, int windowPeriods,
                                 double Omega, double exciterPhase) {
    SteadyStateSummary summary;
    const std::size_t count = window.count;
    const auto lags = static_cast<std::size_t>(std::max(1, samplesPerPeriod));
    if (window.X.empty() || count < 2 * lags) return summary;
    const std::size_t periods = std::min<std::size_t>(
        static_cast<std::size_t>(std::max(1, windowPeriods)), (count - lags + 1) / lags);
    const std::size_t W = periods * lags;
    const std::size_t first = count - W;
    summary.valid = true;
    summary.windowSamples = W;
    const std::size_t n = window.X.size() - 1;
    const double* x0 = window.X[0];
    bool allIn = n > 0, allAnti = n > 0;
    // e^{−iψ} on the window's samples, ψ = Ωτ + phase of X_0: the same for every oscillator.
    std::vector<double> cosPsi(W), sinPsi(W);
    for (std::size_t s = 0; s < W; ++s) {
        const double psi = Omega * window.tau[first + s] + exciterPhase;
        cosPsi[s] = std::cos(psi);
        sinPsi[s] = std::sin(psi);
    }
    detail::CrossCorrelator correlator(count, W, lags);
    for (std::size_t i = 1; i <= n; ++i) {
        const double* x = window.X[i];
        OscillatorSummary o;
        o.i = i;
        const auto [lo, hi] = std::minmax_element(x + first, x + count);
        o.minX = *lo;
        o.maxX = *hi;
        o.range = o.maxX - o.minX;
        o.amplitude = 0.5 * o.range;
        // First harmonic at Ω over whole periods: (2/W) Σ X e^{−iψ}.
        double re = 0.0, im = 0.0;
        const double* xw = x + first;
        for (std::size_t s = 0; s < W; ++s) {
            re += xw[s] * cosPsi[s];
            im += xw[s] * -sinPsi[s];
        }
        std::complex<double> sum(re, im);
        sum *= 2.0 / static_cast<double>(W);
        o.harmonicAmplitude = std::abs(sum);
        o.harmonicPhase = std::arg(sum);
        const CorrelationCurve vsExciter = correlator.correlate(x, x0);
        const CorrelationCurve vsNeighbour = correlator.correlate(x, window.X[i - 1]);
        o.dtauMax = vsExciter.dtauMax;
        o.rMax = vsExciter.rMax;
        o.dtauMaxNeighbour = vsNeighbour.dtauMax;
        o.rMaxNeighbour = vsNeighbour.rMax;
        o.regime = classifyShift(o.dtauMaxNeighbour);
        o.regimeVsExciter = classifyShift(o.dtauMax);
        allIn = allIn && o.regime == Regime::InPhase;
        allAnti = allAnti && o.regime == Regime::AntiPhase;
        summary.oscillators.push_back(o);
    }
    summary.chainRegime = allIn ? Regime::InPhase : allAnti ? Regime::AntiPhase : Regime::Neither;
    return summary;
}

}  // namespace detail

}  // namespace chainlab
