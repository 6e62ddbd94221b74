#include "chainlab/correlation.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

#include <unsupported/Eigen/FFT>

#include "correlation_engine.hpp"

namespace chainlab {

namespace detail {

namespace {

// Below this many multiply-adds the direct sum is cheaper than three transforms.
constexpr std::size_t kDirectLimit = 1u << 15;

// The smallest N ≥ minimum that is a multiple of 4 (kissfft's fast real transform) with only
// the factors 2, 3, 5 (its fast radices).
std::size_t fftSize(std::size_t minimum) {
    std::size_t best = 4;
    while (best < minimum) best *= 2;
    for (std::size_t p5 = 1; p5 < best; p5 *= 5) {
        for (std::size_t p35 = p5; p35 < best; p35 *= 3) {
            std::size_t n = 4 * p35;
            while (n < minimum) n *= 2;
            best = std::min(best, n);
        }
    }
    return best;
}

}  // namespace

struct CrossCorrelator::Fft {
    Eigen::FFT<double> fft;
};

CrossCorrelator::CrossCorrelator(std::size_t count, std::size_t windowSamples, std::size_t lags)
    : count_(count), W_(windowSamples), lags_(lags) {
    valid_ = lags > 0 && windowSamples > 0 && count >= windowSamples + lags - 1;
    if (!valid_) return;
    useFft_ = windowSamples * lags > kDirectLimit;
    r_.resize(lags);
    if (!useFft_) return;
    N_ = fftSize(windowSamples + lags - 1);
    fft_ = std::make_unique<Fft>();
    fft_->fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
    fft_->fft.SetFlag(Eigen::FFT<double>::Unscaled);
    buffer_.assign(N_, 0.0);
}

CrossCorrelator::~CrossCorrelator() = default;

const CrossCorrelator::Spectrum& CrossCorrelator::spectrum(const double* x, bool windowRole) {
    Cached* slot = nullptr;
    if (windowRole) {
        slot = &window_;
        if (slot->x == x) return slot->s;
    } else {
        for (Cached& c : delayed_) {
            if (c.x == x) {
                lastUse_[&c - delayed_] = ++clock_;
                return c.s;
            }
        }
        const int lru = lastUse_[0] <= lastUse_[1] ? 0 : 1;
        slot = &delayed_[lru];
        lastUse_[lru] = ++clock_;
    }
    // The last W + lags − 1 samples; the windowed role keeps only the last W of them.
    const std::size_t start = count_ - W_ - (lags_ - 1);
    const std::size_t head = windowRole ? lags_ - 1 : 0;
    std::fill(buffer_.begin(), buffer_.end(), 0.0);
    std::copy(x + start + head, x + count_, buffer_.begin() + static_cast<long>(head));
    slot->s.resize(N_ / 2 + 1);
    fft_->fft.fwd(slot->s.data(), buffer_.data(), static_cast<long>(N_));
    slot->x = x;
    return slot->s;
}

CorrelationCurve CrossCorrelator::correlate(const double* xi, const double* xj) {
    CorrelationCurve curve;
    if (!valid_) return curve;
    const double norm = 1.0 / static_cast<double>(W_);
    const std::size_t first = count_ - W_;
    curve.shift.resize(lags_);
    curve.r.resize(lags_);
    if (useFft_) {
        const Spectrum& A = spectrum(xi, true);
        const Spectrum& B = spectrum(xj, false);
        product_.resize(A.size());
        for (std::size_t k = 0; k < A.size(); ++k) {
            // A·conj(B) spelled out: std::complex's operator* checks for NaN/inf per product.
            const double ar = A[k].real(), ai = A[k].imag(), br = B[k].real(), bi = B[k].imag();
            product_[k] = {ar * br + ai * bi, ai * br - ar * bi};
        }
        fft_->fft.inv(buffer_.data(), product_.data(), static_cast<long>(N_));
        const double scale = norm / static_cast<double>(N_);
        for (std::size_t J = 0; J < lags_; ++J) curve.r[J] = buffer_[J] * scale;
    } else {
        for (std::size_t J = 0; J < lags_; ++J) {
            const double* a = xi + first;
            const double* b = xj + first - J;
            double sum = 0.0;
            for (std::size_t I = 0; I < W_; ++I) sum += a[I] * b[I];
            curve.r[J] = sum * norm;
        }
    }
    for (std::size_t J = 0; J < lags_; ++J) {
        curve.shift[J] = static_cast<double>(J) / static_cast<double>(lags_);
    }
    locateMaximum(curve);
    return curve;
}

void locateMaximum(CorrelationCurve& curve) {
    const std::size_t lags = curve.r.size();
    if (lags == 0) return;
    const auto best = static_cast<std::size_t>(std::max_element(curve.r.begin(), curve.r.end()) -
                                               curve.r.begin());
    // r is periodic in the lag over one period of a periodic steady state: refine the maximum
    // with a parabola through its cyclic neighbours.
    const double left = curve.r[(best + lags - 1) % lags];
    const double centre = curve.r[best];
    const double right = curve.r[(best + 1) % lags];
    const double curvature = left - 2.0 * centre + right;
    double offset = 0.0;
    if (lags >= 3 && curvature < 0.0) {
        offset = std::clamp(0.5 * (left - right) / curvature, -0.5, 0.5);
    }
    double shift = (static_cast<double>(best) + offset) / static_cast<double>(lags);
    shift -= std::floor(shift);
    if (shift >= 1.0) shift = 0.0;
    curve.dtauMax = shift;
    // Height of that parabola's vertex.
    curve.rMax =
        offset != 0.0 ? centre - 0.125 * (left - right) * (left - right) / curvature : centre;
}

}  // namespace detail

CorrelationCurve crossCorrelation(const double* xi, const double* xj, std::size_t count,
                                  std::size_t windowSamples, std::size_t lags) {
    detail::CrossCorrelator correlator(count, windowSamples, lags);
    return correlator.correlate(xi, xj);
}

const char* regimeName(Regime regime) {
    switch (regime) {
        case Regime::InPhase:
            return "in-phase";
        case Regime::AntiPhase:
            return "anti-phase";
        case Regime::Neither:
            return "neither";
    }
    return "neither";
}

Regime classifyShift(double dtauMax) {
    const double fromZero = std::min(dtauMax, 1.0 - dtauMax);  // cyclic distance to 0 ≡ 1
    if (fromZero < 0.2) return Regime::InPhase;
    if (std::fabs(dtauMax - 0.5) < 0.2) return Regime::AntiPhase;
    return Regime::Neither;
}

}  // namespace chainlab
