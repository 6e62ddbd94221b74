// merge: the results of a sweep's, map's or basin map's shards (--shard k/N, one job each)
// joined into the CSV, JSON and PNG that one run of the whole would have written.
#include <iostream>

#include <nlohmann/json.hpp>

#include "chainlab/batch/basin_cells.hpp"
#include "chainlab/batch/sweep_shards.hpp"
#include "chainlab/files/atomic_file.hpp"
#include "chainlab/files/sweep_files.hpp"
#include "chainlab/model/parsed.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "provenance.hpp"
#ifdef CHAINLAB_CLI_PLOTS
#include "figure_writers.hpp"
#endif

namespace chainlab::cli {

namespace {

// "part 2" in a core problem's field as the file it came from.
std::vector<Problem> namedByFile(const std::vector<Problem>& problems,
                                 const std::vector<std::string>& files) {
    std::vector<Problem> named;
    for (const Problem& p : problems) {
        const std::string prefix = "part ";
        std::string field = p.field;
        if (field.rfind(prefix, 0) == 0) {
            const std::size_t end = field.find(':');
            const std::size_t k = std::stoul(field.substr(prefix.size())) - 1;
            if (k < files.size()) {
                field = files[k] + (end == std::string::npos ? "" : field.substr(end));
            }
        }
        named.push_back({field, p.message});
    }
    return named;
}

int mergeBasinShards(const std::vector<std::string>& files, const Options& options) {
    std::vector<nlohmann::json> parts;
    for (const std::string& file : files) {
        std::string error;
        const std::optional<std::string> text = readTextFile(file, &error);
        nlohmann::json j = text ? nlohmann::json::parse(*text, nullptr, false) : nlohmann::json();
        if (!text || j.is_discarded()) {
            return reportProblems({{file, text ? "not valid JSON" : error}});
        }
        parts.push_back(std::move(j));
    }
    const Parsed<BasinMap> merged = chainlab::mergeBasinShards(parts, 0);
    if (!merged.ok()) return reportProblems(namedByFile(merged.problems, files));
    const BasinMap& map = *merged.value;
    std::string error;
    if (options.has("csv") && !writeFileAtomically(options.get("csv"), basinCsv(map), &error)) {
        return reportProblems({{"--csv", error}});
    }
    if (options.has("json") && !writeJsonWithProvenance(options.get("json"), basinMapToJson(map),
                                                        map.definition.base, &error, 1)) {
        return reportProblems({{"--json", error}});
    }
    if (options.has("png")) {
#ifdef CHAINLAB_CLI_PLOTS
        const FigureWriters* writers = figureWriters(&error);
        if (writers == nullptr ||
            !writers->writeBasinPng(map, ui::FigureOptions{}, options.get("png"), &error)) {
            return reportProblems({{"--png", error}});
        }
#else
        return reportProblems({{"--png", "PNG output needs the GUI build of ChainLab"}});
#endif
    }
    return kExitOk;
}

// The kind of the first part's document ("chainlab-sweep", "chainlab-basin-shard"), or "".
std::string documentKind(const std::string& file) {
    const std::optional<std::string> text = readTextFile(file);
    if (!text) return "";
    const nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
    return j.is_object() ? j.value("kind", std::string()) : std::string();
}

}  // namespace

int mergeCommand(const Arguments& args) {
    if (helpRequested("merge", args)) return kExitOk;
    std::vector<std::string> partFiles;
    std::size_t first = 0;
    while (first < args.size() && !args[first].empty() && args[first][0] != '-') {
        partFiles.push_back(args[first++]);
    }
    Options options;
    int code = kExitOk;
    if (!parseOrReport(options,
                       Arguments(args.begin() + static_cast<std::ptrdiff_t>(first), args.end()),
                       {"csv", "json", "png", "plot"}, {}, code)) {
        return code;
    }
    std::vector<Problem> problems;
    if (partFiles.empty()) problems.push_back({"PART.json", "give the shards' --json files"});
    if (!options.has("csv") && !options.has("json") && !options.has("png")) {
        problems.push_back({"--csv", "give at least one of --csv, --json, --png"});
    }
    checkOutputs(options, {"csv", "json", "png"}, problems);
    if (problems.empty() && documentKind(partFiles.front()) == "chainlab-basin-shard") {
        return mergeBasinShards(partFiles, options);
    }
    std::vector<SweepResult> parts;
    for (const std::string& file : partFiles) {
        Parsed<SweepResult> part = loadSweepResultFile(file);
        problems.insert(problems.end(), part.problems.begin(), part.problems.end());
        if (part.ok()) parts.push_back(std::move(*part.value));
    }
    if (!problems.empty()) return reportProblems(problems);
    const Parsed<SweepResult> merged = mergeSweepResults(parts);
    if (!merged.ok()) return reportProblems(namedByFile(merged.problems, partFiles));
    const SweepResult& result = *merged.value;
    std::string error;
    if (options.has("csv") && !writeFileAtomically(options.get("csv"), sweepCsv(result), &error)) {
        return reportProblems({{"--csv", error}});
    }
    if (options.has("json") &&
        !writeJsonWithProvenance(options.get("json"), sweepResultToJson(result),
                                 result.definition.base, &error, 1)) {
        return reportProblems({{"--json", error}});
    }
    if (options.has("png") &&
        !writePng(result, options.get("png"), options.get("plot", "dtau_max"), "", error)) {
        return reportProblems({{"--png", error}});
    }
    return kExitOk;
}

}  // namespace chainlab::cli
