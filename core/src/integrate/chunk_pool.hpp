// Internal: trace chunks recycled through their deleter. A chunk that every sink has released
// goes back to the pool's shelf with its memory still mapped, and the next chunk is filled in
// it: a fresh chunk per delivery made glibc map (or grow the heap) and unmap (trim) its pages
// every time, and a page fault costs as much as integrating a few samples of a long chain.
// The shelf outlives the pool while chunks are out, so a sink may hold a chunk past the run.
#pragma once

#include <cstddef>
#include <memory>
#include <mutex>
#include <vector>

#include "chainlab/integrate/trace.hpp"

namespace chainlab::detail {

class ChunkPool {
  public:
    explicit ChunkPool(std::size_t keep) : shelf_(std::make_shared<Shelf>()) {
        shelf_->keep = keep;
    }
    ~ChunkPool() {
        const std::lock_guard<std::mutex> lock(shelf_->mutex);
        shelf_->open = false;
        shelf_->free.clear();
    }
    ChunkPool(const ChunkPool&) = delete;
    ChunkPool& operator=(const ChunkPool&) = delete;

    // An empty chunk of n oscillators with room for `samples` samples.
    std::shared_ptr<TraceChunk> acquire(std::size_t n, std::size_t samples) {
        std::unique_ptr<TraceChunk> chunk;
        {
            const std::lock_guard<std::mutex> lock(shelf_->mutex);
            if (!shelf_->free.empty()) {
                chunk = std::move(shelf_->free.back());
                shelf_->free.pop_back();
            }
        }
        if (!chunk) chunk = std::make_unique<TraceChunk>();
        chunk->n = n;
        chunk->tau.clear();
        chunk->x0.clear();
        chunk->X.clear();
        chunk->V.clear();
        chunk->tau.reserve(samples);
        chunk->x0.reserve(samples);
        chunk->X.reserve(samples * n);
        chunk->V.reserve(samples * n);
        // The shelf's mutex orders the last holder's reads before the next fill.
        return std::shared_ptr<TraceChunk>(
            chunk.release(), [shelf = shelf_](TraceChunk* released) { shelf->putBack(released); });
    }

  private:
    struct Shelf {
        std::mutex mutex;
        std::vector<std::unique_ptr<TraceChunk>> free;
        std::size_t keep = 0;
        bool open = true;
        void putBack(TraceChunk* released) {
            std::unique_ptr<TraceChunk> chunk(released);
            const std::lock_guard<std::mutex> lock(mutex);
            if (open && free.size() < keep) free.push_back(std::move(chunk));
        }
    };
    std::shared_ptr<Shelf> shelf_;
};

}  // namespace chainlab::detail
