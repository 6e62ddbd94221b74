#include "distributed_jobs.hpp"

#include <algorithm>
#include <chrono>
#include <optional>
#include <thread>

#include <nlohmann/json.hpp>

#include "chainlab/batch/basin_cells.hpp"
#include "chainlab/files/sweep_files.hpp"
#include "cli_common.hpp"

namespace chainlab::cli {

namespace {

using nlohmann::json;

// A job's definition parsed once per rank, not once per chunk.
struct ParsedJob {
    std::string text;
    SweepDefinition definition;
    BifurcationDefinition bifurcation;
    bool isBifurcation = false;
    BasinMapDefinition basins;
    bool isBasins = false;
    // The map's scouts, run once by this process for all its chunks of the map.
    std::optional<BasinScouts> scouts;
    int threads = 0;
    bool ok = false;
};

int threadsPerRank(int asked, const MpiJobs& mpi) {
    if (asked > 0) return asked;
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    return std::max(1, cores / std::max(1, mpi.localSize));
}

}  // namespace

std::vector<std::string> runJobCells(const std::string& job,
                                     const std::vector<std::size_t>& cells) {
    static ParsedJob parsed;
    if (parsed.text != job) {
        parsed = ParsedJob{};
        parsed.text = job;
        const json j = json::parse(job, nullptr, false);
        const std::string kind = j.is_discarded() ? "" : j.value("kind", std::string());
        parsed.threads = j.is_discarded() ? 0 : j.value("threads", 0);
        if (kind == "sweep") {
            const Parsed<SweepDefinition> d =
                sweepDefinitionFromJson(j.value("definition", json()));
            if (d.ok()) parsed.definition = *d.value;
            parsed.ok = d.ok();
        } else if (kind == "basins") {
            const Parsed<BasinMapDefinition> d =
                basinDefinitionFromJson(j.value("definition", json()));
            if (d.ok()) parsed.basins = *d.value;
            parsed.ok = d.ok();
            parsed.isBasins = true;
        } else if (kind == "bifurcation") {
            const Parsed<BifurcationResult> r =
                bifurcationResultFromJson(j.value("result", json()));
            if (r.ok()) parsed.bifurcation = r.value->definition;
            parsed.ok = r.ok();
            parsed.isBifurcation = true;
        }
    }
    std::vector<std::string> payloads;
    if (!parsed.ok) {
        payloads.assign(cells.size(), std::string());  // rank 0 marks these cells failed
        return payloads;
    }
    if (parsed.isBasins) {
        BasinOptions options;
        options.threads = parsed.threads;
        options.cancel = &interruptFlag();
        if (!parsed.scouts) parsed.scouts = runBasinScouts(parsed.basins, options);
        const BasinCellVerdicts run = runBasinCells(parsed.basins, cells, options, &*parsed.scouts);
        for (std::size_t k = 0; k < cells.size(); ++k) {
            if (run.cancelled[k]) {
                payloads.emplace_back();  // not run: rank 0 keeps the cell cancelled
            } else {
                payloads.push_back(runAttractorToJson(run.verdicts[k]).dump());
            }
        }
        return payloads;
    }
    if (parsed.isBifurcation) {
        for (std::size_t k : cells) {
            BifurcationDefinition one = parsed.bifurcation;
            one.directions = k == 0 ? BifurcationDirections::Up : BifurcationDirections::Down;
            BifurcationOptions options;
            options.threads = 1;
            options.cancel = &interruptFlag();
            payloads.push_back(bifurcationResultToJson(runBifurcation(one, options)).dump());
        }
        return payloads;
    }
    SweepOptions options;
    options.threads = parsed.threads;
    options.cancel = &interruptFlag();
    options.cells = cells;
    const SweepResult result = runSweep(parsed.definition, options);
    for (std::size_t k : cells) payloads.push_back(sweepCellToJson(result.cells[k]).dump());
    return payloads;
}

SweepResult runSweepOverRanks(const MpiJobs& mpi, const SweepDefinition& d,
                              const SweepOptions& options, std::string& error) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    SweepResult result;
    result.definition = d;
    result.threads = threadsPerRank(options.threads, mpi);
    const std::size_t total = d.cellCount();
    result.cells.resize(total);
    const json job = {
        {"kind", "sweep"}, {"definition", sweepDefinitionToJson(d)}, {"threads", result.threads}};
    // Chunks small enough that every rank gets many (the last ones even out the ranks' ends),
    // large enough to fill each rank's threads and SIMD lanes.
    const std::size_t ranks = static_cast<std::size_t>(std::max(1, mpi.size));
    const std::size_t chunk = std::clamp<std::size_t>(total / (ranks * 16), 1, 256);
    SweepProgress progress;
    progress.total = total;
    auto sink = [&](std::size_t index, const std::string& payload) {
        if (index >= total) return;
        const json j = json::parse(payload, nullptr, false);
        Parsed<SweepCell> cell = sweepCellFromJson(j, d, index);
        if (cell.ok()) {
            result.cells[index] = std::move(*cell.value);
        } else {
            result.cells[index].status = CellStatus::Failed;
            result.cells[index].message = "the cell's result did not arrive intact";
        }
        ++progress.done;
        if (result.cells[index].status == CellStatus::Failed) ++progress.failed;
        progress.elapsedSeconds = std::chrono::duration<double>(Clock::now() - start).count();
        progress.remainingSeconds = progress.elapsedSeconds *
                                    static_cast<double>(total - progress.done) /
                                    static_cast<double>(progress.done);
        if (options.onCell) options.onCell(index, result.cells[index], progress);
    };
    static const std::atomic<bool> never{false};
    mpi.distribute(job.dump(), total, chunk, runJobCells, sink,
                   options.cancel != nullptr ? *options.cancel : never, error);
    for (std::size_t k = 0; k < total; ++k) {
        SweepCell& cell = result.cells[k];
        cell.values = cellValues(d, k);
        cell.oscillators.resize(d.oscillators.size());
        if (cell.status == CellStatus::Pending) cell.status = CellStatus::Cancelled;
    }
    result.wallSeconds = std::chrono::duration<double>(Clock::now() - start).count();
    return result;
}

}  // namespace chainlab::cli

namespace chainlab::cli {

BasinMap runBasinMapOverRanks(const MpiJobs& mpi, const BasinMapDefinition& d,
                              const BasinOptions& options, std::string& error) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    const int threads = threadsPerRank(options.threads, mpi);
    const std::size_t total = d.cellCount();
    std::vector<RunAttractor> verdicts(total);
    std::vector<char> cancelled(total, 1);
    const json job = {
        {"kind", "basins"}, {"definition", basinDefinitionToJson(d)}, {"threads", threads}};
    const std::size_t ranks = static_cast<std::size_t>(std::max(1, mpi.size));
    const std::size_t chunk = std::clamp<std::size_t>(total / (ranks * 16), 1, 1024);
    BatchProgress progress;
    progress.total = total;
    auto sink = [&](std::size_t index, const std::string& payload) {
        if (index >= total || payload.empty()) return;
        const json j = json::parse(payload, nullptr, false);
        if (!runAttractorFromJson(j, verdicts[index])) return;
        cancelled[index] = 0;
        ++progress.done;
        progress.elapsedSeconds = std::chrono::duration<double>(Clock::now() - start).count();
        progress.remainingSeconds = progress.elapsedSeconds *
                                    static_cast<double>(total - progress.done) /
                                    static_cast<double>(progress.done);
        if (options.onCell) options.onCell(index, progress);
    };
    static const std::atomic<bool> never{false};
    mpi.distribute(job.dump(), total, chunk, runJobCells, sink,
                   options.cancel != nullptr ? *options.cancel : never, error);
    BasinMap map = basinMapFromVerdicts(d, verdicts, cancelled, threads);
    map.wallSeconds = std::chrono::duration<double>(Clock::now() - start).count();
    return map;
}

BifurcationResult runBifurcationOverRanks(const MpiJobs& mpi, const BifurcationDefinition& d,
                                          const BifurcationOptions& options, std::string& error) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    BifurcationResult result;
    result.definition = d;
    result.threads = 1;
    BifurcationResult empty;
    empty.definition = d;
    const json job = {{"kind", "bifurcation"}, {"result", bifurcationResultToJson(empty)}};
    bool arrived[2] = {false, false};
    SweepProgress progress;
    progress.total = 2 * d.values.size();
    auto sink = [&](std::size_t direction, const std::string& payload) {
        if (direction > 1) return;
        const json j = json::parse(payload, nullptr, false);
        Parsed<BifurcationResult> part = bifurcationResultFromJson(j);
        if (!part.ok()) return;
        arrived[direction] = true;
        auto& cells = direction == 0 ? part.value->upCells : part.value->downCells;
        (direction == 0 ? result.up : result.down) =
            direction == 0 ? part.value->up : part.value->down;
        for (const BifurcationCell& cell : cells) {
            ++progress.done;
            if (cell.status == CellStatus::Failed) ++progress.failed;
            progress.elapsedSeconds = std::chrono::duration<double>(Clock::now() - start).count();
            if (options.onCell) options.onCell(cell, progress);
        }
        (direction == 0 ? result.upCells : result.downCells) = std::move(cells);
    };
    static const std::atomic<bool> never{false};
    mpi.distribute(job.dump(), 2, 1, runJobCells, sink,
                   options.cancel != nullptr ? *options.cancel : never, error);
    // A direction that did not come back: its values in the order it would have run them.
    for (std::size_t direction = 0; direction < 2; ++direction) {
        if (arrived[direction]) continue;
        std::vector<double> values = d.values;
        std::sort(values.begin(), values.end());
        if (direction == 1) std::reverse(values.begin(), values.end());
        auto& cells = direction == 0 ? result.upCells : result.downCells;
        (direction == 0 ? result.up : result.down) = values;
        for (double v : values) {
            BifurcationCell cell;
            cell.value = v;
            cell.direction = direction == 0 ? SweepDirection::Up : SweepDirection::Down;
            cell.status = CellStatus::Cancelled;
            cells.push_back(cell);
        }
    }
    result.wallSeconds = std::chrono::duration<double>(Clock::now() - start).count();
    return result;
}

}  // namespace chainlab::cli
