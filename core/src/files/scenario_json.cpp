#include "chainlab/files/scenario_json.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "chainlab/files/atomic_file.hpp"

namespace chainlab {

using nlohmann::json;

namespace {

std::string typeName(const json& v) {
    if (v.is_number()) return "a number";
    if (v.is_string()) return "a string";
    if (v.is_boolean()) return "true/false";
    if (v.is_array()) return "an array";
    if (v.is_object()) return "an object";
    return "null";
}

// Reads one JSON object strictly: every key must be known, every value of the right type.
class ObjectReader {
  public:
    ObjectReader(const json& object, std::string path, std::vector<Problem>& problems)
        : object_(object), path_(std::move(path)), problems_(problems) {}

    bool isObject() {
        if (object_.is_object()) return true;
        fail(path_, "must be an object (is " + typeName(object_) + ")");
        return false;
    }
    // Reports every key not in `known`.
    void rejectUnknown(const std::set<std::string>& known) {
        for (auto it = object_.begin(); it != object_.end(); ++it) {
            if (known.count(it.key()) != 0) continue;
            // An empty key still needs a name the message can point at.
            fail(field(it.key().empty() ? std::string("\"\"") : it.key()), "unknown key");
        }
    }
    bool has(const std::string& key) const { return object_.contains(key); }
    const json& at(const std::string& key) const { return object_.at(key); }
    std::string field(const std::string& key) const {
        return path_.empty() ? key : path_ + "." + key;
    }

    void number(const std::string& key, double& target, bool required = false) {
        if (!has(key)) {
            if (required) fail(field(key), "is required");
            return;
        }
        const json& v = at(key);
        if (!v.is_number()) {
            fail(field(key), "must be a number (is " + typeName(v) + ")");
            return;
        }
        target = v.get<double>();
        if (!std::isfinite(target)) fail(field(key), "must be a finite number");
    }
    // True when target was set from the document.
    bool integer(const std::string& key, long long& target, bool required = false) {
        if (!has(key)) {
            if (required) fail(field(key), "is required");
            return false;
        }
        const json& v = at(key);
        // Past ±9e15 a double no longer holds every whole number, and long long would wrap.
        constexpr double kLargest = 9e15;
        if (v.is_number_unsigned() && v.get<unsigned long long>() > 9000000000000000ULL) {
            fail(field(key), "is too large (is " + v.dump() + ")");
        } else if (v.is_number_integer()) {
            target = v.get<long long>();
            return true;
        } else if (v.is_number_float() && std::floor(v.get<double>()) == v.get<double>()) {
            if (std::fabs(v.get<double>()) < kLargest) {
                target = static_cast<long long>(v.get<double>());
                return true;
            }
            fail(field(key), "is too large (is " + v.dump() + ")");
        } else {
            fail(field(key),
                 "must be a whole number (is " + (v.is_number() ? v.dump() : typeName(v)) + ")");
        }
        return false;
    }
    void boolean(const std::string& key, bool& target) {
        if (!has(key)) return;
        const json& v = at(key);
        if (!v.is_boolean()) {
            fail(field(key), "must be true or false (is " + typeName(v) + ")");
            return;
        }
        target = v.get<bool>();
    }
    void string(const std::string& key, std::string& target) {
        if (!has(key)) return;
        const json& v = at(key);
        if (!v.is_string()) {
            fail(field(key), "must be a string (is " + typeName(v) + ")");
            return;
        }
        target = v.get<std::string>();
    }
    // A number array; a single number is accepted where `scalarAllowed`.
    void numbers(const std::string& key, std::vector<double>& target, bool required,
                 bool scalarAllowed = false) {
        if (!has(key)) {
            if (required) fail(field(key), "is required");
            return;
        }
        const json& v = at(key);
        if (scalarAllowed && v.is_number()) {
            target = {v.get<double>()};
            if (!std::isfinite(target[0])) fail(field(key), "must be a finite number");
            return;
        }
        if (!v.is_array()) {
            fail(field(key), std::string("must be ") + (scalarAllowed ? "a number or " : "") +
                                 "an array of numbers (is " + typeName(v) + ")");
            return;
        }
        target.clear();
        for (std::size_t i = 0; i < v.size(); ++i) {
            const std::string name = field(key) + "[" + std::to_string(i) + "]";
            if (!v[i].is_number()) {
                fail(name, "must be a number (is " + typeName(v[i]) + ")");
                continue;
            }
            target.push_back(v[i].get<double>());
            if (!std::isfinite(target.back())) fail(name, "must be a finite number");
        }
    }
    void fail(const std::string& field, const std::string& message) {
        problems_.push_back({field, message});
    }

  private:
    const json& object_;
    std::string path_;
    std::vector<Problem>& problems_;
};

void readChain(const json& j, Scenario& s, std::vector<Problem>& problems, bool& dimensional) {
    ObjectReader r(j, "chain", problems);
    if (!r.isObject()) return;
    r.rejectUnknown({"n", "uniform", "links", "dimensional"});
    long long n = 0;
    if (r.integer("n", n, true) && n < 1) {
        r.fail("chain.n", "must be at least 1 (is " + std::to_string(n) + ")");
    }
    if (n < 1) n = 0;
    s.chain.n = static_cast<std::size_t>(n);
    const int forms = int(r.has("uniform")) + int(r.has("links")) + int(r.has("dimensional"));
    if (forms != 1) {
        r.fail("chain", "needs exactly one of \"uniform\", \"links\", \"dimensional\"");
        return;
    }
    if (r.has("uniform")) {
        s.chain.kind = ChainKind::Uniform;
        ObjectReader u(r.at("uniform"), "chain.uniform", problems);
        if (!u.isObject()) return;
        u.rejectUnknown({"alpha", "beta", "gamma"});
        u.number("alpha", s.chain.alpha, true);
        u.number("beta", s.chain.beta, true);
        u.number("gamma", s.chain.gamma, true);
    } else if (r.has("links")) {
        s.chain.kind = ChainKind::Links;
        ObjectReader l(r.at("links"), "chain.links", problems);
        if (!l.isObject()) return;
        l.rejectUnknown(
            {"alpha_left", "alpha_right", "beta_left", "beta_right", "gamma_left", "gamma_right"});
        Chain& c = s.chain.links;
        l.numbers("alpha_left", c.alphaLeft, true);
        l.numbers("alpha_right", c.alphaRight, true);
        l.numbers("beta_left", c.betaLeft, true);
        l.numbers("beta_right", c.betaRight, true);
        l.numbers("gamma_left", c.gammaLeft, true);
        l.numbers("gamma_right", c.gammaRight, true);
    } else {
        s.chain.kind = ChainKind::Dimensional;
        dimensional = true;
        ObjectReader d(r.at("dimensional"), "chain.dimensional", problems);
        if (!d.isObject()) return;
        d.rejectUnknown({"m", "k", "kp", "c", "g"});
        DimensionalChain& dc = s.chain.dimensional;
        d.numbers("m", dc.m, true);
        d.numbers("k", dc.k, true);
        d.numbers("kp", dc.kp, true);
        d.numbers("c", dc.c, true);
        d.number("g", dc.g);
    }
}

void readExcitation(const json& j, Scenario& s, bool dimensional, std::vector<Problem>& problems) {
    ObjectReader r(j, "excitation", problems);
    if (!r.isObject()) return;
    if (dimensional && (r.has("A0") || r.has("omega_ex"))) {
        r.rejectUnknown({"A0", "omega_ex"});
        double A0 = 0.0, omegaEx = 0.0;
        r.number("A0", A0, true);
        r.number("omega_ex", omegaEx, true);
        const DimensionalChain& d = s.chain.dimensional;
        const bool usable = !d.m.empty() && !d.k.empty() && d.m[0] > 0 && d.k[0] > 0 && d.g > 0;
        if (usable) {
            const Excitation e = excitationFromDimensional(d, A0, omegaEx);
            s.excitation.a0 = e.a0;
            s.excitation.Omega = e.Omega;
        }
        return;
    }
    r.rejectUnknown({"a0", "Omega", "phase"});
    r.number("a0", s.excitation.a0, true);
    r.number("Omega", s.excitation.Omega, true);
    r.number("phase", s.excitation.phase);
}

}  // namespace

Parsed<Scenario> scenarioFromJson(const json& j) {
    Parsed<Scenario> result;
    std::vector<Problem>& problems = result.problems;
    Scenario s;
    ObjectReader top(j, "", problems);
    if (!j.is_object()) {
        problems.push_back({"(document)", "must be a JSON object (is " + typeName(j) + ")"});
        return result;
    }
    top.rejectUnknown({"schema", "title", "note", "figure", "view", "chain", "excitation",
                       "friction", "initial", "run", "analysis"});
    long long schema = 0;
    top.integer("schema", schema, true);
    if (top.has("schema") && schema != kScenarioSchema && problems.empty()) {
        problems.push_back({"schema", "unsupported version " + std::to_string(schema) +
                                          " (this ChainLab reads " +
                                          std::to_string(kScenarioSchema) + ")"});
    }
    top.string("title", s.title);
    top.string("note", s.note);
    top.string("figure", s.figure);
    if (top.has("view")) {
        ObjectReader v(j.at("view"), "view", problems);
        if (v.isObject()) {
            v.rejectUnknown({"oscillators"});
            std::vector<double> shown;
            v.numbers("oscillators", shown, false);
            for (double x : shown) {
                const bool number = x >= 1 && x <= double(kMaxOscillators) && std::floor(x) == x;
                if (number)
                    s.shownOscillators.push_back(std::size_t(x));
                else
                    v.fail("view.oscillators", "entries must be oscillator numbers 1..n");
            }
        }
    }
    bool dimensional = false;
    if (top.has("chain"))
        readChain(j.at("chain"), s, problems, dimensional);
    else
        problems.push_back({"chain", "is required"});
    if (top.has("excitation"))
        readExcitation(j.at("excitation"), s, dimensional, problems);
    else
        problems.push_back({"excitation", "is required"});
    if (top.has("friction")) {
        ObjectReader f(j.at("friction"), "friction", problems);
        if (f.isObject()) {
            f.rejectUnknown({"enabled", "mu", "eta"});
            f.boolean("enabled", s.friction.enabled);
            f.number("mu", s.friction.mu);
            f.number("eta", s.friction.eta);
        }
    }
    if (top.has("initial")) {
        ObjectReader i(j.at("initial"), "initial", problems);
        if (i.isObject()) {
            i.rejectUnknown({"X0", "V0"});
            i.numbers("X0", s.initialX, false, true);
            i.numbers("V0", s.initialV, false, true);
        }
    }
    if (top.has("run")) {
        ObjectReader r(j.at("run"), "run", problems);
        if (r.isObject()) {
            r.rejectUnknown({"tau_end", "samples_per_period", "rtol", "atol", "method"});
            r.number("tau_end", s.run.tauEnd);
            long long spp = s.run.samplesPerPeriod;
            r.integer("samples_per_period", spp);
            s.run.samplesPerPeriod = static_cast<int>(std::clamp<long long>(spp, -1, 1LL << 30));
            r.number("rtol", s.run.rtol);
            r.number("atol", s.run.atol);
            std::string method = methodName(s.run.method);
            r.string("method", method);
            if (!methodFromName(method, s.run.method)) {
                r.fail("run.method", "unknown method \"" + method +
                                         "\" (use auto, dop853, dopri5 or rosenbrock4)");
            }
        }
    }
    if (top.has("analysis")) {
        ObjectReader a(j.at("analysis"), "analysis", problems);
        if (a.isObject()) {
            a.rejectUnknown({"window_periods"});
            long long k = s.analysis.windowPeriods;
            a.integer("window_periods", k);
            s.analysis.windowPeriods = static_cast<int>(std::clamp<long long>(k, -1, 1LL << 30));
        }
    }
    if (!problems.empty()) return result;
    std::vector<Problem> invalid = validate(s);
    if (!invalid.empty()) {
        result.problems = std::move(invalid);
        return result;
    }
    result.value = std::move(s);
    return result;
}

namespace {

// Follows the key path of a SAX parse, so that a syntax error, or a number too large for a
// double (which nlohmann reports as out_of_range, not parse_error), names the field it is in.
class PathTracker final : public nlohmann::json_sax<json> {
  public:
    bool null() override { return value(); }
    bool boolean(bool) override { return value(); }
    bool number_integer(number_integer_t) override { return value(); }
    bool number_unsigned(number_unsigned_t) override { return value(); }
    bool number_float(number_float_t, const string_t&) override { return value(); }
    bool string(string_t&) override { return value(); }
    bool binary(binary_t&) override { return value(); }
    bool start_object(std::size_t) override { return open(false); }
    bool key(string_t& name) override {
        frames_.back().key = name;
        frames_.back().inValue = true;
        return true;
    }
    bool end_object() override { return close(); }
    bool start_array(std::size_t) override { return open(true); }
    bool end_array() override { return close(); }
    bool parse_error(std::size_t position, const std::string&,
                     const json::exception& error) override {
        position_ = position;
        what_ = error.what();
        return false;
    }

    Problem problem(const std::string& text, const std::string& origin) const {
        std::string path;
        for (const Frame& f : frames_) {
            if (f.array)
                path += "[" + std::to_string(f.count) + "]";
            else if (f.inValue)
                path += (path.empty() ? "" : ".") + f.key;
        }
        // Drop nlohmann's "[json.exception.parse_error.101] " tag: it means nothing to a user.
        std::string detail = what_;
        if (const auto tag = detail.find("] ");
            detail.rfind("[json.", 0) == 0 && tag != std::string::npos) {
            detail.erase(0, tag + 2);
        }
        if (detail.find(" line ") == std::string::npos) {
            const std::size_t end = std::min(position_, text.size());
            const std::size_t line =
                1 + std::size_t(std::count(text.begin(), text.begin() + long(end), '\n'));
            const std::size_t lineStart = text.rfind('\n', end == 0 ? 0 : end - 1);
            const std::size_t column = lineStart == std::string::npos ? end : end - lineStart - 1;
            detail += " at line " + std::to_string(line) + ", column " + std::to_string(column);
        }
        if (path.empty()) return {origin, "not valid JSON (" + detail + ")"};
        return {path, "not valid JSON (" + detail + ") in " + origin};
    }

  private:
    struct Frame {
        bool array = false;
        std::string key;        // the member being read (objects)
        bool inValue = false;   // between a key and the end of its value
        std::size_t count = 0;  // elements completed (arrays)
    };
    bool open(bool array) {
        frames_.push_back({array, {}, false, 0});
        return true;
    }
    bool close() {
        frames_.pop_back();
        return value();
    }
    // A value is complete: the next array element, or back between members.
    bool value() {
        if (!frames_.empty()) {
            Frame& f = frames_.back();
            if (f.array)
                ++f.count;
            else
                f.inValue = false;
        }
        return true;
    }

    std::vector<Frame> frames_;
    std::size_t position_ = 0;
    std::string what_ = "syntax error";
};

}  // namespace

Parsed<Scenario> scenarioFromText(const std::string& text, const std::string& origin) {
    Parsed<Scenario> result;
    json j = json::parse(text, nullptr, false);
    if (j.is_discarded()) {
        // Parse again only to say where and in which field it went wrong.
        PathTracker tracker;
        json::sax_parse(text, &tracker);
        result.problems.push_back(tracker.problem(text, origin));
        return result;
    }
    return scenarioFromJson(j);
}

Parsed<Scenario> loadScenarioFile(const std::string& path) {
    std::string error;
    const std::optional<std::string> text = readTextFile(path, &error);
    if (!text) {
        Parsed<Scenario> result;
        result.problems.push_back({path, error});
        return result;
    }
    return scenarioFromText(*text, path);
}

json scenarioToJson(const Scenario& s) {
    json j;
    j["schema"] = kScenarioSchema;
    if (!s.title.empty()) j["title"] = s.title;
    if (!s.note.empty()) j["note"] = s.note;
    if (!s.figure.empty()) j["figure"] = s.figure;
    if (!s.shownOscillators.empty()) j["view"]["oscillators"] = s.shownOscillators;
    json chain;
    chain["n"] = s.chain.n;
    switch (s.chain.kind) {
        case ChainKind::Uniform:
            chain["uniform"] = {
                {"alpha", s.chain.alpha}, {"beta", s.chain.beta}, {"gamma", s.chain.gamma}};
            break;
        case ChainKind::Links: {
            const Chain& c = s.chain.links;
            chain["links"] = {{"alpha_left", c.alphaLeft}, {"alpha_right", c.alphaRight},
                              {"beta_left", c.betaLeft},   {"beta_right", c.betaRight},
                              {"gamma_left", c.gammaLeft}, {"gamma_right", c.gammaRight}};
            break;
        }
        case ChainKind::Dimensional: {
            const DimensionalChain& d = s.chain.dimensional;
            chain["dimensional"] = {{"m", d.m}, {"k", d.k}, {"kp", d.kp}, {"c", d.c}, {"g", d.g}};
            break;
        }
    }
    j["chain"] = chain;
    j["excitation"] = {{"a0", s.excitation.a0}, {"Omega", s.excitation.Omega}};
    if (s.excitation.phase != 0.0) j["excitation"]["phase"] = s.excitation.phase;
    j["friction"] = {
        {"enabled", s.friction.enabled}, {"mu", s.friction.mu}, {"eta", s.friction.eta}};
    auto numberOrArray = [](const std::vector<double>& values) {
        return values.size() == 1 ? json(values.front()) : json(values);
    };
    j["initial"]["X0"] = numberOrArray(s.initialX);
    // Released from rest is the paper's (and the default) case; files then read as before.
    const bool atRest =
        std::all_of(s.initialV.begin(), s.initialV.end(), [](double v) { return v == 0.0; });
    if (!atRest || s.initialV.size() > 1) j["initial"]["V0"] = numberOrArray(s.initialV);
    j["run"] = {{"tau_end", s.run.tauEnd},
                {"samples_per_period", s.run.samplesPerPeriod},
                {"rtol", s.run.rtol},
                {"atol", s.run.atol},
                {"method", methodName(s.run.method)}};
    j["analysis"] = {{"window_periods", s.analysis.windowPeriods}};
    return j;
}

std::optional<Problem> applyOverride(json& document, const std::string& assignment) {
    const auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0) {
        return Problem{assignment, "an override must read key.path=value"};
    }
    const std::string path = assignment.substr(0, eq);
    const std::string text = assignment.substr(eq + 1);
    // A document holding text that is not UTF-8 could never be written out again (dump throws).
    try {
        static_cast<void>(json(assignment).dump());
    } catch (const json::type_error&) {
        return Problem{path, "is not valid UTF-8 text"};
    }
    json value = json::parse(text, nullptr, false);
    if (value.is_discarded()) value = text;  // a bare word such as rosenbrock4
    json* node = &document;
    std::stringstream segments(path);
    std::string segment;
    std::vector<std::string> parts;
    while (std::getline(segments, segment, '.')) parts.push_back(segment);
    for (const std::string& key : parts) {
        if (key.empty()) return Problem{path, "empty key in override path"};
        const bool isIndex = key.find_first_not_of("0123456789") == std::string::npos;
        if (node->is_array() && isIndex) {
            // Too many digits for any array (and for stoul, which would throw).
            const std::size_t index = key.size() > 9 ? node->size() : std::stoul(key);
            if (index >= node->size()) {
                return Problem{path, "index " + key + " is past the end of the array"};
            }
            node = &(*node)[index];
        } else if (node->is_object() || node->is_null()) {
            node = &(*node)[key];
        } else {
            return Problem{path, "\"" + key + "\" is not inside an object"};
        }
    }
    *node = value;
    return std::nullopt;
}

}  // namespace chainlab
