// Shared plumbing of chainlab-cli commands: parsed options, scenario loading (--preset,
// --scenario, --set), exit codes and problem reporting.
#pragma once

#include <atomic>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "chainlab/model/model.hpp"
#include "command_spec.hpp"

namespace chainlab::cli {

enum ExitCode : int {
    kExitOk = 0,
    kExitBadInput = 2,     // bad option, scenario, preset or output path
    kExitSolverFailed = 3  // the integrator failed (data so far is written)
};

// The options that name a file the command writes: "-" there is standard output.
bool isOutputOption(const std::string& name);

// The parsed options of one command (command_spec.hpp parses them by its declaration). Asking
// for an option the command does not declare is a programming error (std::logic_error): what a
// command reads is what its --help lists.
class Options {
  public:
    explicit Options(const CommandSpec& spec) : spec_(&spec) {}
    void add(const std::string& name, const std::string& value);  // a flag: empty value
    void addPositional(const std::string& value) { positionals_.push_back(value); }

    bool has(const std::string& name) const;
    std::string get(const std::string& name, const std::string& fallback = "") const;
    std::vector<std::string> all(const std::string& name) const;  // repeated options
    const std::vector<std::string>& positionals() const { return positionals_; }
    // Numeric option; records a problem naming the option when it is not a number.
    std::optional<double> number(const std::string& name, std::vector<Problem>& problems) const;
    std::optional<long> integer(const std::string& name, std::vector<Problem>& problems) const;
    const CommandSpec& spec() const { return *spec_; }

  private:
    void checkDeclared(const std::string& name) const;
    const CommandSpec* spec_;
    std::multimap<std::string, std::string> values_;
    std::vector<std::string> positionals_;
};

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
