#include "chainlab/batch/sweep_definition.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "chainlab/model/predictions.hpp"

namespace chainlab {

using Kind = SweepParameter::Kind;

namespace {

std::string shortNumber(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", v);
    return buffer;
}

bool isWhole(double v) {
    return std::isfinite(v) && std::fabs(v - std::round(v)) < 1e-9;
}

bool needsUniformChain(Kind kind) {
    return kind == Kind::Alpha || kind == Kind::Beta || kind == Kind::Gamma || kind == Kind::N;
}

const char* chainKindName(ChainKind kind) {
    switch (kind) {
        case ChainKind::Uniform:
            return "uniform";
        case ChainKind::Links:
            return "links";
        case ChainKind::Dimensional:
            return "dimensional";
    }
    return "?";
}

// X_i0 or V_i0 of oscillator i (1-based) in a list of one common value or one per oscillator.
std::optional<Problem> setInitialValue(std::vector<double>& values, const std::string& field,
                                       std::size_t n, std::size_t i, double v) {
    if (i > n) {
        return Problem{field, "oscillator " + std::to_string(i) +
                                  " does not exist (n = " + std::to_string(n) + ")"};
    }
    if (values.size() == 1) values.assign(n, values.front());
    if (values.size() != n) return Problem{field, "must be one number or one per oscillator"};
    values[i - 1] = v;
    return std::nullopt;
}

}  // namespace

const std::vector<std::string>& sweepParameterNames() {
    static const std::vector<std::string> names{
        "a0", "Omega", "alpha", "beta", "gamma", "mu", "eta", "n", "X0", "X0.<i>", "V0", "V0.<i>"};
    return names;
}

std::optional<SweepParameter> parseSweepParameter(const std::string& name, std::string* error) {
    static const std::vector<std::pair<std::string, Kind>> table{
        {"a0", Kind::A0},       {"Omega", Kind::Omega}, {"omega", Kind::Omega},
        {"alpha", Kind::Alpha}, {"beta", Kind::Beta},   {"gamma", Kind::Gamma},
        {"mu", Kind::Mu},       {"eta", Kind::Eta},     {"n", Kind::N},
        {"X0", Kind::X0All},    {"V0", Kind::V0All}};
    for (const auto& [key, kind] : table) {
        if (name == key) {
            SweepParameter p;
            p.kind = kind;
            p.name = kind == Kind::Omega ? "Omega" : key;
            return p;
        }
    }
    for (const auto& [prefix, kind] : {std::pair{"X0.", Kind::X0One}, {"V0.", Kind::V0One}}) {
        if (name.rfind(prefix, 0) != 0 || name.size() <= 3) continue;
        const std::string digits = name.substr(3);
        char* end = nullptr;
        const long i = std::strtol(digits.c_str(), &end, 10);
        if (end != nullptr && *end == '\0' && i >= 1) {
            SweepParameter p;
            p.kind = kind;
            p.index = static_cast<std::size_t>(i);
            p.name = prefix + std::to_string(i);
            return p;
        }
    }
    if (error != nullptr) {
        *error = "unknown sweep parameter \"" + name +
                 "\" (known: a0, Omega, alpha, beta, gamma, mu, eta, n, X0, X0.<i>, V0, V0.<i>)";
    }
    return std::nullopt;
}

std::string sweepParameterSymbol(const SweepParameter& p) {
    switch (p.kind) {
        case Kind::A0:
            return "a0";
        case Kind::Omega:
            return "Ω";
        case Kind::Alpha:
            return "α";
        case Kind::Beta:
            return "β";
        case Kind::Gamma:
            return "γ";
        case Kind::Mu:
            return "μ";
        case Kind::Eta:
            return "η";
        case Kind::N:
            return "n";
        case Kind::X0All:
            return "X_i0";
        case Kind::X0One:
            return "X_i0 (i = " + std::to_string(p.index) + ")";
        case Kind::V0All:
            return "V_i0";
        case Kind::V0One:
            return "V_i0 (i = " + std::to_string(p.index) + ")";
    }
    return p.name;
}

std::optional<Problem> applySweepParameter(Scenario& s, const SweepParameter& p, double v) {
    switch (p.kind) {
        case Kind::A0:
            s.excitation.a0 = v;
            break;
        case Kind::Omega:
            s.excitation.Omega = v;
            break;
        case Kind::Alpha:
            s.chain.alpha = v;
            break;
        case Kind::Beta:
            s.chain.beta = v;
            break;
        case Kind::Gamma:
            s.chain.gamma = v;
            break;
        case Kind::Mu:
            s.friction.enabled = true;
            s.friction.mu = v;
            break;
        case Kind::Eta:
            s.friction.enabled = true;
            s.friction.eta = v;
            break;
        case Kind::N:
            if (!isWhole(v) || v < 1) {
                return Problem{"chain.n", "must be a whole number ≥ 1 (is " + shortNumber(v) + ")"};
            }
            s.chain.n = static_cast<std::size_t>(std::llround(v));
            break;
        case Kind::X0All:
            s.initialX.assign(1, v);
            break;
        case Kind::V0All:
            s.initialV.assign(1, v);
            break;
        case Kind::X0One:
            return setInitialValue(s.initialX, "initial.X0", s.size(), p.index, v);
        case Kind::V0One:
            return setInitialValue(s.initialV, "initial.V0", s.size(), p.index, v);
    }
    if (needsUniformChain(p.kind) && s.chain.kind != ChainKind::Uniform) {
        return Problem{p.kind == Kind::N ? "chain.n" : "chain.uniform." + p.name,
                       std::string("sweeping ") + p.name + " needs a uniform chain (this one is " +
                           chainKindName(s.chain.kind) + ")"};
    }
    return std::nullopt;
}

std::vector<double> rangeValues(double from, double to, double step) {
    std::vector<double> values;
    if (!(step > 0) || !std::isfinite(from) || !std::isfinite(to) || to < from) return values;
    const double count = std::floor((to - from) / step + 1e-9) + 1.0;
    if (count > 1e7) return values;
    values.reserve(static_cast<std::size_t>(count));
    for (std::size_t k = 0; k < static_cast<std::size_t>(count); ++k) {
        // 12 significant digits remove the binary noise of from + k·step (2.0000000000000004).
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%.12g", from + static_cast<double>(k) * step);
        values.push_back(std::strtod(buffer, nullptr));
    }
    return values;
}

namespace {

std::vector<std::string> split(const std::string& text, char separator) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (true) {
        const std::size_t end = text.find(separator, start);
        parts.push_back(text.substr(start, end - start));
        if (end == std::string::npos) return parts;
        start = end + 1;
    }
}

std::optional<double> toNumber(const std::string& text) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end == nullptr || *end != '\0' || !std::isfinite(v)) return std::nullopt;
    return v;
}

}  // namespace

Parsed<SweepAxis> parseAxisSpec(const std::string& spec) {
    Parsed<SweepAxis> out;
    SweepAxis axis;
    const std::size_t eq = spec.find('=');
    const std::size_t colon = spec.find(':');
    auto fail = [&](const std::string& message) {
        out.problems.push_back({spec, message});
        return out;
    };
    if (eq != std::string::npos && (colon == std::string::npos || eq < colon)) {
        axis.parameter = spec.substr(0, eq);
        for (const std::string& item : split(spec.substr(eq + 1), ',')) {
            const std::optional<double> v = toNumber(item);
            if (!v) return fail("\"" + item + "\" is not a number");
            axis.values.push_back(*v);
        }
    } else {
        const std::vector<std::string> parts = split(spec, ':');
        if (parts.size() != 4) return fail("expected NAME:FROM:TO:STEP or NAME=V1,V2,...");
        axis.parameter = parts[0];
        std::optional<double> numbers[3];
        for (int k = 0; k < 3; ++k) {
            numbers[k] = toNumber(parts[static_cast<std::size_t>(k) + 1]);
            if (!numbers[k]) return fail("\"" + parts[k + 1] + "\" is not a number");
        }
        axis.values = rangeValues(*numbers[0], *numbers[1], *numbers[2]);
        if (axis.values.empty()) return fail("needs FROM ≤ TO and STEP > 0 (at most 1e7 values)");
    }
    std::string error;
    const std::optional<SweepParameter> p = parseSweepParameter(axis.parameter, &error);
    if (!p) return fail(error);
    axis.parameter = p->name;
    out.value = axis;
    return out;
}

const char* omegaRuleName(OmegaRule rule) {
    return rule == OmegaRule::AntiPhasePrediction ? "prediction" : "fixed";
}

bool omegaRuleFromName(const std::string& name, OmegaRule& rule) {
    if (name == "fixed")
        rule = OmegaRule::Fixed;
    else if (name == "prediction" || name == "anti-phase")
        rule = OmegaRule::AntiPhasePrediction;
    else
        return false;
    return true;
}

std::string oscillatorLabel(std::size_t oscillator) {
    return oscillator == kLastOscillator ? "last" : std::to_string(oscillator);
}

Parsed<std::vector<std::size_t>> parseOscillatorList(const std::string& text) {
    Parsed<std::vector<std::size_t>> out;
    std::vector<std::size_t> list;
    for (const std::string& item : split(text, ',')) {
        if (item == "last" || item == "n") {
            list.push_back(kLastOscillator);
            continue;
        }
        char* end = nullptr;
        const long i = std::strtol(item.c_str(), &end, 10);
        if (item.empty() || end == nullptr || *end != '\0' || i < 1) {
            out.problems.push_back(
                {"--oscillators", "\"" + item + "\" is not an oscillator (1..n or last)"});
            return out;
        }
        list.push_back(static_cast<std::size_t>(i));
    }
    out.value = list;
    return out;
}

std::size_t SweepDefinition::cellCount() const {
    if (axes.empty()) return 0;
    std::size_t count = 1;
    for (const SweepAxis& a : axes) count *= a.values.size();
    return count;
}

namespace {

constexpr int kMaxLyapunovPeriods = 1000000;

}  // namespace

std::vector<Problem> validateSweep(const SweepDefinition& d) {
    std::vector<Problem> problems;
    if (d.axes.empty() || d.axes.size() > 2) {
        problems.push_back({"axes", "a sweep has one axis, a map two"});
        return problems;
    }
    bool sweepsN = false;
    for (std::size_t a = 0; a < d.axes.size(); ++a) {
        const SweepAxis& axis = d.axes[a];
        const std::string field = d.isMap() ? (a == 0 ? "x" : "y") : "param";
        std::string error;
        const std::optional<SweepParameter> p = parseSweepParameter(axis.parameter, &error);
        if (!p) {
            problems.push_back({field, error});
            continue;
        }
        if (axis.values.empty()) problems.push_back({field, "has no values"});
        if (p->kind == Kind::N) {
            sweepsN = true;
            for (double v : axis.values) {
                if (!isWhole(v) || v < 1) {
                    problems.push_back(
                        {field, "n must be whole numbers ≥ 1 (has " + shortNumber(v) + ")"});
                    break;
                }
            }
            if (d.base.initialX.size() != 1) {
                problems.push_back({"initial.X0", "sweeping n needs one common X_i0"});
            }
            if (d.base.initialV.size() != 1) {
                problems.push_back({"initial.V0", "sweeping n needs one common V_i0"});
            }
        }
        if (needsUniformChain(p->kind) && d.base.chain.kind != ChainKind::Uniform) {
            problems.push_back({p->kind == Kind::N ? "chain.n" : "chain.uniform." + p->name,
                                "sweeping " + p->name + " needs a uniform chain (this one is " +
                                    chainKindName(d.base.chain.kind) + ")"});
        }
        if (p->kind == Kind::Omega && d.omegaRule == OmegaRule::AntiPhasePrediction) {
            problems.push_back({field, "Ω cannot be both swept and set from the prediction"});
        }
        if (d.isMap() && a == 1 && p->name == d.axes[0].parameter) {
            problems.push_back({"y", "must differ from x"});
        }
    }
    if (d.lyapunovPeriods < 0 || d.lyapunovPeriods > kMaxLyapunovPeriods) {
        problems.push_back({"lyapunov_periods", "must be between 0 (off) and 1e6 (is " +
                                                    std::to_string(d.lyapunovPeriods) + ")"});
    }
    if (d.oscillators.empty()) problems.push_back({"oscillators", "choose at least one"});
    for (std::size_t i : d.oscillators) {
        if (i != kLastOscillator && !sweepsN && i > d.base.size()) {
            problems.push_back(
                {"oscillators", "oscillator " + std::to_string(i) +
                                    " does not exist (n = " + std::to_string(d.base.size()) + ")"});
        }
    }
    return problems;
}

std::vector<double> cellValues(const SweepDefinition& d, std::size_t index) {
    std::vector<double> values;
    std::size_t rest = index;
    for (const SweepAxis& axis : d.axes) {
        const std::size_t size = std::max<std::size_t>(1, axis.values.size());
        values.push_back(axis.values.empty() ? kNotComputed : axis.values[rest % size]);
        rest /= size;
    }
    return values;
}

Parsed<Scenario> cellScenario(const SweepDefinition& d, std::size_t index) {
    Parsed<Scenario> out;
    Scenario s = d.base;
    const std::vector<double> values = cellValues(d, index);
    std::string title;
    for (std::size_t a = 0; a < d.axes.size(); ++a) {
        std::string error;
        const std::optional<SweepParameter> p = parseSweepParameter(d.axes[a].parameter, &error);
        if (!p) {
            out.problems.push_back({d.axes[a].parameter, error});
            return out;
        }
        if (const std::optional<Problem> problem = applySweepParameter(s, *p, values[a])) {
            out.problems.push_back(*problem);
            return out;
        }
        title +=
            (title.empty() ? "" : ", ") + sweepParameterSymbol(*p) + " = " + shortNumber(values[a]);
    }
    if (d.omegaRule == OmegaRule::AntiPhasePrediction) {
        // Validate first: the prediction of an invalid chain (α < 0) is meaningless.
        out.problems = validate(s);
        if (!out.problems.empty()) return out;
        s.excitation.Omega = antiPhasePrediction(s);
        title += ", Ω = " + shortNumber(s.excitation.Omega) + " (Eq. 35)";
    }
    out.problems = validate(s);
    if (!out.problems.empty()) return out;
    s.title = (d.base.title.empty() ? std::string("Sweep") : d.base.title) + " — " + title;
    out.value = s;
    return out;
}

}  // namespace chainlab
