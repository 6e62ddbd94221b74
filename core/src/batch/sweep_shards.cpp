#include "chainlab/batch/sweep_shards.hpp"
#include "chainlab/files/sweep_files.hpp"

#include <algorithm>
#include <cstdlib>

#include <nlohmann/json.hpp>

namespace chainlab {

Parsed<Shard> parseShard(const std::string& text) {
    Parsed<Shard> out;
    const std::size_t slash = text.find('/');
    const auto whole = [](const std::string& part, std::size_t& value) {
        if (part.empty() || part.size() > 9 ||
            !std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; })) {
            return false;
        }
        value = std::strtoul(part.c_str(), nullptr, 10);
        return true;
    };
    Shard shard;
    if (slash == std::string::npos || !whole(text.substr(0, slash), shard.index) ||
        !whole(text.substr(slash + 1), shard.count) || shard.count == 0 || shard.index == 0 ||
        shard.index > shard.count) {
        out.problems.push_back({"shard", "must be K/N with 1 <= K <= N (is \"" + text + "\")"});
        return out;
    }
    out.value = shard;
    return out;
}

std::vector<std::size_t> shardCells(std::size_t cellCount, const Shard& shard) {
    std::vector<std::size_t> cells;
    if (shard.count == 0 || shard.index == 0) return cells;
    for (std::size_t k = shard.index - 1; k < cellCount; k += shard.count) cells.push_back(k);
    return cells;
}

Parsed<SweepResult> mergeSweepResults(const std::vector<SweepResult>& parts) {
    Parsed<SweepResult> out;
    if (parts.empty()) {
        out.problems.push_back({"parts", "give at least one result"});
        return out;
    }
    SweepResult merged;
    merged.definition = parts.front().definition;
    const nlohmann::json definition = sweepDefinitionToJson(merged.definition);
    const std::size_t total = merged.definition.cellCount();
    merged.cells.resize(total);
    std::vector<std::size_t> owner(total, parts.size());
    for (std::size_t p = 0; p < parts.size(); ++p) {
        const SweepResult& part = parts[p];
        const std::string name = "part " + std::to_string(p + 1);
        if (sweepDefinitionToJson(part.definition) != definition || part.cells.size() != total) {
            out.problems.push_back({name, "is a different sweep from part 1"});
            return out;
        }
        merged.wallSeconds = std::max(merged.wallSeconds, part.wallSeconds);
        merged.threads = std::max(merged.threads, part.threads);
        for (std::size_t k = 0; k < total; ++k) {
            if (part.cells[k].status == CellStatus::Pending) continue;
            if (owner[k] != parts.size()) {
                out.problems.push_back({name, "computed cell " + std::to_string(k) +
                                                  ", which part " + std::to_string(owner[k] + 1) +
                                                  " computed too"});
                return out;
            }
            owner[k] = p;
            merged.cells[k] = part.cells[k];
        }
    }
    const auto missing =
        static_cast<std::size_t>(std::count(owner.begin(), owner.end(), parts.size()));
    if (missing > 0) {
        const std::size_t first = static_cast<std::size_t>(
            std::find(owner.begin(), owner.end(), parts.size()) - owner.begin());
        out.problems.push_back({"parts", std::to_string(missing) + " of " + std::to_string(total) +
                                             " cells are in no part (the first: cell " +
                                             std::to_string(first) + "); is a shard missing?"});
        return out;
    }
    out.value = std::move(merged);
    return out;
}

}  // namespace chainlab
