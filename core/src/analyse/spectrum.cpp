#include "chainlab/analyse/spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <mutex>
#include <new>
#include <stdexcept>

#include <fftw3.h>

#include "analyse/fftw_planner.hpp"
#include "chainlab/analyse/analysis.hpp"
#include "chainlab/integrate/simulate.hpp"

namespace chainlab {

namespace {

struct FftwFree {
    void operator()(void* p) const { fftw_free(p); }
};

// One r2c transform of N reals, planned and destroyed under the planner's mutex.
class RealTransform {
  public:
    explicit RealTransform(std::size_t N)
        : input_(static_cast<double*>(fftw_malloc(sizeof(double) * N))),
          output_(static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) * (N / 2 + 1)))) {
        if (!input_ || !output_) throw std::bad_alloc();
        const std::lock_guard<std::mutex> lock(detail::fftwPlannerMutex());
        plan_ =
            fftw_plan_dft_r2c_1d(static_cast<int>(N), input_.get(), output_.get(), FFTW_ESTIMATE);
        if (plan_ == nullptr) throw std::runtime_error("FFTW plan");
    }
    ~RealTransform() {
        const std::lock_guard<std::mutex> lock(detail::fftwPlannerMutex());
        fftw_destroy_plan(plan_);
    }
    RealTransform(const RealTransform&) = delete;
    RealTransform& operator=(const RealTransform&) = delete;

    double* input() { return input_.get(); }
    std::complex<double> bin(std::size_t k) const {
        return {output_.get()[k][0], output_.get()[k][1]};
    }
    void execute() { fftw_execute(plan_); }

  private:
    std::unique_ptr<double[], FftwFree> input_;
    std::unique_ptr<fftw_complex[], FftwFree> output_;
    fftw_plan plan_ = nullptr;
};

}  // namespace

double AmplitudeSpectrum::harmonic(std::size_t i, int h) const {
    if (h < 0 || i >= amplitude.size()) return 0.0;
    const std::size_t bin = static_cast<std::size_t>(h) * static_cast<std::size_t>(periods);
    return bin < amplitude[i].size() ? amplitude[i][bin] : 0.0;
}

AmplitudeSpectrum amplitudeSpectrum(const SeriesWindow& window, int samplesPerPeriod, int periods,
                                    double Omega) {
    AmplitudeSpectrum s;
    s.Omega = Omega;
    s.periods = periods;
    s.samplesPerPeriod = samplesPerPeriod;
    if (periods < 1 || samplesPerPeriod < 1 || window.X.empty()) return s;
    const std::size_t N =
        static_cast<std::size_t>(periods) * static_cast<std::size_t>(samplesPerPeriod);
    if (window.samples() < N) return s;
    const std::size_t first = window.samples() - N;
    const std::size_t bins = N / 2 + 1;
    s.omega.resize(bins);
    for (std::size_t k = 0; k < bins; ++k) s.omega[k] = Omega * double(k) / periods;
    RealTransform fft(N);
    const std::size_t n = window.X.size() - 1;
    s.amplitude.assign(n, std::vector<double>(bins));
    for (std::size_t i = 0; i < n; ++i) {
        const std::vector<double>& x = window.X[i + 1];
        std::copy(x.begin() + static_cast<std::ptrdiff_t>(first), x.end(), fft.input());
        fft.execute();
        for (std::size_t k = 0; k < bins; ++k) {
            // The DC and (even N) Nyquist bins have no mirror image in the one-sided spectrum.
            const bool unpaired = k == 0 || 2 * k == N;
            s.amplitude[i][k] = (unpaired ? 1.0 : 2.0) * std::abs(fft.bin(k)) / double(N);
        }
    }
    return s;
}

std::vector<SpectralPeak> spectralPeaks(const AmplitudeSpectrum& spectrum, std::size_t i,
                                        double relativeFloor, std::size_t maxPeaks) {
    std::vector<SpectralPeak> peaks;
    if (i >= spectrum.oscillators() || spectrum.bins() < 3) return peaks;
    const std::vector<double>& a = spectrum.amplitude[i];
    const double largest = *std::max_element(a.begin() + 1, a.end());
    if (!(largest > 0.0)) return peaks;
    const double floor = relativeFloor * largest;
    for (std::size_t k = 1; k < a.size(); ++k) {
        const bool aboveLeft = a[k] > a[k - 1];
        const bool aboveRight = k + 1 == a.size() || a[k] >= a[k + 1];
        if (!aboveLeft || !aboveRight || a[k] < floor) continue;
        SpectralPeak peak;
        peak.omega = spectrum.omega[k];
        peak.amplitude = a[k];
        peak.harmonic = double(k) / spectrum.periods;
        peak.isHarmonic = k % static_cast<std::size_t>(spectrum.periods) == 0;
        peaks.push_back(peak);
    }
    std::stable_sort(peaks.begin(), peaks.end(), [](const SpectralPeak& x, const SpectralPeak& y) {
        return x.amplitude > y.amplitude;
    });
    if (peaks.size() > maxPeaks) peaks.resize(maxPeaks);
    return peaks;
}

std::vector<Problem> validateSpectrum(const Scenario& scenario, const SpectrumSettings& settings) {
    std::vector<Problem> problems = validate(scenario);
    if (settings.transientPeriods < 0) {
        problems.push_back({"transient_periods", "must not be negative"});
    }
    if (settings.periods < 1) problems.push_back({"periods", "must be at least 1"});
    // The transform's size is an int for FFTW, and the run holds n series of it.
    const double samples = double(settings.periods) * scenario.run.samplesPerPeriod;
    if (samples * double(std::max<std::size_t>(scenario.size(), 1)) > 2e8) {
        problems.push_back({"periods", "periods · samples per period · n must be at most 2e8"});
    }
    return problems;
}

SpectrumRun runSpectrum(const Scenario& scenario, const SpectrumSettings& settings,
                        const std::atomic<bool>* cancel) {
    SpectrumRun run;
    const std::vector<Problem> problems = validateSpectrum(scenario, settings);
    if (!problems.empty()) {
        for (const Problem& p : problems) {
            run.message += (run.message.empty() ? "" : "; ") + toString(p);
        }
        return run;
    }
    Simulator simulator(scenario);
    const double h = simulator.gridStep();
    const long S = scenario.run.samplesPerPeriod;
    const long first = settings.transientPeriods * S;
    const long end = first + settings.periods * S;  // one past the last sample transformed
    // Half a step before the first sample and after the last, so rounding of τ_I = I h cannot
    // add or drop a sample.
    WindowCollector collector(scenario.size(), (double(first) - 0.5) * h, h);
    collector.reserve(static_cast<std::size_t>(end - first));
    const RunOutcome outcome =
        simulator.advanceTo((double(end) - 0.5) * h,
                            [&](const TraceChunkPtr& chunk) { collector.add(*chunk); }, cancel);
    if (outcome.status != RunStatus::Finished) {
        run.message = outcome.status == RunStatus::Cancelled ? "cancelled" : outcome.message;
        return run;
    }
    run.spectrum = amplitudeSpectrum(collector.window(), static_cast<int>(S), settings.periods,
                                     scenario.excitation.Omega);
    run.finished = run.spectrum.bins() > 0;
    if (!run.finished) run.message = "the run delivered too few samples";
    return run;
}

}  // namespace chainlab
