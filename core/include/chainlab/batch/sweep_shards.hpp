// A sweep or map split into shards that run as separate jobs (a scheduler's job array) and are
// merged afterwards into the result a single run writes. Shard k of N takes the cells
// k−1, k−1+N, k−1+2N, ...: neighbouring cells, which cost alike, land in different shards, so
// the shards finish together.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "chainlab/batch/sweep.hpp"
#include "chainlab/model/parsed.hpp"

namespace chainlab {

struct Shard {
    std::size_t index = 1;  // 1..count
    std::size_t count = 1;
};

// "k/N" with 1 <= k <= N.
Parsed<Shard> parseShard(const std::string& text);

// The cells shard runs, in ascending order.
std::vector<std::size_t> shardCells(std::size_t cellCount, const Shard& shard);

// One result from parts of the same definition: each cell is taken from the one part that
// computed it (not pending there). Fails, naming the cell or the part, when definitions differ,
// a cell was computed by two parts, or a cell by none. wallSeconds is the longest part's,
// threads the largest.
Parsed<SweepResult> mergeSweepResults(const std::vector<SweepResult>& parts);

}  // namespace chainlab
