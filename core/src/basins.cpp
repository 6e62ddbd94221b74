#include "chainlab/basins.hpp"

#include "chainlab/basin_cells.hpp"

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
            {"extrapolation_tolerance", s.extrapolationTolerance}};
}

json attractorToJson(const Attractor& a, std::size_t n) {
    json section = json::array();
    for (std::size_t j = 0; n > 0 && (j + 1) * 2 * n <= a.cycle.size(); ++j) {
        const auto from = a.cycle.begin() + static_cast<std::ptrdiff_t>(j * 2 * n);
        section.push_back({{"X", std::vector<double>(from, from + static_cast<std::ptrdiff_t>(n))},
                           {"V", std::vector<double>(from + static_cast<std::ptrdiff_t>(n),
                                                     from + static_cast<std::ptrdiff_t>(2 * n))}});
    }
    return {{"id", a.id},
            {"label", a.label},
            {"kind", attractorKindName(a.kind)},
            {"period", a.period},
            {"amplitude", a.amplitude},
            {"harmonic_amplitude", a.harmonicAmplitude},
            {"amplitude_scale", a.scale},
            {"cells", a.cells},
            {"fraction", a.fraction},
            {"section", section}};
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
    j["cells"] = {{"columns", d.columns()}, {"rows", d.rows()}, {"id", map.cells}};
    j["cancelled"] = map.cancelledCells();
    j["wall_time_s"] = map.wallSeconds;
    j["threads"] = map.threads;
    return j;
}

}  // namespace chainlab
