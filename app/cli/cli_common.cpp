#include "cli_common.hpp"

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <iostream>

#include <nlohmann/json.hpp>

#include "chainlab/files/atomic_file.hpp"
#include "chainlab/files/scenario_json.hpp"
#include "chainlab/model/presets.hpp"

namespace chainlab::cli {

bool Options::parse(const std::vector<std::string>& args, const std::vector<std::string>& valued,
                    const std::vector<std::string>& flags, std::string& error) {
    auto known = [](const std::vector<std::string>& list, const std::string& name) {
        return std::find(list.begin(), list.end(), name) != list.end();
    };
    for (std::size_t k = 0; k < args.size(); ++k) {
        const std::string& arg = args[k];
        if (arg.rfind("--", 0) != 0) {
            error = "unexpected argument \"" + arg + "\"";
            return false;
        }
        std::string name = arg.substr(2), value;
        const auto eq = name.find('=');
        const bool inlineValue = eq != std::string::npos;
        if (inlineValue) {
            value = name.substr(eq + 1);
            name = name.substr(0, eq);
        }
        if (known(flags, name)) {
            if (inlineValue) {
                error = "--" + name + " takes no value";
                return false;
            }
            values_.emplace(name, "");
        } else if (known(valued, name)) {
            if (!inlineValue) {
                if (k + 1 >= args.size()) {
                    error = "--" + name + " needs a value";
                    return false;
                }
                value = args[++k];
            }
            values_.emplace(name, value);
        } else {
            error = "unknown option --" + name + " (see --help)";
            return false;
        }
    }
    // Data on standard output must not be interleaved with the human-readable table.
    std::string toStdout;
    for (const auto& [name, value] : values_) {
        if (!isStandardStream(value) || !isOutputOption(name)) continue;
        if (!toStdout.empty()) {
            error = "--" + toStdout + " and --" + name +
                    " both write to standard output (-): give one of them a file";
            return false;
        }
        toStdout = name;
    }
    if (!toStdout.empty() && known(flags, "quiet")) values_.emplace("quiet", "");
    return true;
}

bool isOutputOption(const std::string& name) {
    static const std::vector<std::string> outputs{"csv", "json", "png", "h5", "error-csv"};
    return std::find(outputs.begin(), outputs.end(), name) != outputs.end();
}

std::string Options::get(const std::string& name, const std::string& fallback) const {
    const auto it = values_.find(name);
    return it == values_.end() ? fallback : it->second;
}

std::vector<std::string> Options::all(const std::string& name) const {
    std::vector<std::string> out;
    const auto range = values_.equal_range(name);
    for (auto it = range.first; it != range.second; ++it) out.push_back(it->second);
    return out;
}

std::optional<double> Options::number(const std::string& name,
                                      std::vector<Problem>& problems) const {
    if (!has(name)) return std::nullopt;
    const std::string text = get(name);
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end == nullptr || *end != '\0' || !std::isfinite(v)) {
        problems.push_back({"--" + name, "must be a finite number (is \"" + text + "\")"});
        return std::nullopt;
    }
    return v;
}

std::optional<long> Options::integer(const std::string& name,
                                     std::vector<Problem>& problems) const {
    if (!has(name)) return std::nullopt;
    const std::string text = get(name);
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || end == nullptr || *end != '\0') {
        problems.push_back({"--" + name, "must be a whole number (is \"" + text + "\")"});
        return std::nullopt;
    }
    return v;
}

bool parseOrReport(Options& options, const std::vector<std::string>& args,
                   const std::vector<std::string>& valued, const std::vector<std::string>& flags,
                   int& exitCode) {
    std::string error;
    if (!options.parse(args, valued, flags, error)) {
        std::cerr << "chainlab-cli: " << error << "\n";
        exitCode = kExitBadInput;
        return false;
    }
    return true;
}

const std::vector<std::string>& scenarioOptions() {
    static const std::vector<std::string> options{"preset", "scenario", "set"};
    return options;
}

namespace {

// A GUI session (.chainlab: {"schema", "scenario", "view", ...}) and a result file of this
// CLI ({"provenance": {"scenario"}}) hold a whole scenario: it is taken from them, so either
// can be given where a scenario is.
nlohmann::json embeddedScenario(nlohmann::json document) {
    if (!document.is_object()) return document;
    if (document.contains("scenario") && document["scenario"].is_object() &&
        !document.contains("chain")) {
        return document["scenario"];
    }
    if (document.contains("provenance") && document["provenance"].is_object() &&
        document["provenance"].contains("scenario")) {
        return document["provenance"]["scenario"];
    }
    return document;
}

}  // namespace

std::optional<Scenario> loadScenario(const Options& options, std::vector<Problem>& problems) {
    if (options.has("preset") && options.has("scenario")) {
        problems.push_back({"--preset", "give either --preset or --scenario, not both"});
        return std::nullopt;
    }
    nlohmann::json document;
    std::string origin = "(basic data set)";
    if (options.has("preset") || options.has("scenario")) {
        std::string path;
        if (options.has("preset")) {
            const std::string name = options.get("preset");
            const std::optional<std::string> found = findPreset(name);
            if (!found) {
                // loadPreset words the message with the list of known presets.
                const Parsed<Scenario> missing = loadPreset(name);
                problems.insert(problems.end(), missing.problems.begin(), missing.problems.end());
                return std::nullopt;
            }
            path = *found;
        } else {
            path = options.get("scenario");
        }
        origin = path;
        std::string error;
        const std::optional<std::string> text = readTextFile(path, &error);
        if (!text) {
            problems.push_back({path, error});
            return std::nullopt;
        }
        document = nlohmann::json::parse(*text, nullptr, false);
        if (document.is_discarded()) {
            // Let the core word the parse error with its position.
            const Parsed<Scenario> parsed = scenarioFromText(*text, path);
            problems.insert(problems.end(), parsed.problems.begin(), parsed.problems.end());
            return std::nullopt;
        }
        document = embeddedScenario(std::move(document));
    } else {
        document = scenarioToJson(basicScenario(3));
    }
    for (const std::string& assignment : options.all("set")) {
        if (const std::optional<Problem> problem = applyOverride(document, assignment)) {
            problems.push_back(*problem);
        }
    }
    if (!problems.empty()) return std::nullopt;
    Parsed<Scenario> parsed = scenarioFromJson(document);
    if (!parsed.ok()) {
        for (Problem& p : parsed.problems) {
            if (p.field.empty()) p.field = origin;
            problems.push_back(p);
        }
        return std::nullopt;
    }
    return parsed.value;
}

int reportProblems(const std::vector<Problem>& problems) {
    for (const Problem& p : problems) std::cerr << "chainlab-cli: " << toString(p) << "\n";
    return kExitBadInput;
}

bool outputWritable(const std::string& path, std::string& error) {
    AtomicFile probe(path);
    if (!probe.open(&error)) return false;
    probe.discard();
    return true;
}

bool checkOutputs(const Options& options, const std::vector<std::string>& names,
                  std::vector<Problem>& problems) {
    for (const std::string& name : names) {
        if (!options.has(name)) continue;
        if (name == "h5" && isStandardStream(options.get(name))) {
            problems.push_back({"--h5", "cannot be standard output (-): HDF5 needs a file"});
            continue;
        }
        std::string error;
        if (!outputWritable(options.get(name), error)) problems.push_back({"--" + name, error});
    }
    return problems.empty();
}

std::string axisSpec(const Options& options, std::vector<Problem>& problems) {
    std::string spec = options.get("param");
    if (options.has("values")) return spec + "=" + options.get("values");
    for (const char* o : {"from", "to", "step"}) {
        if (options.has(o)) {
            spec += ":" + options.get(o);
        } else {
            problems.push_back({std::string("--") + o, "is needed (or --values)"});
        }
    }
    return spec;
}

int boundedOption(const Options& options, const std::string& name, long lo, long hi, int fallback,
                  std::vector<Problem>& problems) {
    const std::size_t before = problems.size();
    const std::optional<long> v = options.integer(name, problems);
    if (!v) return fallback;
    if (*v < lo || *v > hi) {
        problems.push_back({"--" + name, "must be between " + std::to_string(lo) + " and " +
                                             std::to_string(hi) + " (is " + std::to_string(*v) +
                                             ")"});
    }
    return problems.size() == before ? static_cast<int>(*v) : fallback;
}

std::vector<std::string> withScenarioOptions(std::vector<std::string> valued) {
    valued.insert(valued.end(), scenarioOptions().begin(), scenarioOptions().end());
    return valued;
}

namespace {

std::atomic<bool> interruptRequested{false};
extern "C" void onInterrupt(int) {
    interruptRequested.store(true);
}

}  // namespace

const std::atomic<bool>& interruptFlag() {
    return interruptRequested;
}
bool interrupted() {
    return interruptRequested.load();
}
InterruptGuard::InterruptGuard() {
    interruptRequested.store(false);
    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);  // what mpirun and batch schedulers send on Ctrl+C/kill
}
InterruptGuard::~InterruptGuard() {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
}

}  // namespace chainlab::cli
