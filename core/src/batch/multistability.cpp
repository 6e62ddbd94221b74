#include "chainlab/batch/multistability.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <type_traits>
#include <utility>

#include <omp.h>
#include <nlohmann/json.hpp>

#include "chainlab/batch/basins.hpp"
#include "chainlab/files/scenario_json.hpp"

namespace chainlab {

using nlohmann::json;

namespace {

constexpr int kMaxStarts = 1024;

void checkAxis(const SweepAxis& axis, const char* field, std::vector<Problem>& problems) {
    using Kind = SweepParameter::Kind;
    std::string error;
    const std::optional<SweepParameter> p = parseSweepParameter(axis.parameter, &error);
    if (!p) {
        problems.push_back({field, error});
        return;
    }
    if (p->kind == Kind::N || p->kind == Kind::X0All || p->kind == Kind::X0One ||
        p->kind == Kind::V0All || p->kind == Kind::V0One) {
        problems.push_back({field, "\"" + axis.parameter +
                                       "\" is not a parameter of a multistability map (a0, Omega, "
                                       "alpha, beta, gamma, mu, eta); the initial states are "
                                       "drawn"});
    }
    if (axis.values.empty()) problems.push_back({field, "has no values"});
}

// SplitMix64: a fixed sequence for a seed on every platform.
std::uint64_t splitMix(std::uint64_t& state) {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

double uniform(std::uint64_t& state, double half) {
    const double u = static_cast<double>(splitMix(state) >> 11) * 0x1.0p-53;  // [0, 1)
    return half * (2.0 * u - 1.0);
}

}  // namespace

std::vector<Problem> validateMultistability(const MultistabilityDefinition& d) {
    std::vector<Problem> problems = validate(d.base);
    checkAxis(d.x, "x", problems);
    checkAxis(d.y, "y", problems);
    if (problems.empty() && d.x.parameter == d.y.parameter) {
        problems.push_back({"y", "is the same parameter as x (" + d.x.parameter + ")"});
    }
    if (d.starts < 1 || d.starts > kMaxStarts) {
        problems.push_back(
            {"starts", "must be between 1 and 1024 (is " + std::to_string(d.starts) + ")"});
    }
    if (!(d.boxX >= 0.0) || !std::isfinite(d.boxX)) {
        problems.push_back({"box_x", "must be a finite number ≥ 0"});
    }
    if (!(d.boxV >= 0.0) || !std::isfinite(d.boxV)) {
        problems.push_back({"box_v", "must be a finite number ≥ 0"});
    }
    for (const Problem& p : validateAttractorSettings(d.settings)) problems.push_back(p);
    if (d.cellCount() * static_cast<std::size_t>(std::max(1, d.starts)) > 100000000) {
        problems.push_back({"starts", "more than 1e8 runs"});
    }
    return problems;
}

std::vector<double> multistabilityStarts(const MultistabilityDefinition& d) {
    const std::size_t n = d.base.size();
    std::uint64_t state = d.seed;
    std::vector<double> starts(static_cast<std::size_t>(std::max(0, d.starts)) * 2 * n);
    for (std::size_t s = 0; s < starts.size() / std::max<std::size_t>(1, 2 * n); ++s) {
        for (std::size_t i = 0; i < n; ++i) starts[2 * n * s + i] = uniform(state, d.boxX);
        for (std::size_t i = 0; i < n; ++i) starts[2 * n * s + n + i] = uniform(state, d.boxV);
    }
    return starts;
}

std::size_t MultistabilityMap::maxAttractors() const {
    std::size_t most = 0;
    for (const MultistabilityCell& c : cells) most = std::max(most, c.attractors);
    return most;
}

MultistabilityMap runMultistability(const MultistabilityDefinition& d,
                                    const MultistabilityOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    MultistabilityMap map;
    map.definition = d;
    map.threads = options.threads > 0 ? options.threads : omp_get_max_threads();
    const std::size_t count = d.cellCount();
    map.cells.resize(count);
    const std::vector<Problem> problems = validateMultistability(d);
    const auto K = static_cast<std::size_t>(std::max(1, d.starts));
    const std::size_t n = d.base.size();
    const std::vector<double> starts = multistabilityStarts(d);
    std::vector<Scenario> scenarios;
    std::vector<std::size_t> runCell;  // the cell of each run
    std::vector<Scenario> cellScenarios(count);
    for (std::size_t c = 0; c < count; ++c) {
        MultistabilityCell& cell = map.cells[c];
        const double x = d.x.values[c % d.columns()], y = d.y.values[c / d.columns()];
        cell.values = {x, y};
        if (!problems.empty()) {
            cell.status = CellStatus::Failed;
            cell.message = toString(problems.front());
            continue;
        }
        Scenario s = attractorRunScenario(d.base, d.settings);
        std::optional<Problem> problem =
            applySweepParameter(s, *parseSweepParameter(d.x.parameter), x);
        if (!problem) problem = applySweepParameter(s, *parseSweepParameter(d.y.parameter), y);
        s = attractorRunScenario(s, d.settings);  // τ_end from the cell's Ω
        if (!problem) {
            const std::vector<Problem> invalid = validate(s);
            if (!invalid.empty()) problem = invalid.front();
        }
        if (problem) {
            cell.status = CellStatus::Failed;
            cell.message = toString(*problem);
            continue;
        }
        cellScenarios[c] = s;
        for (std::size_t k = 0; k < K; ++k) {
            Scenario run = s;
            const auto from = starts.begin() + static_cast<std::ptrdiff_t>(2 * n * k);
            run.initialX.assign(from, from + static_cast<std::ptrdiff_t>(n));
            run.initialV.assign(from + static_cast<std::ptrdiff_t>(n),
                                from + static_cast<std::ptrdiff_t>(2 * n));
            scenarios.push_back(std::move(run));
            runCell.push_back(c);
        }
    }
    std::vector<AttractorTracker> trackers;
    trackers.reserve(scenarios.size());
    for (const Scenario& s : scenarios) {
        trackers.emplace_back(n, s.excitation.Omega, s.excitation.a0, d.settings);
    }
    BatchOptions batch;
    batch.threads = options.threads;
    batch.cancel = options.cancel;
    batch.probe = [&trackers](std::size_t index, std::int64_t k, const double* state) {
        return trackers[index].add(k, state);
    };
    if (options.onRun) {
        batch.onResult = [&](std::size_t, const BatchResult&, const BatchProgress& p) {
            options.onRun(p);
        };
    }
    const std::vector<BatchResult> results = runBatch(scenarios, batch);
    // The runs of a cell are consecutive, in the order of the starts.
    for (std::size_t r = 0; r < results.size();) {
        const std::size_t c = runCell[r];
        std::vector<RunAttractor> verdicts;
        std::vector<char> cancelled;
        for (; r < results.size() && runCell[r] == c; ++r) {
            const bool wasCancelled = results[r].outcome.status == RunStatus::Cancelled;
            cancelled.push_back(wasCancelled ? 1 : 0);
            verdicts.push_back(wasCancelled ? RunAttractor() : trackers[r].finish(results[r]));
        }
        const Scenario& s = cellScenarios[c];
        AttractorCatalogue catalogue = catalogueAttractors(
            verdicts, cancelled, n, s.excitation.Omega, d.settings.matchTolerance);
        MultistabilityCell& cell = map.cells[c];
        cell.startIds = catalogue.runIds;
        cell.cancelled =
            static_cast<std::size_t>(std::count(cancelled.begin(), cancelled.end(), 1));
        for (Attractor& a : catalogue.attractors) {
            if (a.kind == AttractorKind::Periodic) {
                cell.found.push_back(std::move(a));
            } else if (a.kind == AttractorKind::NotSettled) {
                cell.notSettled = a.cells;
            } else {
                cell.diverged = a.cells;
            }
        }
        cell.attractors = cell.found.size();
        cell.status = cell.cancelled == K ? CellStatus::Cancelled : CellStatus::Ok;
    }
    for (MultistabilityCell& cell : map.cells) {
        if (cell.status == CellStatus::Pending) cell.status = CellStatus::Cancelled;
    }
    map.wallSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return map;
}

std::string multistabilityCsv(const MultistabilityMap& map) {
    std::ostringstream out;
    out.precision(15);  // the axes' values as given (rangeValues: 12 digits)
    const MultistabilityDefinition& d = map.definition;
    out << d.x.parameter << ',' << d.y.parameter
        << ",attractors,not_settled,diverged,cancelled,periods,status\n";
    for (const MultistabilityCell& c : map.cells) {
        out << c.values[0] << ',' << c.values[1] << ',' << c.attractors << ',' << c.notSettled
            << ',' << c.diverged << ',' << c.cancelled << ',';
        for (std::size_t a = 0; a < c.found.size(); ++a) {
            out << (a > 0 ? " " : "") << c.found[a].period;
        }
        out << ',' << cellStatusName(c.status);
        if (!c.message.empty()) {
            std::string message = c.message;
            std::replace(message.begin(), message.end(), ',', ';');
            std::replace(message.begin(), message.end(), '\n', ' ');
            out << ": " << message;
        }
        out << '\n';
    }
    return out.str();
}

json multistabilityToJson(const MultistabilityMap& map) {
    const MultistabilityDefinition& d = map.definition;
    const std::size_t n = d.base.size();
    json starts = json::array();
    const std::vector<double> states = multistabilityStarts(d);
    for (std::size_t s = 0; n > 0 && (s + 1) * 2 * n <= states.size(); ++s) {
        starts.push_back(
            std::vector<double>(states.begin() + static_cast<std::ptrdiff_t>(2 * n * s),
                                states.begin() + static_cast<std::ptrdiff_t>(2 * n * (s + 1))));
    }
    json cells = json::array();
    for (const MultistabilityCell& c : map.cells) {
        json found = json::array();
        for (const Attractor& a : c.found) found.push_back(attractorToJson(a, n));
        cells.push_back({{"x", c.values[0]},
                         {"y", c.values[1]},
                         {"status", cellStatusName(c.status)},
                         {"message", c.message},
                         {"attractors", c.attractors},
                         {"not_settled", c.notSettled},
                         {"diverged", c.diverged},
                         {"cancelled", c.cancelled},
                         {"found", found},
                         {"start_ids", c.startIds}});
    }
    json j;
    j["schema"] = 1;
    j["kind"] = "chainlab-multistability";
    // The basin map's own settings (its scouts, recurrence and orbits) do not apply here.
    json settings = attractorSettingsToJson(d.settings);
    for (const char* key : {"shoot_orbits", "recurrence_radius", "recurrence_periods",
                            "linearity_tolerance", "scout_stride"}) {
        settings.erase(key);
    }
    j["definition"] = {{"scenario", scenarioToJson(d.base)},
                       {"x", {{"parameter", d.x.parameter}, {"values", d.x.values}}},
                       {"y", {{"parameter", d.y.parameter}, {"values", d.y.values}}},
                       {"starts", d.starts},
                       {"seed", d.seed},
                       {"box_x", d.boxX},
                       {"box_v", d.boxV},
                       {"settings", settings}};
    j["starts"] = starts;
    j["cells"] = cells;
    j["max_attractors"] = map.maxAttractors();
    j["wall_time_s"] = map.wallSeconds;
    j["threads"] = map.threads;
    return j;
}

namespace {

// The definition of multistabilityToJson's "definition"; problems prefixed "definition.".
void definitionFromJson(const json& j, MultistabilityDefinition& d,
                        std::vector<Problem>& problems) {
    if (!j.is_object()) {
        problems.push_back({"definition", "must be an object"});
        return;
    }
    const Parsed<Scenario> scenario = scenarioFromJson(j.value("scenario", json::object()));
    for (const Problem& p : scenario.problems)
        problems.push_back({"definition.scenario." + p.field, p.message});
    if (scenario.value) d.base = *scenario.value;
    for (const auto& [field, axis] : {std::pair<const char*, SweepAxis*>{"x", &d.x}, {"y", &d.y}}) {
        const json a = j.value(field, json());
        if (!a.is_object() || !a.value("parameter", json()).is_string() ||
            !a.value("values", json()).is_array()) {
            problems.push_back(
                {std::string("definition.") + field, "needs \"parameter\" and \"values\""});
            continue;
        }
        axis->parameter = a["parameter"].get<std::string>();
        for (const json& v : a["values"]) {
            if (!v.is_number()) {
                problems.push_back(
                    {std::string("definition.") + field + ".values", "must be numbers"});
                break;
            }
            axis->values.push_back(v.get<double>());
        }
    }
    const auto integer = [&](const char* key, auto& value) {
        const json v = j.value(key, json());
        if (!v.is_number_integer() && !v.is_number_unsigned())
            problems.push_back({std::string("definition.") + key, "must be an integer"});
        else
            value = v.get<std::remove_reference_t<decltype(value)>>();
    };
    const auto number = [&](const char* key, double& value) {
        const json v = j.value(key, json());
        if (!v.is_number())
            problems.push_back({std::string("definition.") + key, "must be a number"});
        else
            value = v.get<double>();
    };
    integer("starts", d.starts);
    integer("seed", d.seed);
    number("box_x", d.boxX);
    number("box_v", d.boxV);
    const json settings = j.value("settings", json::object());
    if (!settings.is_object()) {
        problems.push_back({"definition.settings", "must be an object"});
        return;
    }
    try {
        d.settings = attractorSettingsFromJson(settings);
    } catch (const json::exception&) {
        problems.push_back({"definition.settings", "has a value of the wrong type"});
    }
}

}  // namespace

Parsed<MultistabilityMap> multistabilityFromJson(const json& j) {
    Parsed<MultistabilityMap> out;
    if (!j.is_object() || j.value("kind", std::string()) != "chainlab-multistability") {
        out.problems.push_back(
            {"kind", "is not a multistability map (\"kind\": \"chainlab-multistability\")"});
        return out;
    }
    MultistabilityMap map;
    MultistabilityDefinition& d = map.definition;
    definitionFromJson(j.value("definition", json()), d, out.problems);
    if (out.problems.empty()) {
        for (const Problem& p : validateMultistability(d))
            out.problems.push_back({"definition." + p.field, p.message});
    }
    if (!out.problems.empty()) return out;
    const json cells = j.value("cells", json());
    if (!cells.is_array() || cells.size() != d.cellCount()) {
        out.problems.push_back(
            {"cells", "needs one entry per cell (" + std::to_string(d.cellCount()) + ")"});
        return out;
    }
    const std::size_t n = d.base.size();
    for (std::size_t k = 0; k < cells.size(); ++k) {
        const json& c = cells[k];
        const std::string field = "cells[" + std::to_string(k) + "]";
        const auto fail = [&](const std::string& key, const std::string& message) {
            out.problems.push_back({field + (key.empty() ? "" : "." + key), message});
            return out;
        };
        if (!c.is_object()) return fail("", "must be an object");
        MultistabilityCell cell;
        // The values are the grid's, row by row, as runMultistability lays them out.
        cell.values = {d.x.values[k % d.columns()], d.y.values[k / d.columns()]};
        for (const auto& [key, value] :
             {std::pair<const char*, double>{"x", cell.values[0]}, {"y", cell.values[1]}}) {
            if (!c.value(key, json()).is_number() || c[key].get<double>() != value)
                return fail(key, "is not the grid's value of this cell");
        }
        const std::string status =
            c.value("status", json()).is_string() ? c["status"].get<std::string>() : std::string();
        bool known = false;
        for (CellStatus s :
             {CellStatus::Pending, CellStatus::Ok, CellStatus::Failed, CellStatus::Cancelled}) {
            if (status == cellStatusName(s)) {
                cell.status = s;
                known = true;
            }
        }
        if (!known) return fail("status", "unknown \"" + status + "\"");
        if (c.contains("message")) {
            if (!c["message"].is_string()) return fail("message", "must be a string");
            cell.message = c["message"].get<std::string>();
        }
        for (const auto& [key, count] :
             {std::pair<const char*, std::size_t*>{"attractors", &cell.attractors},
              {"not_settled", &cell.notSettled},
              {"diverged", &cell.diverged},
              {"cancelled", &cell.cancelled}}) {
            const json v = c.value(key, json());
            if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<long long>() >= 0))
                return fail(key, "must be a count");
            *count = v.get<std::size_t>();
        }
        const json found = c.value("found", json::array());
        if (!found.is_array()) return fail("found", "must be an array");
        for (std::size_t a = 0; a < found.size(); ++a) {
            Attractor attractor;
            bool ok = false;
            try {
                ok = attractorFromJson(found[a], n, attractor);
            } catch (const json::exception&) {
                ok = false;
            }
            if (!ok) return fail("found[" + std::to_string(a) + "]", "is not an attractor");
            cell.found.push_back(std::move(attractor));
        }
        if (cell.found.size() != cell.attractors)
            return fail("attractors", "differs from the number found");
        const json ids = c.value("start_ids", json::array());
        if (!ids.is_array()) return fail("start_ids", "must be an array");
        for (const json& id : ids) {
            if (!id.is_number_integer()) return fail("start_ids", "must be integers");
            cell.startIds.push_back(id.get<int>());
        }
        map.cells.push_back(std::move(cell));
    }
    if (j.contains("wall_time_s") && j["wall_time_s"].is_number())
        map.wallSeconds = j["wall_time_s"].get<double>();
    if (j.contains("threads") && j["threads"].is_number_integer())
        map.threads = j["threads"].get<int>();
    out.value = std::move(map);
    return out;
}

}  // namespace chainlab
