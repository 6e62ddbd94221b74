// Scenario files (JSON, "schema": 1, strict: unknown keys and wrong types are errors), the
// `--set key.path=value` overrides, CSV writers that stream, and atomic file writes (write a
// temporary file beside the target, fsync, rename), so nothing is ever half-written.
#pragma once

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "chainlab/analysis.hpp"
#include "chainlab/model.hpp"
#include "chainlab/simulate.hpp"
#include "chainlab/trace.hpp"
#include "chainlab/transmission.hpp"

namespace chainlab {

constexpr int kScenarioSchema = 1;

// A value or the list of problems that prevented it.
template <class T>
struct Parsed {
    std::optional<T> value;
    std::vector<Problem> problems;
    bool ok() const { return value.has_value() && problems.empty(); }
};

Parsed<Scenario> scenarioFromJson(const nlohmann::json& json);
Parsed<Scenario> scenarioFromText(const std::string& text, const std::string& origin);
Parsed<Scenario> loadScenarioFile(const std::string& path);
nlohmann::json scenarioToJson(const Scenario& scenario);

// Applies "key.path=value" to a scenario document; value is parsed as JSON when it can be
// (numbers, true/false, arrays), else taken as a string. Returns a problem on a bad form.
std::optional<Problem> applyOverride(nlohmann::json& document, const std::string& assignment);

// The path that names standard input (readTextFile) or standard output (AtomicFile), as the
// command-line convention has it.
constexpr const char* kStandardStream = "-";
inline bool isStandardStream(const std::string& path) {
    return path == kStandardStream;
}

// Reads a whole file, or standard input for "-"; nullopt and a message when it cannot.
std::optional<std::string> readTextFile(const std::string& path, std::string* error = nullptr);

// Writes content to path atomically. Returns false and a message on failure (nothing left).
bool writeFileAtomically(const std::string& path, const std::string& content,
                         std::string* error = nullptr);

// A file being written that appears at its path only on commit(); removed if never committed.
// "-" writes to standard output as it goes: nothing there can be taken back.
class AtomicFile {
  public:
    explicit AtomicFile(std::string path);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    bool open(std::string* error = nullptr);
    std::FILE* stream() { return stream_; }
    bool commit(std::string* error = nullptr);
    void discard();

  private:
    std::string path_, temporaryPath_;
    std::FILE* stream_ = nullptr;
};

// Streams trace chunks as CSV rows: tau,X0,X1..Xn,V1..Vn (full precision).
class TraceCsvWriter {
  public:
    TraceCsvWriter(std::string path, std::size_t n);
    bool open(std::string* error = nullptr);
    void write(const TraceChunk& chunk);
    void write(const SlowFlowChunk& chunk);  // tau,a1..an,phi1..phin (slow-flow files)
    bool commit(std::string* error = nullptr);

  private:
    AtomicFile file_;
    std::size_t n_;
    bool slowFlowHeader_ = false, headerWritten_ = false;
};

// penetration_depth (null when none), decay_per_oscillator, fit_oscillators [first, last] and
// the definition in words: the "transmission" of a run summary.
nlohmann::json transmissionToJson(const Transmission& transmission);

// JSON summary of a run, as documented in the README (`simulate --json`): tauEnd is the
// scenario's τ_end, finalTau the time of finalState (τ_end for a finished run).
nlohmann::json runSummaryToJson(const SteadyStateSummary& summary, const RunOutcome& outcome,
                                double tauEnd, const std::vector<double>& finalState,
                                double finalTau, double wallTimeSeconds);

// Shortest round-trip text of a double (for CSV).
std::string formatDouble(double value);

}  // namespace chainlab
