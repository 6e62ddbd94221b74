#include "chainlab/analyse/correlation.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstring>
#include <map>
#include <mutex>
#include <new>
#include <stdexcept>

#include <fftw3.h>

#include "analyse/correlation_engine.hpp"
#include "analyse/fftw_planner.hpp"
#include "integrate/simd_clones.hpp"

namespace chainlab {

namespace detail {

std::mutex& fftwPlannerMutex() {
    static std::mutex mutex;
    return mutex;
}

namespace {

// The smallest N ≥ minimum that is a multiple of 4 with only the factors 2, 3, 5 (FFTW's fast
// codelets; the same sizes as with the kissfft of before).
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

// For SegmentCorrelator: the smallest N ≥ minimum of the form 2^a or 5·2^a. FFTW_ESTIMATE's
// plans for these are faster per point than those with factors 3² or 3³, so a slightly longer
// transform of this form beats the shortest smooth size (core_benchmarks).
std::size_t fastFftSize(std::size_t minimum) {
    std::size_t p2 = 4;
    while (p2 < minimum) p2 *= 2;
    std::size_t p5 = 5 * 4;
    while (p5 < minimum) p5 *= 2;
    return std::min(p2, p5);
}

struct FftwFree {
    void operator()(void* p) const { fftw_free(p); }
};
template <class V>
using FftwArray = std::unique_ptr<V[], FftwFree>;
template <class V>
FftwArray<V> fftwArray(std::size_t count) {
    auto* p = static_cast<V*>(fftw_malloc(sizeof(V) * std::max<std::size_t>(count, 1)));
    if (p == nullptr) throw std::bad_alloc();
    return FftwArray<V>(p);
}

// One pair of plans per size for the whole process. FFTW's planner is not thread-safe, its
// execution on new arrays is: plans are made under a mutex, on fftw_malloc'ed arrays (the
// arrays they are executed on are fftw_malloc'ed too, so the SIMD alignment matches).
struct Plans {
    fftw_plan forward = nullptr;  // r2c, N reals -> N/2+1 complex
    fftw_plan inverse = nullptr;  // c2r, unnormalised
};
Plans plansFor(std::size_t N) {
    static std::map<std::size_t, Plans> plans;
    const std::lock_guard<std::mutex> lock(detail::fftwPlannerMutex());
    Plans& p = plans[N];
    if (p.forward == nullptr) {
        const int n = static_cast<int>(N);
        FftwArray<double> real = fftwArray<double>(N);
        FftwArray<fftw_complex> spectrum = fftwArray<fftw_complex>(N / 2 + 1);
        // FFTW_ESTIMATE: no timing runs, so the plan (and the rounding) is always the same.
        p.forward = fftw_plan_dft_r2c_1d(n, real.get(), spectrum.get(), FFTW_ESTIMATE);
        p.inverse = fftw_plan_dft_c2r_1d(n, spectrum.get(), real.get(), FFTW_ESTIMATE);
        if (p.forward == nullptr || p.inverse == nullptr) throw std::runtime_error("FFTW plan");
    }
    return p;
}

}  // namespace

namespace {

// The transforms' workspace of both correlators: N reals in (padded series) and out (inverse
// transform), cached spectra of N/2+1 bins (CrossCorrelator: window + 2 delayed; SegmentCorrelator:
// kSlots), and their product.
struct FftWorkspace {
    Plans plans;
    FftwArray<double> input, output;
    FftwArray<fftw_complex> spectra;
    FftwArray<fftw_complex> product;
    std::size_t bins = 0;
    // Every spectrum starts on a 64-byte boundary, as the arrays the plans were made on: FFTW
    // requires arrays of the plan's alignment, and a transform's rounding then does not depend
    // on the slot it lands in.
    std::size_t slotStride() const { return (bins + 3) / 4 * 4; }
    void allocateSpectra(std::size_t slots) {
        spectra = fftwArray<fftw_complex>(slots * slotStride());
    }
    // Non-const on purpose: it hands out the spectra for writing.
    std::complex<double>* slot(int k) {  // NOLINT(readability-make-member-function-const)
        return reinterpret_cast<std::complex<double>*>(spectra.get() +
                                                       static_cast<std::size_t>(k) * slotStride());
    }
};

}  // namespace

struct CrossCorrelator::Fft : FftWorkspace {};

CrossCorrelator::CrossCorrelator(std::size_t count, std::size_t windowSamples, std::size_t lags)
    : count_(count), W_(windowSamples), lags_(lags) {
    valid_ = lags > 0 && windowSamples > 0 && count >= windowSamples + lags - 1;
    if (!valid_) return;
    N_ = fftSize(windowSamples + lags - 1);
    fft_ = std::make_unique<Fft>();
    fft_->plans = plansFor(N_);
    fft_->bins = N_ / 2 + 1;
    fft_->input = fftwArray<double>(N_);
    fft_->output = fftwArray<double>(N_);
    fft_->allocateSpectra(3);
    fft_->product = fftwArray<fftw_complex>(fft_->bins);
    // The zero padding after the W + lags − 1 samples is never written again (an out-of-place
    // r2c keeps its input).
    std::fill(fft_->input.get(), fft_->input.get() + N_, 0.0);
    window_.slot = 0;
    delayed_[0].slot = 1;
    delayed_[1].slot = 2;
}

CrossCorrelator::~CrossCorrelator() = default;

const std::complex<double>* CrossCorrelator::spectrum(const double* x, bool windowRole) {
    Cached* slot = nullptr;
    if (windowRole) {
        slot = &window_;
        if (slot->x == x) return fft_->slot(slot->slot);
    } else {
        for (Cached& c : delayed_) {
            if (c.x == x) {
                lastUse_[&c - delayed_] = ++clock_;
                return fft_->slot(c.slot);
            }
        }
        const int lru = lastUse_[0] <= lastUse_[1] ? 0 : 1;
        slot = &delayed_[lru];
        lastUse_[lru] = ++clock_;
    }
    // The last W + lags − 1 samples; the windowed role keeps only the last W of them.
    const std::size_t start = count_ - W_ - (lags_ - 1);
    const std::size_t head = windowRole ? lags_ - 1 : 0;
    double* in = fft_->input.get();
    std::fill(in, in + head, 0.0);
    std::memcpy(in + head, x + start + head, sizeof(double) * (count_ - start - head));
    std::complex<double>* out = fft_->slot(slot->slot);
    fftw_execute_dft_r2c(fft_->plans.forward, in, reinterpret_cast<fftw_complex*>(out));
    slot->x = x;
    return out;
}

namespace {

// The lags a blocked sum holds in registers at once: 4 or 5 AVX-512 vectors, whichever leaves
// fewer unused lags in the last block (200 lags: 5 blocks of 40 rather than 7 of 32).
constexpr std::size_t kLagBlock = 32, kWideLagBlock = 40;

// Block after block of `block` lags of directSums (inlined into each of its clones).
template <std::size_t block>
void lagBlocks(const double* a, const double* rb, std::size_t W, std::size_t lags, double norm,
               double* r) {
    for (std::size_t J0 = 0; J0 < lags; J0 += block) {
        double sum[block] = {};
        for (std::size_t I = 0; I < W; ++I) {
            const double aI = a[I];
            const double* src = rb + (W - 1 - I + J0);
            for (std::size_t k = 0; k < block; ++k) sum[k] += aI * src[k];
        }
        for (std::size_t k = 0; k < block && J0 + k < lags; ++k) r[J0 + k] = sum[k] * norm;
    }
}

// r_J = (1/W) Σ_I xi[first + I] · xj[first + I − J], J < lags, each sum over I in order from
// +0 as a plain loop adds them. With xj's segment reversed (rb[k] = xj[first + W − 1 − k]),
// xj[first + I − J] = rb[W − 1 − I + J] runs forward in J: a block of lags takes
// xi[first + I] · rb[...] for every I into sums held in registers, instead of one sum per lag
// whose additions wait on each other. The lanes are independent: the same on every CPU and for
// either block size. rb: W + lags − 1 + kWideLagBlock values of scratch (a block past the last
// lag reads zeros).
CHAINLAB_CLONES("avx512f", "avx2", "default")
void directSums(const double* xi, const double* xj, std::size_t first, std::size_t W,
                std::size_t lags, double* rb, double* r) {
    const std::size_t length = W + lags - 1;
    const double* last = xj + first + W - 1;
    for (std::size_t k = 0; k < length; ++k) rb[k] = *(last - k);
    for (std::size_t k = length; k < length + kWideLagBlock; ++k) rb[k] = 0.0;
    const double norm = 1.0 / static_cast<double>(W);
    const auto padded = [lags](std::size_t block) { return (lags + block - 1) / block * block; };
    if (padded(kWideLagBlock) < padded(kLagBlock)) {
        lagBlocks<kWideLagBlock>(xi + first, rb, W, lags, norm, r);
    } else {
        lagBlocks<kLagBlock>(xi + first, rb, W, lags, norm, r);
    }
}

}  // namespace

void directCorrelation(const double* xi, const double* xj, std::size_t first, std::size_t W,
                       std::size_t lags, std::vector<double>& scratch, std::vector<double>& r) {
    scratch.resize(W + lags - 1 + kWideLagBlock);
    r.resize(lags);
    directSums(xi, xj, first, W, lags, scratch.data(), r.data());
}

namespace {

// P = A·conj(B), bin by bin, spelled out: std::complex's operator* checks for NaN/inf per
// product. Lanes independent: the same on every CPU (simd_clones.hpp).
CHAINLAB_CLONES("avx512f", "avx2", "default")
void crossSpectrum(const std::complex<double>* A, const std::complex<double>* B, fftw_complex* P,
                   std::size_t bins) {
    for (std::size_t k = 0; k < bins; ++k) {
        const double ar = A[k].real(), ai = A[k].imag(), br = B[k].real(), bi = B[k].imag();
        P[k][0] = ar * br + ai * bi;
        P[k][1] = ai * br - ar * bi;
    }
}

// The lags as fractions of the period (if asked for), and the maximum.
void finishCurve(CorrelationCurve& curve, bool withShifts) {
    const std::size_t lags = curve.r.size();
    if (withShifts) {
        curve.shift.resize(lags);
        for (std::size_t J = 0; J < lags; ++J)
            curve.shift[J] = static_cast<double>(J) / static_cast<double>(lags);
    }
    locateMaximum(curve);
}

// The index std::max_element gives (the first of the largest values; NaNs after r[0] never
// taken), by a maximum in 8 independent parts, exact in any order, and a search for its first
// occurrence. r[0] NaN: std::max_element itself.
CHAINLAB_CLONES("avx512f", "avx2", "default")
std::size_t firstLargest(const double* r, std::size_t count) {
    if (count == 0 || std::isnan(r[0])) {
        return static_cast<std::size_t>(std::max_element(r, r + count) - r);
    }
    constexpr std::size_t kParts = 8;
    double part[kParts];
    for (double& p : part) p = r[0];
    std::size_t J = 0;
    for (; J + kParts <= count; J += kParts) {
        for (std::size_t k = 0; k < kParts; ++k) part[k] = r[J + k] > part[k] ? r[J + k] : part[k];
    }
    for (; J < count; ++J) part[0] = r[J] > part[0] ? r[J] : part[0];
    double largest = part[0];
    for (std::size_t k = 1; k < kParts; ++k) largest = part[k] > largest ? part[k] : largest;
    for (J = 0; J < count; ++J) {
        if (r[J] == largest) return J;
    }
    return 0;  // not reached: largest is one of the values
}

}  // namespace

CorrelationCurve CrossCorrelator::correlate(const double* xi, const double* xj, bool withShifts) {
    CorrelationCurve curve;
    if (!valid_) return curve;
    curve.r.resize(lags_);
    const std::complex<double>* A = spectrum(xi, true);
    const std::complex<double>* B = spectrum(xj, false);
    crossSpectrum(A, B, fft_->product.get(), fft_->bins);
    double* r = fft_->output.get();
    fftw_execute_dft_c2r(fft_->plans.inverse, fft_->product.get(), r);  // destroys P
    const double norm = 1.0 / static_cast<double>(W_);
    const double scale = norm / static_cast<double>(N_);
    for (std::size_t J = 0; J < lags_; ++J) curve.r[J] = r[J] * scale;
    finishCurve(curve, withShifts);
    return curve;
}

namespace {

// The history's extra zeros after rb (historyTerms).
constexpr std::size_t kHistoryBlock = 32;

// head[J] = Σ_{m=J}^{history−1} a[m] b[m−J], J ≤ history: with b reversed (rb[k] =
// b[history − 1 − k]) b[m − J] = rb[history − 1 − m + J] runs forward in J, so a block of 32
// lags takes a[m] rb[...] for every m into 32 sums held in registers (4 AVX-512 vectors). The
// terms m < J of a block read the zeros after rb and add ±0 to a sum that is still +0. Each
// head[J] sums its m in order: the lanes are independent, the same on every CPU. (Passes of
// head[0..m] += a[m] rb[...], one per m, reload and store the sums at every m.)
CHAINLAB_CLONES("avx512f", "avx2", "default")
void historyTerms(const double* a, const double* b, std::size_t history, double* rb, double* head) {
    for (std::size_t k = 0; k < history; ++k) rb[k] = b[history - 1 - k];
    for (std::size_t k = history; k < history + kHistoryBlock; ++k) rb[k] = 0.0;
    for (std::size_t J0 = 0; J0 <= history; J0 += kHistoryBlock) {
        double sum[kHistoryBlock] = {};
        for (std::size_t m = J0; m < history; ++m) {
            const double am = a[m];
            const double* src = rb + (history - 1 - m + J0);
            for (std::size_t k = 0; k < kHistoryBlock; ++k) sum[k] += am * src[k];
        }
        for (std::size_t k = 0; k < kHistoryBlock && J0 + k <= history; ++k) head[J0 + k] = sum[k];
    }
}

}  // namespace

struct SegmentCorrelator::Fft : FftWorkspace {
    std::vector<double> reversed, head;  // the history's terms (correlate)
};

SegmentCorrelator::SegmentCorrelator(std::size_t count, std::size_t windowSamples, std::size_t lags)
    : count_(count), W_(windowSamples), lags_(lags) {
    valid_ = lags > 0 && windowSamples > 0 && count >= windowSamples + lags - 1;
    if (!valid_) return;
    N_ = fastFftSize(windowSamples + 2 * (lags - 1));
    fft_ = std::make_unique<Fft>();
    fft_->plans = plansFor(N_);
    fft_->bins = N_ / 2 + 1;
    fft_->input = fftwArray<double>(N_);
    fft_->output = fftwArray<double>(N_);
    fft_->allocateSpectra(kSlots);
    fft_->product = fftwArray<fftw_complex>(fft_->bins);
    fft_->reversed.resize(lags - 1 + kHistoryBlock);
    fft_->head.resize(lags);
    // The padding after the segment is never written again (an out-of-place r2c keeps its input).
    std::fill(fft_->input.get(), fft_->input.get() + N_, 0.0);
}

SegmentCorrelator::~SegmentCorrelator() = default;

const std::complex<double>* SegmentCorrelator::spectrum(const double* x) {
    int lru = 0;
    for (int k = 0; k < kSlots; ++k) {
        if (cached_[k] == x) {
            lastUse_[k] = ++clock_;
            return fft_->slot(k);
        }
        if (lastUse_[k] < lastUse_[lru]) lru = k;
    }
    const std::size_t length = W_ + lags_ - 1;
    std::memcpy(fft_->input.get(), x + (count_ - length), sizeof(double) * length);
    std::complex<double>* out = fft_->slot(lru);
    fftw_execute_dft_r2c(fft_->plans.forward, fft_->input.get(),
                         reinterpret_cast<fftw_complex*>(out));
    cached_[lru] = x;
    lastUse_[lru] = ++clock_;
    return out;
}

CorrelationCurve SegmentCorrelator::correlate(const double* xi, const double* xj, bool withShifts) {
    CorrelationCurve curve;
    if (!valid_) return curve;
    const double norm = 1.0 / static_cast<double>(W_);
    const std::size_t first = count_ - W_;
    curve.r.resize(lags_);
    const std::complex<double>* A = spectrum(xi);
    const std::complex<double>* B = spectrum(xj);
    crossSpectrum(A, B, fft_->product.get(), fft_->bins);
    double* r = fft_->output.get();
    fftw_execute_dft_c2r(fft_->plans.inverse, fft_->product.get(), r);  // destroys P
    // The history: xi at segment indices m < lags − 1 (before the window), paired with xj at
    // m − J.
    const std::size_t history = lags_ - 1;
    double* h = fft_->head.data();
    historyTerms(xi + (first - history), xj + (first - history), history, fft_->reversed.data(), h);
    const double scale = 1.0 / static_cast<double>(N_);
    for (std::size_t J = 0; J < lags_; ++J) curve.r[J] = (r[J] * scale - h[J]) * norm;
    finishCurve(curve, withShifts);
    return curve;
}

DirectCorrelator::DirectCorrelator(std::size_t count, std::size_t windowSamples, std::size_t lags)
    : count_(count), W_(windowSamples), lags_(lags) {
    valid_ = lags > 0 && windowSamples > 0 && count >= windowSamples + lags - 1;
}

CorrelationCurve DirectCorrelator::correlate(const double* xi, const double* xj, bool withShifts) {
    CorrelationCurve curve;
    if (!valid_) return curve;
    directCorrelation(xi, xj, count_ - W_, W_, lags_, scratch_, curve.r);
    finishCurve(curve, withShifts);
    return curve;
}

namespace {

// Below this many multiply-adds a curve's sums cost less than its three transforms.
constexpr std::size_t kDirectPerCurve = std::size_t(1) << 15;
// Below this many over all of the curves, the sums cost less than making the transforms' plans
// (FFTW's planner is slow the first time in a process, and a run alone waits for it).
constexpr std::size_t kDirectPerCorrelator = std::size_t(10) << 20;
// Windows of fewer periods than this transform each series twice (CrossCorrelator): that costs
// less than SegmentCorrelator's history terms, lags²/2 products, which do not shrink with the
// window.
constexpr std::size_t kSegmentFromPeriods = 4;

}  // namespace

Correlator::Correlator(std::size_t count, std::size_t windowSamples, std::size_t lags,
                       std::size_t curves) {
    const std::size_t sums = windowSamples * lags;
    if (sums <= kDirectPerCurve || curves * sums <= kDirectPerCorrelator) {
        direct_.emplace(count, windowSamples, lags);
    } else if (lags == 0 || windowSamples / lags < kSegmentFromPeriods) {
        cross_.emplace(count, windowSamples, lags);
    } else {
        segment_.emplace(count, windowSamples, lags);
    }
}

CorrelationCurve Correlator::correlate(const double* xi, const double* xj, bool withShifts) {
    if (direct_) return direct_->correlate(xi, xj, withShifts);
    if (cross_) return cross_->correlate(xi, xj, withShifts);
    return segment_->correlate(xi, xj, withShifts);
}

void locateMaximum(CorrelationCurve& curve) {
    const std::size_t lags = curve.r.size();
    if (lags == 0) return;
    const std::size_t best = firstLargest(curve.r.data(), lags);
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
    detail::Correlator correlator(count, windowSamples, lags, 1);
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
