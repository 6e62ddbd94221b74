// ChunkPool (core/src/integrate/chunk_pool.hpp): a released chunk is filled again, its memory kept;
// a chunk held past the pool is freed by its last holder.
#include <gtest/gtest.h>

#include <memory>

#include "integrate/chunk_pool.hpp"

namespace {

using chainlab::detail::ChunkPool;

TEST(ChunkPool, AReleasedChunkIsReusedWithItsCapacity) {
    ChunkPool pool(2);
    const chainlab::TraceChunk* first = nullptr;
    {
        std::shared_ptr<chainlab::TraceChunk> chunk = pool.acquire(3, 100);
        chunk->tau.push_back(1.0);
        first = chunk.get();
    }
    const std::shared_ptr<chainlab::TraceChunk> again = pool.acquire(3, 10);
    EXPECT_EQ(again.get(), first);
    EXPECT_TRUE(again->tau.empty());
    EXPECT_GE(again->X.capacity(), 300u);
    EXPECT_EQ(again->n, 3u);
}

TEST(ChunkPool, AHeldChunkIsNotHandedOutTwice) {
    ChunkPool pool(4);
    const std::shared_ptr<chainlab::TraceChunk> a = pool.acquire(1, 8);
    const std::shared_ptr<chainlab::TraceChunk> b = pool.acquire(1, 8);
    EXPECT_NE(a.get(), b.get());
}

TEST(ChunkPool, AChunkMayOutliveItsPool) {
    std::shared_ptr<const chainlab::TraceChunk> kept;
    {
        ChunkPool pool(1);
        std::shared_ptr<chainlab::TraceChunk> chunk = pool.acquire(2, 4);
        chunk->tau.assign({0.0, 1.0});
        kept = chunk;
    }
    EXPECT_EQ(kept->samples(), 2u);  // the pool is gone; releasing `kept` frees it (ASan)
    kept.reset();
}

}  // namespace
