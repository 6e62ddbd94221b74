#include "chainlab/integrate/process_heap.hpp"

#include <cstdint>
#include <cstdlib>

#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace chainlab {

void growHeapOnHugePages() {
#if defined(__GLIBC__) && defined(MADV_HUGEPAGE)
    constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
    constexpr int kStep = 32 << 20;
    // One arena: the run's helper threads (the window's preparation, half of the analysis)
    // allocate from the same heap.
    if (mallopt(M_TOP_PAD, kStep) == 0 || mallopt(M_MMAP_THRESHOLD, kStep) == 0 ||
        mallopt(M_TRIM_THRESHOLD, 2 * kStep) == 0 || mallopt(M_ARENA_MAX, 1) == 0) {
        return;
    }
    // Larger than what is left of the heap: it grows now, by the probe and the step (volatile:
    // a block never used would be optimised away).
    const auto before = reinterpret_cast<std::uintptr_t>(sbrk(0));
    void* volatile probe = std::malloc(kStep / 2);
    const auto after = reinterpret_cast<std::uintptr_t>(sbrk(0));
    const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
    if (probe == nullptr || page == 0 || after <= before + kHuge) {
        std::free(probe);
        return;
    }
    const std::uintptr_t start = (before + page - 1) / page * page;
    madvise(reinterpret_cast<void*>(start), after - start, MADV_HUGEPAGE);
    // The next blocks start where the probe did, in a 2 MiB page that holds older heap and so
    // stays in small pages: a filler (kept) takes the rest of it, so that they start on a page
    // of their own. glibc's chunk: its start 16 bytes before the block, its size the request
    // + 8 rounded up to 16.
    const std::uintptr_t chunk = reinterpret_cast<std::uintptr_t>(probe) - 16;
    std::free(probe);
    const std::uintptr_t boundary = (before + kHuge - 1) / kHuge * kHuge;
    if (boundary > chunk + 64) {
        void* volatile filler = std::malloc(boundary - chunk - 16 - 8);
        static_cast<void>(filler);
    }
#endif
}

}  // namespace chainlab
