// Internal: odeint dense-output steppers behind one small interface, and the loop that samples
// them onto the uniform grid τ_I = I h. Shared by the full simulation and the slow flow.
#pragma once

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <functional>
#include <memory>
#include <new>
#include <string>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "chainlab/simulate.hpp"

namespace chainlab::detail {

class DenseEngine {
  public:
    virtual ~DenseEngine() = default;
    virtual void initialize(const double* y, double tau, double dt) = 0;
    virtual std::pair<double, double> step() = 0;     // one accepted step: [τ_old, τ_new]
    virtual void stateAt(double tau, double* y) = 0;  // dense output in the last step
    // The first half of the state (the positions) at least, for an analysis window.
    virtual void positionsAt(double tau, double* y) { stateAt(tau, y); }
    // The positions at the `count` times taus of the last step (none at the run's end) into
    // out[i stride + s], i < n: the samples of a step at once, into one column per oscillator.
    // False: not offered (then positionsAt, sample by sample).
    virtual bool positionsBatch(const double* taus, std::size_t count, double* out,
                                std::size_t stride) {
        static_cast<void>(taus), static_cast<void>(count), static_cast<void>(out);
        static_cast<void>(stride);
        return false;
    }
    // positionsBatch taken (but for the end step): short chains on DOP853.
    virtual bool offersBatches() const { return false; }
    virtual const double* currentState() const = 0;
    virtual double currentTime() const = 0;
    virtual double currentStep() const = 0;
    virtual std::size_t stateSize() const = 0;
};

// Adapts any odeint dense-output stepper whose state is a contiguous vector type.
template <class Dense, class State, class System>
class OdeintDenseEngine final : public DenseEngine {
  public:
    OdeintDenseEngine(Dense stepper, System system, std::size_t size)
        : stepper_(std::move(stepper)), system_(std::move(system)), y_(size), out_(size) {}

    void initialize(const double* y, double tau, double dt) override {
        for (std::size_t i = 0; i < y_.size(); ++i) y_[i] = y[i];
        stepper_.initialize(y_, tau, dt);
    }
    std::pair<double, double> step() override { return stepper_.do_step(system_); }
    void stateAt(double tau, double* y) override {
        stepper_.calc_state(tau, out_);
        for (std::size_t i = 0; i < out_.size(); ++i) y[i] = out_[i];
    }
    const double* currentState() const override { return &stepper_.current_state()[0]; }
    double currentTime() const override { return stepper_.current_time(); }
    double currentStep() const override { return stepper_.current_time_step(); }
    std::size_t stateSize() const override { return y_.size(); }

  private:
    Dense stepper_;
    System system_;
    State y_, out_;
};

// Every y[i], i < size, finite. The sampler checks each step's state: long states (2000
// components a step for n = 1000) in one pass vectorised for the CPU at hand (simulate.cpp),
// short ones inline (a call cost W1 5 %).
bool allFiniteLong(const double* y, std::size_t size);
constexpr std::size_t kAllFiniteLongFrom = 64;  // components
inline bool allFinite(const double* y, std::size_t size) {
    if (size >= kAllFiniteLongFrom) return allFiniteLong(y, size);
    bool finite = true;
    for (std::size_t i = 0; i < size; ++i) finite &= std::isfinite(y[i]);
    return finite;
}

using SampleSink = std::function<void(double tau, const double* y)>;
// The grid samples of one step at once (taus, count): false when it did not take them (then
// they go one by one to the SampleSink).
using BatchSink = std::function<bool(const double* taus, std::size_t count)>;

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

// Steps `engine` and delivers every grid sample up to tauTarget (inclusive, within rounding).
// The engine must have been initialised at or before grid.tau().
// positionsOnly: the sink reads the positions only (DenseEngine::positionsAt).
// batch (optional): takes the samples of a step at once where it can.
inline GridResult sampleOnGrid(DenseEngine& engine, GridPosition& grid, double tauTarget,
                               const SampleSink& sink, const std::atomic<bool>* cancel,
                               std::vector<double>& scratch, bool positionsOnly = false,
                               const BatchSink* batch = nullptr) {
    GridResult result;
    const std::size_t size = engine.stateSize();  // (a virtual call: not once per component)
    scratch.resize(size);
    const auto lastSample = static_cast<std::int64_t>(std::floor(tauTarget / grid.h + 1e-9));
    std::vector<double> taus;
    try {
        while (grid.nextSample <= lastSample) {
            const double tauSample = grid.tau();
            if (batch != nullptr && engine.currentTime() >= tauSample) {
                taus.clear();
                for (GridPosition g = grid; g.nextSample <= lastSample; ++g.nextSample) {
                    if (g.tau() > engine.currentTime()) break;
                    taus.push_back(g.tau());
                }
                if ((*batch)(taus.data(), taus.size())) {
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

// Column-major storage for the samples of an analysis window: `columns` series of `rows`
// samples, column c at column(c), in one block that is never zero-filled (every sample used is
// written). A large block is mapped on its own with transparent huge pages: with 4 KiB pages
// the 34 MB window of W4 (n = 1000) cost ~8000 page faults of ~15 µs each in this VM (~0.1 s,
// more than the integration); with 2 MiB pages 17 faults (~3 ms, the kernel zeroing them).
// When a block is freed, its thread keeps the mapping (one per thread) for the next window of
// about the same size: the runs of a sweep or map of long chains then take no new pages (the
// kernel zeroing W4's fresh window was 10 % of the run). The memory is released at thread exit.
class ColumnBlock {
  public:
    ColumnBlock(std::size_t columns, std::size_t rows)
        // An odd number of cache lines per column: the columns of one sample do not all fall
        // into the same cache sets.
        : stride_((((rows + 7) / 8) | 1) * 8), columns_(columns) {
        const std::size_t count = std::max<std::size_t>(1, stride_ * columns);
        bytes_ = count * sizeof(double);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
        if (bytes_ >= kHugeFrom) {
            const std::size_t needed = (bytes_ + kHuge - 1) / kHuge * kHuge + kHuge;  // to align
            SpareMapping& spare = spareMapping();
            if (spare.map != nullptr && spare.bytes >= needed && spare.bytes <= 2 * needed) {
                map_ = std::exchange(spare.map, nullptr);  // already advised
                mapped_ = spare.bytes;
            } else {
                void* p = mmap(nullptr, needed, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS,
                               -1, 0);
                if (p == MAP_FAILED) throw std::bad_alloc();
                map_ = p;
                mapped_ = needed;
                // Only advice: without huge pages the block still works, with small pages.
                madvise(alignedStart(), mapped_ - kHuge, MADV_HUGEPAGE);
            }
            data_ = reinterpret_cast<double*>(alignedStart());
            return;
        }
#endif
        owned_.reset(new double[count]);  // default-initialised: not zeroed
        data_ = owned_.get();
    }
    ~ColumnBlock() {
#if defined(__linux__)
        if (map_ != nullptr) spareMapping().keep(map_, mapped_);
#endif
    }
    ColumnBlock(const ColumnBlock&) = delete;
    ColumnBlock& operator=(const ColumnBlock&) = delete;

    double* column(std::size_t c) {
        return data_ + c * stride_;
    }
    const double* column(std::size_t c) const {
        return data_ + c * stride_;
    }
    std::size_t columns() const {
        return columns_;
    }
    std::size_t stride() const {  // column(c + 1) − column(c)
        return stride_;
    }

  private:
    // The mapping a thread keeps from its last large block (the newest replaces an older one).
    struct SpareMapping {
        void* map = nullptr;
        std::size_t bytes = 0;
        void keep(void* newer, std::size_t newerBytes) {
#if defined(__linux__)
            if (map != nullptr) munmap(map, bytes);
#endif
            map = newer;
            bytes = newerBytes;
        }
        ~SpareMapping() {
            keep(nullptr, 0);
        }
    };
    static SpareMapping& spareMapping() {
        thread_local SpareMapping spare;
        return spare;
    }
    char* alignedStart() const {
        const auto address = reinterpret_cast<std::uintptr_t>(map_);
        return reinterpret_cast<char*>((address + kHuge - 1) / kHuge * kHuge);
    }
    static constexpr std::size_t kHuge = std::size_t(2) << 20, kHugeFrom = std::size_t(4) << 20;
    std::size_t stride_, columns_, bytes_ = 0, mapped_ = 0;
    void* map_ = nullptr;
    std::unique_ptr<double[]> owned_;
    double* data_ = nullptr;
};

// Fills columns 1..n of a ColumnBlock with the positions X_1..X_n of consecutive samples: a few
// samples are staged as rows (contiguous copies), then written out column by column, whole
// cache lines at a time, instead of n scattered stores per sample.
class ColumnWriter {
  public:
    ColumnWriter(ColumnBlock& block, std::size_t n) : block_(block), n_(n), stage_(kStage * n) {}
    void add(const double* x) {
        std::memcpy(stage_.data() + staged_ * n_, x, sizeof(double) * n_);
        if (++staged_ == kStage) flush();
    }
    void flush() {
        for (std::size_t i = 0; i < n_; ++i) {
            double* column = block_.column(i + 1) + written_;
            const double* from = stage_.data() + i;
            for (std::size_t s = 0; s < staged_; ++s) column[s] = from[s * n_];
        }
        written_ += staged_;
        staged_ = 0;
    }
    // The next `count` rows for a writer of their own (after the staged ones): where they go in
    // column c is block.column(c) + the returned row.
    std::size_t reserve(std::size_t count) {
        flush();
        const std::size_t row = written_;
        written_ += count;
        return row;
    }

  private:
    static constexpr std::size_t kStage = 8;  // one cache line of each column
    ColumnBlock& block_;
    std::size_t n_, written_ = 0, staged_ = 0;
    std::vector<double> stage_;
};

}  // namespace chainlab::detail
