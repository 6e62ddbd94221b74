// merge: the results of a sweep or map's shards (--shard k/N, one job each) joined into the
// CSV, JSON and PNG that one run of the whole would have written.
#include <iostream>

#include "chainlab/io.hpp"
#include "chainlab/sweep_shards.hpp"
#include "cli_common.hpp"
#include "commands.hpp"

namespace chainlab::cli {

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
    std::vector<SweepResult> parts;
    for (const std::string& file : partFiles) {
        Parsed<SweepResult> part = loadSweepResultFile(file);
        problems.insert(problems.end(), part.problems.begin(), part.problems.end());
        if (part.ok()) parts.push_back(std::move(*part.value));
    }
    if (!problems.empty()) return reportProblems(problems);
    const Parsed<SweepResult> merged = mergeSweepResults(parts);
    if (!merged.ok()) {
        std::vector<Problem> named;
        for (const Problem& p : merged.problems) {
            const std::string prefix = "part ";
            std::string field = p.field;
            if (field.rfind(prefix, 0) == 0) {
                const std::size_t k = std::stoul(field.substr(prefix.size())) - 1;
                if (k < partFiles.size()) field = partFiles[k];
            }
            named.push_back({field, p.message});
        }
        return reportProblems(named);
    }
    const SweepResult& result = *merged.value;
    std::string error;
    if (options.has("csv") && !writeFileAtomically(options.get("csv"), sweepCsv(result), &error)) {
        return reportProblems({{"--csv", error}});
    }
    if (options.has("json") && !saveSweepResultFile(options.get("json"), result, &error)) {
        return reportProblems({{"--json", error}});
    }
    if (options.has("png") &&
        !writePng(result, options.get("png"), options.get("plot", "dtau_max"), "", error)) {
        return reportProblems({{"--png", error}});
    }
    return kExitOk;
}

}  // namespace chainlab::cli
