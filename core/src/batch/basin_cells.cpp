#include "chainlab/batch/basin_cells.hpp"

#include "chainlab/files/scenario_json.hpp"
#include "chainlab/nonlinear/attractor_orbits.hpp"

#include <algorithm>
#include <chrono>
#include <optional>

#include <nlohmann/json.hpp>

namespace chainlab {

using nlohmann::json;

namespace {

// The cells' runs in one batch, each tracked (and, with known attractors, recognised by
// recurrence); progress offset by the runs of an earlier batch.
struct CellBatch {
    const BasinMapDefinition* definition = nullptr;
    const BasinOptions* options = nullptr;
    const std::vector<KnownAttractor>* known = nullptr;
    std::size_t before = 0, total = 0;  // runs done before this batch, runs of both
    double elapsedBefore = 0.0;
    std::vector<char> report;  // 1: the cell's end goes to onCell
};

void runCellBatch(const CellBatch& b, const std::vector<std::size_t>& cells,
                  std::vector<RunAttractor>& verdicts, std::vector<char>& cancelled) {
    const BasinMapDefinition& definition = *b.definition;
    const Scenario& base = definition.base;
    std::vector<Scenario> scenarios;
    scenarios.reserve(cells.size());
    for (std::size_t c : cells) scenarios.push_back(basinCellScenario(definition, c));
    std::vector<AttractorTracker> trackers(
        cells.size(), AttractorTracker(base.size(), base.excitation.Omega, base.excitation.a0,
                                       definition.settings, b.known));
    BatchOptions batch;
    batch.threads = b.options->threads;
    batch.cancel = b.options->cancel;
    batch.probe = [&trackers](std::size_t index, std::int64_t k, const double* state) {
        return trackers[index].add(k, state);
    };
    if (b.options->onCell) {
        batch.onResult = [&](std::size_t index, const BatchResult&, const BatchProgress& p) {
            if (!b.report[index]) return;
            BatchProgress whole = p;
            whole.done += b.before;
            whole.total = b.total;
            whole.elapsedSeconds += b.elapsedBefore;
            whole.remainingSeconds = whole.elapsedSeconds *
                                     static_cast<double>(whole.total - whole.done) /
                                     static_cast<double>(std::max<std::size_t>(1, whole.done));
            b.options->onCell(cells[index], whole);
        };
    }
    const std::vector<BatchResult> results = runBatch(scenarios, batch);
    verdicts.assign(cells.size(), RunAttractor());
    cancelled.assign(cells.size(), 1);
    for (std::size_t k = 0; k < cells.size(); ++k) {
        if (results[k].outcome.status == RunStatus::Cancelled) continue;
        cancelled[k] = 0;
        verdicts[k] = trackers[k].finish(results[k]);
    }
}

bool isScout(const BasinMapDefinition& d, std::size_t cell) {
    const auto stride = static_cast<std::size_t>(d.settings.scoutStride);
    const std::size_t nx = std::max<std::size_t>(1, d.columns());
    return (cell % nx) % stride == 0 && (cell / nx) % stride == 0;
}

// The position of a scout cell among the scouts (row by row).
std::size_t scoutIndex(const BasinMapDefinition& d, std::size_t cell) {
    const auto stride = static_cast<std::size_t>(d.settings.scoutStride);
    const std::size_t nx = std::max<std::size_t>(1, d.columns());
    const std::size_t perRow = (nx + stride - 1) / stride;
    return (cell / nx / stride) * perRow + (cell % nx) / stride;
}

bool recurrenceUsed(const AttractorSettings& s) {
    return s.recurrenceRadius > 0.0 && s.scoutStride >= 2;
}

// The stable period-1 orbits through the scouts' attractors, to be recognised by recurrence.
std::vector<KnownAttractor> knownAttractors(const BasinMapDefinition& d,
                                            const BasinCellVerdicts& scouts, int threads) {
    const Scenario& base = d.base;
    AttractorCatalogue catalogue =
        catalogueAttractors(scouts.verdicts, scouts.cancelled, base.size(), base.excitation.Omega,
                            d.settings.matchTolerance);
    shootAttractorOrbits(catalogue.attractors, base, d.settings.matchTolerance, threads);
    std::vector<KnownAttractor> known;
    const std::size_t width = 2 * base.size();
    for (const Attractor& a : catalogue.attractors) {
        const AttractorOrbit& o = a.orbit;
        if (a.kind != AttractorKind::Periodic || a.period != 1 || !o.matched || !o.stable ||
            o.state.size() != width || o.monodromy.size() != width * width) {
            continue;
        }
        known.push_back({o.state, o.monodromy, a.scale, a.cycle});
    }
    return known;
}

BasinScouts scoutsOf(const BasinMapDefinition& definition, const BasinOptions& options,
                     CellBatch batch) {
    BasinScouts scouts;
    scouts.used = recurrenceUsed(definition.settings);
    if (!scouts.used) return scouts;
    for (std::size_t c = 0; c < definition.cellCount(); ++c) {
        if (isScout(definition, c)) scouts.cells.push_back(c);
    }
    if (batch.report.size() != scouts.cells.size()) batch.report.assign(scouts.cells.size(), 0);
    runCellBatch(batch, scouts.cells, scouts.run.verdicts, scouts.run.cancelled);
    scouts.known = knownAttractors(definition, scouts.run, options.threads);
    return scouts;
}

}  // namespace

BasinScouts runBasinScouts(const BasinMapDefinition& definition, const BasinOptions& options) {
    CellBatch batch;
    batch.definition = &definition;
    batch.options = &options;
    return scoutsOf(definition, options, batch);
}

BasinCellVerdicts runBasinCells(const BasinMapDefinition& definition,
                                const std::vector<std::size_t>& cells, const BasinOptions& options,
                                const BasinScouts* given) {
    const auto start = std::chrono::steady_clock::now();
    BasinCellVerdicts out;
    CellBatch batch;
    batch.definition = &definition;
    batch.options = &options;
    if (!recurrenceUsed(definition.settings)) {
        batch.total = cells.size();
        batch.report.assign(cells.size(), 1);
        runCellBatch(batch, cells, out.verdicts, out.cancelled);
        return out;
    }
    std::vector<std::size_t> others;
    std::vector<char> askedScout;
    std::size_t scoutCount = 0;
    for (std::size_t c = 0; c < definition.cellCount(); ++c) scoutCount += isScout(definition, c);
    askedScout.assign(scoutCount, 0);
    for (std::size_t c : cells) {
        if (isScout(definition, c)) {
            askedScout[scoutIndex(definition, c)] = 1;
        } else {
            others.push_back(c);
        }
    }
    BasinScouts own;
    const BasinScouts* scouts = given;
    if (scouts == nullptr || !scouts->used || scouts->cells.size() != scoutCount) {
        // The asked scouts' ends are this run's progress too.
        batch.total = scoutCount + others.size();
        batch.report = askedScout;
        own = scoutsOf(definition, options, batch);
        scouts = &own;
        batch.before = scoutCount;
    } else {
        batch.total = others.size();
    }
    batch.known = &scouts->known;
    batch.elapsedBefore =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    batch.report.assign(others.size(), 1);
    std::vector<RunAttractor> otherVerdicts;
    std::vector<char> otherCancelled;
    runCellBatch(batch, others, otherVerdicts, otherCancelled);
    // Back into the order asked for.
    out.verdicts.resize(cells.size());
    out.cancelled.resize(cells.size());
    std::size_t next = 0;
    for (std::size_t k = 0; k < cells.size(); ++k) {
        const std::size_t c = cells[k];
        if (isScout(definition, c)) {
            const std::size_t s = scoutIndex(definition, c);
            out.verdicts[k] = scouts->run.verdicts[s];
            out.cancelled[k] = scouts->run.cancelled[s];
        } else {
            out.verdicts[k] = otherVerdicts[next];
            out.cancelled[k] = otherCancelled[next];
            ++next;
        }
    }
    return out;
}

BasinMap basinMapFromVerdicts(const BasinMapDefinition& definition,
                              const std::vector<RunAttractor>& verdicts,
                              const std::vector<char>& cancelled, int threads) {
    BasinMap map;
    map.definition = definition;
    map.threads = threads;
    const Scenario& base = definition.base;
    AttractorCatalogue catalogue =
        catalogueAttractors(verdicts, cancelled, base.size(), base.excitation.Omega,
                            definition.settings.matchTolerance);
    if (definition.settings.shootOrbits) {
        shootAttractorOrbits(catalogue.attractors, base, definition.settings.matchTolerance,
                             threads);
    }
    measureAttractorAmplitudes(catalogue.attractors, base, threads);
    map.cells = std::move(catalogue.runIds);
    map.attractors = std::move(catalogue.attractors);
    map.settledAt.resize(verdicts.size());
    for (std::size_t c = 0; c < verdicts.size(); ++c) map.settledAt[c] = verdicts[c].settledAt;
    return map;
}

json runAttractorToJson(const RunAttractor& v) {
    return {{"kind", attractorKindName(v.kind)},
            {"period", v.period},
            {"cycle", v.cycle},
            {"scale", v.scale},
            {"settled_at", v.settledAt},
            {"detail", v.detail}};
}

bool runAttractorFromJson(const json& j, RunAttractor& v) {
    if (!j.is_object()) return false;
    const std::string kind = j.value("kind", std::string());
    bool known = false;
    for (AttractorKind k :
         {AttractorKind::Periodic, AttractorKind::NotSettled, AttractorKind::Diverged}) {
        if (kind == attractorKindName(k)) {
            v.kind = k;
            known = true;
        }
    }
    if (!known || !j.contains("cycle") || !j["cycle"].is_array()) return false;
    v.period = j.value("period", 0);
    v.cycle = j["cycle"].get<std::vector<double>>();
    v.scale = j.value("scale", 0.0);
    v.settledAt = j.value("settled_at", std::int64_t{0});
    v.detail = j.value("detail", std::string());
    return true;
}

json basinDefinitionToJson(const BasinMapDefinition& d) {
    return {{"scenario", scenarioToJson(d.base)},
            {"x", {{"parameter", d.x.parameter}, {"values", d.x.values}}},
            {"y", {{"parameter", d.y.parameter}, {"values", d.y.values}}},
            {"settings", attractorSettingsToJson(d.settings)}};
}

Parsed<BasinMapDefinition> basinDefinitionFromJson(const json& j) {
    Parsed<BasinMapDefinition> out;
    if (!j.is_object()) {
        out.problems.push_back({"definition", "must be an object"});
        return out;
    }
    BasinMapDefinition d;
    const Parsed<Scenario> scenario = scenarioFromJson(j.value("scenario", json::object()));
    for (const Problem& p : scenario.problems) {
        out.problems.push_back({"definition.scenario." + p.field, p.message});
    }
    if (scenario.value) d.base = *scenario.value;
    for (const auto& [field, axis] : {std::pair<const char*, SweepAxis*>{"x", &d.x}, {"y", &d.y}}) {
        const json a = j.value(field, json::object());
        if (!a.is_object() || !a.value("parameter", json()).is_string() ||
            !a.value("values", json()).is_array()) {
            out.problems.push_back(
                {std::string("definition.") + field, "needs \"parameter\" and \"values\""});
            continue;
        }
        axis->parameter = a["parameter"].get<std::string>();
        for (const json& v : a["values"]) {
            if (v.is_number()) axis->values.push_back(v.get<double>());
        }
    }
    try {
        d.settings = attractorSettingsFromJson(j.value("settings", json::object()));
    } catch (const json::exception&) {
        out.problems.push_back({"definition.settings", "has a value of the wrong type"});
    }
    if (out.problems.empty()) {
        for (const Problem& p : validateBasinMap(d)) {
            out.problems.push_back({"definition." + p.field, p.message});
        }
    }
    if (out.problems.empty()) out.value = std::move(d);
    return out;
}

json basinShardToJson(const BasinMapDefinition& definition, const Shard& shard,
                      const std::vector<std::size_t>& cells, const BasinCellVerdicts& run) {
    json list = json::array();
    for (std::size_t k = 0; k < cells.size(); ++k) {
        if (run.cancelled[k])
            list.push_back({{"index", cells[k]}, {"cancelled", true}});
        else
            list.push_back({{"index", cells[k]}, {"verdict", runAttractorToJson(run.verdicts[k])}});
    }
    return {{"schema", 1},
            {"kind", "chainlab-basin-shard"},
            {"shard", std::to_string(shard.index) + "/" + std::to_string(shard.count)},
            {"definition", basinDefinitionToJson(definition)},
            {"cells", list}};
}

Parsed<BasinMap> mergeBasinShards(const std::vector<json>& parts, int threads) {
    Parsed<BasinMap> out;
    if (parts.empty()) {
        out.problems.push_back({"parts", "give at least one shard"});
        return out;
    }
    std::optional<BasinMapDefinition> definition;
    json definitionJson;
    std::vector<RunAttractor> verdicts;
    std::vector<char> cancelled;
    std::vector<std::size_t> owner;
    for (std::size_t p = 0; p < parts.size(); ++p) {
        const json& part = parts[p];
        const std::string name = "part " + std::to_string(p + 1);
        if (!part.is_object() || part.value("kind", std::string()) != "chainlab-basin-shard") {
            out.problems.push_back(
                {name, "is not a basin map shard (\"kind\": \"chainlab-basin-shard\")"});
            return out;
        }
        if (!definition) {
            const Parsed<BasinMapDefinition> d =
                basinDefinitionFromJson(part.value("definition", json()));
            if (!d.ok()) {
                for (const Problem& q : d.problems)
                    out.problems.push_back({name + ": " + q.field, q.message});
                return out;
            }
            definition = *d.value;
            definitionJson = basinDefinitionToJson(*definition);
            const std::size_t total = definition->cellCount();
            verdicts.resize(total);
            cancelled.assign(total, 1);
            owner.assign(total, parts.size());
        } else {
            const Parsed<BasinMapDefinition> d =
                basinDefinitionFromJson(part.value("definition", json()));
            if (!d.ok() || basinDefinitionToJson(*d.value) != definitionJson) {
                out.problems.push_back({name, "is a different basin map from part 1"});
                return out;
            }
        }
        for (const json& cell : part.value("cells", json::array())) {
            const std::size_t index = cell.value("index", owner.size());
            if (index >= owner.size()) {
                out.problems.push_back({name, "has a cell beyond the map"});
                return out;
            }
            if (owner[index] != parts.size()) {
                out.problems.push_back({name, "holds cell " + std::to_string(index) +
                                                  ", which part " +
                                                  std::to_string(owner[index] + 1) + " holds too"});
                return out;
            }
            owner[index] = p;
            if (cell.value("cancelled", false)) continue;
            if (!runAttractorFromJson(cell.value("verdict", json()), verdicts[index])) {
                out.problems.push_back({name, "cell " + std::to_string(index) + " has no verdict"});
                return out;
            }
            cancelled[index] = 0;
        }
    }
    const auto missing =
        static_cast<std::size_t>(std::count(owner.begin(), owner.end(), parts.size()));
    if (missing > 0) {
        out.problems.push_back({"parts", std::to_string(missing) + " of " +
                                             std::to_string(owner.size()) +
                                             " cells are in no part; is a shard missing?"});
        return out;
    }
    out.value = basinMapFromVerdicts(*definition, verdicts, cancelled, threads);
    return out;
}

}  // namespace chainlab
