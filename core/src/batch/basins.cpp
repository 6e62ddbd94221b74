#include "chainlab/batch/basins.hpp"

#include "chainlab/batch/basin_cells.hpp"
#include "chainlab/nonlinear/attractor_orbits.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include <omp.h>
#include <nlohmann/json.hpp>

namespace chainlab {

using nlohmann::json;

namespace {

bool initialStateCoordinate(const SweepParameter& p) {
    using Kind = SweepParameter::Kind;
    return p.kind == Kind::X0All || p.kind == Kind::X0One || p.kind == Kind::V0All ||
           p.kind == Kind::V0One;
}

void checkAxis(const SweepAxis& axis, const char* field, const Scenario& base,
               std::vector<Problem>& problems) {
    std::string error;
    const std::optional<SweepParameter> p = parseSweepParameter(axis.parameter, &error);
    if (!p) {
        problems.push_back({field, error});
        return;
    }
    if (!initialStateCoordinate(*p)) {
        problems.push_back({field, "\"" + axis.parameter +
                                       "\" is not an initial-state coordinate (X0, X0.<i>, V0, "
                                       "V0.<i>)"});
        return;
    }
    if (p->index > base.size()) {
        problems.push_back({field, "oscillator " + std::to_string(p->index) +
                                       " is beyond the chain (n = " + std::to_string(base.size()) +
                                       ")"});
    }
    if (axis.values.empty()) problems.push_back({field, "has no values"});
    for (double v : axis.values) {
        if (!std::isfinite(v)) {
            problems.push_back({field, "values must be finite"});
            break;
        }
    }
}

}  // namespace

std::vector<Problem> validateBasinMap(const BasinMapDefinition& d) {
    std::vector<Problem> problems = validate(d.base);
    checkAxis(d.x, "x", d.base, problems);
    checkAxis(d.y, "y", d.base, problems);
    if (problems.empty()) {
        const SweepParameter px = *parseSweepParameter(d.x.parameter);
        const SweepParameter py = *parseSweepParameter(d.y.parameter);
        const bool xDisplacement =
            px.kind == SweepParameter::Kind::X0All || px.kind == SweepParameter::Kind::X0One;
        const bool yDisplacement =
            py.kind == SweepParameter::Kind::X0All || py.kind == SweepParameter::Kind::X0One;
        const bool xAll =
            px.kind == SweepParameter::Kind::X0All || px.kind == SweepParameter::Kind::V0All;
        const bool yAll =
            py.kind == SweepParameter::Kind::X0All || py.kind == SweepParameter::Kind::V0All;
        // The same coordinate twice, or X0 of all with one X0.<i>: one axis would overwrite
        // the other.
        if (xDisplacement == yDisplacement && (px.index == py.index || xAll || yAll)) {
            problems.push_back(
                {"y", "sets the same initial coordinate as x (" + px.name + ", " + py.name + ")"});
        }
    }
    for (const Problem& p : validateAttractorSettings(d.settings)) problems.push_back(p);
    if (d.cellCount() > 100000000) problems.push_back({"x", "more than 1e8 cells"});
    return problems;
}

Scenario basinCellScenario(const BasinMapDefinition& d, std::size_t index) {
    Scenario s = attractorRunScenario(d.base, d.settings);
    const std::size_t nx = std::max<std::size_t>(1, d.columns());
    const double x = d.x.values.at(index % nx), y = d.y.values.at(index / nx);
    if (const auto px = parseSweepParameter(d.x.parameter)) applySweepParameter(s, *px, x);
    if (const auto py = parseSweepParameter(d.y.parameter)) applySweepParameter(s, *py, y);
    std::ostringstream title;
    title.precision(6);
    title << d.base.title << " (" << d.x.parameter << " = " << x << ", " << d.y.parameter << " = "
          << y << ")";
    s.title = title.str();
    return s;
}

std::size_t BasinMap::cancelledCells() const {
    return static_cast<std::size_t>(std::count(cells.begin(), cells.end(), kCancelledId));
}

bool BasinMap::onBoundary(std::size_t index) const {
    const std::size_t nx = definition.columns(), ny = definition.rows();
    if (index >= cells.size() || cells[index] == kCancelledId || nx == 0) return false;
    const std::size_t ix = index % nx, iy = index / nx;
    const auto differs = [&](std::size_t other) {
        return cells[other] != kCancelledId && cells[other] != cells[index];
    };
    return (ix > 0 && differs(index - 1)) || (ix + 1 < nx && differs(index + 1)) ||
           (iy > 0 && differs(index - nx)) || (iy + 1 < ny && differs(index + nx));
}

const Attractor* BasinMap::attractor(int id) const {
    for (const Attractor& a : attractors) {
        if (a.id == id) return &a;
    }
    return nullptr;
}

BasinMap runBasinMap(const BasinMapDefinition& definition, const BasinOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
    const std::size_t count = definition.cellCount();
    BasinCellVerdicts run;
    if (validateBasinMap(definition).empty()) {
        std::vector<std::size_t> cells(count);
        for (std::size_t c = 0; c < count; ++c) cells[c] = c;
        run = runBasinCells(definition, cells, options);
    } else {
        run.verdicts.resize(count);
        run.cancelled.assign(count, 1);
    }
    BasinMap map = basinMapFromVerdicts(definition, run.verdicts, run.cancelled, threads);
    map.wallSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return map;
}

std::string basinCsv(const BasinMap& map) {
    std::ostringstream out;
    out.precision(15);  // the axes' values as given (rangeValues: 12 digits)
    const BasinMapDefinition& d = map.definition;
    out << d.x.parameter << ',' << d.y.parameter << ",attractor,label,period,settled_at,boundary\n";
    for (std::size_t c = 0; c < map.cells.size(); ++c) {
        const int id = map.cells[c];
        const Attractor* a = map.attractor(id);
        out << d.x.values[c % d.columns()] << ',' << d.y.values[c / d.columns()] << ',' << id << ','
            << (a != nullptr ? a->label : "cancelled") << ',' << (a != nullptr ? a->period : 0)
            << ',' << (id == kCancelledId ? 0 : map.settledAt[c]) << ','
            << (map.onBoundary(c) ? 1 : 0) << '\n';
    }
    return out.str();
}

json attractorSettingsToJson(const AttractorSettings& s) {
    return {{"max_periods", s.maxPeriods},
            {"check_every", s.checkEvery},
            {"points", s.points},
            {"max_cycle", s.maxCycle},
            {"settle_tolerance", s.settleTolerance},
            {"match_tolerance", s.matchTolerance},
            {"divergence_bound", s.divergenceBound},
            {"extrapolation_tolerance", s.extrapolationTolerance},
            {"shoot_orbits", s.shootOrbits},
            {"recurrence_radius", s.recurrenceRadius},
            {"recurrence_periods", s.recurrencePeriods},
            {"linearity_tolerance", s.linearityTolerance},
            {"scout_stride", s.scoutStride}};
}

json attractorToJson(const Attractor& a, std::size_t n) {
    json section = json::array();
    for (std::size_t j = 0; n > 0 && (j + 1) * 2 * n <= a.cycle.size(); ++j) {
        const auto from = a.cycle.begin() + static_cast<std::ptrdiff_t>(j * 2 * n);
        section.push_back({{"X", std::vector<double>(from, from + static_cast<std::ptrdiff_t>(n))},
                           {"V", std::vector<double>(from + static_cast<std::ptrdiff_t>(n),
                                                     from + static_cast<std::ptrdiff_t>(2 * n))}});
    }
    return {
        {"id", a.id},
        {"label", a.label},
        {"kind", attractorKindName(a.kind)},
        {"period", a.period},
        {"amplitude", a.amplitude},
        {"harmonic_amplitude", a.harmonicAmplitude},
        {"amplitude_scale", a.scale},
        {"cells", a.cells},
        {"fraction", a.fraction},
        {"section", section},
        {"orbit", a.kind == AttractorKind::Periodic && (a.orbit.converged || !a.orbit.state.empty())
                      ? attractorOrbitToJson(a.orbit, n)
                      : json()}};
}

json basinMapToJson(const BasinMap& map) {
    const BasinMapDefinition& d = map.definition;
    json attractors = json::array();
    for (const Attractor& a : map.attractors)
        attractors.push_back(attractorToJson(a, d.base.size()));
    json j;
    j["schema"] = 1;
    j["kind"] = "chainlab-basins";
    j["definition"] = basinDefinitionToJson(d);
    j["attractors"] = attractors;
    j["cells"] = {{"columns", d.columns()},
                  {"rows", d.rows()},
                  {"id", map.cells},
                  {"settled_at", map.settledAt}};
    j["cancelled"] = map.cancelledCells();
    j["wall_time_s"] = map.wallSeconds;
    j["threads"] = map.threads;
    return j;
}

namespace {

bool attractorOrbitFromJson(const json& j, std::size_t n, AttractorOrbit& o) {
    if (!j.is_object()) return false;
    o.converged = j.value("converged", false);
    o.message = j.value("message", std::string());
    o.matched = j.value("matched", false);
    o.distance = j.value("distance", 0.0);
    o.stable = j.value("stable", false);
    o.residual = j.value("residual", 0.0);
    o.iterations = j.value("iterations", 0);
    o.state.clear();
    if (j.contains("state")) {
        const json& state = j["state"];
        if (!state.is_object() || !state.value("X", json()).is_array() ||
            !state.value("V", json()).is_array()) {
            return false;
        }
        o.state = state["X"].get<std::vector<double>>();
        const std::vector<double> V = state["V"].get<std::vector<double>>();
        o.state.insert(o.state.end(), V.begin(), V.end());
        if (o.state.size() != 2 * n) return false;
    }
    o.multipliers.clear();
    for (const json& mu : j.value("multipliers", json::array())) {
        if (!mu.is_array() || mu.size() != 2 || !mu[0].is_number() || !mu[1].is_number()) {
            return false;
        }
        o.multipliers.emplace_back(mu[0].get<double>(), mu[1].get<double>());
    }
    return true;
}

}  // namespace

bool attractorFromJson(const json& j, std::size_t n, Attractor& a) {
    if (!j.is_object() || !j.value("id", json()).is_number_integer() ||
        !j.value("label", json()).is_string()) {
        return false;
    }
    a.id = j["id"].get<int>();
    a.label = j["label"].get<std::string>();
    const std::string kind = j.value("kind", std::string());
    bool known = false;
    for (AttractorKind k :
         {AttractorKind::Periodic, AttractorKind::NotSettled, AttractorKind::Diverged}) {
        if (kind == attractorKindName(k)) {
            a.kind = k;
            known = true;
        }
    }
    if (!known) return false;
    a.period = j.value("period", 0);
    a.amplitude = j.value("amplitude", std::vector<double>());
    a.harmonicAmplitude = j.value("harmonic_amplitude", std::vector<double>());
    a.scale = j.value("amplitude_scale", 0.0);
    a.cells = j.value("cells", std::size_t{0});
    a.fraction = j.value("fraction", 0.0);
    a.cycle.clear();
    for (const json& point : j.value("section", json::array())) {
        const std::vector<double> X = point.value("X", std::vector<double>());
        const std::vector<double> V = point.value("V", std::vector<double>());
        if (X.size() != n || V.size() != n) return false;
        a.cycle.insert(a.cycle.end(), X.begin(), X.end());
        a.cycle.insert(a.cycle.end(), V.begin(), V.end());
    }
    if (j.contains("orbit") && !j["orbit"].is_null() &&
        !attractorOrbitFromJson(j["orbit"], n, a.orbit)) {
        return false;
    }
    return true;
}

AttractorSettings attractorSettingsFromJson(const json& s) {
    AttractorSettings t;
    if (!s.is_object()) return t;
    t.maxPeriods = s.value("max_periods", t.maxPeriods);
    t.checkEvery = s.value("check_every", t.checkEvery);
    t.points = s.value("points", t.points);
    t.maxCycle = s.value("max_cycle", t.maxCycle);
    t.settleTolerance = s.value("settle_tolerance", t.settleTolerance);
    t.matchTolerance = s.value("match_tolerance", t.matchTolerance);
    t.divergenceBound = s.value("divergence_bound", t.divergenceBound);
    t.extrapolationTolerance = s.value("extrapolation_tolerance", t.extrapolationTolerance);
    t.shootOrbits = s.value("shoot_orbits", t.shootOrbits);
    t.recurrenceRadius = s.value("recurrence_radius", t.recurrenceRadius);
    t.recurrencePeriods = s.value("recurrence_periods", t.recurrencePeriods);
    t.linearityTolerance = s.value("linearity_tolerance", t.linearityTolerance);
    t.scoutStride = s.value("scout_stride", t.scoutStride);
    return t;
}

Parsed<BasinMap> basinMapFromJson(const json& j) {
    Parsed<BasinMap> out;
    if (!j.is_object() || j.value("kind", std::string()) != "chainlab-basins") {
        out.problems.push_back({"kind", "is not a basin map (\"kind\": \"chainlab-basins\")"});
        return out;
    }
    const Parsed<BasinMapDefinition> d = basinDefinitionFromJson(j.value("definition", json()));
    if (!d.ok()) {
        out.problems = d.problems;
        return out;
    }
    BasinMap map;
    map.definition = *d.value;
    const std::size_t n = map.definition.base.size();
    const json attractors = j.value("attractors", json());
    if (!attractors.is_array()) {
        out.problems.push_back({"attractors", "must be an array"});
        return out;
    }
    for (std::size_t k = 0; k < attractors.size(); ++k) {
        Attractor a;
        bool read = false;
        try {
            read = attractorFromJson(attractors[k], n, a);
        } catch (const json::exception&) {
            read = false;  // a value of the wrong type
        }
        if (!read) {
            out.problems.push_back(
                {"attractors[" + std::to_string(k) + "]", "is not an attractor of this map"});
            return out;
        }
        map.attractors.push_back(std::move(a));
    }
    const json cells = j.value("cells", json());
    const std::size_t count = map.definition.cellCount();
    if (!cells.is_object() || !cells.value("id", json()).is_array() ||
        cells["id"].size() != count) {
        out.problems.push_back(
            {"cells.id", "needs one attractor id per cell (" + std::to_string(count) + ")"});
        return out;
    }
    for (const json& id : cells["id"]) {
        const int value = id.is_number_integer() ? id.get<int>() : kCancelledId - 1;
        if (value != kCancelledId && map.attractor(value) == nullptr) {
            out.problems.push_back({"cells.id", "names an attractor not in the table"});
            return out;
        }
        map.cells.push_back(value);
    }
    map.settledAt = cells.value("settled_at", std::vector<std::int64_t>(count, 0));
    if (map.settledAt.size() != count) {
        out.problems.push_back({"cells.settled_at", "needs one period per cell"});
        return out;
    }
    map.wallSeconds = j.value("wall_time_s", 0.0);
    map.threads = j.value("threads", 1);
    out.value = std::move(map);
    return out;
}

}  // namespace chainlab
