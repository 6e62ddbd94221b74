#include "chainlab/sweep.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <mutex>

#include <nlohmann/json.hpp>

#include "chainlab/analysis.hpp"
#include "chainlab/batch.hpp"
#include "chainlab/lyapunov.hpp"
#include "chainlab/predictions.hpp"
#include "chainlab/simulate.hpp"

namespace chainlab {

using json = nlohmann::json;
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

const char* cellStatusName(CellStatus status) {
    switch (status) {
        case CellStatus::Pending:
            return "pending";
        case CellStatus::Ok:
            return "ok";
        case CellStatus::Failed:
            return "failed";
        case CellStatus::Cancelled:
            return "cancelled";
    }
    return "?";
}

std::size_t SweepResult::count(CellStatus status) const {
    return static_cast<std::size_t>(std::count_if(
        cells.begin(), cells.end(), [&](const SweepCell& c) { return c.status == status; }));
}

namespace {

// The cell's figures from a finished run of its scenario s; false (cell failed) when the run
// was too short for the steady-state window.
void fillCell(const SweepDefinition& d, const Scenario& s, const SteadyStateSummary& summary,
              SweepCell& cell) {
    if (!summary.valid) {
        cell.status = CellStatus::Failed;
        cell.message = "run too short for the steady-state window (τ_end below " +
                       std::to_string(s.analysis.windowPeriods + 1) + " periods)";
        return;
    }
    for (std::size_t k = 0; k < d.oscillators.size(); ++k) {
        const std::size_t i = d.oscillators[k] == kLastOscillator ? s.size() : d.oscillators[k];
        if (i < 1 || i > summary.oscillators.size()) continue;  // beyond this cell's n
        const OscillatorSummary& o = summary.oscillators[i - 1];
        CellOscillator& c = cell.oscillators[k];
        c.i = i;
        c.dtauMax = o.dtauMax;
        c.rMax = o.rMax;
        c.dtauMaxNeighbour = o.dtauMaxNeighbour;
        c.rMaxNeighbour = o.rMaxNeighbour;
        c.amplitude = o.amplitude;
        c.harmonicAmplitude = o.harmonicAmplitude;
        c.range = o.range;
        c.regime = o.regimeVsExciter;
        c.regimeNeighbour = o.regime;
    }
    cell.response = summary.response;
    cell.status = CellStatus::Ok;
}

bool needsChaosTest(const SweepDefinition& d, const SweepCell& cell) {
    return d.lyapunovPeriods > 0 && cell.status == CellStatus::Ok && cell.response &&
           cell.response->kind != ResponseKind::Periodic;
}

// The largest exponent of the cell's attractor, from the state its run ended in (τ_end).
void testForChaos(const SweepDefinition& d, const Scenario& s, const std::vector<double>& endState,
                  SweepCell& cell, const std::atomic<bool>* cancel) {
    const double lambda = largestExponentFrom(s, endState, s.run.tauEnd, d.lyapunovPeriods, cancel);
    if (std::isfinite(lambda)) applyLargestLyapunov(*cell.response, lambda);
}

// The cell of a run that ended (finished, failed or cancelled).
void cellFromOutcome(const SweepDefinition& d, const Scenario& s, const RunOutcome& outcome,
                     const SteadyStateSummary& summary, SweepCell& cell) {
    cell.Omega = s.excitation.Omega;
    if (outcome.status == RunStatus::Cancelled) {
        cell.status = CellStatus::Cancelled;
    } else if (outcome.status == RunStatus::Failed) {
        cell.status = CellStatus::Failed;
        cell.message = outcome.message;
    } else {
        fillCell(d, s, summary, cell);
    }
}

}  // namespace

SweepCell runSweepCell(const SweepDefinition& d, std::size_t index,
                       const std::atomic<bool>* cancel) {
    SweepCell cell;
    cell.values = cellValues(d, index);
    cell.oscillators.resize(d.oscillators.size());
    const Parsed<Scenario> parsed = cellScenario(d, index);
    if (!parsed.ok()) {
        cell.status = CellStatus::Failed;
        cell.message = parsed.problems.empty() ? "invalid" : toString(parsed.problems.front());
        return cell;
    }
    const BatchResult run = runAnalysed(*parsed.value, cancel);
    cellFromOutcome(d, *parsed.value, run.outcome, run.summary, cell);
    if (needsChaosTest(d, cell)) testForChaos(d, *parsed.value, run.endState, cell, cancel);
    return cell;
}

SweepResult runSweep(const SweepDefinition& d, const SweepOptions& options) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    SweepResult result;
    result.definition = d;
    const std::vector<Problem> problems = validateSweep(d);
    const std::size_t total = d.cellCount();
    result.cells.resize(total);
    for (std::size_t k = 0; k < total; ++k) {
        result.cells[k].values = cellValues(d, k);
        result.cells[k].oscillators.resize(d.oscillators.size());
    }
    std::vector<std::size_t> toRun = options.cells;
    if (toRun.empty()) {
        toRun.resize(total);
        for (std::size_t k = 0; k < total; ++k) toRun[k] = k;
    }
    toRun.erase(
        std::remove_if(toRun.begin(), toRun.end(), [&](std::size_t k) { return k >= total; }),
        toRun.end());
    if (!problems.empty()) {
        for (std::size_t k : toRun) {
            result.cells[k].status = CellStatus::Failed;
            result.cells[k].message = toString(problems.front());
        }
        return result;
    }
    const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
    result.threads = threads;
    SweepProgress progress;
    progress.total = toRun.size();
    std::mutex progressMutex;
    // Called once per cell, after it is stored, from any worker thread.
    auto cellDone = [&](std::size_t index) {
        const std::lock_guard<std::mutex> lock(progressMutex);
        ++progress.done;
        if (result.cells[index].status == CellStatus::Failed) ++progress.failed;
        progress.elapsedSeconds = std::chrono::duration<double>(Clock::now() - start).count();
        progress.remainingSeconds = progress.elapsedSeconds *
                                    static_cast<double>(progress.total - progress.done) /
                                    static_cast<double>(progress.done);
        if (options.onCell) {
            try {
                options.onCell(index, result.cells[index], progress);
            } catch (...) {
                // A failing observer must not abort the sweep.
            }
        }
    };

    // The valid cells as one batch (SIMD lanes for short chains, both cores); a cell whose
    // values cannot be applied fails alone.
    std::vector<Scenario> scenarios;
    std::vector<std::size_t> batchCells;
    for (std::size_t k : toRun) {
        Parsed<Scenario> parsed = cellScenario(d, k);
        if (parsed.ok()) {
            scenarios.push_back(std::move(*parsed.value));
            batchCells.push_back(k);
            continue;
        }
        result.cells[k].status = CellStatus::Failed;
        result.cells[k].message =
            parsed.problems.empty() ? "invalid" : toString(parsed.problems.front());
        cellDone(k);
    }
    BatchOptions batch;
    batch.threads = threads;
    batch.cancel = options.cancel;
    // Cells that need a chaos test wait for it (after the batch, in parallel) to be done.
    std::vector<std::pair<std::size_t, std::vector<double>>> chaosTests;
    batch.onResult = [&](std::size_t j, const BatchResult& run, const BatchProgress&) {
        SweepCell& cell = result.cells[batchCells[j]];
        cellFromOutcome(d, scenarios[j], run.outcome, run.summary, cell);
        if (needsChaosTest(d, cell)) {
            chaosTests.emplace_back(j, run.endState);
            return;
        }
        cellDone(batchCells[j]);
    };
    runBatch(scenarios, batch);
    const auto tests = static_cast<std::ptrdiff_t>(chaosTests.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (std::ptrdiff_t t = 0; t < tests; ++t) {
        const auto& [j, endState] = chaosTests[static_cast<std::size_t>(t)];
        testForChaos(d, scenarios[j], endState, result.cells[batchCells[j]], options.cancel);
        cellDone(batchCells[j]);
    }
    result.wallSeconds = std::chrono::duration<double>(Clock::now() - start).count();
    return result;
}

// ---------------------------------------------------------------------------------------------
// CSV and JSON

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
