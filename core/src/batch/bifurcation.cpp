#include "chainlab/batch/bifurcation.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <tuple>

#include <nlohmann/json.hpp>

#include "chainlab/files/scenario_json.hpp"
#include "chainlab/files/trace_csv.hpp"

namespace chainlab {

using nlohmann::json;

const char* directionName(SweepDirection direction) {
    return direction == SweepDirection::Up ? "up" : "down";
}

const char* directionsName(BifurcationDirections directions) {
    switch (directions) {
        case BifurcationDirections::Up:
            return "up";
        case BifurcationDirections::Down:
            return "down";
        case BifurcationDirections::Both:
            return "both";
    }
    return "both";
}

bool directionsFromName(const std::string& name, BifurcationDirections& directions) {
    for (auto d :
         {BifurcationDirections::Up, BifurcationDirections::Down, BifurcationDirections::Both}) {
        if (name == directionsName(d)) {
            directions = d;
            return true;
        }
    }
    return false;
}

std::vector<Problem> validateBifurcation(const BifurcationDefinition& d) {
    std::vector<Problem> problems;
    std::string error;
    const std::optional<SweepParameter> p = parseSweepParameter(d.parameter, &error);
    if (!p) {
        problems.push_back({"param", error});
    } else if (p->kind == SweepParameter::Kind::N) {
        problems.push_back({"param", "n cannot be continued: the state changes size"});
    } else if (p->kind == SweepParameter::Kind::X0All || p->kind == SweepParameter::Kind::X0One ||
               p->kind == SweepParameter::Kind::V0All || p->kind == SweepParameter::Kind::V0One) {
        problems.push_back({"param",
                            "the initial state is what a continuation carries over; sweep it with "
                            "`sweep` or `map` instead"});
    }
    using Kind = SweepParameter::Kind;
    if (p && (p->kind == Kind::Alpha || p->kind == Kind::Beta || p->kind == Kind::Gamma) &&
        d.base.chain.kind != ChainKind::Uniform) {
        problems.push_back(
            {"chain.uniform." + p->name, "sweeping " + p->name + " needs a uniform chain"});
    }
    if (d.values.empty()) problems.push_back({"values", "has no values"});
    for (double v : d.values) {
        if (!std::isfinite(v)) {
            problems.push_back({"values", "must be finite numbers"});
            break;
        }
    }
    if (d.oscillators.empty()) problems.push_back({"oscillators", "choose at least one"});
    for (std::size_t i : d.oscillators) {
        if (i != kLastOscillator && i > d.base.size()) {
            problems.push_back(
                {"oscillators", "oscillator " + std::to_string(i) +
                                    " does not exist (n = " + std::to_string(d.base.size()) + ")"});
        }
    }
    for (Problem problem : validateSectionSettings(d.section)) {
        problem.field = "section." + problem.field;
        problems.push_back(problem);
    }
    if (d.classification.maxPeriod < 1) {
        problems.push_back({"classification.max_period", "must be at least 1"});
    }
    if (!(d.classification.tolerance > 0)) {
        problems.push_back({"classification.tolerance", "must be positive"});
    }
    return problems;
}

std::size_t BifurcationResult::count(CellStatus status) const {
    std::size_t c = 0;
    for (const auto* cells : {&upCells, &downCells}) {
        for (const BifurcationCell& cell : *cells) c += cell.status == status ? 1 : 0;
    }
    return c;
}

namespace {

using Clock = std::chrono::steady_clock;

struct ProgressReporter {
    ProgressReporter(const BifurcationOptions& o, std::size_t total, Clock::time_point t0)
        : options(o), start(t0) {
        progress.total = total;
    }
    const BifurcationOptions& options;
    std::mutex mutex;
    SweepProgress progress;
    Clock::time_point start;

    void report(const BifurcationCell& cell) {
        std::lock_guard<std::mutex> lock(mutex);
        ++progress.done;
        if (cell.status == CellStatus::Failed) ++progress.failed;
        progress.elapsedSeconds = std::chrono::duration<double>(Clock::now() - start).count();
        // The directions run side by side: the rest takes the mean time per cell of one thread.
        const double perCell = progress.elapsedSeconds / static_cast<double>(progress.done);
        progress.remainingSeconds = perCell * static_cast<double>(progress.total - progress.done);
        if (options.onCell) options.onCell(cell, progress);
    }
};

std::size_t resolvedOscillator(std::size_t i, std::size_t n) {
    return i == kLastOscillator ? n : i;
}

// One direction: every cell from the end state of the last cell that finished.
void runDirection(const BifurcationDefinition& d, const SweepParameter& parameter,
                  SweepDirection direction, const std::vector<double>& values,
                  std::vector<BifurcationCell>& cells, const BifurcationOptions& options,
                  ProgressReporter& reporter) {
    const std::size_t n = d.base.size();
    std::vector<double> carried;  // [X, V] at the end of the last good cell
    for (std::size_t c = 0; c < values.size(); ++c) {
        BifurcationCell& cell = cells[c];
        cell.value = values[c];
        cell.direction = direction;
        if (options.cancel != nullptr && options.cancel->load()) {
            cell.status = CellStatus::Cancelled;
            reporter.report(cell);
            continue;
        }
        Scenario s = d.base;
        if (const std::optional<Problem> problem = applySweepParameter(s, parameter, values[c])) {
            cell.status = CellStatus::Failed;
            cell.message = toString(*problem);
            reporter.report(cell);
            continue;
        }
        if (carried.size() == 2 * n) {
            s.initialX.assign(carried.begin(), carried.begin() + static_cast<long>(n));
            s.initialV.assign(carried.begin() + static_cast<long>(n), carried.end());
            cell.continued = true;
        }
        const std::vector<Problem> invalid = validate(s);
        if (!invalid.empty()) {
            cell.status = CellStatus::Failed;
            cell.message = toString(invalid.front());
            reporter.report(cell);
            continue;
        }
        const StroboscopicSection section = stroboscopicSection(s, d.section, options.cancel);
        if (section.outcome.status == RunStatus::Cancelled) {
            cell.status = CellStatus::Cancelled;
            reporter.report(cell);
            continue;
        }
        if (section.outcome.status == RunStatus::Failed) {
            cell.status = CellStatus::Failed;
            cell.message = section.outcome.message;
            reporter.report(cell);
            continue;
        }
        for (std::size_t chosen : d.oscillators) {
            const std::size_t i = resolvedOscillator(chosen, n) - 1;
            std::vector<double> X(section.points()), V(section.points());
            for (std::size_t k = 0; k < section.points(); ++k) {
                X[k] = section.X(k, i);
                V[k] = section.V(k, i);
            }
            cell.X.push_back(std::move(X));
            cell.V.push_back(std::move(V));
        }
        cell.response = classifyResponse(section, d.classification);
        cell.status = CellStatus::Ok;
        cell.endState = section.endState;
        carried = section.endState;
        reporter.report(cell);
    }
}

}  // namespace

BifurcationResult runBifurcation(const BifurcationDefinition& d,
                                 const BifurcationOptions& options) {
    const Clock::time_point start = Clock::now();
    BifurcationResult result;
    result.definition = d;
    const bool up = d.directions != BifurcationDirections::Down;
    const bool down = d.directions != BifurcationDirections::Up;
    std::vector<double> sorted = d.values;
    std::sort(sorted.begin(), sorted.end());
    if (up) result.up = sorted;
    if (down) result.down.assign(sorted.rbegin(), sorted.rend());
    result.upCells.resize(result.up.size());
    result.downCells.resize(result.down.size());
    const std::vector<Problem> problems = validateBifurcation(d);
    if (!problems.empty()) {
        for (auto [values, cells, direction] :
             {std::tuple{&result.up, &result.upCells, SweepDirection::Up},
              {&result.down, &result.downCells, SweepDirection::Down}}) {
            for (std::size_t c = 0; c < values->size(); ++c) {
                (*cells)[c].value = (*values)[c];
                (*cells)[c].direction = direction;
                (*cells)[c].status = CellStatus::Failed;
                (*cells)[c].message = toString(problems.front());
            }
        }
        return result;
    }
    const SweepParameter parameter = *parseSweepParameter(d.parameter);
    ProgressReporter reporter(options, result.up.size() + result.down.size(), start);
    const int directions = (up ? 1 : 0) + (down ? 1 : 0);
    const int wanted = options.threads > 0 ? options.threads : omp_get_max_threads();
    result.threads = std::max(1, std::min(directions, wanted));
#pragma omp parallel for schedule(static, 1) num_threads(result.threads)
    for (int k = 0; k < 2; ++k) {
        if (k == 0 && up) {
            runDirection(d, parameter, SweepDirection::Up, result.up, result.upCells, options,
                         reporter);
        } else if (k == 1 && down) {
            runDirection(d, parameter, SweepDirection::Down, result.down, result.downCells, options,
                         reporter);
        }
    }
    result.wallSeconds = std::chrono::duration<double>(Clock::now() - start).count();
    return result;
}

std::string bifurcationCsv(const BifurcationResult& result) {
    const BifurcationDefinition& d = result.definition;
    std::string text = "parameter,direction,oscillator,X,V\n";
    for (const auto* cells : {&result.upCells, &result.downCells}) {
        for (const BifurcationCell& cell : *cells) {
            if (cell.status != CellStatus::Ok) continue;
            const std::string prefix =
                formatDouble(cell.value) + "," + directionName(cell.direction) + ",";
            for (std::size_t j = 0; j < cell.X.size(); ++j) {
                const std::string oscillator =
                    std::to_string(resolvedOscillator(d.oscillators[j], d.base.size()));
                for (std::size_t k = 0; k < cell.X[j].size(); ++k) {
                    text += prefix + oscillator + "," + formatDouble(cell.X[j][k]) + "," +
                            formatDouble(cell.V[j][k]) + "\n";
                }
            }
        }
    }
    return text;
}

json bifurcationResultToJson(const BifurcationResult& result) {
    const BifurcationDefinition& d = result.definition;
    json oscillators = json::array();
    for (std::size_t i : d.oscillators) oscillators.push_back(resolvedOscillator(i, d.base.size()));
    json definition = {
        {"base", scenarioToJson(d.base)},
        {"parameter", d.parameter},
        {"values", d.values},
        {"direction", directionsName(d.directions)},
        {"oscillators", oscillators},
        {"section",
         {{"transient_periods", d.section.transientPeriods},
          {"periods", d.section.periods},
          {"phase", d.section.phase}}},
        {"classification",
         {{"max_period", d.classification.maxPeriod}, {"tolerance", d.classification.tolerance}}}};
    json cells = json::array();
    for (const auto* list : {&result.upCells, &result.downCells}) {
        for (const BifurcationCell& cell : *list) {
            json c = {{"value", cell.value},
                      {"direction", directionName(cell.direction)},
                      {"status", cellStatusName(cell.status)},
                      {"continued", cell.continued}};
            if (!cell.message.empty()) c["message"] = cell.message;
            if (cell.status == CellStatus::Ok) {
                c["classification"] = classificationToJson(cell.response);
                json points = json::array();
                for (std::size_t j = 0; j < cell.X.size(); ++j) {
                    points.push_back(
                        {{"oscillator", oscillators[j]}, {"X", cell.X[j]}, {"V", cell.V[j]}});
                }
                c["points"] = points;
                c["end_state"] = cell.endState;
            }
            cells.push_back(c);
        }
    }
    return {{"schema", 1},    {"kind", "chainlab-bifurcation"},     {"definition", definition},
            {"cells", cells}, {"wall_seconds", result.wallSeconds}, {"threads", result.threads}};
}

namespace {

// A number of the document, NaN for null (how NaN and infinities are written) or absent.
double numberOr(const json& j, const char* key, double fallback = kNotComputed) {
    if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return fallback;
    return j[key].get<double>();
}

bool numbers(const json& j, std::vector<double>& out) {
    if (!j.is_array()) return false;
    out.clear();
    for (const json& v : j) {
        if (!v.is_number()) return false;
        out.push_back(v.get<double>());
    }
    return true;
}

Parsed<BifurcationResult> readResult(const json& j) {
    Parsed<BifurcationResult> out;
    auto fail = [&](const std::string& field, const std::string& message) {
        out.problems.push_back({field, message});
        return out;
    };
    if (!j.is_object() || j.value("kind", std::string()) != "chainlab-bifurcation") {
        return fail("kind",
                    "not a ChainLab bifurcation result (\"kind\": \"chainlab-bifurcation\")");
    }
    if (j.value("schema", 0) != 1) return fail("schema", "must be 1");
    const json def = j.value("definition", json());
    if (!def.is_object()) return fail("definition", "must be an object");
    BifurcationResult r;
    BifurcationDefinition& d = r.definition;
    const Parsed<Scenario> base = scenarioFromJson(def.value("base", json()));
    if (!base.ok()) {
        for (const Problem& p : base.problems)
            out.problems.push_back({"definition.base." + p.field, p.message});
        return out;
    }
    d.base = *base.value;
    d.parameter = def.value("parameter", std::string());
    if (!numbers(def.value("values", json()), d.values)) {
        return fail("definition.values", "must be an array of numbers");
    }
    if (!directionsFromName(def.value("direction", std::string()), d.directions)) {
        return fail("definition.direction", "must be \"up\", \"down\" or \"both\"");
    }
    d.oscillators.clear();
    for (const json& o : def.value("oscillators", json::array())) {
        if (!o.is_number_unsigned() || o.get<std::size_t>() < 1) {
            return fail("definition.oscillators", "must be oscillators 1..n");
        }
        d.oscillators.push_back(o.get<std::size_t>());
    }
    const json section = def.value("section", json::object());
    d.section.transientPeriods = section.value("transient_periods", d.section.transientPeriods);
    d.section.periods = section.value("periods", d.section.periods);
    d.section.phase = section.value("phase", d.section.phase);
    const json classification = def.value("classification", json::object());
    d.classification.maxPeriod = classification.value("max_period", d.classification.maxPeriod);
    d.classification.tolerance = classification.value("tolerance", d.classification.tolerance);
    for (const Problem& p : validateBifurcation(d)) {
        out.problems.push_back({"definition." + p.field, p.message});
    }
    if (!out.problems.empty()) return out;
    const json cells = j.value("cells", json());
    if (!cells.is_array()) return fail("cells", "must be an array");
    const std::size_t n = d.base.size();
    for (std::size_t k = 0; k < cells.size(); ++k) {
        const json& c = cells[k];
        const std::string field = "cells[" + std::to_string(k) + "]";
        if (!c.is_object()) return fail(field, "must be an object");
        BifurcationCell cell;
        cell.value = numberOr(c, "value");
        const std::string direction = c.value("direction", std::string());
        if (direction != "up" && direction != "down") {
            return fail(field + ".direction", "must be \"up\" or \"down\"");
        }
        cell.direction = direction == "up" ? SweepDirection::Up : SweepDirection::Down;
        const std::string status = c.value("status", std::string());
        bool known = false;
        for (CellStatus s :
             {CellStatus::Pending, CellStatus::Ok, CellStatus::Failed, CellStatus::Cancelled}) {
            if (status == cellStatusName(s)) {
                cell.status = s;
                known = true;
            }
        }
        if (!known) return fail(field + ".status", "unknown \"" + status + "\"");
        cell.message = c.value("message", std::string());
        cell.continued = c.value("continued", false);
        if (cell.status == CellStatus::Ok) {
            const json points = c.value("points", json());
            if (!points.is_array() || points.size() != d.oscillators.size()) {
                return fail(field + ".points", "needs one entry per oscillator");
            }
            for (const json& p : points) {
                std::vector<double> X, V;
                if (!p.is_object() || !numbers(p.value("X", json()), X) ||
                    !numbers(p.value("V", json()), V) || X.size() != V.size()) {
                    return fail(field + ".points", "needs arrays X and V of one length");
                }
                cell.X.push_back(std::move(X));
                cell.V.push_back(std::move(V));
            }
            if (c.contains("end_state") &&
                (!numbers(c["end_state"], cell.endState) || cell.endState.size() != 2 * n)) {
                return fail(field + ".end_state",
                            "must hold 2n = " + std::to_string(2 * n) + " numbers");
            }
            if (!classificationFromJson(c.value("classification", json::object()), cell.response)) {
                return fail(field + ".classification", "unknown response class");
            }
        }
        (cell.direction == SweepDirection::Up ? r.up : r.down).push_back(cell.value);
        (cell.direction == SweepDirection::Up ? r.upCells : r.downCells).push_back(std::move(cell));
    }
    r.wallSeconds = numberOr(j, "wall_seconds", 0.0);
    r.threads = j.value("threads", 1);
    out.value = std::move(r);
    return out;
}

}  // namespace

Parsed<BifurcationResult> bifurcationResultFromJson(const json& j) {
    try {
        return readResult(j);
    } catch (const json::exception& e) {  // a key of the wrong type
        Parsed<BifurcationResult> out;
        out.problems.push_back({"bifurcation", std::string("malformed: ") + e.what()});
        return out;
    }
}

}  // namespace chainlab
