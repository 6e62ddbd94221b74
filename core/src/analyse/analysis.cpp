#include "chainlab/analyse/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <exception>
#include <limits>
#include <system_error>
#include <thread>

#include "analyse/correlation_engine.hpp"
#include "integrate/simd_clones.hpp"
#include "integrate/steppers/fast_math.hpp"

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

void WindowCollector::reserve(std::size_t samples) {
    window_.tau.reserve(samples);
    for (auto& x : window_.X) x.reserve(samples);
    for (auto& v : window_.V) v.reserve(samples);
}

void WindowCollector::add(const TraceChunk& chunk) {
    const std::size_t n = chunk.n;
    const double from = tauFrom_ - 1e-6 * window_.h;
    const std::size_t count = chunk.samples();
    // A chunk's samples are in time order, so those it gives the window are its last ones:
    // appended series by series, one tight loop each, instead of 2n + 2 push_backs per sample.
    // Samples out of order take the loop below.
    std::size_t first = 0;
    while (first < count && chunk.tau[first] < from) ++first;
    bool ordered = true;
    for (std::size_t s = first; s < count && ordered; ++s) ordered = !(chunk.tau[s] < from);
    if (ordered) {
        const std::size_t added = count - first;
        if (added == 0) return;
        window_.tau.insert(window_.tau.end(), chunk.tau.begin() + first, chunk.tau.end());
        window_.X[0].insert(window_.X[0].end(), chunk.x0.begin() + first, chunk.x0.end());
        window_.V[0].resize(window_.V[0].size() + added, 0.0);  // X_0' is not in the chunk
        const auto extend = [added](std::vector<double>& series) {
            const std::size_t at = series.size();
            series.resize(at + added);
            return series.data() + at;
        };
        for (std::size_t i = 0; i < n; ++i) {
            double* x = extend(window_.X[i + 1]);
            double* v = extend(window_.V[i + 1]);
            const double* cx = chunk.X.data() + first * n + i;
            const double* cv = chunk.V.data() + first * n + i;
            for (std::size_t s = 0; s < added; ++s) {
                x[s] = cx[s * n];
                v[s] = cv[s * n];
            }
        }
        return;
    }
    for (std::size_t s = 0; s < count; ++s) {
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

std::size_t windowSamplesExpected(const Scenario& scenario) {
    const double h = scenario.excitation.period() / scenario.run.samplesPerPeriod;
    if (!(h > 0.0) || !(scenario.run.tauEnd >= 0.0)) return 0;
    const double span = scenario.run.tauEnd - analysisWindowStart(scenario);
    return static_cast<std::size_t>(std::max(0.0, std::ceil(span / h))) + 2;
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

namespace {

// e^{−iψ} on the segment's samples, ψ = Ω τ + phase: fastmath's sincos (< 1 ulp, as libm's;
// lanes independent, so the same in every clone); returns max |ψ|.
CHAINLAB_CLONES("avx512f", "avx2", "default")
double exciterPhasors(const double* tau, std::size_t count, double Omega, double phase,
                      double* cosPsi, double* sinPsi) {
    double psiMax = 0.0;
#pragma omp simd reduction(max : psiMax)
    for (std::size_t s = 0; s < count; ++s) {
        const double psi = Omega * tau[s] + phase;
        detail::fastmath::sinCosReduced(psi, sinPsi[s], cosPsi[s]);
        psiMax = std::max(psiMax, std::fabs(psi));
    }
    return psiMax;
}

// One oscillator's window x[0..W): its extremes and the first harmonic's sums Σ x cos ψ and
// Σ x sin ψ. The sums in 8 partial sums, added in a fixed order: the same on every CPU and in
// every clone (a vectorised reduction would sum in as many parts as a vector has lanes).
struct WindowMoments {
    double lo, hi, C, S;
};
CHAINLAB_CLONES("avx512f", "avx2", "default")
WindowMoments windowMoments(const double* x, const double* cosPsi, const double* sinPsi,
                            std::size_t W) {
    constexpr std::size_t kParts = 8;
    double lo[kParts], hi[kParts], C[kParts] = {}, S[kParts] = {};
    for (std::size_t k = 0; k < kParts; ++k) lo[k] = hi[k] = x[0];
    std::size_t s = 0;
    for (; s + kParts <= W; s += kParts) {
        for (std::size_t k = 0; k < kParts; ++k) {
            const double v = x[s + k];
            lo[k] = std::min(lo[k], v);
            hi[k] = std::max(hi[k], v);
            C[k] += v * cosPsi[s + k];
            S[k] += v * sinPsi[s + k];
        }
    }
    for (std::size_t k = 0; s + k < W; ++k) {
        const double v = x[s + k];
        lo[k] = std::min(lo[k], v);
        hi[k] = std::max(hi[k], v);
        C[k] += v * cosPsi[s + k];
        S[k] += v * sinPsi[s + k];
    }
    WindowMoments m{lo[0], hi[0], 0.0, 0.0};
    for (std::size_t k = 1; k < kParts; ++k) {
        m.lo = std::min(m.lo, lo[k]);
        m.hi = std::max(m.hi, hi[k]);
    }
    m.C = ((C[0] + C[1]) + (C[2] + C[3])) + ((C[4] + C[5]) + (C[6] + C[7]));
    m.S = ((S[0] + S[1]) + (S[2] + S[3])) + ((S[4] + S[5]) + (S[6] + S[7]));
    return m;
}

}  // namespace

void prepareWindowAnalysis(std::size_t count, std::size_t n, int samplesPerPeriod,
                           int windowPeriods) {
    // The segment analyseWindow correlates, as it computes it below.
    const auto lags = static_cast<std::size_t>(std::max(1, samplesPerPeriod));
    if (count < 2 * lags) return;
    const std::size_t periods = std::min<std::size_t>(
        static_cast<std::size_t>(std::max(1, windowPeriods)), (count - lags + 1) / lags);
    const Correlator plans(count, periods * lags, lags, n);
}

namespace {

// The window's stroboscopic points, one per period from its first sample: X_i there and, in
// place of V_i/Ω, X_i a quarter period later. The window holds no velocities; for a harmonic
// motion X(τ + T/4) = V(τ)/Ω exactly (so the amplitude scale is the classification's), and a
// period-p motion repeats both.
ResponseClassification classifyWindow(const WindowView& window, std::size_t first, std::size_t lags,
                                      std::size_t periods, double Omega, double a0) {
    const std::size_t n = window.X.size() - 1;
    const std::size_t quarter = std::max<std::size_t>(1, (lags + 2) / 4);
    std::vector<double> states(2 * n * periods);
    for (std::size_t k = 0; k < periods; ++k) {
        const std::size_t at = first + k * lags;
        double* point = states.data() + 2 * n * k;
        for (std::size_t i = 0; i < n; ++i) {
            point[i] = window.X[i + 1][at];
            point[n + i] = Omega * window.X[i + 1][std::min(at + quarter, window.count - 1)];
        }
    }
    SectionPoints points;
    points.n = n;
    points.Omega = Omega;
    points.a0 = a0;
    points.count = periods;
    points.states = states.data();
    return classifyResponse(points);
}

// Chains shorter than this are analysed on one thread: starting a thread costs more than
// their correlations.
constexpr std::size_t kHelperFrom = 64;

}  // namespace

SteadyStateSummary analyseWindow(const WindowView& window, int samplesPerPeriod, int windowPeriods,
                                 double Omega, double exciterPhase, bool helperThread) {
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
    // e^{−iψ}, ψ = Ωτ + phase of X_0, on the samples of the segment the correlations read (the
    // window and its history of lags − 1 samples before it): the same for every oscillator.
    const std::size_t history = lags - 1, segment = first - history;
    std::vector<double> cosPsi(W + history), sinPsi(W + history);
    // libm beyond fastmath's range.
    const double* tauSegment = window.tau + segment;
    const double psiMax =
        exciterPhasors(tauSegment, W + history, Omega, exciterPhase, cosPsi.data(), sinPsi.data());
    if (!(psiMax <= detail::fastmath::kSinCosLimit)) {
        for (std::size_t s = 0; s < W + history; ++s) {
            const double psi = Omega * tauSegment[s] + exciterPhase;
            if (!(std::fabs(psi) <= detail::fastmath::kSinCosLimit)) {
                cosPsi[s] = std::cos(psi);
                sinPsi[s] = std::sin(psi);
            }
        }
    }
    const double* cosW = cosPsi.data() + history;
    const double* sinW = sinPsi.data() + history;
    // Against X_0: when X_0 is the exciter a0 cos ψ on the whole segment (to the rounding of ψ),
    // r(J) = (a0/W) Σ X cos(ψ − θ_J) = (a0/W) (C cos θ_J + S sin θ_J), θ_J = Ω (τ_first −
    // τ_{first−J}), with C, S the harmonic's sums: no transform. Otherwise (an Ω changed during
    // the window) X_0 is correlated as any series.
    double a0 = 0.0;
    bool pureExciter = false;
    {
        double xc = 0.0, cc = 0.0;
#pragma omp simd reduction(+ : xc, cc)
        for (std::size_t s = 0; s < W; ++s) {
            xc += x0[first + s] * cosW[s];
            cc += cosW[s] * cosW[s];
        }
        if (cc > 0.25 * static_cast<double>(W)) {
            a0 = xc / cc;
            const double tolerance =
                std::fabs(a0) * (1e-13 + 32.0 * std::numeric_limits<double>::epsilon() * psiMax);
            pureExciter = true;
            for (std::size_t s = 0; s < W + history && pureExciter; ++s) {
                pureExciter = std::fabs(x0[segment + s] - a0 * cosPsi[s]) <= tolerance;
            }
        }
    }
    std::vector<double> cosTheta(lags), sinTheta(lags);
    for (std::size_t J = 0; J < lags && pureExciter; ++J) {
        const double theta = Omega * (window.tau[first] - window.tau[first - J]);
        cosTheta[J] = std::cos(theta);
        sinTheta[J] = std::sin(theta);
    }
    const double norm = 1.0 / static_cast<double>(W);
    // One curve per oscillator against its neighbour (those against X_0 are the closed form
    // above in the usual case), for the oscillators [from, to) with a correlator of their own:
    // each oscillator's results do not depend on what the correlator did before.
    summary.oscillators.resize(n);
    const auto summarise = [&](std::size_t from, std::size_t to) {
        Correlator correlator(count, W, lags, n);
        CorrelationCurve vsExciter;
        for (std::size_t i = from; i < to; ++i) {
            const double* x = window.X[i];
            OscillatorSummary& o = summary.oscillators[i - 1];
            o.i = i;
            const WindowMoments moments = windowMoments(x + first, cosW, sinW, W);
            o.minX = moments.lo;
            o.maxX = moments.hi;
            o.range = o.maxX - o.minX;
            o.amplitude = 0.5 * o.range;
            // First harmonic at Ω over whole periods: (2/W) Σ X e^{−iψ}.
            const double C = moments.C, S = moments.S;
            std::complex<double> sum(C, -S);
            sum *= 2.0 / static_cast<double>(W);
            o.harmonicAmplitude = std::abs(sum);
            o.harmonicPhase = std::arg(sum);
            if (pureExciter) {
                // (The maximum only: no shifts.)
                vsExciter.r.resize(lags);
                for (std::size_t J = 0; J < lags; ++J) {
                    vsExciter.r[J] = a0 * norm * (C * cosTheta[J] + S * sinTheta[J]);
                }
                detail::locateMaximum(vsExciter);
            }
            // X_1's neighbour is X_0: when that is the exciter's cosine, the closed form above is
            // that correlation. The neighbour before X_0 otherwise: with X_0 transformed too, the
            // correlator's cache then holds X_0, X_{i−1}, X_i when X_{i+1} comes, and replaces
            // X_{i−1}.
            const CorrelationCurve vsNeighbour =
                i == 1 && pureExciter ? vsExciter : correlator.correlate(x, window.X[i - 1], false);
            if (!pureExciter) vsExciter = correlator.correlate(x, x0, false);
            o.dtauMax = vsExciter.dtauMax;
            o.rMax = vsExciter.rMax;
            o.dtauMaxNeighbour = vsNeighbour.dtauMax;
            o.rMaxNeighbour = vsNeighbour.rMax;
            o.regime = classifyShift(o.dtauMaxNeighbour);
            o.regimeVsExciter = classifyShift(o.dtauMax);
        }
    };
    // The second half on a helper thread when one is wanted and can be had.
    const std::size_t middle = helperThread && n >= kHelperFrom ? 1 + n / 2 : n + 1;
    std::exception_ptr helperError;
    std::thread helper;
    if (middle <= n) {
        try {
            helper = std::thread([&] {
                try {
                    summarise(middle, n + 1);
                } catch (...) {
                    helperError = std::current_exception();
                }
            });
        } catch (const std::system_error&) {
            summarise(middle, n + 1);
        }
    }
    try {
        summarise(1, middle);
    } catch (...) {
        if (helper.joinable()) helper.join();
        throw;
    }
    if (helper.joinable()) helper.join();
    if (helperError) std::rethrow_exception(helperError);
    for (const OscillatorSummary& o : summary.oscillators) {
        allIn = allIn && o.regime == Regime::InPhase;
        allAnti = allAnti && o.regime == Regime::AntiPhase;
    }
    summary.chainRegime = allIn ? Regime::InPhase : allAnti ? Regime::AntiPhase : Regime::Neither;
    summary.response = classifyWindow(window, first, lags, periods, Omega, std::fabs(a0));
    return summary;
}

}  // namespace detail

}  // namespace chainlab
