// Shared plumbing of chainlab-cli commands: option parsing, scenario loading (--preset,
// --scenario, --set), exit codes and problem reporting.
#pragma once

#include <atomic>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "chainlab/model/model.hpp"

namespace chainlab::cli {

enum ExitCode : int {
    kExitOk = 0,
    kExitBadInput = 2,     // bad option, scenario, preset or output path
    kExitSolverFailed = 3  // the integrator failed (data so far is written)
};

// The options that name a file the command writes: "-" there is standard output.
bool isOutputOption(const std::string& name);

// Options of one command: --name value, --name=value, or bare --flag. At most one output
// option may be "-"; when one is, a command that takes --quiet is quiet (its table would mix
// with the data).
class Options {
  public:
    // flags: options that take no value.
    bool parse(const std::vector<std::string>& args, const std::vector<std::string>& valued,
               const std::vector<std::string>& flags, std::string& error);
    bool has(const std::string& name) const { return values_.count(name) > 0; }
    std::string get(const std::string& name, const std::string& fallback = "") const;
    std::vector<std::string> all(const std::string& name) const;  // repeated options
    // Numeric option; records a problem naming the option when it is not a number.
    std::optional<double> number(const std::string& name, std::vector<Problem>& problems) const;
    std::optional<long> integer(const std::string& name, std::vector<Problem>& problems) const;

  private:
    std::multimap<std::string, std::string> values_;
};

// Parses a command's options; on a bad option prints it to stderr, sets exitCode to
// kExitBadInput and returns false.
bool parseOrReport(Options& options, const std::vector<std::string>& args,
                   const std::vector<std::string>& valued, const std::vector<std::string>& flags,
                   int& exitCode);

// Options every scenario command takes.
const std::vector<std::string>& scenarioOptions();  // --preset --scenario --set

// Builds the scenario from --preset NAME or --scenario FILE (default: the basic data set) and
// applies every --set key.path=value. Problems are returned by field name.
std::optional<Scenario> loadScenario(const Options& options, std::vector<Problem>& problems);

// Prints one line per problem to stderr and returns kExitBadInput.
int reportProblems(const std::vector<Problem>& problems);

// Checks that an output file can be created (before a long run) without leaving anything.
bool outputWritable(const std::string& path, std::string& error);
// Every output path of `names` that was given must be writable before a long run starts;
// a problem per one that is not, by option name.
bool checkOutputs(const Options& options, const std::vector<std::string>& names,
                  std::vector<Problem>& problems);
// A one-parameter axis from --param NAME with --values LIST or --from A --to B --step H, as
// parseAxisSpec reads it ("NAME=LIST" or "NAME:A:B:H"); a problem per missing option.
std::string axisSpec(const Options& options, std::vector<Problem>& problems);
// The option's whole number in [lo, hi], or fallback when absent; a problem naming the option
// when it is not a whole number or out of range (then fallback too).
int boundedOption(const Options& options, const std::string& name, long lo, long hi, int fallback,
                  std::vector<Problem>& problems);
// The command's own valued options followed by the scenario options.
std::vector<std::string> withScenarioOptions(std::vector<std::string> valued);

// Set by Ctrl+C (SIGINT) or SIGTERM while an InterruptGuard lives: a long run polls it as its
// cancel flag and ends cleanly, with what it computed written (exit code 130).
const std::atomic<bool>& interruptFlag();
bool interrupted();
class InterruptGuard {
  public:
    InterruptGuard();  // clears the flag and takes SIGINT and SIGTERM
    ~InterruptGuard();
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;
};

}  // namespace chainlab::cli
