#include "chainlab/files/sweep_files.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "chainlab/files/atomic_file.hpp"
#include "chainlab/files/scenario_json.hpp"
#include "chainlab/files/trace_csv.hpp"

namespace chainlab {

using json = nlohmann::json;

namespace {

std::string csvField(const std::string& text) {
    if (text.find_first_of(",\"\n") == std::string::npos) return text;
    std::string quoted = "\"";
    for (char c : text) {
        if (c == '"') quoted += '"';
        quoted += c;
    }
    return quoted + "\"";
}

std::string numberField(double v) {
    return std::isfinite(v) ? formatDouble(v) : "";
}

std::string statusText(const SweepCell& cell) {
    if (cell.status == CellStatus::Failed) return "failed: " + cell.message;
    return cellStatusName(cell.status);
}

json number(double v) {
    return std::isfinite(v) ? json(v) : json(nullptr);
}
double numberFrom(const json& j, const char* key) {
    const auto it = j.find(key);
    return it != j.end() && it->is_number() ? it->get<double>() : kNotComputed;
}

bool regimeFromName(const std::string& name, Regime& regime) {
    for (Regime r : {Regime::InPhase, Regime::AntiPhase, Regime::Neither}) {
        if (name == regimeName(r)) {
            regime = r;
            return true;
        }
    }
    return false;
}

}  // namespace

std::string sweepCsv(const SweepResult& result) {
    const SweepDefinition& d = result.definition;
    std::string out;
    for (const SweepAxis& axis : d.axes) out += axis.parameter + ",";
    for (std::size_t i : d.oscillators) {
        const std::string l = oscillatorLabel(i);
        for (const char* quantity : {"dtau_max_", "r_max_", "amplitude_", "range_", "regime_"}) {
            out.append(quantity).append(l).append(",");
        }
    }
    out += "response,period,status\n";
    for (const SweepCell& cell : result.cells) {
        for (double v : cell.values) out += numberField(v) + ",";
        for (std::size_t k = 0; k < d.oscillators.size(); ++k) {
            const CellOscillator o =
                k < cell.oscillators.size() ? cell.oscillators[k] : CellOscillator{};
            const bool computed = cell.status == CellStatus::Ok && o.i != 0;
            out += numberField(o.dtauMax) + "," + numberField(o.rMax) + "," +
                   numberField(o.amplitude) + "," + numberField(o.range) + "," +
                   (computed ? regimeName(o.regime) : "") + ",";
        }
        if (cell.response) {
            out += responseLabel(*cell.response) + "," + std::to_string(cell.response->period);
        } else {
            out += ",";
        }
        out += "," + csvField(statusText(cell)) + "\n";
    }
    return out;
}

json sweepDefinitionToJson(const SweepDefinition& d) {
    json axes = json::array();
    for (const SweepAxis& a : d.axes)
        axes.push_back({{"parameter", a.parameter}, {"values", a.values}});
    json oscillators = json::array();
    for (std::size_t i : d.oscillators) {
        oscillators.push_back(i == kLastOscillator ? json("last") : json(i));
    }
    return {{"scenario", scenarioToJson(d.base)},
            {"axes", axes},
            {"omega_rule", omegaRuleName(d.omegaRule)},
            {"oscillators", oscillators},
            {"lyapunov_periods", d.lyapunovPeriods}};
}

Parsed<SweepDefinition> sweepDefinitionFromJson(const json& j) {
    Parsed<SweepDefinition> out;
    SweepDefinition d;
    if (!j.is_object()) {
        out.problems.push_back({"definition", "must be an object"});
        return out;
    }
    const Parsed<Scenario> scenario = scenarioFromJson(j.value("scenario", json::object()));
    for (const Problem& p : scenario.problems) {
        out.problems.push_back({"definition.scenario." + p.field, p.message});
    }
    if (scenario.value) d.base = *scenario.value;
    const json axes = j.value("axes", json::array());
    if (!axes.is_array())
        out.problems.push_back({"definition.axes", "must be an array"});
    else {
        for (const json& a : axes) {
            SweepAxis axis;
            if (!a.is_object() || !a.contains("parameter") || !a["parameter"].is_string() ||
                !a.contains("values") || !a["values"].is_array()) {
                out.problems.push_back(
                    {"definition.axes", "each axis needs \"parameter\" and \"values\""});
                continue;
            }
            axis.parameter = a["parameter"].get<std::string>();
            for (const json& v : a["values"]) {
                if (v.is_number())
                    axis.values.push_back(v.get<double>());
                else
                    out.problems.push_back({"definition.axes.values", "must be numbers"});
            }
            d.axes.push_back(axis);
        }
    }
    const std::string rule = j.value("omega_rule", std::string("fixed"));
    if (!omegaRuleFromName(rule, d.omegaRule)) {
        out.problems.push_back({"definition.omega_rule", "unknown rule \"" + rule + "\""});
    }
    if (j.contains("lyapunov_periods")) {
        if (j["lyapunov_periods"].is_number_integer())
            d.lyapunovPeriods = j["lyapunov_periods"].get<int>();
        else
            out.problems.push_back({"definition.lyapunov_periods", "must be a whole number"});
    }
    d.oscillators.clear();
    for (const json& o : j.value("oscillators", json::array())) {
        if (o.is_string() && o.get<std::string>() == "last")
            d.oscillators.push_back(kLastOscillator);
        else if (o.is_number_unsigned() && o.get<std::size_t>() >= 1)
            d.oscillators.push_back(o.get<std::size_t>());
        else
            out.problems.push_back({"definition.oscillators", "must be 1..n or \"last\""});
    }
    if (out.problems.empty()) {
        for (const Problem& p : validateSweep(d)) {
            out.problems.push_back({"definition." + p.field, p.message});
        }
    }
    if (out.problems.empty()) out.value = d;
    return out;
}

json sweepCellToJson(const SweepCell& c) {
    json oscillators = json::array();
    for (const CellOscillator& o : c.oscillators) {
        oscillators.push_back({{"i", o.i},
                               {"dtau_max", number(o.dtauMax)},
                               {"r_max", number(o.rMax)},
                               {"dtau_max_neighbour", number(o.dtauMaxNeighbour)},
                               {"r_max_neighbour", number(o.rMaxNeighbour)},
                               {"amplitude", number(o.amplitude)},
                               {"harmonic_amplitude", number(o.harmonicAmplitude)},
                               {"range", number(o.range)},
                               {"regime", regimeName(o.regime)},
                               {"regime_neighbour", regimeName(o.regimeNeighbour)}});
    }
    json values = json::array();
    for (double v : c.values) values.push_back(number(v));
    json cell = {{"values", values},
                 {"Omega", number(c.Omega)},
                 {"status", cellStatusName(c.status)},
                 {"message", c.message},
                 {"oscillators", oscillators}};
    if (c.response) cell["response"] = classificationToJson(*c.response);
    return cell;
}

Parsed<SweepCell> sweepCellFromJson(const json& c, const SweepDefinition& d, std::size_t k) {
    Parsed<SweepCell> out;
    const std::string field = "cells[" + std::to_string(k) + "]";
    SweepCell cell;
    cell.values = cellValues(d, k);
    if (!c.is_object()) {
        out.problems.push_back({field, "must be an object"});
        return out;
    }
    cell.Omega = numberFrom(c, "Omega");
    const std::string status = c.value("status", std::string("pending"));
    bool known = false;
    for (CellStatus s :
         {CellStatus::Pending, CellStatus::Ok, CellStatus::Failed, CellStatus::Cancelled}) {
        if (status == cellStatusName(s)) {
            cell.status = s;
            known = true;
        }
    }
    if (!known) {
        out.problems.push_back({field + ".status", "unknown \"" + status + "\""});
        return out;
    }
    cell.message = c.value("message", std::string());
    const json oscillators = c.value("oscillators", json::array());
    cell.oscillators.resize(d.oscillators.size());
    for (std::size_t m = 0; m < cell.oscillators.size() && m < oscillators.size(); ++m) {
        const json& o = oscillators[m];
        CellOscillator& x = cell.oscillators[m];
        x.i = o.value("i", std::size_t{0});
        x.dtauMax = numberFrom(o, "dtau_max");
        x.rMax = numberFrom(o, "r_max");
        x.dtauMaxNeighbour = numberFrom(o, "dtau_max_neighbour");
        x.rMaxNeighbour = numberFrom(o, "r_max_neighbour");
        x.amplitude = numberFrom(o, "amplitude");
        x.harmonicAmplitude = numberFrom(o, "harmonic_amplitude");
        x.range = numberFrom(o, "range");
        regimeFromName(o.value("regime", std::string()), x.regime);
        regimeFromName(o.value("regime_neighbour", std::string()), x.regimeNeighbour);
    }
    if (c.contains("response")) {
        ResponseClassification response;
        if (!classificationFromJson(c["response"], response)) {
            out.problems.push_back({field + ".response", "unknown response class"});
            return out;
        }
        cell.response = response;
    }
    out.value = std::move(cell);
    return out;
}

json sweepResultToJson(const SweepResult& r) {
    json cells = json::array();
    for (const SweepCell& c : r.cells) cells.push_back(sweepCellToJson(c));
    return {{"schema", kSweepSchema},
            {"kind", "chainlab-sweep"},
            {"definition", sweepDefinitionToJson(r.definition)},
            {"wall_seconds", r.wallSeconds},
            {"threads", r.threads},
            {"cells", cells}};
}

Parsed<SweepResult> sweepResultFromJson(const json& j) {
    Parsed<SweepResult> out;
    if (!j.is_object() || j.value("kind", std::string()) != "chainlab-sweep") {
        out.problems.push_back(
            {"kind", "not a ChainLab sweep result (\"kind\": \"chainlab-sweep\")"});
        return out;
    }
    if (!j.contains("schema") || !j["schema"].is_number_integer() ||
        j["schema"].get<int>() != kSweepSchema) {
        out.problems.push_back({"schema", "must be " + std::to_string(kSweepSchema)});
        return out;
    }
    Parsed<SweepDefinition> definition = sweepDefinitionFromJson(j.value("definition", json()));
    if (!definition.ok()) {
        out.problems = definition.problems;
        return out;
    }
    SweepResult r;
    r.definition = *definition.value;
    r.wallSeconds = j.value("wall_seconds", 0.0);
    r.threads = j.value("threads", 1);
    const json cells = j.value("cells", json::array());
    const std::size_t total = r.definition.cellCount();
    if (!cells.is_array() || cells.size() != total) {
        out.problems.push_back({"cells", "must hold " + std::to_string(total) + " cells"});
        return out;
    }
    for (std::size_t k = 0; k < total; ++k) {
        Parsed<SweepCell> cell = sweepCellFromJson(cells[k], r.definition, k);
        if (!cell.ok()) {
            out.problems = cell.problems;
            return out;
        }
        r.cells.push_back(std::move(*cell.value));
    }
    out.value = std::move(r);
    return out;
}

Parsed<SweepResult> loadSweepResultFile(const std::string& path) {
    Parsed<SweepResult> out;
    std::string error;
    const std::optional<std::string> text = readTextFile(path, &error);
    if (!text) {
        out.problems.push_back({path, error});
        return out;
    }
    const json j = json::parse(*text, nullptr, false);
    if (j.is_discarded()) {
        out.problems.push_back({path, "not valid JSON"});
        return out;
    }
    out = sweepResultFromJson(j);
    for (Problem& p : out.problems) p.field = path + ": " + p.field;
    return out;
}

bool saveSweepResultFile(const std::string& path, const SweepResult& result, std::string* error) {
    return writeFileAtomically(path, sweepResultToJson(result).dump(1) + "\n", error);
}

}  // namespace chainlab
