// Internal: column-major storage of an analysis window (ColumnBlock) and the writer that fills
// it sample by sample (ColumnWriter). The block's memory policy (no zero-fill, huge pages, one
// mapping kept per thread) is what makes a long chain's window cheap: the reasons are below.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <new>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace chainlab::detail {

// Column-major storage for the samples of an analysis window: `columns` series of `rows`
// samples, column c at column(c), in one block that is never zero-filled (every sample used is
// written). A large block is mapped on its own with transparent huge pages: a long chain's
// window (tens of MB for n = 1000) in 4 KiB pages takes thousands of page faults, which cost
// more than the integration; 2 MiB pages take a few dozen. When a block is freed, its thread
// keeps the mapping (one per thread) for the next window of about the same size: the runs of a
// sweep or map of long chains then take no new pages, which the kernel would zero first. The
// memory is released at thread exit.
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

    // Faults the block's pages in now, e.g. on a second thread while the run's transient
    // integrates, rather than at the first write of each (the kernel zeroes every fresh page).
    // The contents are not changed, so another thread may write the block meanwhile. Only for
    // a block mapped on its own; small ones are on the heap.
    void populate() const {
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
        if (map_ != nullptr) madvise(alignedStart(), bytes_, MADV_POPULATE_WRITE);
#endif
    }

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
    ColumnWriter(ColumnBlock& block, std::size_t n) : block_(block), n_(n) {}
    void add(const double* x) {
        // Made at the first sample: a run whose samples all come in batches (reserve) needs
        // none.
        if (stage_.empty()) stage_.resize(kStage * n_);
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
