#include "chainlab/files/run_summary_json.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

namespace chainlab {

using nlohmann::json;

json transmissionToJson(const Transmission& t) {
    json j;
    j["penetration_depth"] = t.penetrationDepth ? json(*t.penetrationDepth) : json(nullptr);
    j["decay_per_oscillator"] = t.decayPerOscillator;
    j["fit_oscillators"] = {t.fitFirst, t.fitLast};
    j["definition"] =
        "e-folding length in oscillators: -1/slope of the least-squares line of "
        "ln(harmonic_amplitude_i) against i over fit_oscillators (from i = 1 while it falls, "
        "within the first half of the chain); null when it does not decay";
    return j;
}

namespace {

// An oscillator's members in json's order (keys sorted), to `field(name, value)`: the one list
// of them for the document and the stream.
template <class Field>
void forEachOscillatorMember(const OscillatorSummary& o, Field&& field) {
    field("amplitude", o.amplitude);
    field("dtau_max", o.dtauMax);
    field("dtau_max_neighbour", o.dtauMaxNeighbour);
    field("harmonic_amplitude", o.harmonicAmplitude);
    field("harmonic_phase", o.harmonicPhase);
    field("i", o.i);
    field("max", o.maxX);
    field("min", o.minX);
    field("r_max", o.rMax);
    field("r_max_neighbour", o.rMaxNeighbour);
    field("range", o.range);
    field("regime", regimeName(o.regime));
    field("regime_vs_exciter", regimeName(o.regimeVsExciter));
}

// The summary's members other than "oscillators" and "final" (which grow with the chain, and
// which each writer writes its own way), to `small(name, value)`: the one list of them.
template <class Small>
void forEachSmallMember(const SteadyStateSummary& summary, const RunOutcome& outcome, double tauEnd,
                        double wallTimeSeconds, Small&& small) {
    small("regime", regimeName(summary.chainRegime));
    small("analysis_valid", summary.valid);
    if (summary.valid) small("response", classificationToJson(summary.response));
    if (summary.valid) small("transmission", transmissionToJson(transmissionAlongChain(summary)));
    small("window_samples", summary.windowSamples);
    small("status", runStatusName(outcome.status));
    small("tau_end", tauEnd);
    if (!outcome.message.empty()) small("message", outcome.message);
    small("solver", json{{"method", methodName(outcome.stats.method)},
                         {"steps", outcome.stats.steps},
                         {"rhs_evaluations", outcome.stats.rhsEvaluations},
                         {"jacobian_evaluations", outcome.stats.jacobianEvaluations}});
    small("wall_time_s", wallTimeSeconds);
}

}  // namespace

json runSummaryToJson(const SteadyStateSummary& summary, const RunOutcome& outcome, double tauEnd,
                      const std::vector<double>& finalState, double finalTau,
                      double wallTimeSeconds) {
    json j;
    json oscillators = json::array();
    for (const OscillatorSummary& o : summary.oscillators) {
        json member;
        forEachOscillatorMember(
            o, [&member](const char* name, const auto& value) { member[name] = value; });
        oscillators.push_back(std::move(member));
    }
    j["oscillators"] = std::move(oscillators);
    forEachSmallMember(summary, outcome, tauEnd, wallTimeSeconds,
                       [&j](const char* name, const auto& value) { j[name] = value; });
    const std::size_t n = finalState.size() / 2;
    j["final"] = {{"tau", finalTau},
                  {"X", std::vector<double>(finalState.begin(), finalState.begin() + long(n))},
                  {"V", std::vector<double>(finalState.begin() + long(n), finalState.end())}};
    return j;
}

namespace {

// json's serializer and output adapter live in its detail namespace: they are what json::dump
// itself runs, and the stream's byte-for-byte test against dump() catches any change of theirs.
static_assert(NLOHMANN_JSON_VERSION_MAJOR == 3 && NLOHMANN_JSON_VERSION_MINOR >= 11,
              "the run summary's stream uses nlohmann::json 3.11's serializer");

// Takes the serializer's output into a buffer and writes it to a file in large pieces.
class FileOutput : public nlohmann::detail::output_adapter_protocol<char> {
  public:
    explicit FileOutput(std::FILE* file) : file_(file) {}
    FileOutput(const FileOutput&) = delete;
    FileOutput& operator=(const FileOutput&) = delete;
    void write_character(char c) override {
        if (used_ == sizeof buffer_) flush();
        buffer_[used_++] = c;
    }
    void write_characters(const char* s, std::size_t length) override {
        if (used_ + length > sizeof buffer_) flush();
        if (length > sizeof buffer_) {
            failed_ = failed_ || std::fwrite(s, 1, length, file_) != length;
            return;
        }
        std::memcpy(buffer_ + used_, s, length);
        used_ += length;
    }
    bool flush() {
        failed_ = failed_ || std::fwrite(buffer_, 1, used_, file_) != used_;
        used_ = 0;
        return !failed_;
    }

  private:
    std::FILE* file_;
    char buffer_[16384];
    std::size_t used_ = 0;
    bool failed_ = false;
};

// A JSON document written member by member with the layout of json::dump(indent), each value
// formatted by json's own serializer (so numbers and strings are the same bytes). The caller
// gives an object's members in json's order: keys sorted as std::string compares them.
class JsonStream {
  public:
    JsonStream(std::shared_ptr<FileOutput> output, int indent)
        : output_(output),
          serializer_(output, ' '),
          pretty_(indent >= 0),
          step_(static_cast<unsigned>(std::max(0, indent))) {}

    void beginObject() { begin('{'); }
    void endObject() { end('}'); }
    void beginArray() { begin('['); }
    void endArray() { end(']'); }
    // The next member of the object being written (a key of plain characters: not escaped).
    void key(const char* name) {
        separate();
        output_->write_character('"');
        output_->write_characters(name, std::strlen(name));
        output_->write_characters("\": ", pretty_ ? 3 : 2);
    }
    // The same for any key (escaped as json escapes it).
    void escapedKey(const std::string& name) {
        separate();
        serializer_.dump(json(name), pretty_, false, step_, 0);
        output_->write_characters(": ", pretty_ ? 2 : 1);
    }
    // The next element of the array being written.
    void element() { separate(); }
    void value(const json& v) { serializer_.dump(v, pretty_, false, step_, depth() * step_); }
    void member(const char* name, const json& v) {
        key(name);
        value(v);
    }

  private:
    unsigned depth() const { return static_cast<unsigned>(empty_.size()); }
    void begin(char bracket) {
        output_->write_character(bracket);
        empty_.push_back(true);
    }
    void separate() {
        if (!empty_.back()) output_->write_character(',');
        empty_.back() = false;
        newLine(depth());
    }
    void end(char bracket) {
        const bool empty = empty_.back();
        empty_.pop_back();
        if (!empty) newLine(depth());
        output_->write_character(bracket);
    }
    void newLine(unsigned level) {
        if (!pretty_) return;
        output_->write_character('\n');
        for (unsigned k = 0; k < level * step_; ++k) output_->write_character(' ');
    }

    std::shared_ptr<FileOutput> output_;
    nlohmann::detail::serializer<json> serializer_;
    bool pretty_;
    unsigned step_;
    std::vector<bool> empty_;  // per open container: nothing written into it yet
};

void writeOscillator(JsonStream& out, const OscillatorSummary& o) {
    out.beginObject();
    forEachOscillatorMember(
        o, [&out](const char* name, const auto& value) { out.member(name, value); });
    out.endObject();
}

void writeNumbers(JsonStream& out, const double* begin, const double* end) {
    out.beginArray();
    for (const double* v = begin; v != end; ++v) {
        out.element();
        out.value(*v);
    }
    out.endArray();
}

}  // namespace

bool writeRunSummaryJson(std::FILE* file, const SteadyStateSummary& summary,
                         const RunOutcome& outcome, double tauEnd,
                         const std::vector<double>& finalState, double finalTau,
                         double wallTimeSeconds, const json& extra, int indent) {
    const auto output = std::make_shared<FileOutput>(file);
    JsonStream out(output, indent);
    // The members as runSummaryToJson makes them, the large ones written in place.
    std::map<std::string, std::function<void()>> members;
    const auto small = [&](const char* name, json value) {
        members[name] = [&out, value = std::move(value)] { out.value(value); };
    };
    members["oscillators"] = [&] {
        out.beginArray();
        for (const OscillatorSummary& o : summary.oscillators) {
            out.element();
            writeOscillator(out, o);
        }
        out.endArray();
    };
    forEachSmallMember(summary, outcome, tauEnd, wallTimeSeconds, small);
    const std::size_t n = finalState.size() / 2;
    members["final"] = [&] {
        out.beginObject();
        out.key("V");
        writeNumbers(out, finalState.data() + n, finalState.data() + 2 * n);
        out.key("X");
        writeNumbers(out, finalState.data(), finalState.data() + n);
        out.member("tau", finalTau);
        out.endObject();
    };
    if (extra.is_object()) {
        for (auto member = extra.begin(); member != extra.end(); ++member) {
            const json& value = member.value();
            members[member.key()] = [&out, &value] { out.value(value); };
        }
    }
    out.beginObject();
    for (const auto& [name, write] : members) {
        out.escapedKey(name);
        write();
    }
    out.endObject();
    return output->flush();
}

}  // namespace chainlab
