#include "chainlab/files/command_lines.hpp"

#include <nlohmann/json.hpp>

#include "chainlab/files/trace_csv.hpp"
#include "chainlab/model/parsed.hpp"

namespace chainlab {

namespace {

using nlohmann::json;

std::string pythonLiteral(const json& value) {
    switch (value.type()) {
        case json::value_t::null:
            return "None";
        case json::value_t::boolean:
            return value.get<bool>() ? "True" : "False";
        case json::value_t::array: {
            std::string text = "[";
            for (std::size_t k = 0; k < value.size(); ++k) {
                text += (k ? ", " : "") + pythonLiteral(value[k]);
            }
            return text + "]";
        }
        case json::value_t::object: {
            std::string text = "{";
            bool first = true;
            for (auto it = value.begin(); it != value.end(); ++it) {
                text +=
                    (first ? "" : ", ") + json(it.key()).dump() + ": " + pythonLiteral(it.value());
                first = false;
            }
            return text + "}";
        }
        default:
            return value.dump();  // numbers and strings read the same in Python
    }
}

// "NAME:FROM:TO:STEP" when the values are that range exactly, else "NAME=V1,V2,...".
std::string axisText(const SweepAxis& axis) {
    const std::vector<double>& v = axis.values;
    if (v.size() >= 3) {
        const double step = v[1] - v[0];
        const std::string spec = axis.parameter + ":" + formatDouble(v.front()) + ":" +
                                 formatDouble(v.back()) + ":" + formatDouble(step);
        const Parsed<SweepAxis> again = parseAxisSpec(spec);
        if (again.ok() && again.value->values == v) return spec;
    }
    std::string text = axis.parameter + "=";
    for (std::size_t k = 0; k < v.size(); ++k) text += (k ? "," : "") + formatDouble(v[k]);
    return text;
}

std::string oscillatorsText(const std::vector<std::size_t>& oscillators) {
    std::string text;
    for (std::size_t k = 0; k < oscillators.size(); ++k) {
        text += (k ? "," : "") + oscillatorLabel(oscillators[k]);
    }
    return text;
}

bool defaultOscillators(const SweepDefinition& d) {
    return d.oscillators == std::vector<std::size_t>{kLastOscillator};
}

std::string pythonCall(const std::string& function, std::vector<std::string> arguments,
                       const ScenarioOverrides& overrides) {
    const std::string scenario = pythonScenarioArguments(overrides);
    if (!scenario.empty()) arguments.push_back(scenario);
    std::string call = "chainlab." + function + "(";
    for (std::size_t k = 0; k < arguments.size(); ++k) call += (k ? ", " : "") + arguments[k];
    return call + ")";
}

}  // namespace

std::string shellQuoted(const std::string& argument) {
    const bool safe =
        !argument.empty() && argument.find_first_not_of(
                                 "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                 "0123456789_-+=.,:/@%") == std::string::npos;
    if (safe) return argument;
    std::string quoted = "'";
    for (const char c : argument) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

std::string cliCommandLine(const std::string& command, const ScenarioOverrides& overrides,
                           const std::vector<std::string>& extra) {
    std::string line = "chainlab-cli " + command;
    if (!overrides.preset.empty()) line += " --preset " + shellQuoted(overrides.preset);
    for (const std::string& a : overrides.assignments) line += " --set " + shellQuoted(a);
    for (const std::string& a : extra) line += " " + a;
    return line;
}

std::string pythonScenarioArguments(const ScenarioOverrides& overrides) {
    std::string text;
    if (!overrides.preset.empty()) text = "preset=" + json(overrides.preset).dump();
    if (overrides.assignments.empty()) return text;
    std::string set = "set={";
    for (std::size_t k = 0; k < overrides.assignments.size(); ++k) {
        const std::string& a = overrides.assignments[k];
        const std::size_t eq = a.find('=');
        const std::string valueText = a.substr(eq + 1);
        json value = json::parse(valueText, nullptr, false);
        if (value.is_discarded()) value = valueText;  // a bare word, as --set reads it
        set += (k ? ", " : "") + json(a.substr(0, eq)).dump() + ": " + pythonLiteral(value);
    }
    return text + (text.empty() ? "" : ", ") + set + "}";
}

std::string simulateCommandLine(const Scenario& scenario) {
    return cliCommandLine("simulate", scenarioOverrides(scenario));
}

std::string simulatePython(const Scenario& scenario) {
    return "import chainlab\n\nresult = " +
           pythonCall("simulate", {}, scenarioOverrides(scenario)) +
           "\nprint(result.summary[\"regime\"])\n";
}

std::string sweepCommandLine(const SweepDefinition& definition, const std::string& jsonFile) {
    std::vector<std::string> extra;
    if (definition.isMap()) {
        extra = {"--x", shellQuoted(axisText(definition.axes[0])), "--y",
                 shellQuoted(axisText(definition.axes[1]))};
    } else if (!definition.axes.empty()) {
        const std::string axis = axisText(definition.axes[0]);
        const std::size_t cut = axis.find_first_of(":=");
        extra = {"--param", shellQuoted(definition.axes[0].parameter)};
        if (axis[cut] == '=') {
            extra.insert(extra.end(), {"--values", shellQuoted(axis.substr(cut + 1))});
        } else {
            const std::vector<double>& v = definition.axes[0].values;
            extra.insert(extra.end(),
                         {"--from", formatDouble(v.front()), "--to", formatDouble(v.back()),
                          "--step", formatDouble(v[1] - v[0])});
        }
    }
    if (definition.omegaRule != OmegaRule::Fixed) {
        extra.insert(extra.end(), {"--omega-from", omegaRuleName(definition.omegaRule)});
    }
    if (!defaultOscillators(definition)) {
        extra.insert(extra.end(), {"--oscillators", oscillatorsText(definition.oscillators)});
    }
    if (definition.lyapunovPeriods > 0) {
        extra.insert(extra.end(),
                     {"--lyapunov-periods", std::to_string(definition.lyapunovPeriods)});
    }
    extra.insert(extra.end(), {"--json", shellQuoted(jsonFile)});
    return cliCommandLine(definition.isMap() ? "map" : "sweep", scenarioOverrides(definition.base),
                          extra);
}

std::string sweepPython(const SweepDefinition& definition) {
    std::vector<std::string> arguments;
    if (definition.isMap()) {
        arguments = {json(axisText(definition.axes[0])).dump(),
                     json(axisText(definition.axes[1])).dump()};
    } else if (!definition.axes.empty()) {
        arguments = {json(definition.axes[0].parameter).dump(),
                     pythonLiteral(json(definition.axes[0].values))};
    }
    if (definition.omegaRule != OmegaRule::Fixed) {
        arguments.push_back("omega_from=" + json(omegaRuleName(definition.omegaRule)).dump());
    }
    if (!defaultOscillators(definition)) {
        arguments.push_back("oscillators=" + json(oscillatorsText(definition.oscillators)).dump());
    }
    return "import chainlab\n\nresult = " +
           pythonCall(definition.isMap() ? "map" : "sweep", arguments,
                      scenarioOverrides(definition.base)) +
           "\nprint(result.csv())\n";
}

}  // namespace chainlab
