// A sweep split into shards (sweep_shards.hpp) and the cell subset runs MPI ranks make: every
// cell of a part equals the same cell of one whole run, and the merge of the parts is the whole.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "chainlab/batch/sweep.hpp"
#include "chainlab/batch/sweep_shards.hpp"
#include "chainlab/files/sweep_files.hpp"
#include "chainlab/model/presets.hpp"

namespace chainlab {
namespace {

// A small map whose cells differ (a failing one among them: α < 0 fails its cell alone).
SweepDefinition smallMap() {
    SweepDefinition d;
    d.base = basicScenario(3);
    d.base.run.tauEnd = 300.0;
    d.axes = {{"alpha", {-0.5, 0.5, 1.0}}, {"Omega", {0.3, 1.2, 2.07}}};
    d.oscillators = {1, kLastOscillator};
    return d;
}

std::string cellText(const SweepCell& cell) {
    return sweepCellToJson(cell).dump();
}

TEST(Shards, ParseNamesTheFieldOnBadInput) {
    const Parsed<Shard> ok = parseShard("2/5");
    ASSERT_TRUE(ok.ok());
    EXPECT_EQ(ok.value->index, 2u);
    EXPECT_EQ(ok.value->count, 5u);
    for (const char* bad : {"0/3", "4/3", "1/0", "a/2", "1-2", "2/", "/2", "-1/2", "1/2/3"}) {
        const Parsed<Shard> p = parseShard(bad);
        EXPECT_FALSE(p.ok()) << bad;
        ASSERT_FALSE(p.problems.empty()) << bad;
        EXPECT_EQ(p.problems.front().field, "shard") << bad;
    }
}

TEST(Shards, EveryCellIsInExactlyOneShard) {
    std::vector<int> seen(23, 0);
    for (std::size_t k = 1; k <= 4; ++k) {
        for (std::size_t cell : shardCells(23, {k, 4})) ++seen.at(cell);
    }
    for (int count : seen) EXPECT_EQ(count, 1);
    EXPECT_EQ(shardCells(23, {2, 4}), (std::vector<std::size_t>{1, 5, 9, 13, 17, 21}));
    EXPECT_TRUE(shardCells(3, {5, 5}).empty());
}

TEST(Shards, ASubsetRunsOnlyItsCellsAndEachEqualsTheWholeRunsCell) {
    const SweepDefinition d = smallMap();
    const SweepResult whole = runSweep(d, {});
    ASSERT_EQ(whole.count(CellStatus::Failed), 3u);  // the α < 0 row
    SweepOptions options;
    options.cells = {7, 0, 4};
    std::size_t reported = 0;
    options.onCell = [&](std::size_t, const SweepCell&, const SweepProgress& p) {
        ++reported;
        EXPECT_EQ(p.total, 3u);
    };
    const SweepResult part = runSweep(d, options);
    EXPECT_EQ(reported, 3u);
    for (std::size_t k = 0; k < d.cellCount(); ++k) {
        const bool inPart = k == 0 || k == 4 || k == 7;
        if (inPart) {
            EXPECT_EQ(cellText(part.cells[k]), cellText(whole.cells[k])) << k;
        } else {
            EXPECT_EQ(part.cells[k].status, CellStatus::Pending) << k;
        }
    }
}

TEST(Shards, CellJsonRoundTripsExactly) {
    const SweepDefinition d = smallMap();
    const SweepResult whole = runSweep(d, {});
    for (std::size_t k = 0; k < d.cellCount(); ++k) {
        const Parsed<SweepCell> back = sweepCellFromJson(sweepCellToJson(whole.cells[k]), d, k);
        ASSERT_TRUE(back.ok()) << k;
        EXPECT_EQ(cellText(*back.value), cellText(whole.cells[k])) << k;
        ASSERT_EQ(back.value->oscillators.size(), whole.cells[k].oscillators.size());
        if (whole.cells[k].status == CellStatus::Ok) {
            EXPECT_EQ(back.value->oscillators[0].amplitude,
                      whole.cells[k].oscillators[0].amplitude);
        }
    }
    const Parsed<SweepCell> bad = sweepCellFromJson(nlohmann::json{{"status", "done"}}, d, 5);
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.problems.front().field, "cells[5].status");
}

TEST(Shards, MergedShardsAreTheWholeRun) {
    const SweepDefinition d = smallMap();
    const SweepResult whole = runSweep(d, {});
    std::vector<SweepResult> parts;
    for (std::size_t k = 1; k <= 3; ++k) {
        SweepOptions options;
        options.cells = shardCells(d.cellCount(), {k, 3});
        parts.push_back(runSweep(d, options));
    }
    const Parsed<SweepResult> merged = mergeSweepResults(parts);
    ASSERT_TRUE(merged.ok());
    EXPECT_EQ(sweepCsv(*merged.value), sweepCsv(whole));
    nlohmann::json a = sweepResultToJson(*merged.value), b = sweepResultToJson(whole);
    for (auto* j : {&a, &b}) {
        j->erase("wall_seconds");
        j->erase("threads");
    }
    EXPECT_EQ(a, b);
}

TEST(Shards, MergeRefusesAMissingADoubledOrAForeignPart) {
    const SweepDefinition d = smallMap();
    std::vector<SweepResult> parts;
    for (std::size_t k = 1; k <= 3; ++k) {
        SweepOptions options;
        options.cells = shardCells(d.cellCount(), {k, 3});
        parts.push_back(runSweep(d, options));
    }
    const Parsed<SweepResult> missing = mergeSweepResults({parts[0], parts[2]});
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.problems.front().message.find("3 of 9 cells are in no part"),
              std::string::npos)
        << missing.problems.front().message;
    const Parsed<SweepResult> twice = mergeSweepResults({parts[0], parts[1], parts[2], parts[1]});
    ASSERT_FALSE(twice.ok());
    EXPECT_EQ(twice.problems.front().field, "part 4");
    SweepResult foreign = parts[1];
    foreign.definition.base.excitation.a0 *= 2;
    const Parsed<SweepResult> other = mergeSweepResults({parts[0], foreign, parts[2]});
    ASSERT_FALSE(other.ok());
    EXPECT_EQ(other.problems.front().field, "part 2");
    EXPECT_FALSE(mergeSweepResults({}).ok());
}

}  // namespace
}  // namespace chainlab
